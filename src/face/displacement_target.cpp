#include "face/displacement_target.h"

#include <limits>

#include <glm/geometric.hpp>

#include "face/face_rig_deform.h"
#include "face/point_grid.h"
#include "facs/au_frame.h"

namespace mien {
namespace {

// The parts a target is measured on: the skin for the linear AUs and the lids, the lower teeth
// for the jaw, the eyeballs for the eyes. Inner parts (the mouth's inside, gums) are shaped too
// differently from head to head to be worth fitting.
bool measured_kind(PartKind kind) {
    return kind == PartKind::skin || kind == PartKind::teeth_lower || kind == PartKind::eye_left ||
           kind == PartKind::eye_right;
}

}  // namespace

DisplacementTarget rig_target(const FaceRig& rig, const FaceRig& other, int au) {
    DisplacementTarget target;
    target.au = au;
    AuFrame frame;
    if (au == 30) {
        frame.set(au, Side::left, 1.0f);
        target.right = false;
    } else {
        frame.set(au, Side::both, 1.0f);
    }
    Pose pose = make_pose(other);
    deform_positions(other, frame, pose);
    for (std::size_t p = 0; p < rig.rest_positions.size(); ++p) {
        if (!measured_kind(rig.kinds[p]) || p >= pose.positions.size())
            continue;
        for (std::size_t i = 0; i < rig.rest_positions[p].size(); ++i) {
            target.rest.push_back(rig.rest_positions[p][i]);
            target.displacement.push_back(pose.positions[p][i] - other.rest_positions[p][i]);
            target.kinds.push_back(rig.kinds[p]);
        }
    }
    target.source = "another rig";
    return target;
}

void match_target_kinds(DisplacementTarget& target, const FaceRig& rig, float max_distance) {
    std::vector<glm::vec3> points;
    std::vector<PartKind> kinds;
    for (std::size_t p = 0; p < rig.rest_positions.size(); ++p) {
        for (const glm::vec3& v : rig.rest_positions[p]) {
            points.push_back(v);
            kinds.push_back(rig.kinds[p]);
        }
    }
    const PointGrid grid(std::move(points));
    target.kinds.assign(target.rest.size(), PartKind::other);
    for (std::size_t i = 0; i < target.rest.size(); ++i) {
        const std::int64_t k = grid.nearest(target.rest[i], max_distance);
        if (k >= 0)
            target.kinds[i] = kinds[static_cast<std::size_t>(k)];
    }
}

DisplacementTarget carry_target(const DisplacementTarget& source, const FaceRig& source_rig,
                                const FaceRig& destination, float reach) {
    // The source's points in its face frame, one grid per kind (the skin's split at the mouth
    // line, so that a lip never takes the other lip's motion: they touch at rest).
    enum Bin { skin_above, skin_below, teeth, eye_left, eye_right, bins };
    auto bin_of = [](PartKind kind, float above) -> int {
        switch (kind) {
            case PartKind::skin:
                return above >= 0.5f ? skin_above : skin_below;
            case PartKind::teeth_lower:
                return teeth;
            case PartKind::eye_left:
                return eye_left;
            case PartKind::eye_right:
                return eye_right;
            default:
                return -1;
        }
    };
    std::vector<glm::vec3> points[bins];
    std::vector<glm::vec3> moves[bins];
    for (std::size_t i = 0; i < source.rest.size() && i < source.kinds.size(); ++i) {
        const glm::vec3 v = source_rig.frame.to_frame(source.rest[i]);
        const RigPointWeights w = rig_point_weights(source_rig, v, source.kinds[i]);
        const int b =
            bin_of(source.kinds[i], w.mask[static_cast<std::size_t>(RigMask::above_mouth)]);
        if (b < 0)
            continue;
        points[b].push_back(v);
        moves[b].push_back(source_rig.frame.direction_to_frame(source.displacement[i]) /
                           source_rig.frame.scale);
    }
    std::vector<PointGrid> grids;
    for (int b = 0; b < bins; ++b)
        grids.emplace_back(points[b]);

    DisplacementTarget out;
    out.au = source.au;
    out.left = source.left;
    out.right = source.right;
    out.dense = source.dense;
    out.source = source.source + " (carried)";
    for (std::size_t p = 0; p < destination.rest_positions.size(); ++p) {
        const PartKind kind = destination.kinds[p];
        if (!measured_kind(kind))
            continue;
        for (const glm::vec3& rest : destination.rest_positions[p]) {
            const glm::vec3 v = destination.frame.to_frame(rest);
            const RigPointWeights w = rig_point_weights(destination, v, kind);
            const int b = bin_of(kind, w.mask[static_cast<std::size_t>(RigMask::above_mouth)]);
            if (b < 0 || points[b].empty())
                continue;
            const std::int64_t k = grids[static_cast<std::size_t>(b)].nearest(v, reach);
            if (k < 0)
                continue;
            out.rest.push_back(rest);
            out.displacement.push_back(
                destination.frame.direction_to_model(moves[b][static_cast<std::size_t>(k)]) *
                destination.frame.scale);
            out.kinds.push_back(kind);
        }
    }
    return out;
}

}  // namespace mien
