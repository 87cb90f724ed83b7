#include "face/face_rig_build.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "face/eyeball_guard.h"

namespace mien {
namespace rig_build {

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

}  // namespace rig_build

using namespace rig_build;

namespace {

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

}  // namespace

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

}  // namespace mien
