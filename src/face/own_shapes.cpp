#include "face/own_shapes.h"

#include <algorithm>
#include <map>
#include <set>

#include "face/point_grid.h"
#include "face/wrinkles.h"
#include "source/closest_names.h"

namespace mien {
namespace {

// Below this share of its skin found in the shapes' neutral, a model is not the shapes' mesh.
constexpr float kMinSkinBound = 0.9f;

RigSide rig_side(MappingSide side) {
    switch (side) {
        case MappingSide::left:
            return RigSide::left;
        case MappingSide::right:
            return RigSide::right;
        case MappingSide::both:
            break;
    }
    return RigSide::both;
}

// `frame` without the AUs the group's parts take from the rig.
AuFrame rig_share(const AuFrame& frame, const OwnShapes::Group& group) {
    AuFrame out = frame;
    for (std::size_t s = 0; s < static_cast<std::size_t>(kAuCount); ++s) {
        if (group.left[s])
            out.left[s] = 0.0f;
        if (group.right[s])
            out.right[s] = 0.0f;
    }
    return out;
}

}  // namespace

OwnShapesBinding bind_own_shapes(const FaceModel& model, const SculptedShapes& shapes,
                                 const ShapeMapping& mapping, const std::string& mapping_name,
                                 bool strict_names) {
    OwnShapesBinding binding;
    const std::vector<std::string> available = shapes.names();
    const std::vector<std::string> resolved = resolve_shape_names(mapping, available);
    if (strict_names) {
        for (std::size_t i = 0; i < mapping.links.size(); ++i) {
            if (!resolved[i].empty())
                continue;
            const ShapeLink& l = mapping.links[i];
            std::string hint = did_you_mean(closest_names(l.shape, available));
            if (hint.empty())
                hint =
                    "the face's shapes are listed by `mien face info " + shapes.neutral_path + "`";
            binding.diagnostics.push_back(make_error(
                mapping.source, l.shape_span,
                "the face has no shape '" + l.shape + "' (" + shapes.directory + ")", hint));
        }
        if (has_errors(binding.diagnostics))
            return binding;
    }

    // Each model vertex's vertex in the shapes' neutral, by position.
    float extent = 0.0f;
    if (!shapes.neutral.empty()) {
        glm::vec3 lo = shapes.neutral.front(), hi = lo;
        for (const glm::vec3& p : shapes.neutral) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    }
    const float tolerance = std::max(kBindTolerance, extent * 1e-6f);
    const PointGrid grid(shapes.neutral);
    // Model vertices per neutral vertex (CSR): usually one, more where parts overlap.
    std::vector<std::uint32_t> first(shapes.neutral.size() + 1, 0);
    std::vector<std::int64_t> found;
    std::vector<std::pair<int, std::uint32_t>> model_vertex;  // (part, vertex) per found entry
    OwnShapes own;
    own.mapping_name = mapping_name;
    for (std::size_t p = 0; p < model.parts.size(); ++p) {
        const MeshPart& part = model.parts[p];
        std::size_t bound = 0;
        for (std::size_t v = 0; v < part.positions.size(); ++v) {
            const std::int64_t at = grid.nearest(part.positions[v], tolerance);
            ++own.model_vertices;
            if (at < 0)
                continue;
            ++bound;
            found.push_back(at);
            model_vertex.emplace_back(static_cast<int>(p), static_cast<std::uint32_t>(v));
            ++first[static_cast<std::size_t>(at) + 1];
        }
        own.bound_vertices += bound;
        if (part.kind == PartKind::skin && !part.positions.empty() &&
            static_cast<float>(bound) < kMinSkinBound * static_cast<float>(part.positions.size())) {
            binding.diagnostics.push_back(make_error(
                make_source(shapes.neutral_path, ""), {},
                "the shapes are not this face's: only " + std::to_string(bound) + " of the " +
                    std::to_string(part.positions.size()) + " vertices of its part '" + part.name +
                    "' are at a vertex of the shapes' neutral mesh",
                "the shapes must displace the very mesh given with --face (the same vertices "
                "at the same places)"));
            return binding;
        }
    }
    for (std::size_t i = 1; i < first.size(); ++i)
        first[i] += first[i - 1];
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    std::vector<std::uint32_t> order(found.size());
    for (std::size_t k = 0; k < found.size(); ++k)
        order[fill[static_cast<std::size_t>(found[k])]++] = static_cast<std::uint32_t>(k);

    // The shapes the mapping names, each once, in the order of the mapping's links.
    std::map<std::string, int> shape_index;
    for (std::size_t i = 0; i < mapping.links.size(); ++i) {
        const ShapeLink& l = mapping.links[i];
        if (resolved[i].empty())
            continue;
        auto [it, inserted] = shape_index.emplace(resolved[i], static_cast<int>(own.shapes.size()));
        if (inserted) {
            OwnShapes::Shape shape;
            shape.name = resolved[i];
            // Its displacement on each model vertex, part by part.
            std::vector<std::vector<OwnShapes::Entry>> per_part(model.parts.size());
            for (const SculptedShapes::Delta& d : shapes.shapes.at(resolved[i])) {
                if (d.vertex >= shapes.neutral.size())
                    continue;  // checked by the loaders; kept out of the way all the same
                for (std::uint32_t k = first[d.vertex]; k < first[d.vertex + 1]; ++k) {
                    const auto& [part, vertex] = model_vertex[order[k]];
                    per_part[static_cast<std::size_t>(part)].push_back({vertex, d.displacement});
                }
            }
            for (std::size_t p = 0; p < per_part.size(); ++p) {
                if (per_part[p].empty())
                    continue;
                std::sort(per_part[p].begin(), per_part[p].end(),
                          [](const OwnShapes::Entry& a, const OwnShapes::Entry& b) {
                              return a.vertex < b.vertex;
                          });
                shape.parts.push_back({static_cast<int>(p),
                                       static_cast<std::uint32_t>(own.entries.size()),
                                       static_cast<std::uint32_t>(per_part[p].size())});
                own.entries.insert(own.entries.end(), per_part[p].begin(), per_part[p].end());
            }
            own.shapes.push_back(std::move(shape));
        }
        own.links.push_back({au_slot(l.au), rig_side(l.side), it->second, l.weight});
    }

    // The AUs each part takes from the rig, and the parts grouped by them.
    for (std::size_t p = 0; p < model.parts.size(); ++p) {
        OwnShapes::Group taken;
        for (const OwnShapes::Link& link : own.links) {
            const OwnShapes::Shape& shape = own.shapes[static_cast<std::size_t>(link.shape)];
            const bool moves_part = std::any_of(
                shape.parts.begin(), shape.parts.end(), [&](const OwnShapes::PartRange& r) {
                    return r.part == static_cast<int>(p) && r.count > 0;
                });
            if (!moves_part || link.slot < 0)
                continue;
            const auto s = static_cast<std::size_t>(link.slot);
            if (link.side != RigSide::right)
                taken.left[s] = true;
            if (link.side != RigSide::left)
                taken.right[s] = true;
        }
        auto same =
            std::find_if(own.groups.begin(), own.groups.end(), [&](const OwnShapes::Group& g) {
                return g.left == taken.left && g.right == taken.right;
            });
        if (same == own.groups.end()) {
            taken.parts.assign(model.parts.size(), 0);
            own.groups.push_back(std::move(taken));
            same = own.groups.end() - 1;
        }
        same->parts[p] = 1;
    }
    binding.shapes = std::move(own);
    return binding;
}

std::array<AuDriver, kAuCount> au_drivers(const FaceRig* rig, const OwnShapes* shapes) {
    std::array<AuDriver, kAuCount> out;
    out.fill(AuDriver::none);
    if (rig) {
        auto mark = [&](int au) {
            const int slot = au_slot(au);
            if (slot >= 0)
                out[static_cast<std::size_t>(slot)] = AuDriver::rig;
        };
        // An AU the rig has a motion for drives only what the face has: no eyeballs, no gaze.
        const bool jaw = std::any_of(rig->jaw.begin(), rig->jaw.end(),
                                     [](const auto& list) { return !list.empty(); });
        const bool lids = std::any_of(rig->eyes.begin(), rig->eyes.end(), [](const auto& e) {
            return !e.upper.empty() || !e.lower.empty();
        });
        const bool eyeballs = rig->eyes[0].part >= 0 || rig->eyes[1].part >= 0;
        for (const FaceRig::SparseTerm& t : rig->terms)
            if (t.count > 0)
                out[static_cast<std::size_t>(t.slot)] = AuDriver::rig;
        for (const auto& j : rig->data.jaw)
            if (jaw)
                mark(j.au);
        for (const auto& t : rig->data.tongue)
            if (rig->tongue_part >= 0 || (jaw && t.jaw_opening != 0.0f))
                mark(t.au);
        for (const auto& l : rig->data.lids)
            if (lids)
                mark(l.au);
        for (const auto& e : rig->data.eyes)
            if (eyeballs)
                mark(e.au);
        for (const auto& h : rig->data.head)
            mark(h.au);
    }
    if (shapes) {
        for (const OwnShapes::Group& g : shapes->groups)
            for (std::size_t s = 0; s < out.size(); ++s)
                if (g.left[s] || g.right[s])
                    out[s] = AuDriver::shapes;
    }
    return out;
}

std::string describe_au_drivers(const std::array<AuDriver, kAuCount>& drivers) {
    std::string by[3];
    const std::span<const ActionUnit> catalogue = au_catalogue();
    for (std::size_t s = 0; s < drivers.size() && s < catalogue.size(); ++s) {
        std::string& list = by[static_cast<int>(drivers[s])];
        list += (list.empty() ? "" : " ") + std::to_string(catalogue[s].number);
    }
    auto part = [](const std::string& list) { return list.empty() ? std::string("none") : list; };
    return "AUs by its shapes: " + part(by[0]) + "; by the rig: " + part(by[1]) +
           "; by neither: " + part(by[2]);
}

void deform_with_own_shapes(const FaceRig& rig, const OwnShapes& shapes, const AuFrame& frame,
                            Pose& out) {
    copy_rest_pose(rig, out);
    shape_wrinkles(rig.wrinkles, frame, out.wrinkles);
    for (const OwnShapes::Group& g : shapes.groups)
        add_linear_terms(rig, rig_share(frame, g), out, g.parts);
    for (const OwnShapes::Link& link : shapes.links) {
        if (link.slot < 0)
            continue;
        const float w = intensity(frame, link.slot, link.side) * link.weight;
        if (w == 0.0f)
            continue;
        for (const OwnShapes::PartRange& r :
             shapes.shapes[static_cast<std::size_t>(link.shape)].parts) {
            glm::vec3* ps = out.positions[static_cast<std::size_t>(r.part)].data();
            const OwnShapes::Entry* e = shapes.entries.data() + r.first;
            for (std::uint32_t k = 0; k < r.count; ++k)
                ps[e[k].vertex] += w * e[k].delta;
        }
    }
    for (const OwnShapes::Group& g : shapes.groups)
        apply_rig_motions(rig, rig_share(frame, g), out, g.parts);
    update_normals(rig, out);
}

}  // namespace mien
