#include "face/face_rig_deform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "face/eyeball_guard.h"
#include "face/face_rig_build.h"

namespace mien {
namespace {

using namespace rig_build;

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
