#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "face/face_model.h"
#include "face/face_rig.h"
#include "face/landmarks.h"
#include "face/rig_data.h"
#include "source/diagnostic.h"

// What an AU does to a head, measured: points of the head at rest and how far each moves when the
// AU is applied at full intensity on the sides it names. The rig fit (face/rig_fit.h) fits the
// rig's parameters to it. Targets come from a head's own sculpted shapes through a shape mapping
// (face/sculpted_shapes.h), from a marker file (face/marker_file.h), from another rig
// (rig_target below), or carried from another head (carry_target below).
namespace mien {

struct DisplacementTarget {
    int au = 0;
    bool left = true, right = true;  // the sides the AU is applied on
    // The head's own model units (metres), parallel arrays: a point at rest and its displacement.
    std::vector<glm::vec3> rest, displacement;
    // The part each point lies on, when the target knows it (empty: found by matching the points to
    // the head the fit runs on).
    std::vector<PartKind> kinds;
    bool dense = true;   // covers a head's vertices (a picture of it can be made), not markers
    std::string source;  // what it is, for reports: "mouthSmile_L 1 + mouthSmile_R 1"
};

// The field another rig gives AU `au` on the head `rig` is bound to (`other` bound to the same
// head): every vertex of the skin, lower teeth and eyes, at full intensity on both sides (AU30 on
// the subject's left, its sides being its direction).
DisplacementTarget rig_target(const FaceRig& rig, const FaceRig& other, int au);

// `source`, measured on the head whose landmarks are `source_landmarks`, carried to the head of
// `destination` through the landmark-normalised face frame: each destination vertex (skin, lower
// teeth, eyes) takes the displacement of the nearest source point of the same kind on the same
// side of the mouth line, within `reach` face units (0.12: 7.5 mm on a 63 mm interocular
// distance), scaled by the ratio of the two faces' sizes; vertices without one are left out.
// The source's kinds must be known (match_target_kinds).
DisplacementTarget carry_target(const DisplacementTarget& source, const FaceRig& source_rig,
                                const FaceRig& destination, float reach = 0.12f);

// The parts of `target`'s points, from the nearest vertex of the head `rig` is bound to within
// `max_distance` metres (PartKind::other beyond it). Sets target.kinds.
void match_target_kinds(DisplacementTarget& target, const FaceRig& rig, float max_distance);

}  // namespace mien
