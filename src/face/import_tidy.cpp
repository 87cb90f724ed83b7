#include "face/import_tidy.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace mien {
namespace import_tidy {

std::string lower(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool contains(std::string_view haystack, std::string_view needle) {
    return haystack.find(needle) != std::string_view::npos;
}

float srgb_to_linear(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 srgb_to_linear(glm::vec3 c) {
    return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
}

namespace {

// ---------------------------------------------------------------------------------------------
// Names

// Words of a name: split at non-letters and at lower-to-upper changes, so "M_ScleraLeft",
// "helper-l-eye" and "teeth_lower" all give their parts.
std::vector<std::string> words_of(std::string_view names) {
    std::vector<std::string> words;
    std::string word;
    char previous = 0;
    for (const char c : names) {
        const bool letter = std::isalnum(static_cast<unsigned char>(c)) != 0;
        const bool camel_break = letter && std::isupper(static_cast<unsigned char>(c)) &&
                                 std::islower(static_cast<unsigned char>(previous));
        if ((!letter || camel_break) && !word.empty()) {
            words.push_back(lower(word));
            word.clear();
        }
        if (letter)
            word += c;
        previous = c;
    }
    if (!word.empty())
        words.push_back(lower(word));
    return words;
}

bool has_word(const std::vector<std::string>& words, std::initializer_list<std::string_view> any) {
    for (const std::string& w : words) {
        for (std::string_view a : any) {
            if (w == a)
                return true;
        }
    }
    return false;
}

// ---------------------------------------------------------------------------------------------
// Colours

// mien's face colours (linear RGB), used for recognised parts whose file colour is a neutral
// grey: an untextured grey skin would read as a clay bust, not as a face.
struct Palette {
    glm::vec3 skin = srgb_to_linear(glm::vec3(0.84f, 0.66f, 0.58f));
    glm::vec3 sclera = srgb_to_linear(glm::vec3(0.93f, 0.91f, 0.88f));
    glm::vec3 iris = srgb_to_linear(glm::vec3(0.38f, 0.27f, 0.17f));
    glm::vec3 limbus = srgb_to_linear(glm::vec3(0.16f, 0.11f, 0.08f));
    glm::vec3 pupil = glm::vec3(0.008f);
    glm::vec3 teeth = srgb_to_linear(glm::vec3(0.93f, 0.90f, 0.83f));
    glm::vec3 tongue = srgb_to_linear(glm::vec3(0.76f, 0.40f, 0.42f));
    glm::vec3 cavity = srgb_to_linear(glm::vec3(0.22f, 0.07f, 0.07f));
};

// Shading parameters per kind (see the renderer: specular 0.5 is a reflectance of 4 %).
Material material_for(PartKind kind, glm::vec3 colour) {
    Material m;
    m.base_colour = colour;
    switch (kind) {
        case PartKind::skin:
            m.roughness = 0.5f;
            m.specular = 0.35f;
            break;
        case PartKind::eye_left:
        case PartKind::eye_right:
            m.roughness = 0.06f;
            m.specular = 0.6f;
            break;
        case PartKind::teeth_upper:
        case PartKind::teeth_lower:
            m.roughness = 0.3f;
            m.specular = 0.5f;
            break;
        case PartKind::tongue:
            m.roughness = 0.3f;
            m.specular = 0.45f;
            break;
        case PartKind::mouth_cavity:
            m.roughness = 0.8f;
            m.specular = 0.2f;
            break;
        case PartKind::other:
            break;
    }
    return m;
}

bool is_neutral_grey(glm::vec3 c) {
    const float spread = std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b});
    return spread < 0.02f;
}

Box box_of(const std::vector<glm::vec3>& positions) {
    Box box;
    for (const glm::vec3& p : positions)
        box.add(p);
    return box;
}

// Connected components of a part's triangles (vertices sharing triangles), as vertex labels.
std::vector<std::uint32_t> vertex_components(const MeshPart& part, std::uint32_t& count) {
    std::vector<std::uint32_t> parent(part.positions.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t v) {
        while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
        return v;
    };
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        const std::uint32_t a = find(part.indices[t]);
        for (int k = 1; k < 3; ++k) {
            const std::uint32_t b = find(part.indices[t + k]);
            if (a != b)
                parent[b] = a;
        }
    }
    std::map<std::uint32_t, std::uint32_t> label;
    std::vector<std::uint32_t> out(part.positions.size());
    for (std::size_t v = 0; v < out.size(); ++v) {
        const auto [it, inserted] = label.emplace(find(static_cast<std::uint32_t>(v)),
                                                  static_cast<std::uint32_t>(label.size()));
        out[v] = it->second;
    }
    count = static_cast<std::uint32_t>(label.size());
    return out;
}

// The sub-part of `part` made of the vertices with keep[v]; indices renumbered.
MeshPart sub_part(const MeshPart& part, const std::vector<bool>& keep) {
    MeshPart out;
    out.name = part.name;
    out.kind = part.kind;
    out.material = part.material;
    std::vector<std::uint32_t> remap(part.positions.size(), UINT32_MAX);
    for (std::size_t v = 0; v < part.positions.size(); ++v) {
        if (!keep[v])
            continue;
        remap[v] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(part.positions[v]);
        if (!part.colours.empty())
            out.colours.push_back(part.colours[v]);
    }
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        if (!keep[part.indices[t]])
            continue;
        for (int k = 0; k < 3; ++k)
            out.indices.push_back(remap[part.indices[t + k]]);
    }
    return out;
}

// A teeth mesh that holds both rows (ICT's) is split, tooth by tooth, at the widest vertical gap
// between the teeth: the rig moves the lower row with the jaw.
std::vector<MeshPart> split_teeth_rows(const MeshPart& part) {
    std::uint32_t count = 0;
    const std::vector<std::uint32_t> component = vertex_components(part, count);
    if (count < 2)
        return {part};
    std::vector<Box> boxes(count);
    for (std::size_t v = 0; v < part.positions.size(); ++v)
        boxes[component[v]].add(part.positions[v]);
    std::vector<float> heights;
    for (const Box& b : boxes)
        heights.push_back(b.centre().y);
    std::vector<float> sorted = heights;
    std::sort(sorted.begin(), sorted.end());
    float best_gap = 0.0f, split = 0.0f;
    for (std::size_t i = 1; i < sorted.size(); ++i) {
        if (sorted[i] - sorted[i - 1] > best_gap) {
            best_gap = sorted[i] - sorted[i - 1];
            split = (sorted[i] + sorted[i - 1]) * 0.5f;
        }
    }
    std::vector<bool> upper(part.positions.size());
    for (std::size_t v = 0; v < upper.size(); ++v)
        upper[v] = heights[component[v]] > split;
    std::vector<bool> lower(upper.size());
    std::transform(upper.begin(), upper.end(), lower.begin(), [](bool u) { return !u; });
    MeshPart top = sub_part(part, upper);
    MeshPart bottom = sub_part(part, lower);
    if (top.indices.empty() || bottom.indices.empty())
        return {part};
    top.kind = PartKind::teeth_upper;
    bottom.kind = PartKind::teeth_lower;
    top.name += " (upper)";
    bottom.name += " (lower)";
    return {std::move(top), std::move(bottom)};
}

// An eyeball looks down +Z; its front may bulge (the cornea), so its centre is found from its
// width and its back rather than from the middle of its box.
struct Eyeball {
    glm::vec3 centre;
    float radius;
};

Eyeball eyeball_of(const std::vector<glm::vec3>& positions) {
    const Box box = box_of(positions);
    const float radius = std::max(box.size().x, box.size().y) * 0.5f;
    const glm::vec3 middle = box.centre();
    return {glm::vec3(middle.x, middle.y, box.min.z + radius), radius};
}

// Eyes without their own colours get a sclera, an iris and a pupil painted on the vertices,
// by the angle from the eye's forward axis (+Z, where the face looks): the iris spans about 29
// degrees (11.7 mm on a 24 mm ball), the pupil a third of that. A part named as the sclera stays
// white all over (its iris is another part); one named as the pupil is black.
void paint_eye(MeshPart& part, const std::string& names, const Palette& palette) {
    const std::vector<std::string> words = words_of(names);
    part.colours.resize(part.positions.size());
    if (has_word(words, {"sclera", "white"})) {
        std::fill(part.colours.begin(), part.colours.end(), palette.sclera);
        return;
    }
    if (has_word(words, {"pupil"})) {
        std::fill(part.colours.begin(), part.colours.end(), palette.pupil);
        return;
    }
    const Eyeball ball = eyeball_of(part.positions);
    for (std::size_t v = 0; v < part.positions.size(); ++v) {
        const glm::vec3 d = part.positions[v] - ball.centre;
        const float length = glm::length(d);
        const float angle = length > 0.0f ? std::acos(std::clamp(d.z / length, -1.0f, 1.0f)) : 3.0f;
        const float r = angle / glm::radians(29.0f);
        glm::vec3 c = palette.sclera;
        if (r < 0.36f) {
            c = palette.pupil;
        } else if (r < 0.86f) {
            c = palette.iris;
        } else if (r < 1.0f) {
            c = palette.limbus;
        }
        part.colours[v] = c;
    }
}

// Parts that share a name, a kind and a colour (a mesh Assimp split, or instances of one mesh
// under a node) become one.
std::vector<MeshPart> merge_alike(std::vector<MeshPart> parts) {
    std::vector<MeshPart> out;
    for (MeshPart& part : parts) {
        auto same = std::find_if(out.begin(), out.end(), [&](const MeshPart& o) {
            return o.name == part.name && o.kind == part.kind &&
                   o.material.base_colour == part.material.base_colour &&
                   o.colours.empty() == part.colours.empty();
        });
        if (same == out.end()) {
            out.push_back(std::move(part));
            continue;
        }
        const auto base = static_cast<std::uint32_t>(same->positions.size());
        same->positions.insert(same->positions.end(), part.positions.begin(), part.positions.end());
        same->colours.insert(same->colours.end(), part.colours.begin(), part.colours.end());
        for (std::uint32_t i : part.indices)
            same->indices.push_back(base + i);
    }
    return out;
}

}  // namespace

std::vector<RawPart> kinds_from_names(std::vector<RawPart>& raw,
                                      std::vector<std::string>& skipped_parts) {
    std::vector<RawPart> kept;
    for (RawPart& r : raw) {
        if (is_helper_part(r.names)) {
            if (std::find(skipped_parts.begin(), skipped_parts.end(), r.part.name) ==
                skipped_parts.end()) {
                skipped_parts.push_back(r.part.name);
            }
            continue;
        }
        const std::optional<PartKind> kind = guess_part_kind(r.names);
        r.kind_from_names = kind.has_value();
        r.part.kind = kind.value_or(PartKind::other);
        if (r.part.kind == PartKind::eye_left || r.part.kind == PartKind::eye_right) {
            // The subject's left is +X in the face frame.
            r.part.kind = box_of(r.part.positions).centre().x >= 0.0f ? PartKind::eye_left
                                                                      : PartKind::eye_right;
        }
        kept.push_back(std::move(r));
    }
    return kept;
}

void open_corneas(std::vector<RawPart>& parts) {
    for (const PartKind side : {PartKind::eye_left, PartKind::eye_right}) {
        RawPart* sclera = nullptr;
        bool has_iris = false;
        for (RawPart& r : parts) {
            if (r.part.kind != side)
                continue;
            const std::vector<std::string> words = words_of(r.names);
            if (has_word(words, {"sclera"}))
                sclera = &r;
            if (has_word(words, {"iris"}))
                has_iris = true;
        }
        if (!sclera || !has_iris)
            continue;
        const Eyeball ball = eyeball_of(sclera->part.positions);
        std::vector<std::uint32_t> kept;
        const std::vector<std::uint32_t>& indices = sclera->part.indices;
        const std::vector<glm::vec3>& positions = sclera->part.positions;
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
            const glm::vec3 c =
                (positions[indices[t]] + positions[indices[t + 1]] + positions[indices[t + 2]]) /
                3.0f;
            const bool cornea =
                c.z > ball.centre.z && glm::length(c - ball.centre) > ball.radius * 1.03f;
            if (!cornea)
                kept.insert(kept.end(), indices.begin() + t, indices.begin() + t + 3);
        }
        if (!kept.empty() && kept.size() < indices.size())
            sclera->part.indices = std::move(kept);
    }
}

void choose_skin(std::vector<RawPart>& kept) {
    if (std::none_of(kept.begin(), kept.end(),
                     [](const RawPart& r) { return r.part.kind == PartKind::skin; })) {
        RawPart* biggest = nullptr;
        for (RawPart& r : kept) {
            if (r.kind_from_names)
                continue;
            if (!biggest || r.part.indices.size() > biggest->part.indices.size())
                biggest = &r;
        }
        if (biggest)
            biggest->part.kind = PartKind::skin;
    }
}

std::vector<MeshPart> finish_parts(std::vector<RawPart>& kept, float metres_per_unit,
                                   bool face_palette) {
    const Palette palette;
    std::vector<MeshPart> parts;
    for (RawPart& r : kept) {
        for (glm::vec3& p : r.part.positions)
            p *= metres_per_unit;
        const bool recognised = r.part.kind != PartKind::other;
        const bool use_palette = face_palette && recognised && r.part.colours.empty() &&
                                 (r.has_texture || is_neutral_grey(r.file_colour));
        glm::vec3 colour = r.file_colour;
        if (use_palette) {
            switch (r.part.kind) {
                case PartKind::skin:
                    colour = palette.skin;
                    break;
                case PartKind::eye_left:
                case PartKind::eye_right:
                    colour = palette.sclera;
                    break;
                case PartKind::teeth_upper:
                case PartKind::teeth_lower:
                    colour = palette.teeth;
                    break;
                case PartKind::tongue:
                    colour = palette.tongue;
                    break;
                case PartKind::mouth_cavity:
                    colour = palette.cavity;
                    break;
                case PartKind::other:
                    break;
            }
        }
        r.part.material = material_for(r.part.kind, colour);
        const bool eye = r.part.kind == PartKind::eye_left || r.part.kind == PartKind::eye_right;
        if (eye && use_palette)
            paint_eye(r.part, r.names, palette);
        const std::vector<std::string> words = words_of(r.names);
        const bool row_named = has_word(words, {"upper", "lower", "top", "bottom", "bot"});
        if (r.part.kind == PartKind::teeth_upper && !row_named) {
            for (MeshPart& row : split_teeth_rows(r.part))
                parts.push_back(std::move(row));
        } else {
            parts.push_back(std::move(r.part));
        }
    }
    std::vector<MeshPart> merged = merge_alike(std::move(parts));
    for (MeshPart& part : merged)
        compute_normals(part.positions, part.indices, part.normals);
    return merged;
}

}  // namespace import_tidy

using namespace import_tidy;

std::optional<PartKind> guess_part_kind(std::string_view names) {
    const std::vector<std::string> words = words_of(names);
    const std::string all = lower(names);
    // Order matters: "eyelashes" and "eyebrow" are not eyes, "mouth socket" is not skin.
    if (contains(all, "lash") || contains(all, "brow") || contains(all, "hair"))
        return std::nullopt;
    if (contains(all, "eyelid") || (has_word(words, {"lid", "lids"})))
        return PartKind::skin;
    if (contains(all, "tongue"))
        return PartKind::tongue;
    if (contains(all, "teeth") || contains(all, "tooth") || contains(all, "dental")) {
        if (has_word(words, {"lower", "bottom", "bot", "mandibular"}))
            return PartKind::teeth_lower;
        return PartKind::teeth_upper;
    }
    if (has_word(words, {"gum", "gums", "gingiva"}))
        return PartKind::tongue;
    if ((contains(all, "mouth") &&
         has_word(words, {"cavity", "socket", "inside", "interior", "inner", "bag"})) ||
        has_word(words, {"oral", "throat", "pharynx"})) {
        return PartKind::mouth_cavity;
    }
    if (contains(all, "sclera") || contains(all, "iris") || contains(all, "pupil") ||
        contains(all, "eyeball") || has_word(words, {"eye", "eyes", "eyel", "eyer"})) {
        return PartKind::eye_left;
    }
    if (has_word(words, {"skin", "face", "head", "body", "neck", "ear", "ears", "lip", "lips",
                         "backhead", "scalp", "nose"})) {
        return PartKind::skin;
    }
    return std::nullopt;
}

bool is_helper_part(std::string_view names) {
    const std::vector<std::string> words = words_of(names);
    const std::string all = lower(names);
    if (has_word(words, {"joint"}))
        return true;  // MakeHuman's joint marker cubes
    if (has_word(words, {"helper"}) && has_word(words, {"tights", "skirt", "hair", "genital"})) {
        return true;  // MakeHuman's clothing and hair proxies
    }
    // Eyelashes are strips that need an alpha texture; opaque they read as thick black liner.
    if (contains(all, "lash"))
        return true;
    return contains(all, "occlusion") || contains(all, "eyeblend") ||
           (has_word(words, {"eye"}) && has_word(words, {"blend"})) || contains(all, "lacrimal") ||
           contains(all, "tearline") || contains(all, "cornea");
}

}  // namespace mien
