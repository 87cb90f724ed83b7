#include "face/face_model.h"

#include <glm/geometric.hpp>

namespace mien {

const char* part_kind_name(PartKind kind) {
    switch (kind) {
        case PartKind::skin:
            return "skin";
        case PartKind::eye_left:
            return "eye_left";
        case PartKind::eye_right:
            return "eye_right";
        case PartKind::teeth_upper:
            return "teeth_upper";
        case PartKind::teeth_lower:
            return "teeth_lower";
        case PartKind::tongue:
            return "tongue";
        case PartKind::mouth_cavity:
            return "mouth_cavity";
        case PartKind::other:
            break;
    }
    return "other";
}

std::size_t FaceModel::vertex_count() const {
    std::size_t n = 0;
    for (const MeshPart& p : parts)
        n += p.positions.size();
    return n;
}

std::size_t FaceModel::triangle_count() const {
    std::size_t n = 0;
    for (const MeshPart& p : parts)
        n += p.indices.size() / 3;
    return n;
}

Pose rest_pose(const FaceModel& model) {
    Pose pose;
    for (const MeshPart& p : model.parts) {
        pose.positions.push_back(p.positions);
        pose.normals.push_back(p.normals);
    }
    return pose;
}

void compute_normals(const std::vector<glm::vec3>& positions,
                     const std::vector<std::uint32_t>& indices, std::vector<glm::vec3>& normals) {
    normals.assign(positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        // The cross product's length is twice the triangle's area: area weighting for free.
        const glm::vec3 n = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
        normals[a] += n;
        normals[b] += n;
        normals[c] += n;
    }
    for (glm::vec3& n : normals) {
        const float length = glm::length(n);
        n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

}  // namespace mien
