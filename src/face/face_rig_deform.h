#pragma once

#include <cstdint>
#include <vector>

#include "face/face_model.h"
#include "face/face_rig.h"
#include "facs/au_frame.h"

// Applying AU values to a rig's head: the rig (face/face_rig.h) is built once; these turn each
// frame's AU intensities into a Pose of it. None allocates or fails once given a make_pose() pose.

namespace mien {

// Limits of the lid closure all AUs together may ask for (several closing AUs still close the eye
// once; an upper lid opens at most by the turn that would close it, which bares white above the
// iris), and the lift of a closing upper lid (a share of its distance from the eye centre at
// closure 1, scaled by the point's lid weight) so that it rides over the lower one.
inline constexpr float kUpperClosureMin = -1.0f, kUpperClosureMax = 1.0f;
inline constexpr float kLowerClosureMin = -0.3f, kLowerClosureMax = 1.0f;
inline constexpr float kUpperLidLift = 0.04f;

// Which intensity drives a motion of an AU on a side (both = the larger).
float intensity(const AuFrame& frame, int slot, RigSide side);

// A Pose shaped for this rig, at rest.
Pose make_pose(const FaceRig& rig);

// Deforms the rest head by the frame: linear AUs added (skin they push into an eyeball stopped
// just outside it: face/eyeball_guard.h), then jaw (lower teeth, tongue and mouth
// inside with it), the tongue's own motion, lids, eyes and head (that order, always), then smooth
// normals; the pose's wrinkles are those the frame drives. `out` must come from make_pose() (its
// buffers are reused: no allocation). The same frame always gives the same pose.
void deform(const FaceRig& rig, const AuFrame& frame, Pose& out);

// Which parts of a pose a stage touches: parts[p] != 0 for part p; empty means every part.
using PartMask = std::vector<std::uint8_t>;

// deform_positions' stages one at a time, each on the parts `parts` marks, for a face whose own
// sculpted shapes take some AUs from the rig on some of its parts (face/own_shapes.h): the rest
// pose; the linear terms (and the eyeball guard, when the skin is among the parts); the motions
// (jaw, tongue, lids, eyes, head). deform_positions is the three on every part, with the
// frame's wrinkles. None allocates.
void copy_rest_pose(const FaceRig& rig, Pose& out);
void add_linear_terms(const FaceRig& rig, const AuFrame& frame, Pose& out,
                      const PartMask& parts = {});
void apply_rig_motions(const FaceRig& rig, const AuFrame& frame, Pose& out,
                       const PartMask& parts = {});

// The two halves of deform(), for callers (and benchmarks) that need only one.
void deform_positions(const FaceRig& rig, const AuFrame& frame, Pose& out);
void update_normals(const FaceRig& rig, Pose& pose);

// The reference evaluation the seed's ShowAUs did: every AU's φ and ψ at every vertex, every
// frame, with no precomputed support, and the non-linear weights evaluated afresh. Slow; used by
// tests (deform_positions must match it within 1e-5 model units) and as the benchmark baseline.
void deform_positions_naive(const FaceRig& rig, const AuFrame& frame, Pose& out);

}  // namespace mien
