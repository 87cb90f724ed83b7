#include "export/own_shape_targets.h"

#include <algorithm>

#include "face/face_rig_deform.h"

namespace mien {
namespace {

// Whether the group that holds `part` takes the AU on the side `side` drives from the rig.
bool taken(const OwnShapes& shapes, int part, const AuMorphTargets::Drive& drive) {
    for (const OwnShapes::Group& g : shapes.groups) {
        if (static_cast<std::size_t>(part) >= g.parts.size() ||
            !g.parts[static_cast<std::size_t>(part)])
            continue;
        const auto s = static_cast<std::size_t>(drive.slot);
        switch (drive.side) {
            case RigSide::left:
                return g.left[s];
            case RigSide::right:
                return g.right[s];
            case RigSide::both:
                return g.left[s] || g.right[s];
        }
    }
    return false;
}

}  // namespace

OwnShapeMorphTargets build_own_shape_targets(const FaceRig& rig, const OwnShapes& shapes) {
    OwnShapeMorphTargets out;
    for (const OwnShapes::Shape& shape : shapes.shapes) {
        MorphTarget target{shape.name, {}};
        for (const OwnShapes::PartRange& r : shape.parts) {
            const auto p = static_cast<std::size_t>(r.part);
            // The shape's normals: the part's smooth normals with the shape at weight 1, less
            // the rest's (as the rig's targets have them).
            std::vector<glm::vec3> moved = rig.rest_positions[p];
            for (std::uint32_t k = 0; k < r.count; ++k) {
                const OwnShapes::Entry& e = shapes.entries[r.first + k];
                moved[e.vertex] += e.delta;
            }
            std::vector<glm::vec3> normals;
            compute_normals(moved, rig.indices[p], normals);
            MorphTargetPart part;
            part.part = r.part;
            for (std::uint32_t k = 0; k < r.count; ++k) {
                const OwnShapes::Entry& e = shapes.entries[r.first + k];
                part.vertices.push_back(e.vertex);
                part.position_deltas.push_back(e.delta);
                part.normal_deltas.push_back(normals[e.vertex] - rig.rest_normals[p][e.vertex]);
            }
            target.parts.push_back(std::move(part));
        }
        out.targets.push_back(std::move(target));  // one that moves nothing keeps its index
    }
    out.shape_count = out.targets.size();
    out.links = shapes.links;
    AuMorphTargets rig_targets = build_au_morph_targets(rig);
    for (std::size_t t = 0; t < rig_targets.targets.size(); ++t) {
        MorphTarget& target = rig_targets.targets[t];
        const AuMorphTargets::Drive drive = rig_targets.drives[t];
        target.parts.erase(
            std::remove_if(target.parts.begin(), target.parts.end(),
                           [&](const MorphTargetPart& p) { return taken(shapes, p.part, drive); }),
            target.parts.end());
        if (target.parts.empty())
            continue;
        out.targets.push_back(std::move(target));
        out.rig_drives.push_back(drive);
    }
    return out;
}

void own_shape_target_weights(const OwnShapeMorphTargets& targets, const AuFrame& frame,
                              std::span<float> weights) {
    std::fill(weights.begin(), weights.end(), 0.0f);
    for (const OwnShapes::Link& link : targets.links) {
        const auto t = static_cast<std::size_t>(link.shape);
        if (link.slot >= 0 && t < weights.size())
            weights[t] += intensity(frame, link.slot, link.side) * link.weight;
    }
    for (std::size_t k = 0; k < targets.rig_drives.size(); ++k) {
        const std::size_t t = targets.shape_count + k;
        if (t < weights.size())
            weights[t] = intensity(frame, targets.rig_drives[k].slot, targets.rig_drives[k].side);
    }
}

WeightTrack own_shape_weight_track(const OwnShapeMorphTargets& targets,
                                   std::span<const AuFrame> frames, double fps) {
    // Counted from the drives, so that the targets may have been moved into a scene.
    const std::size_t target_count = targets.shape_count + targets.rig_drives.size();
    return frame_weight_track(target_count, frames.size(), fps,
                              [&](std::size_t k, std::span<float> weights) {
                                  own_shape_target_weights(targets, frames[k], weights);
                              });
}

}  // namespace mien
