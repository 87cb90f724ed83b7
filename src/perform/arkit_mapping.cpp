#include "perform/arkit_mapping.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "facs/action_unit.h"

namespace mien {
namespace {

// Small beside the weights' squares (a bias of 0.001 % at most on an AU the weights fix), and
// far apart, so that the cheaper unknown explains what both could.
constexpr double kBothSidesRidge = 1e-9;
constexpr double kOneSidedRidge = 1e-5;

bool is_eye_au(int au) {
    return au >= 61 && au <= 64;
}

Side side_of(MappingSide side) {
    switch (side) {
        case MappingSide::left:
            return Side::left;
        case MappingSide::right:
            return Side::right;
        case MappingSide::both:
            break;
    }
    return Side::both;
}

// ARKit's shapes without a side in their name: BrowInnerUp, JawOpen, CheekPuff, ...
bool is_midline(std::size_t shape) {
    const std::string_view name = arkit_shape_names()[shape];
    return !name.ends_with("Left") && !name.ends_with("Right");
}

}  // namespace

ShapeMappingResult default_arkit_mapping() {
    return parse_shape_mapping(
        make_source("assets/mappings/arkit.txt", std::string(default_arkit_mapping_text())));
}

ArkitFrame arkit_frame(const ShapeMapping& mapping, const AuFrame& frame) {
    ArkitFrame out;
    for (const auto& [name, weight] : shape_weights(mapping, frame)) {
        if (const auto index = arkit_shape_index(name))
            out.shapes[*index] = std::max(out.shapes[*index], std::clamp(weight, 0.0f, 1.0f));
    }
    out.rotations = live_link_rotations(frame);
    return out;
}

ArkitSolver::ArkitSolver(const ShapeMapping& mapping) {
    // Each AU and side is a column of weights over the 52 shapes.
    struct Channel {
        int au = 0;
        Side side = Side::both;
        std::array<double, kArkitShapeCount> column{};
    };
    std::vector<Channel> channels;
    for (const ShapeLink& link : mapping.links) {
        const auto shape = arkit_shape_index(link.shape);
        const ActionUnit* unit = find_au(link.au);
        if (!shape || !unit || !(link.weight > 0))
            continue;
        Side side = side_of(link.side);
        // One side of ARKit's one midline shape is the AU on both sides: ICT's browInnerUp_L
        // and browInnerUp_R are each ARKit's BrowInnerUp.
        if (!unit->can_be_unilateral || is_midline(*shape))
            side = Side::both;
        auto found = std::find_if(channels.begin(), channels.end(), [&](const Channel& c) {
            return c.au == link.au && c.side == side;
        });
        if (found == channels.end()) {
            channels.push_back({link.au, side, {}});
            found = channels.end() - 1;
        }
        // The two sides of a midline shape are the larger, not the sum (as arkit_frame).
        double& weight = found->column[*shape];
        weight = side == side_of(link.side) ? weight + link.weight
                                            : std::max(weight, double(link.weight));
        read_shapes_[*shape] = true;
    }
    // Channels whose columns point the same way are one group.
    for (const Channel& channel : channels) {
        double norm = 0;
        for (double w : channel.column)
            norm += w * w;
        norm = std::sqrt(norm);
        std::array<double, kArkitShapeCount> direction{};
        for (std::size_t k = 0; k < kArkitShapeCount; ++k)
            direction[k] = channel.column[k] / norm;
        Group* group = nullptr;
        for (Group& g : groups_) {
            double cosine = 0;
            for (std::size_t k = 0; k < kArkitShapeCount; ++k)
                cosine += g.direction[k] * direction[k];
            if (cosine > 1 - 1e-9)
                group = &g;
        }
        if (!group) {
            groups_.push_back({});
            group = &groups_.back();
            group->direction = direction;
            group->eyes = true;
        }
        group->members.push_back({channel.au, channel.side, norm});
        group->eyes = group->eyes && is_eye_au(channel.au);
    }
    for (Group& group : groups_) {
        bool left = false, right = false, midline = false;
        for (std::size_t k = 0; k < kArkitShapeCount; ++k) {
            if (group.direction[k] == 0)
                continue;
            const std::string_view name = arkit_shape_names()[k];
            left = left || name.ends_with("Left");
            right = right || name.ends_with("Right");
            midline = midline || is_midline(k);
        }
        group.one_sided = !midline && left != right;
        std::stable_sort(group.members.begin(), group.members.end(),
                         [](const Member& a, const Member& b) {
                             if (a.scale != b.scale)
                                 return a.scale < b.scale;
                             return a.au > b.au;
                         });
    }
    for (BoundedLeastSquares* problem : {&with_eyes_, &without_eyes_}) {
        for (const Group& group : groups_) {
            problem->columns.emplace_back(group.direction.begin(), group.direction.end());
            double most = 0;
            for (const Member& m : group.members)
                most += m.scale;
            const bool off = problem == &without_eyes_ && group.eyes;
            problem->low.push_back(0.0);
            problem->high.push_back(off ? 0.0 : most);
            problem->ridge.push_back(group.one_sided ? kOneSidedRidge : kBothSidesRidge);
        }
        problem->prepare();
    }
}

AuFrame ArkitSolver::solve(const ArkitFrame& frame, bool eye_shapes,
                           std::vector<double>* warm) const {
    const std::vector<double> y(frame.shapes.begin(), frame.shapes.end());
    const std::vector<double> amounts =
        (eye_shapes ? with_eyes_ : without_eyes_).solve(y, warm && !warm->empty() ? warm : nullptr);
    if (warm)
        *warm = amounts;
    AuFrame out;
    for (std::size_t g = 0; g < groups_.size(); ++g) {
        const std::vector<Member>& members = groups_[g].members;
        double left = amounts[g];
        // The members below the group's strongest rise together, at one intensity (AU25 and
        // AU26 on jawOpen); then the strongest, one after the other.
        const double strongest = members.back().scale;
        double together = 0;
        for (const Member& m : members)
            together += m.scale < strongest ? m.scale : 0;
        const double shared = together > 0 ? std::clamp(left / together, 0.0, 1.0) : 0;
        left -= shared * together;
        for (const Member& m : members) {
            double intensity = shared;
            if (m.scale == strongest) {
                intensity = std::clamp(left / m.scale, 0.0, 1.0);
                left -= intensity * m.scale;
            }
            // A channel may already hold this AU's other side.
            out.set(m.au, m.side, std::max(out.get(m.au, m.side), float(intensity)));
        }
    }
    return out;
}

std::vector<int> ArkitSolver::aus() const {
    std::set<int> aus;
    for (const Group& group : groups_) {
        for (const Member& m : group.members)
            aus.insert(m.au);
    }
    return {aus.begin(), aus.end()};
}

}  // namespace mien
