#pragma once

#include "face/face_rig.h"

// For tests that open, close and press the lips of a rigged face.
namespace mien::testing {

// Vertical gap between the lips at the midline: the upper lip's lowest front point minus the
// lower lip's highest, among skin vertices near x = 0 in front of the teeth (negative: they
// pass through each other).
float lip_gap(const FaceRig& rig, const Pose& pose);

}  // namespace mien::testing
