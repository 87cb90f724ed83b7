#include "face/painted_brows.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace mien {

std::vector<PaintedBrow> painted_brows(const FaceLandmarks& l, float interocular) {
    std::vector<PaintedBrow> brows;
    auto make = [&](Landmark inner, Landmark middle, Landmark outer) {
        PaintedBrow b;
        // Brows begin a little medial to the inner brow point and end past the outer one.
        b.inner = l[inner] + 0.25f * (l[inner] - l[middle]);
        b.middle = l[middle];
        b.outer = l[outer] + 0.25f * (l[outer] - l[middle]);
        b.inner_half_width = 0.056f * interocular;  // 3.5 mm on a 63 mm face
        b.outer_half_width = 0.026f * interocular;
        brows.push_back(b);
    };
    make(Landmark::brow_inner_left, Landmark::brow_mid_left, Landmark::brow_outer_left);
    make(Landmark::brow_inner_right, Landmark::brow_mid_right, Landmark::brow_outer_right);
    return brows;
}

namespace {

float smoothstep(float edge0, float edge1, float x) {
    const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

}  // namespace

// A stroke along the quadratic through the three points (through the middle one at its half
// way), followed as 8 chords: hair, with soft edges, a soft head and a thinning tail.
// Keep in step with brow_cover in src/render/shaders.cpp.
float brow_cover(const PaintedBrow& b, glm::vec3 r) {
    const glm::vec3 c = 2.0f * b.middle - 0.5f * (b.inner + b.outer);
    float nearest = 1e9f;
    float nearest_along = 0.0f;
    glm::vec3 from = b.inner;
    for (int i = 1; i <= 8; ++i) {
        const float u = float(i) / 8.0f;
        const glm::vec3 to =
            (1.0f - u) * (1.0f - u) * b.inner + 2.0f * (1.0f - u) * u * c + u * u * b.outer;
        const glm::vec3 e = to - from;
        const float t =
            std::clamp(glm::dot(r - from, e) / std::max(glm::dot(e, e), 1e-12f), 0.0f, 1.0f);
        const float along = (float(i - 1) + t) / 8.0f;  // 0 at the inner end, 1 at the tail
        const float half = b.inner_half_width + (b.outer_half_width - b.inner_half_width) * along;
        const float d = glm::length(r - (from + t * e)) / std::max(half, 1e-9f);
        if (d < nearest) {
            nearest = d;
            nearest_along = along;
        }
        from = to;
    }
    const float across = smoothstep(1.4f, 0.55f, nearest);
    const float ends = smoothstep(-0.05f, 0.08f, nearest_along) *
                       (1.0f - 0.35f * smoothstep(0.75f, 1.0f, nearest_along));
    return b.opacity * across * ends;
}

std::vector<glm::vec3> colours_with_brows(const MeshPart& skin,
                                          const std::vector<PaintedBrow>& brows) {
    std::vector<glm::vec3> colours = skin.colours;
    if (colours.size() != skin.positions.size())
        colours.assign(skin.positions.size(), skin.material.base_colour);
    for (std::size_t i = 0; i < colours.size(); ++i)
        for (const PaintedBrow& b : brows)
            colours[i] = glm::mix(colours[i], b.colour, brow_cover(b, skin.positions[i]));
    return colours;
}

}  // namespace mien
