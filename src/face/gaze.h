#pragma once

#include <glm/vec3.hpp>

#include "face/face_rig.h"
#include "facs/au_frame.h"

// Where the eyes look when an expression does not say: a portrait's subject looks at the camera,
// so a three-quarter still has its eyes turned toward the viewer, not along the head.
namespace mien {

// Adds to `frame` the gaze AUs of `rig` (its `eye` motions: AU61/62 turn, AU63/64 raise or lower)
// that turn the eyes toward `direction` (model coordinates, from the head toward what it looks
// at; need not be unit). Unchanged, and false, when the frame already turns the eyes (any of the
// rig's gaze AUs above zero: the expression's own gaze wins) or the rig has no eye motions. The
// eyes turn at most as far as the rig's full intensity (30 degrees on mien's rig): a camera
// further round is looked toward, as a person would before turning the head.
bool look_toward(const FaceRig& rig, glm::vec3 direction, AuFrame& frame);

}  // namespace mien
