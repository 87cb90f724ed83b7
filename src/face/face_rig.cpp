#include "face/face_rig.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "face/eyeball_guard.h"

namespace mien {
namespace {

using glm::vec3;
using L = Landmark;

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// ---------------------------------------------------------------------------------------------
// Region weights, all in face units (the frame's), from landmarks only, so they carry to any head.

// How much a point lies above the mouth slit: 1 on the upper lip, 0 on the lower one, with a
// hair-thin transition between the mouth corners that widens beyond them into the cheeks.
float above_mouth(vec3 v, const FaceLandmarks& f) {
    const vec3 st = f[L::stomion];
    const vec3 cl = f[L::mouth_corner_left], cr = f[L::mouth_corner_right];
    const float cx = 0.5f * (cl.x - cr.x);
    const float corner_y = 0.5f * (cl.y + cr.y);
    const float u = std::min(1.0f, (v.x * v.x) / (cx * cx));
    const float line = st.y + (corner_y - st.y) * u;
    const float band = 0.002f + 0.5f * smoothstep(0.92f * cx, 1.6f * cx + 0.3f, std::fabs(v.x));
    return smoothstep(-band, band, v.y - line);
}

// The lower jaw's share of a skin point: the lower lip and chin fully, fading under the chin into
// the neck and behind toward the jaw joints (over a wide band: a narrow one folded the skin below
// the ear as the jaw opened).
float jaw_weight_skin(vec3 v, const FaceLandmarks& f) {
    const float below = 1.0f - above_mouth(v, f);
    const float chin_y = f[L::chin].y;
    const float neck = 1.0f - smoothstep(chin_y - 0.10f, chin_y - 0.90f, v.y);
    const float pivot_z = f[L::jaw_pivot].z;
    const float back = smoothstep(pivot_z - 0.40f, pivot_z + 0.50f, v.z);
    return below * neck * back;
}

// Inside parts (mouth cavity, gums) stretch with the jaw: a broad version of the same split.
float jaw_weight_inside(vec3 v, const FaceLandmarks& f) {
    const vec3 st = f[L::stomion];
    return 1.0f - smoothstep(st.y - 0.30f, st.y + 0.15f, v.y);
}

float jaw_weight(PartKind kind, vec3 v, const FaceLandmarks& f) {
    switch (kind) {
        case PartKind::skin:
            return jaw_weight_skin(v, f);
        case PartKind::teeth_lower:
        case PartKind::tongue:
            return 1.0f;
        case PartKind::mouth_cavity:
        case PartKind::other:
            return jaw_weight_inside(v, f);
        case PartKind::teeth_upper:
        case PartKind::eye_left:
        case PartKind::eye_right:
            return 0.0f;
    }
    return 0.0f;
}

// The head's share of a point for head AUs: all of the head, fading down the neck.
float neck_weight(PartKind kind, vec3 v, const FaceLandmarks& f) {
    if (kind != PartKind::skin)
        return 1.0f;
    const float chin_y = f[L::chin].y;
    return smoothstep(chin_y - 1.45f, chin_y - 0.3f, v.y);
}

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

// Measures the margins of one eye's opening from the skin's boundary edges near it: the loop
// of edges used by one triangle only, split at its two corners (the points nearest to and
// farthest from the frame's X axis direction) into an upper and a lower chain.
FaceRig::LidMargins measure_margins(const FaceRig& rig, int skin, bool left) {
    FaceRig::LidMargins m;
    if (skin < 0)
        return m;
    const auto& ps = rig.rest_positions[static_cast<std::size_t>(skin)];
    const auto& idx = rig.indices[static_cast<std::size_t>(skin)];
    const LidGeometry g(rig.frame_landmarks, left, nullptr);
    auto near_eye = [&](std::uint32_t i) {
        const vec3 v = rig.frame.to_frame(ps[i]);
        return glm::length(v - g.centre) < 0.45f && v.z > g.centre.z - 0.05f;
    };
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t a = idx[t + k], b = idx[t + (k + 1) % 3];
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
    std::sort(edges.begin(), edges.end());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary;
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j] == edges[i])
            ++j;
        if (j - i == 1 && near_eye(edges[i].first) && near_eye(edges[i].second))
            boundary.push_back(edges[i]);
        i = j;
    }
    if (boundary.size() < 8)
        return m;
    // Walk the loop from its first edge.
    std::vector<std::uint32_t> loop{boundary[0].first, boundary[0].second};
    std::vector<bool> used(boundary.size(), false);
    used[0] = true;
    for (bool extended = true; extended;) {
        extended = false;
        for (std::size_t e = 0; e < boundary.size(); ++e) {
            if (used[e])
                continue;
            const std::uint32_t tail = loop.back();
            if (boundary[e].first == tail || boundary[e].second == tail) {
                const std::uint32_t next =
                    boundary[e].first == tail ? boundary[e].second : boundary[e].first;
                used[e] = true;
                extended = true;
                if (next == loop.front())
                    break;
                loop.push_back(next);
            }
        }
    }
    if (loop.size() < 8)
        return m;
    std::vector<float> psi(loop.size()), theta(loop.size());
    std::size_t lo_i = 0, hi_i = 0;
    for (std::size_t k = 0; k < loop.size(); ++k) {
        const vec3 v = rig.frame.to_frame(ps[loop[k]]);
        psi[k] = LidGeometry::polar(v, g.centre);
        theta[k] = LidGeometry::elevation(v, g.centre);
        if (psi[k] < psi[lo_i])
            lo_i = k;
        if (psi[k] > psi[hi_i])
            hi_i = k;
    }
    // The two chains from one corner to the other; the one with the higher elevation is upper.
    auto chain = [&](std::size_t from, std::size_t to, int step) {
        std::vector<std::size_t> c;
        for (std::size_t k = from;;
             k = (k + loop.size() + static_cast<std::size_t>(step)) % loop.size()) {
            c.push_back(k);
            if (k == to)
                break;
        }
        return c;
    };
    std::vector<std::size_t> a = chain(lo_i, hi_i, 1), b = chain(lo_i, hi_i, -1);
    auto mean_theta = [&](const std::vector<std::size_t>& c) {
        float sum = 0.0f;
        for (std::size_t k : c)
            sum += theta[k];
        return sum / static_cast<float>(c.size());
    };
    if (mean_theta(a) < mean_theta(b))
        std::swap(a, b);
    // Tabulate each chain by psi, interpolating along it; beyond the corners the corner's value.
    auto tabulate = [&](const std::vector<std::size_t>& c,
                        std::array<float, FaceRig::kMarginBins>& out) {
        for (int bin = 0; bin < FaceRig::kMarginBins; ++bin) {
            const float x =
                (static_cast<float>(bin) + 0.5f) / FaceRig::kMarginBins * std::numbers::pi_v<float>;
            float value = x <= psi[c.front()] ? theta[c.front()] : theta[c.back()];
            for (std::size_t k = 0; k + 1 < c.size(); ++k) {
                const float p0 = psi[c[k]], p1 = psi[c[k + 1]];
                if ((x - p0) * (x - p1) <= 0.0f && p0 != p1) {
                    const float f = (x - p0) / (p1 - p0);
                    value = theta[c[k]] * (1.0f - f) + theta[c[k + 1]] * f;
                    break;
                }
            }
            out[static_cast<std::size_t>(bin)] = value;
        }
    };
    tabulate(a, m.upper);
    tabulate(b, m.lower);
    // Some heads' openings are bounded by the lid's inner surface, curling back into the socket,
    // whose elevations overstate how open the eye is: never let the measured opening at the lid
    // centre exceed the one the lid landmarks show (the shape across the eye is kept).
    {
        const float psi_mid = LidGeometry::polar(
            rig.frame_landmarks[left ? L::lid_upper_left : L::lid_upper_right], g.centre);
        const float measured_gap =
            LidGeometry::table(m.upper, psi_mid) - LidGeometry::table(m.lower, psi_mid);
        const float landmark_gap = g.theta_upper - g.theta_lower;
        if (measured_gap > landmark_gap && landmark_gap > 0.0f) {
            const float k = landmark_gap / measured_gap;
            for (std::size_t bin = 0; bin < m.upper.size(); ++bin) {
                const float mid = 0.5f * (m.upper[bin] + m.lower[bin]);
                m.upper[bin] = mid + (m.upper[bin] - mid) * k;
                m.lower[bin] = mid + (m.lower[bin] - mid) * k;
            }
        }
    }
    // Points at the very corners can lie behind the eye centre, where the elevation wraps round:
    // keep the table within the front of the eye, the upper margin above the lower one.
    const float limit = 1.4f;  // 80°
    for (std::size_t bin = 0; bin < m.upper.size(); ++bin) {
        m.upper[bin] = std::clamp(m.upper[bin], -limit, limit);
        m.lower[bin] = std::clamp(m.lower[bin], -limit, m.upper[bin]);
    }
    m.measured = true;
    return m;
}

// ---------------------------------------------------------------------------------------------
// The seed's linear AU: φ and ψ at a point (face units).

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
float term_mask(const LinearTerm& t, vec3 v, const FaceRig& rig) {
    switch (t.mask) {
        case RigMask::all:
            return 1.0f;
        case RigMask::above_mouth:
            return above_mouth(v, rig.frame_landmarks);
        case RigMask::below_mouth:
            return 1.0f - above_mouth(v, rig.frame_landmarks);
        case RigMask::upper_lids:
        case RigMask::lower_lids: {
            float best = 0.0f;
            for (bool left : {true, false}) {
                float a = 0.0f, w = 0.0f;
                LidGeometry(rig.frame_landmarks, left, &rig.eyes[left ? 0 : 1].margins)
                    .lid(v, t.mask == RigMask::upper_lids, a, w);
                best = std::max(best, w);
            }
            return best;
        }
    }
    return 1.0f;
}

// ---------------------------------------------------------------------------------------------
// Motions for one frame.

struct FrameMotions {
    float jaw_rotation = 0.0f;
    vec3 jaw_translation{0.0f};  // face units
    vec3 tongue_translation{0.0f};
    std::array<float, 2> upper_closure{0.0f, 0.0f}, lower_closure{0.0f, 0.0f};
    float eye_yaw = 0.0f, eye_pitch = 0.0f;
    float head_yaw = 0.0f, head_pitch = 0.0f, head_roll = 0.0f;
    vec3 head_translation{0.0f};
};

FrameMotions frame_motions(const FaceRig& rig, const AuFrame& frame) {
    FrameMotions m;
    const int jaw_sideways = au_slot(30);
    for (const JawMotion& j : rig.data.jaw) {
        const int slot = au_slot(j.au);
        if (slot == jaw_sideways) {
            // The side of AU30 is the direction: left moves the jaw toward the subject's left.
            const float l = frame.left[static_cast<std::size_t>(slot)],
                        r = frame.right[static_cast<std::size_t>(slot)];
            m.jaw_rotation += (l + r) * j.rotation;
            m.jaw_translation +=
                l * j.translation + r * vec3(-j.translation.x, j.translation.y, j.translation.z);
            continue;
        }
        const float t = intensity(frame, slot, RigSide::both);
        m.jaw_rotation += t * j.rotation;
        m.jaw_translation += t * j.translation;
    }
    for (const TongueMotion& tm : rig.data.tongue) {
        const float t = intensity(frame, au_slot(tm.au), RigSide::both);
        m.tongue_translation += t * tm.translation;
        m.jaw_rotation += t * tm.jaw_opening;
    }
    for (const LidMotion& l : rig.data.lids) {
        const int slot = au_slot(l.au);
        for (int e = 0; e < 2; ++e) {
            const float t = intensity(frame, slot, e == 0 ? RigSide::left : RigSide::right);
            m.upper_closure[e] += t * l.upper;
            m.lower_closure[e] += t * l.lower;
        }
    }
    for (int e = 0; e < 2; ++e) {
        // Several closing AUs together still only close the eye once.
        m.upper_closure[e] = std::clamp(m.upper_closure[e], kUpperClosureMin, kUpperClosureMax);
        m.lower_closure[e] = std::clamp(m.lower_closure[e], kLowerClosureMin, kLowerClosureMax);
    }
    for (const EyeMotion& e : rig.data.eyes) {
        const float t = intensity(frame, au_slot(e.au), RigSide::both);
        m.eye_yaw += t * e.yaw;
        m.eye_pitch += t * e.pitch;
    }
    for (const HeadMotion& h : rig.data.head) {
        const float t = intensity(frame, au_slot(h.au), RigSide::both);
        m.head_yaw += t * h.yaw;
        m.head_pitch += t * h.pitch;
        m.head_roll += t * h.roll;
        m.head_translation += t * h.translation;
    }
    return m;
}

glm::mat3 rotation_x(float a) {
    const float c = std::cos(a), s = std::sin(a);
    return glm::mat3(vec3(1, 0, 0), vec3(0, c, s), vec3(0, -s, c));
}
glm::mat3 rotation_y(float a) {
    const float c = std::cos(a), s = std::sin(a);
    return glm::mat3(vec3(c, 0, -s), vec3(0, 1, 0), vec3(s, 0, c));
}
glm::mat3 rotation_z(float a) {
    const float c = std::cos(a), s = std::sin(a);
    return glm::mat3(vec3(c, s, 0), vec3(-s, c, 0), vec3(0, 0, 1));
}

// A rotation written in the face frame, as a model-space matrix.
glm::mat3 to_model(const FaceRig& rig, const glm::mat3& in_frame) {
    return rig.frame.axes * in_frame * glm::transpose(rig.frame.axes);
}

// The non-linear stages, shared by the fast and the naive evaluation; `weights` supplies the
// jaw, lid and neck weights (precomputed lists or evaluated afresh).
template <typename JawPass, typename LidPass, typename NeckWeight, typename PartIn>
void apply_motions(const FaceRig& rig, const FrameMotions& m, Pose& out, JawPass jaw_pass,
                   LidPass lid_pass, NeckWeight neck_weight, PartIn part_in) {
    const float scale = rig.frame.scale;
    // Jaw: rotation about the jaw axis through the pivot, then translation, blended by weight.
    if (m.jaw_rotation != 0.0f || m.jaw_translation != vec3(0.0f)) {
        // A partly weighted point turns by its share of the angle, rather than moving its share of
        // the way to the fully turned point: that chord cuts toward the pivot, so skin between the
        // jaw and the neck would shrink into a crease as the jaw opens. The turns come from a
        // table (neighbouring entries interpolated) to keep trigonometry out of the loop.
        constexpr int kSteps = 32;
        std::array<glm::mat3, kSteps + 1> turn;
        for (int k = 0; k <= kSteps; ++k)
            turn[static_cast<std::size_t>(k)] =
                to_model(rig, rotation_x(m.jaw_rotation * static_cast<float>(k) / kSteps));
        const vec3 pivot = rig.landmarks[L::jaw_pivot];
        const vec3 t = rig.frame.direction_to_model(m.jaw_translation) * scale;
        jaw_pass([&](vec3& p, float w) {
            const float at = std::clamp(w, 0.0f, 1.0f) * kSteps;
            const int k = std::min(static_cast<int>(at), kSteps - 1);
            const float f = at - static_cast<float>(k);
            const vec3 d = p - pivot;
            const vec3 below = turn[static_cast<std::size_t>(k)] * d;
            const vec3 above = turn[static_cast<std::size_t>(k + 1)] * d;
            p = pivot + below + f * (above - below) + w * t;
        });
    }
    // Tongue: its own motion, out of the jaw it rides on (in the opened jaw's frame).
    if (rig.tongue_part >= 0 && part_in(static_cast<std::size_t>(rig.tongue_part)) &&
        m.tongue_translation != vec3(0.0f)) {
        const glm::mat3 r = to_model(rig, rotation_x(m.jaw_rotation));
        const vec3 t = r * rig.frame.direction_to_model(m.tongue_translation) * scale;
        for (vec3& p : out.positions[static_cast<std::size_t>(rig.tongue_part)])
            p += t;
    }
    // Lids: each lid point turns about its eye centre, so it slides over the eyeball at a constant
    // distance (never through it); a closing upper lid lifts slightly to ride over the lower one.
    const vec3 axis = rig.frame.axes[0];
    for (int e = 0; e < 2 && rig.skin_part >= 0 && part_in(static_cast<std::size_t>(rig.skin_part));
         ++e) {
        const vec3 c = rig.eyes[static_cast<std::size_t>(e)].centre;
        for (int upper = 0; upper < 2; ++upper) {
            const float closure = upper ? m.upper_closure[static_cast<std::size_t>(e)]
                                        : m.lower_closure[static_cast<std::size_t>(e)];
            if (closure == 0.0f)
                continue;
            const float lift = upper ? kUpperLidLift * std::max(0.0f, closure) : 0.0f;
            lid_pass(e, upper == 1, [&](vec3& p, float angle, float weight) {
                const float a = closure * angle;
                // Rodrigues' rotation about `axis` through c.
                const vec3 d = p - c;
                const float ca = std::cos(a), sa = std::sin(a);
                const vec3 rotated =
                    d * ca + glm::cross(axis, d) * sa + axis * glm::dot(axis, d) * (1.0f - ca);
                p = c + rotated * (1.0f + lift * weight);
            });
        }
    }
    // Eyes: rigid rotation of each eyeball about its centre.
    if (m.eye_yaw != 0.0f || m.eye_pitch != 0.0f) {
        const glm::mat3 r = to_model(rig, rotation_y(m.eye_yaw) * rotation_x(-m.eye_pitch));
        for (const FaceRig::Eye& eye : rig.eyes) {
            if (eye.part < 0 || !part_in(static_cast<std::size_t>(eye.part)))
                continue;
            for (vec3& p : out.positions[static_cast<std::size_t>(eye.part)])
                p = eye.centre + r * (p - eye.centre);
        }
    }
    // Head: rotation about the neck pivot and translation, fading down the neck.
    if (m.head_yaw != 0.0f || m.head_pitch != 0.0f || m.head_roll != 0.0f ||
        m.head_translation != vec3(0.0f)) {
        const glm::mat3 r = to_model(
            rig, rotation_y(m.head_yaw) * rotation_x(-m.head_pitch) * rotation_z(-m.head_roll));
        const vec3 pivot = rig.landmarks[L::head_pivot];
        const vec3 t = rig.frame.direction_to_model(m.head_translation) * scale;
        for (std::size_t part = 0; part < out.positions.size(); ++part) {
            if (!part_in(part))
                continue;
            std::vector<vec3>& ps = out.positions[part];
            for (std::size_t i = 0; i < ps.size(); ++i) {
                const float w = neck_weight(part, i);
                if (w == 0.0f)
                    continue;
                ps[i] += w * (r * (ps[i] - pivot) + pivot + t - ps[i]);
            }
        }
    }
}

// Whether eye `e` guards a skin point at rest (model units), and its distance from that eye's
// centre: within the reach, and nearer this eye than the other (the left one on a tie).
bool guarded_by(const FaceRig& rig, int e, vec3 rest, float& rest_radius) {
    const FaceRig::Eye& eye = rig.eyes[static_cast<std::size_t>(e)];
    const FaceRig::Eye& other = rig.eyes[static_cast<std::size_t>(1 - e)];
    if (eye.guard_radius <= 0.0f)
        return false;
    rest_radius = glm::length(rest - eye.centre);
    const float to_other = glm::length(rest - other.centre);
    const bool nearer = e == 0 ? rest_radius <= to_other : rest_radius < to_other;
    return nearer && rest_radius < kEyeballGuardReach * rig.frame.scale;
}

// Moves a skin point the linear terms pushed toward an eye centre back out as far as the guard
// asks (face/eyeball_guard.h); only its distance from the centre changes.
void guard_point(const FaceRig::Eye& eye, vec3 rest, float rest_radius, vec3& p) {
    const vec3 d = p - eye.centre;
    const float r = glm::length(d);
    const float kept = guarded_radius(r, rest_radius, eye.guard_radius);
    if (kept == r)
        return;
    const vec3 direction = r > 0.0f ? d / r : (rest - eye.centre) / rest_radius;
    p = eye.centre + direction * kept;
}

void copy_rest(const FaceRig& rig, Pose& out) {
    for (std::size_t p = 0; p < rig.rest_positions.size(); ++p) {
        std::copy(rig.rest_positions[p].begin(), rig.rest_positions[p].end(),
                  out.positions[p].begin());
    }
}

}  // namespace

float intensity(const AuFrame& frame, int slot, RigSide side) {
    const auto s = static_cast<std::size_t>(slot);
    switch (side) {
        case RigSide::left:
            return frame.left[s];
        case RigSide::right:
            return frame.right[s];
        case RigSide::both:
            return std::max(frame.left[s], frame.right[s]);
    }
    return 0.0f;
}

FaceRig FaceRig::build(const FaceModel& model, const FaceLandmarks& landmarks,
                       const RigData& data) {
    return build(model, landmarks, data, default_wrinkle_data().data);
}

FaceRig FaceRig::build(const FaceModel& model, const FaceLandmarks& landmarks, const RigData& data,
                       const WrinkleData& wrinkles) {
    FaceRig rig;
    rig.wrinkles = WrinkleRig::build(model, landmarks, wrinkles);
    rig.landmarks = landmarks;
    rig.frame = face_frame(landmarks);
    rig.frame_landmarks = landmarks_in_frame(landmarks, rig.frame);
    rig.data = data;
    const std::size_t n_parts = model.parts.size();
    rig.jaw.resize(n_parts);
    rig.neck.resize(n_parts);
    for (std::size_t p = 0; p < n_parts; ++p) {
        const MeshPart& part = model.parts[p];
        rig.rest_positions.push_back(part.positions);
        std::vector<vec3> normals = part.normals;
        if (normals.size() != part.positions.size())
            compute_normals(part.positions, part.indices, normals);
        rig.rest_normals.push_back(std::move(normals));
        rig.indices.push_back(part.indices);
        rig.kinds.push_back(part.kind);
        if (part.kind == PartKind::skin && rig.skin_part < 0)
            rig.skin_part = static_cast<int>(p);
        if (part.kind == PartKind::tongue && rig.tongue_part < 0)
            rig.tongue_part = static_cast<int>(p);
        if (part.kind == PartKind::eye_left && rig.eyes[0].part < 0)
            rig.eyes[0].part = static_cast<int>(p);
        if (part.kind == PartKind::eye_right && rig.eyes[1].part < 0)
            rig.eyes[1].part = static_cast<int>(p);
    }
    rig.eyes[0].centre = landmarks[L::eye_centre_left];
    rig.eyes[1].centre = landmarks[L::eye_centre_right];
    rig.eyes[0].margins = measure_margins(rig, rig.skin_part, true);
    rig.eyes[1].margins = measure_margins(rig, rig.skin_part, false);
    for (FaceRig::Eye& eye : rig.eyes) {
        if (eye.part < 0)
            continue;
        float outer = 0.0f;
        for (const vec3& p : rig.rest_positions[static_cast<std::size_t>(eye.part)])
            outer = std::max(outer, glm::length(p - eye.centre));
        eye.guard_radius = outer + kEyeballGuardClearance * rig.frame.scale;
    }
    if (rig.skin_part >= 0) {
        const auto& ps = rig.rest_positions[static_cast<std::size_t>(rig.skin_part)];
        for (int e = 0; e < 2; ++e)
            for (std::size_t i = 0; i < ps.size(); ++i)
                if (float rest_radius = 0.0f; guarded_by(rig, e, ps[i], rest_radius))
                    rig.eyes[static_cast<std::size_t>(e)].guarded.push_back(
                        {static_cast<std::uint32_t>(i), rest_radius});
    }

    // Linear terms: sparse support and displacement basis.
    for (const LinearTerm& t : data.terms) {
        SparseTerm sparse;
        sparse.slot = au_slot(t.au);
        sparse.side = t.side;
        sparse.part = t.part == PartKind::tongue ? rig.tongue_part : rig.skin_part;
        sparse.first = static_cast<std::uint32_t>(rig.entries.size());
        if (sparse.part >= 0) {
            const auto& ps = rig.rest_positions[static_cast<std::size_t>(sparse.part)];
            for (std::size_t i = 0; i < ps.size(); ++i) {
                const vec3 v = rig.frame.to_frame(ps[i]);
                const float phi = term_density(t, v) * term_mask(t, v, rig);
                if (phi < kSupportThreshold)
                    continue;
                const vec3 d =
                    rig.frame.direction_to_model(term_direction(t, v)) * (phi * rig.frame.scale);
                rig.entries.push_back({static_cast<std::uint32_t>(i), d});
            }
        }
        sparse.count = static_cast<std::uint32_t>(rig.entries.size()) - sparse.first;
        rig.terms.push_back(sparse);
    }

    // Jaw and neck weights.
    for (std::size_t p = 0; p < n_parts; ++p) {
        const auto& ps = rig.rest_positions[p];
        std::vector<float> neck(ps.size());
        bool all_one = true;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            const vec3 v = rig.frame.to_frame(ps[i]);
            const float w = jaw_weight(rig.kinds[p], v, rig.frame_landmarks);
            if (w > 0.0f)
                rig.jaw[p].push_back({static_cast<std::uint32_t>(i), w});
            neck[i] = neck_weight(rig.kinds[p], v, rig.frame_landmarks);
            all_one = all_one && neck[i] == 1.0f;
        }
        if (!all_one)
            rig.neck[p] = std::move(neck);
    }

    // Lids.
    if (rig.skin_part >= 0) {
        const auto& ps = rig.rest_positions[static_cast<std::size_t>(rig.skin_part)];
        for (int e = 0; e < 2; ++e) {
            const LidGeometry lid(rig.frame_landmarks, e == 0,
                                  &rig.eyes[static_cast<std::size_t>(e)].margins);
            for (std::size_t i = 0; i < ps.size(); ++i) {
                const vec3 v = rig.frame.to_frame(ps[i]);
                for (bool upper : {true, false}) {
                    float angle = 0.0f, weight = 0.0f;
                    lid.lid(v, upper, angle, weight);
                    if (weight <= 0.0f)
                        continue;
                    (upper ? rig.eyes[static_cast<std::size_t>(e)].upper
                           : rig.eyes[static_cast<std::size_t>(e)].lower)
                        .push_back({static_cast<std::uint32_t>(i), angle, weight});
                }
            }
        }
    }
    return rig;
}

RigPointWeights rig_point_weights(const FaceRig& rig, glm::vec3 v, PartKind kind) {
    RigPointWeights w;
    const float above = above_mouth(v, rig.frame_landmarks);
    w.mask[static_cast<std::size_t>(RigMask::all)] = 1.0f;
    w.mask[static_cast<std::size_t>(RigMask::above_mouth)] = above;
    w.mask[static_cast<std::size_t>(RigMask::below_mouth)] = 1.0f - above;
    w.jaw = jaw_weight(kind, v, rig.frame_landmarks);
    w.neck = neck_weight(kind, v, rig.frame_landmarks);
    for (int e = 0; e < 2; ++e) {
        const LidGeometry lid(rig.frame_landmarks, e == 0,
                              &rig.eyes[static_cast<std::size_t>(e)].margins);
        for (int k = 0; k < 2; ++k) {
            RigPointWeights::Lid& l =
                w.lids[static_cast<std::size_t>(e)][static_cast<std::size_t>(k)];
            lid.lid(v, k == 0, l.angle, l.weight);
            if (l.weight <= 0.0f)
                l = {};
            const auto mask =
                static_cast<std::size_t>(k == 0 ? RigMask::upper_lids : RigMask::lower_lids);
            w.mask[mask] = std::max(w.mask[mask], std::max(0.0f, l.weight));
            if (kind != PartKind::skin)
                l = {};
        }
    }
    return w;
}

Pose make_pose(const FaceRig& rig) {
    Pose pose;
    pose.positions = rig.rest_positions;
    pose.normals = rig.rest_normals;
    pose.wrinkles.reserve(rig.wrinkles.wrinkles.size());
    return pose;
}

void copy_rest_pose(const FaceRig& rig, Pose& out) {
    copy_rest(rig, out);
}

void add_linear_terms(const FaceRig& rig, const AuFrame& frame, Pose& out, const PartMask& parts) {
    auto part_in = [&](std::size_t p) { return parts.empty() || parts[p] != 0; };
    bool skin_moved = false;
    for (const FaceRig::SparseTerm& t : rig.terms) {
        const float tau = intensity(frame, t.slot, t.side);
        if (tau == 0.0f || !part_in(static_cast<std::size_t>(t.part)))
            continue;
        skin_moved = skin_moved || t.part == rig.skin_part;
        vec3* ps = out.positions[static_cast<std::size_t>(t.part)].data();
        const FaceRig::Entry* e = rig.entries.data() + t.first;
        for (std::uint32_t k = 0; k < t.count; ++k)
            ps[e[k].vertex] += tau * e[k].basis;
    }
    if (skin_moved) {
        const auto skin = static_cast<std::size_t>(rig.skin_part);
        for (const FaceRig::Eye& eye : rig.eyes)
            for (const FaceRig::GuardedVertex& g : eye.guarded)
                guard_point(eye, rig.rest_positions[skin][g.vertex], g.rest_radius,
                            out.positions[skin][g.vertex]);
    }
}

void apply_rig_motions(const FaceRig& rig, const AuFrame& frame, Pose& out, const PartMask& parts) {
    auto part_in = [&](std::size_t p) { return parts.empty() || parts[p] != 0; };
    const FrameMotions m = frame_motions(rig, frame);
    apply_motions(
        rig, m, out,
        [&](auto&& move) {
            for (std::size_t p = 0; p < rig.jaw.size(); ++p) {
                if (!part_in(p))
                    continue;
                std::vector<vec3>& ps = out.positions[p];
                for (const FaceRig::Weighted& w : rig.jaw[p])
                    move(ps[w.vertex], w.weight);
            }
        },
        [&](int eye, bool upper, auto&& move) {
            std::vector<vec3>& ps = out.positions[static_cast<std::size_t>(rig.skin_part)];
            const auto& list = upper ? rig.eyes[static_cast<std::size_t>(eye)].upper
                                     : rig.eyes[static_cast<std::size_t>(eye)].lower;
            for (const FaceRig::LidVertex& v : list)
                move(ps[v.vertex], v.angle, v.weight);
        },
        [&](std::size_t part, std::size_t i) {
            return rig.neck[part].empty() ? 1.0f : rig.neck[part][i];
        },
        part_in);
}

void deform_positions(const FaceRig& rig, const AuFrame& frame, Pose& out) {
    copy_rest(rig, out);
    shape_wrinkles(rig.wrinkles, frame, out.wrinkles);
    add_linear_terms(rig, frame, out);
    apply_rig_motions(rig, frame, out);
}

void deform_positions_naive(const FaceRig& rig, const AuFrame& frame, Pose& out) {
    copy_rest(rig, out);
    // Every term at every vertex of its part, whether or not its AU is active.
    for (std::size_t k = 0; k < rig.data.terms.size(); ++k) {
        const LinearTerm& t = rig.data.terms[k];
        const int part = t.part == PartKind::tongue ? rig.tongue_part : rig.skin_part;
        if (part < 0)
            continue;
        const float tau = intensity(frame, au_slot(t.au), t.side);
        const auto& rest = rig.rest_positions[static_cast<std::size_t>(part)];
        std::vector<vec3>& ps = out.positions[static_cast<std::size_t>(part)];
        for (std::size_t i = 0; i < rest.size(); ++i) {
            const vec3 v = rig.frame.to_frame(rest[i]);
            const float phi = term_density(t, v) * term_mask(t, v, rig);
            ps[i] +=
                tau * rig.frame.direction_to_model(term_direction(t, v)) * (phi * rig.frame.scale);
        }
    }
    // The eyeball guard, with each point's eye and rest distance found afresh.
    if (rig.skin_part >= 0) {
        const auto skin = static_cast<std::size_t>(rig.skin_part);
        for (int e = 0; e < 2; ++e)
            for (std::size_t i = 0; i < rig.rest_positions[skin].size(); ++i)
                if (float rest_radius = 0.0f;
                    guarded_by(rig, e, rig.rest_positions[skin][i], rest_radius))
                    guard_point(rig.eyes[static_cast<std::size_t>(e)], rig.rest_positions[skin][i],
                                rest_radius, out.positions[skin][i]);
    }
    const FrameMotions m = frame_motions(rig, frame);
    std::array<LidGeometry, 2> lids{LidGeometry(rig.frame_landmarks, true, &rig.eyes[0].margins),
                                    LidGeometry(rig.frame_landmarks, false, &rig.eyes[1].margins)};
    apply_motions(
        rig, m, out,
        [&](auto&& move) {
            for (std::size_t p = 0; p < rig.rest_positions.size(); ++p) {
                for (std::size_t i = 0; i < rig.rest_positions[p].size(); ++i) {
                    const float w =
                        jaw_weight(rig.kinds[p], rig.frame.to_frame(rig.rest_positions[p][i]),
                                   rig.frame_landmarks);
                    if (w > 0.0f)
                        move(out.positions[p][i], w);
                }
            }
        },
        [&](int eye, bool upper, auto&& move) {
            const auto part = static_cast<std::size_t>(rig.skin_part);
            for (std::size_t i = 0; i < rig.rest_positions[part].size(); ++i) {
                float angle = 0.0f, weight = 0.0f;
                lids[static_cast<std::size_t>(eye)].lid(
                    rig.frame.to_frame(rig.rest_positions[part][i]), upper, angle, weight);
                if (weight > 0.0f)
                    move(out.positions[part][i], angle, weight);
            }
        },
        [&](std::size_t part, std::size_t i) {
            return neck_weight(rig.kinds[part], rig.frame.to_frame(rig.rest_positions[part][i]),
                               rig.frame_landmarks);
        },
        [](std::size_t) { return true; });
}

void update_normals(const FaceRig& rig, Pose& pose) {
    for (std::size_t p = 0; p < pose.positions.size(); ++p) {
        compute_normals(pose.positions[p], rig.indices[p], pose.normals[p]);
    }
}

void deform(const FaceRig& rig, const AuFrame& frame, Pose& out) {
    deform_positions(rig, frame, out);
    update_normals(rig, out);
}

}  // namespace mien
