#include "face/head_sculpt.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace mien {
namespace {

using glm::vec3;

// Polynomial smooth minimum: blends two distances over a band of width k (metres).
float smooth_union(float a, float b, float k) {
    const float h = std::clamp(0.5f + 0.5f * (b - a) / k, 0.0f, 1.0f);
    return b + (a - b) * h - k * h * (1.0f - h);
}

float smooth_subtract(float from, float cut, float k) {
    return -smooth_union(-from, cut, k);
}

float sphere(vec3 p, vec3 c, float r) {
    return glm::length(p - c) - r;
}

// Approximate ellipsoid distance (exact on the surface, good enough near it for projection).
float ellipsoid(vec3 p, vec3 c, vec3 r) {
    const vec3 q = p - c;
    const float k0 = glm::length(q / r);
    const float k1 = glm::length(q / (r * r));
    return k0 < 1e-9f ? -std::min({r.x, r.y, r.z}) : k0 * (k0 - 1.0f) / k1;
}

// Capsule whose radius changes linearly from ra at a to rb at b.
float round_cone(vec3 p, vec3 a, vec3 b, float ra, float rb) {
    const vec3 ab = b - a;
    const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::length(p - (a + t * ab)) - (ra + (rb - ra) * t);
}

// Vertical cylinder of elliptical cross-section, capped by y range.
float neck_column(vec3 p, float cz, float rx, float rz, float y0, float y1) {
    // The neck flares toward the shoulders.
    const float flare = std::max(0.0f, -0.11f - p.y);
    rx += 0.12f * flare;
    rz += 0.16f * flare;
    // The neck leans: the head sits forward of the shoulders, so going down the column moves
    // back (a vertical column reads as a pillar, in profile most).
    cz -= 0.30f * std::max(0.0f, -0.10f - p.y);
    const float radial =
        (std::sqrt((p.x / rx) * (p.x / rx) + ((p.z - cz) / rz) * ((p.z - cz) / rz)) - 1.0f) *
        std::min(rx, rz);
    const float cap = std::max(y0 - p.y, p.y - y1);
    return std::max(radial, cap);
}

// One side (x >= 0) of the bilateral features; evaluated on |x|.
float side_features(vec3 q) {
    // Cheekbone and the soft cheek below it.
    float d = ellipsoid(q, vec3(0.046f, -0.020f, -0.010f), vec3(0.023f, 0.019f, 0.022f));
    d = smooth_union(d, ellipsoid(q, vec3(0.031f, -0.051f, -0.007f), vec3(0.019f, 0.022f, 0.020f)),
                     0.016f);
    // Buccal fat between the cheekbone and the jaw, so the side of the face is not hollow.
    // Far enough forward to meet the cheekbone's lower edge without a gaunt hollow, which the
    // key light would turn into a dark smear down the cheek.
    d = smooth_union(d, ellipsoid(q, vec3(0.042f, -0.054f, -0.020f), vec3(0.018f, 0.027f, 0.028f)),
                     0.018f);
    // Mandible: the body curves from the chin along a broad arch to a jaw angle set low and wide
    // (below the ear lobe, about level with the chin's underside at the back), then the ramus
    // rises to the joint. A straight capsule from chin to angle left the sides of the lower face
    // far behind the lips: a muzzle with a narrow, gaunt jaw.
    // The three pieces meet end to end with equal radii, so a plain union joins them without a
    // seam; blending them with each other, as with the rest of the face, swelled each joint
    // into a lump along the jaw line.
    const float mandible = std::min({round_cone(q, vec3(0.012f, -0.1015f, 0.008f),
                                                vec3(0.032f, -0.101f, -0.010f), 0.013f, 0.012f),
                                     round_cone(q, vec3(0.032f, -0.101f, -0.010f),
                                                vec3(0.053f, -0.089f, -0.056f), 0.012f, 0.011f),
                                     round_cone(q, vec3(0.053f, -0.089f, -0.056f),
                                                vec3(0.057f, -0.025f, -0.066f), 0.011f, 0.012f)});
    d = smooth_union(d, mandible, 0.016f);
    // Soft tissue over the jaw angle and the side of the cheek below the cheekbone (masseter
    // and buccal fat): without it the cheek falls in above the jaw line.
    d = smooth_union(d, ellipsoid(q, vec3(0.044f, -0.058f, -0.030f), vec3(0.020f, 0.036f, 0.032f)),
                     0.016f);
    return d;
}

}  // namespace

float HeadSculpt::distance(vec3 p) const {
    const vec3 q(std::fabs(p.x), p.y, p.z);  // the sculpt is symmetric

    // Cranium.
    float d = ellipsoid(p, vec3(0.0f, 0.016f, -0.070f), vec3(0.076f, 0.092f, 0.094f));
    // The occiput reaches down behind the ears to the nape.
    d = smooth_union(d, ellipsoid(p, vec3(0.0f, -0.030f, -0.098f), vec3(0.058f, 0.062f, 0.062f)),
                     0.020f);
    // Lower face mass behind the features, filling between the cheeks and the jaw.
    d = smooth_union(d, ellipsoid(p, vec3(0.0f, -0.048f, -0.034f), vec3(0.042f, 0.052f, 0.048f)),
                     0.020f);
    d = smooth_union(d, side_features(q), 0.022f);
    // The front of the mandible across the midline (the mirrored halves would leave a crease).
    d = smooth_union(d,
                     round_cone(p, vec3(-0.012f, -0.100f, 0.006f), vec3(0.012f, -0.100f, 0.006f),
                                0.013f, 0.013f),
                     0.010f);
    // Maxilla under the nose and behind the lips.
    // Wide enough to reach past the mouth corners, so the cheek meets it without a crease.
    d = smooth_union(d, ellipsoid(p, vec3(0.0f, -0.054f, 0.000f), vec3(0.037f, 0.025f, 0.021f)),
                     0.014f);
    // The soft tissue around the mouth and over the front of the mandible, broad like the dental
    // arches beneath it, so the lips stand only a little proud of the face around them.
    d = smooth_union(d, ellipsoid(p, vec3(0.0f, -0.083f, -0.030f), vec3(0.055f, 0.027f, 0.050f)),
                     0.014f);
    // Chin: broad, with a solid pogonion.
    d = smooth_union(
        d, ellipsoid(p, vec3(0.0f, -0.1015f, 0.0135f), vec3(0.0210f, 0.0145f, 0.0160f)), 0.012f);
    // Brow ridge.
    d = smooth_union(
        d,
        round_cone(q, vec3(0.0f, 0.021f, 0.010f), vec3(0.046f, 0.025f, -0.007f), 0.0095f, 0.0065f),
        0.012f);
    // Orbits: carve the socket, then lay the lids over the eyeball.
    // The socket is carved by an ellipsoid open to the front, so that nothing overhangs the lid
    // when seen from the template's axis (an overhang would fold the projected rows).
    d = smooth_subtract(
        d, ellipsoid(q, vec3(head::kEyeX, 0.001f, 0.010f), vec3(0.0150f, 0.0125f, 0.030f)), 0.016f);
    d = smooth_union(d, sphere(q, vec3(head::kEyeX, 0.0f, 0.0f), head::kLidRadius), 0.0060f);

    // Nose: bridge, tip, wings and the columella.
    float nose =
        round_cone(p, vec3(0.0f, 0.004f, 0.016f), vec3(0.0f, -0.029f, 0.036f), 0.0055f, 0.0075f);
    nose = smooth_union(nose, sphere(p, vec3(0.0f, -0.031f, 0.0365f), 0.0088f), 0.004f);
    nose = smooth_union(nose, sphere(q, vec3(0.0115f, -0.039f, 0.022f), 0.0068f), 0.004f);
    nose = smooth_union(
        nose, ellipsoid(p, vec3(0.0f, -0.037f, 0.024f), vec3(0.012f, 0.010f, 0.012f)), 0.004f);
    d = smooth_union(d, nose, 0.008f);

    // Lips: upper and lower vermilion as flattened ellipsoids meeting at the mouth slit.
    float lips = ellipsoid(p, vec3(0.0f, -0.0614f, 0.0135f), vec3(0.027f, 0.0088f, 0.0172f));
    lips = smooth_union(
        lips, ellipsoid(p, vec3(0.0f, -0.0757f, 0.0115f), vec3(0.024f, 0.0092f, 0.0172f)), 0.003f);
    d = smooth_union(d, lips, 0.008f);

    // Neck: as wide as the jaw angles where it meets them (a narrow column read as a pillar
    // under a broad face), with the sternocleidomastoids running from behind the ears down and
    // forward to the top of the sternum.
    d = smooth_union(d, neck_column(p, -0.080f, 0.055f, 0.058f, head::kNeckBottomY - 0.05f, -0.04f),
                     0.025f);
    d = smooth_union(d,
                     round_cone(q, vec3(0.048f, -0.048f, -0.096f), vec3(0.013f, -0.205f, -0.052f),
                                0.012f, 0.009f),
                     0.016f);
    return d;
}

vec3 HeadSculpt::normal(vec3 p) const {
    const float h = 1e-4f;
    const vec3 g(distance(p + vec3(h, 0, 0)) - distance(p - vec3(h, 0, 0)),
                 distance(p + vec3(0, h, 0)) - distance(p - vec3(0, h, 0)),
                 distance(p + vec3(0, 0, h)) - distance(p - vec3(0, 0, h)));
    const float l = glm::length(g);
    return l > 0.0f ? g / l : vec3(0, 0, 1);
}

}  // namespace mien
