#pragma once

// What FaceRig::build computes at a point of the head, from the landmarks only: the region
// weights (mouth split, jaw, neck), the lids' geometry, the linear terms' φ and ψ and which eye
// guards a point. The build tabulates them once per vertex (face_rig_build.cpp); the naive
// deformation, the reference the fast one is tested against, evaluates them afresh at every
// vertex and frame (face_rig_deform.cpp). Internal to the rig: other parts use FaceRig and
// rig_point_weights() (face/face_rig.h).

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "face/face_rig.h"

namespace mien::rig_build {

using glm::vec3;
using L = Landmark;

inline float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// ---------------------------------------------------------------------------------------------
// Region weights, all in face units (the frame's), from landmarks only, so they carry to any head
// (face_rig_build.cpp says how each is shaped).
float above_mouth(vec3 v, const FaceLandmarks& f);
float jaw_weight(PartKind kind, vec3 v, const FaceLandmarks& f);
float neck_weight(PartKind kind, vec3 v, const FaceLandmarks& f);

// The lids of one eye: which points ride on which lid and by how much they turn to close it.
// Angles about the eye centre (face frame): psi from the +X axis, theta (elevation) in the YZ
// plane.
struct LidGeometry {
    vec3 centre, inner, outer;
    float theta_inner, theta_outer, theta_upper, theta_lower;  // landmark elevations
    float s_upper, s_lower;                                    // where the lid centres are across
    float margin_radius;
    const FaceRig::LidMargins* margins;

    static float elevation(vec3 v, vec3 c) { return std::atan2(v.y - c.y, v.z - c.z); }
    static float polar(vec3 v, vec3 c) {
        const vec3 d = v - c;
        const float r = glm::length(d);
        return r > 0.0f ? std::acos(std::clamp(d.x / r, -1.0f, 1.0f)) : 0.0f;
    }

    LidGeometry(const FaceLandmarks& f, bool left, const FaceRig::LidMargins* measured)
        : margins(measured) {
        centre = f[left ? L::eye_centre_left : L::eye_centre_right];
        inner = f[left ? L::eye_inner_left : L::eye_inner_right];
        outer = f[left ? L::eye_outer_left : L::eye_outer_right];
        const vec3 up = f[left ? L::lid_upper_left : L::lid_upper_right];
        const vec3 lo = f[left ? L::lid_lower_left : L::lid_lower_right];
        theta_inner = elevation(inner, centre);
        theta_outer = elevation(outer, centre);
        theta_upper = elevation(up, centre);
        theta_lower = elevation(lo, centre);
        s_upper = across(up.x);
        s_lower = across(lo.x);
        margin_radius = 0.5f * (glm::length(up - centre) + glm::length(lo - centre));
    }
    float across(float x) const { return (x - inner.x) / (outer.x - inner.x); }
    float corner_line_y(float s) const {
        return inner.y + (outer.y - inner.y) * std::clamp(s, 0.0f, 1.0f);
    }
    // Without a measured opening: the line between the corners plus a full-shouldered bump through
    // the lid centre.
    float landmark_margin(float s, float theta_mid, float s_mid) const {
        s = std::clamp(s, 0.0f, 1.0f);
        const float line = theta_inner + (theta_outer - theta_inner) * s;
        const float line_mid = theta_inner + (theta_outer - theta_inner) * s_mid;
        const float p = std::log(0.5f) / std::log(std::clamp(s_mid, 0.05f, 0.95f));
        const float bump =
            std::pow(std::max(0.0f, std::sin(std::numbers::pi_v<float> * std::pow(s, p))), 0.6f);
        return line + (theta_mid - line_mid) * bump;
    }
    static float table(const std::array<float, FaceRig::kMarginBins>& t, float psi) {
        const float x = std::clamp(psi / std::numbers::pi_v<float> * FaceRig::kMarginBins - 0.5f,
                                   0.0f, static_cast<float>(FaceRig::kMarginBins - 1));
        const int i = std::min(static_cast<int>(x), FaceRig::kMarginBins - 2);
        const float f = x - static_cast<float>(i);
        return t[static_cast<std::size_t>(i)] * (1.0f - f) + t[static_cast<std::size_t>(i) + 1] * f;
    }
    // The lids meet at 30% of the way up from the lower margin (the upper lid travels most).
    static constexpr float kMeet = 0.30f;
    static constexpr float kUpperOvershoot = 0.05f;
    static constexpr float kUpperOverlap = 0.25f;  // radians past the meeting line: no gap
    static constexpr float kLowerOvershoot = 0.04f;

    // Rotation (radians, + moves the front of the eye downward) at closure 1 and the weight, for a
    // point v; zero weight for points that are not on this lid.
    void lid(vec3 v, bool upper_lid, float& angle, float& weight) const {
        const float s = across(v.x);
        float up, lo;
        if (margins && margins->measured) {
            const float psi = polar(v, centre);
            up = table(margins->upper, psi);
            lo = table(margins->lower, psi);
        } else {
            up = landmark_margin(s, theta_upper, s_upper);
            lo = landmark_margin(s, theta_lower, s_lower);
        }
        const float meet = lo + kMeet * (up - lo);
        const float side = smoothstep(-0.004f, 0.004f, v.y - corner_line_y(s));
        const float on_side = upper_lid ? side : 1.0f - side;
        const float r = glm::length(v - centre);
        const float radial = 1.0f - smoothstep(margin_radius + 0.07f,
                                               margin_radius + (upper_lid ? 0.32f : 0.24f), r);
        const float outside = std::max(0.0f, std::max(-s, s - 1.0f)) * std::fabs(outer.x - inner.x);
        const float across_w = 1.0f - smoothstep(0.0f, 0.18f, outside);
        const float front = smoothstep(-0.10f, 0.05f, v.z - centre.z);
        weight = on_side * radial * across_w * front;
        // The closing upper lid goes a quarter of the opening past the meeting line, riding over
        // the lower lid (it is lifted for that): the margins measured on the opening's edge sit a
        // little inside the visible lid edge, and a closed eye must show no white at all.
        angle =
            upper_lid
                ? weight * std::max(0.0f, up - meet + kUpperOverlap * (up - lo) + kUpperOvershoot)
                : -weight * std::max(0.0f, meet - lo + kLowerOvershoot);
    }
};

// ---------------------------------------------------------------------------------------------
// The seed's linear AU: φ and ψ at a point (face units), and its mask there.

inline float term_density(const LinearTerm& t, vec3 v) {
    const vec3 d = v - t.centre;
    return t.scale * std::exp(-glm::dot(d, t.precision * d));
}
inline vec3 term_direction(const LinearTerm& t, vec3 v) {
    const vec3 d = v - t.centre;
    const float a = t.angles.x + glm::dot(t.gradient[0], d);
    const float b = t.angles.y + glm::dot(t.gradient[1], d);
    return vec3(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
}
float term_mask(const LinearTerm& t, vec3 v, const FaceRig& rig);

// Whether eye `e` guards a skin point at rest (model units), and its distance from that eye's
// centre: within the reach, and nearer this eye than the other (the left one on a tie).
bool guarded_by(const FaceRig& rig, int e, vec3 rest, float& rest_radius);

}  // namespace mien::rig_build
