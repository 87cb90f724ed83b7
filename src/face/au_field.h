#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "face/face_rig.h"

// What one AU of a rig does to each point of a head, for the rig editor's heat map and arrows
// and for "which AUs move this point": the displacement the rig's own deform() gives at full
// intensity (both sides), so that every kind of AU (linear terms, jaw, lids, eyes, head) shows,
// masks and the eyeball guard included.
namespace mien {

// One AU over one part of the head, per vertex of that part.
struct AuField {
    int au = 0;
    int part = -1;
    // The seed's density φ as the rig applies it: the length of the displacement at full
    // intensity, in face units (one unit = the interocular distance). 0 where the AU does not
    // move the vertex.
    std::vector<float> density;
    // The seed's direction ψ: the displacement's unit direction in model space (zero where
    // density is 0).
    std::vector<glm::vec3> direction;
    float peak = 0.0f;  // the largest density
};

// The field of `au` over `part` of the rig's head (-1: its skin). An AU the rig does not move,
// or a part the head has not, gives densities of 0.
AuField au_field(const FaceRig& rig, int au, int part = -1);

struct AuAtVertex {
    int au = 0;
    float density = 0.0f;  // face units at full intensity
};

// The AUs of mien's catalogue that move `vertex` of `part` by at least `threshold` face units at
// full intensity, strongest first (ties by AU number).
std::vector<AuAtVertex> aus_moving_vertex(const FaceRig& rig, int part, std::uint32_t vertex,
                                          float threshold = 1e-3f);

}  // namespace mien
