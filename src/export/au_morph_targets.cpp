#include "export/au_morph_targets.h"

#include <cstdio>
#include <initializer_list>

#include <glm/geometric.hpp>

#include "face/face_rig_deform.h"
#include "facs/action_unit.h"

namespace mien {
namespace {

// The change of every part's positions and normals from rest, per vertex.
struct Displacement {
    std::vector<std::vector<glm::vec3>> positions, normals;
};

Displacement displacement(const FaceRig& rig, int slot, float left, float right, Pose& pose) {
    AuFrame frame;
    frame.left[static_cast<std::size_t>(slot)] = left;
    frame.right[static_cast<std::size_t>(slot)] = right;
    deform(rig, frame, pose);
    Displacement d{pose.positions, pose.normals};
    for (std::size_t p = 0; p < d.positions.size(); ++p) {
        for (std::size_t i = 0; i < d.positions[p].size(); ++i) {
            d.positions[p][i] -= rig.rest_positions[p][i];
            d.normals[p][i] -= rig.rest_normals[p][i];
        }
    }
    return d;
}

struct Weighted {
    float k;
    const Displacement& d;
};

// Σ k·d, part by part (the displacements have the same layout).
Displacement combine(std::initializer_list<Weighted> terms) {
    Displacement sum = terms.begin()->d;
    for (std::size_t p = 0; p < sum.positions.size(); ++p) {
        for (std::size_t i = 0; i < sum.positions[p].size(); ++i) {
            sum.positions[p][i] = glm::vec3(0.0f);
            sum.normals[p][i] = glm::vec3(0.0f);
            for (const Weighted& t : terms) {
                sum.positions[p][i] += t.k * t.d.positions[p][i];
                sum.normals[p][i] += t.k * t.d.normals[p][i];
            }
        }
    }
    return sum;
}

// The vertices a displacement moves by more than the thresholds, as a target; no parts when it
// moves none.
MorphTarget to_target(std::string name, const Displacement& d, float position_threshold,
                      float normal_threshold) {
    MorphTarget target{std::move(name), {}};
    for (std::size_t p = 0; p < d.positions.size(); ++p) {
        MorphTargetPart part;
        part.part = static_cast<int>(p);
        for (std::size_t i = 0; i < d.positions[p].size(); ++i) {
            const glm::vec3 dp = d.positions[p][i], dn = d.normals[p][i];
            if (glm::length(dp) <= position_threshold && glm::length(dn) <= normal_threshold)
                continue;
            part.vertices.push_back(static_cast<std::uint32_t>(i));
            part.position_deltas.push_back(dp);
            part.normal_deltas.push_back(dn);
        }
        if (!part.vertices.empty())
            target.parts.push_back(std::move(part));
    }
    return target;
}

std::string target_name(int au_number, RigSide side) {
    char text[16];
    std::snprintf(text, sizeof text, "AU%02d%s", au_number,
                  side == RigSide::left    ? "_L"
                  : side == RigSide::right ? "_R"
                                           : "");
    return text;
}

}  // namespace

AuMorphTargets build_au_morph_targets(const FaceRig& rig) {
    // The rig's own support threshold (0.63 µm on mien's head); a normal that turns by less than
    // 1e-4 radians is not worth a vertex either.
    const float position_threshold = FaceRig::kSupportThreshold * rig.frame.scale;
    constexpr float kNormalThreshold = 1e-4f;

    AuMorphTargets result;
    Pose pose = make_pose(rig);
    const auto catalogue = au_catalogue();
    for (std::size_t s = 0; s < catalogue.size(); ++s) {
        const int slot = static_cast<int>(s);
        const ActionUnit& au = catalogue[s];
        auto add = [&](RigSide side, const Displacement& d) {
            MorphTarget target =
                to_target(target_name(au.number, side), d, position_threshold, kNormalThreshold);
            if (target.parts.empty())
                return;
            result.targets.push_back(std::move(target));
            result.drives.push_back({slot, side});
        };
        const Displacement both = displacement(rig, slot, 1.0f, 1.0f, pose);
        if (!au.can_be_unilateral) {
            add(RigSide::both, both);
            continue;
        }
        const Displacement left = displacement(rig, slot, 1.0f, 0.0f, pose);
        const Displacement right = displacement(rig, slot, 0.0f, 1.0f, pose);
        add(RigSide::left, combine({{1.0f, both}, {-1.0f, right}}));
        add(RigSide::right, combine({{1.0f, both}, {-1.0f, left}}));
        add(RigSide::both, combine({{1.0f, left}, {1.0f, right}, {-1.0f, both}}));
    }
    return result;
}

void au_target_weights(const AuMorphTargets& targets, const AuFrame& frame,
                       std::span<float> weights) {
    for (std::size_t t = 0; t < targets.drives.size() && t < weights.size(); ++t)
        weights[t] = intensity(frame, targets.drives[t].slot, targets.drives[t].side);
}

WeightTrack au_weight_track(const AuMorphTargets& targets, std::span<const AuFrame> frames,
                            double fps) {
    return frame_weight_track(targets.targets.size(), frames.size(), fps,
                              [&](std::size_t k, std::span<float> weights) {
                                  au_target_weights(targets, frames[k], weights);
                              });
}

}  // namespace mien
