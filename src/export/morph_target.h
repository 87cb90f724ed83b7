#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace mien {

// One shape of a face as an exporter writes it: for every part it moves, the vertices it moves
// and their displacement at weight 1 (model units) and the change of their normals. A weight w
// adds w times the deltas to the rest head, as glTF morph targets do. Whatever made the shape
// (mien's AU rig, later a face's own sculpted shapes) is forgotten here: exporters see only this.
struct MorphTargetPart {
    int part = 0;                            // index into FaceModel::parts
    std::vector<std::uint32_t> vertices;     // strictly increasing
    std::vector<glm::vec3> position_deltas;  // one per vertex in `vertices`
    std::vector<glm::vec3> normal_deltas;    // one per vertex in `vertices`
};

struct MorphTarget {
    std::string name;                    // unique within a set: "AU12_L"
    std::vector<MorphTargetPart> parts;  // only the parts it moves, in part order
};

}  // namespace mien
