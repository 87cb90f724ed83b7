#include "face/au_field.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "face/face_rig_deform.h"
#include "facs/action_unit.h"

namespace mien {
namespace {

AuFrame full(int au) {
    AuFrame frame;
    frame.set(au, Side::both, 1.0f);
    return frame;
}

}  // namespace

AuField au_field(const FaceRig& rig, int au, int part) {
    AuField field;
    field.au = au;
    field.part = part < 0 ? rig.skin_part : part;
    if (field.part < 0 || static_cast<std::size_t>(field.part) >= rig.rest_positions.size())
        return field;
    const auto& rest = rig.rest_positions[static_cast<std::size_t>(field.part)];
    field.density.assign(rest.size(), 0.0f);
    field.direction.assign(rest.size(), glm::vec3(0.0f));
    if (!find_au(au))
        return field;
    Pose pose = make_pose(rig);
    deform_positions(rig, full(au), pose);
    const auto& moved = pose.positions[static_cast<std::size_t>(field.part)];
    for (std::size_t i = 0; i < rest.size(); ++i) {
        const glm::vec3 d = moved[i] - rest[i];
        const float length = glm::length(d);
        if (length <= 0.0f)
            continue;
        field.density[i] = length / rig.frame.scale;
        field.direction[i] = d / length;
        field.peak = std::max(field.peak, field.density[i]);
    }
    return field;
}

std::vector<AuAtVertex> aus_moving_vertex(const FaceRig& rig, int part, std::uint32_t vertex,
                                          float threshold) {
    std::vector<AuAtVertex> out;
    if (part < 0 || static_cast<std::size_t>(part) >= rig.rest_positions.size() ||
        vertex >= rig.rest_positions[static_cast<std::size_t>(part)].size())
        return out;
    const glm::vec3 rest = rig.rest_positions[static_cast<std::size_t>(part)][vertex];
    Pose pose = make_pose(rig);
    for (const ActionUnit& au : au_catalogue()) {
        deform_positions(rig, full(au.number), pose);
        const float density =
            glm::length(pose.positions[static_cast<std::size_t>(part)][vertex] - rest) /
            rig.frame.scale;
        if (density >= threshold)
            out.push_back({au.number, density});
    }
    std::stable_sort(out.begin(), out.end(), [](const AuAtVertex& a, const AuAtVertex& b) {
        return a.density > b.density;
    });
    return out;
}

}  // namespace mien
