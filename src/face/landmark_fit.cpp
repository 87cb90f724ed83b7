#include "face/landmark_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string_view>

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <glm/geometric.hpp>

#include "face/data_file.h"
#include "face/default_head.h"
#include "face/landmark_file.h"
#include "face/point_grid.h"

namespace mien {
namespace {

using glm::vec3;
using L = Landmark;

const MeshPart* first_part(const FaceModel& model, PartKind kind) {
    for (const MeshPart& part : model.parts) {
        if (part.kind == kind && !part.positions.empty())
            return &part;
    }
    return nullptr;
}

// Landmarks on the skin's surface, carried by projection; the others (eye centres, pivots) lie
// inside the head.
bool on_surface(L l) {
    return l != L::eye_centre_left && l != L::eye_centre_right && l != L::jaw_pivot &&
           l != L::head_pivot;
}

// An eyeball's centre, as the importer finds it: its front may bulge (the cornea), so the centre
// comes from its width and its back, not from the middle of its box.
vec3 eyeball_centre(const MeshPart& part) {
    vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const vec3& p : part.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const float radius = std::max(hi.x - lo.x, hi.y - lo.y) * 0.5f;
    return {(lo.x + hi.x) * 0.5f, (lo.y + hi.y) * 0.5f, lo.z + radius};
}

// Closest point to p on the triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
vec3 closest_on_triangle(vec3 p, vec3 a, vec3 b, vec3 c) {
    const vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f)
        return a;
    const vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3)
        return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f)
        return a + ab * (d1 / (d1 - d3));
    const vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6)
        return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f)
        return a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float denom = 1.0f / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// The target's skin: positions, normals, a grid for nearest vertices and each vertex's
// triangles for exact closest points.
struct Surface {
    const MeshPart& part;
    std::vector<vec3> normals;
    PointGrid grid;
    std::vector<std::uint32_t> tri_first, tri_list;  // vertex → triangles (CSR)

    explicit Surface(const MeshPart& skin) : part(skin), grid(skin.positions) {
        normals = skin.normals;
        if (normals.size() != skin.positions.size())
            compute_normals(skin.positions, skin.indices, normals);
        tri_first.assign(skin.positions.size() + 1, 0);
        for (std::uint32_t i : skin.indices)
            ++tri_first[i + 1];
        for (std::size_t v = 0; v < skin.positions.size(); ++v)
            tri_first[v + 1] += tri_first[v];
        tri_list.resize(skin.indices.size());
        std::vector<std::uint32_t> fill(tri_first.begin(), tri_first.end() - 1);
        for (std::size_t k = 0; k < skin.indices.size(); ++k)
            tri_list[fill[skin.indices[k]]++] = static_cast<std::uint32_t>(k / 3);
    }

    // The closest point of the triangles around the vertex nearest to p.
    vec3 project(vec3 p) const {
        const std::int64_t v = grid.nearest(p, std::numeric_limits<float>::max());
        if (v < 0)
            return p;
        vec3 best = part.positions[static_cast<std::size_t>(v)];
        float best_d = glm::length(best - p);
        for (std::uint32_t k = tri_first[static_cast<std::size_t>(v)];
             k < tri_first[static_cast<std::size_t>(v) + 1]; ++k) {
            const std::size_t t = tri_list[k] * 3u;
            const vec3 q = closest_on_triangle(p, part.positions[part.indices[t]],
                                               part.positions[part.indices[t + 1]],
                                               part.positions[part.indices[t + 2]]);
            const float d = glm::length(q - p);
            if (d < best_d) {
                best_d = d;
                best = q;
            }
        }
        return best;
    }
};

// A point of the reference's face, relative to the reference's mid-eyes point.
struct Sample {
    vec3 position;
    vec3 normal;
};

// The reference's face: the skin in front of the ears, from above the brows to below the chin,
// where faces are alike enough to match; the cranium, ears and neck differ between heads and
// are often missing (masks) or part of a body.
std::vector<Sample> face_samples(const MeshPart& skin, const FaceLandmarks& landmarks,
                                 const FaceFrame& frame) {
    std::vector<vec3> normals = skin.normals;
    if (normals.size() != skin.positions.size())
        compute_normals(skin.positions, skin.indices, normals);
    const FaceLandmarks f = landmarks_in_frame(landmarks, frame);
    const float top = f[L::brow_mid_left].y + 0.55f;
    const float bottom = f[L::chin].y - 0.25f;
    std::vector<Sample> out;
    for (std::size_t i = 0; i < skin.positions.size(); ++i) {
        const vec3 v = frame.to_frame(skin.positions[i]);
        if (v.y > top || v.y < bottom || std::fabs(v.x) > 1.15f || v.z < -0.45f)
            continue;
        // Facing away (inner lips, the lids' inner loops): not on the outer surface.
        if (frame.direction_to_frame(normals[i]).z < -0.2f)
            continue;
        out.push_back({skin.positions[i] - frame.origin, normals[i]});
    }
    // About 3000 samples are plenty for ten parameters and keep each round at a few ms.
    const std::size_t stride = std::max<std::size_t>(1, out.size() / 3000);
    std::vector<Sample> thinned;
    for (std::size_t i = 0; i < out.size(); i += stride)
        thinned.push_back(out[i]);
    return thinned;
}

// The global part of the fit: y = t + s · R · (stretch ∘ x), x relative to the reference's
// mid-eyes point; stretch along the reference's own axes (those of the face frame on mien's
// head).
struct GlobalParams {
    double rotation[3] = {0, 0, 0};  // angle-axis
    double translation[3] = {0, 0, 0};
    double log_scale[1] = {0};
    double log_stretch[3] = {0, 0, 0};

    template <typename T>
    static void apply(const T* rot, const T* trans, const T* log_s, const T* log_stretch,
                      const T x[3], T y[3]) {
        const T u[3] = {x[0] * exp(log_stretch[0]), x[1] * exp(log_stretch[1]),
                        x[2] * exp(log_stretch[2])};
        T ru[3];
        ceres::AngleAxisRotatePoint(rot, u, ru);
        const T s = exp(log_s[0]);
        for (int k = 0; k < 3; ++k)
            y[k] = trans[k] + s * ru[k];
    }
    vec3 apply(vec3 x) const {
        const double in[3] = {x.x, x.y, x.z};
        double out[3];
        apply(rotation, translation, log_scale, log_stretch, in, out);
        return {static_cast<float>(out[0]), static_cast<float>(out[1]), static_cast<float>(out[2])};
    }
    vec3 rotate(vec3 n) const {
        const double in[3] = {n.x, n.y, n.z};
        double out[3];
        ceres::AngleAxisRotatePoint(rotation, in, out);
        return {static_cast<float>(out[0]), static_cast<float>(out[1]), static_cast<float>(out[2])};
    }
    glm::mat3 rotation_matrix() const {
        return {rotate(vec3(1, 0, 0)), rotate(vec3(0, 1, 0)), rotate(vec3(0, 0, 1))};
    }
};

// Point-to-plane distance to the matched surface point, plus a weaker point-to-point pull that
// keeps a sparse target (a few hundred vertices) from letting the face slide along itself.
constexpr double kPointWeight = 0.3;

struct GlobalResidual {
    double x[3], q[3], n[3];

    template <typename T>
    bool operator()(const T* rot, const T* trans, const T* log_s, const T* log_stretch,
                    T* r) const {
        const T xt[3] = {T(x[0]), T(x[1]), T(x[2])};
        T y[3];
        GlobalParams::apply(rot, trans, log_s, log_stretch, xt, y);
        const T d[3] = {y[0] - q[0], y[1] - q[1], y[2] - q[2]};
        r[0] = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
        for (int k = 0; k < 3; ++k)
            r[k + 1] = kPointWeight * d[k];
        return true;
    }
};

// The local warp: y = G(x) + Σ w_k(x) d_k, Gaussian weights of nodes at the reference's surface
// landmarks, so features (nose, lips, brows) can settle where the target's are. Linear in d, so
// the Jacobian is written out.
class WarpResidual : public ceres::CostFunction {
  public:
    WarpResidual(vec3 base, vec3 q, vec3 n, std::vector<double> weights)
        : base_(base), q_(q), n_(n), w_(std::move(weights)) {
        set_num_residuals(4);
        for (std::size_t k = 0; k < w_.size(); ++k)
            mutable_parameter_block_sizes()->push_back(3);
    }
    bool Evaluate(double const* const* d, double* r, double** jacobians) const override {
        double y[3] = {base_.x, base_.y, base_.z};
        for (std::size_t k = 0; k < w_.size(); ++k) {
            for (int c = 0; c < 3; ++c)
                y[c] += w_[k] * d[k][c];
        }
        const double e[3] = {y[0] - q_.x, y[1] - q_.y, y[2] - q_.z};
        r[0] = e[0] * n_.x + e[1] * n_.y + e[2] * n_.z;
        for (int c = 0; c < 3; ++c)
            r[c + 1] = kPointWeight * e[c];
        if (jacobians) {
            const double n[3] = {n_.x, n_.y, n_.z};
            for (std::size_t k = 0; k < w_.size(); ++k) {
                double* j = jacobians[k];
                if (!j)
                    continue;
                for (int c = 0; c < 3; ++c) {
                    j[c] = w_[k] * n[c];
                    for (int row = 1; row < 4; ++row)
                        j[row * 3 + c] = row - 1 == c ? w_[k] * kPointWeight : 0.0;
                }
            }
        }
        return true;
    }

  private:
    vec3 base_, q_, n_;
    std::vector<double> w_;
};

// weight · x: a prior pulling a 3-vector towards zero.
struct Damping {
    double weight;
    template <typename T>
    bool operator()(const T* x, T* r) const {
        for (int k = 0; k < 3; ++k)
            r[k] = weight * x[k];
        return true;
    }
};

// weight · (a − b): two 3-vectors kept alike.
struct Tie {
    double weight;
    template <typename T>
    bool operator()(const T* a, const T* b, T* r) const {
        for (int k = 0; k < 3; ++k)
            r[k] = weight * (a[k] - b[k]);
        return true;
    }
};

struct Match {
    vec3 q, n;
};

// The target point a transformed sample matches: the nearest vertex within `reach`, facing the
// same way (a lip does not match the other lip's inside, a cheek not the ear behind it).
std::optional<Match> match(const Surface& s, vec3 y, vec3 normal, float reach) {
    const std::int64_t j = s.grid.nearest(y, reach);
    if (j < 0)
        return std::nullopt;
    const vec3 n = s.normals[static_cast<std::size_t>(j)];
    if (glm::dot(n, normal) < 0.5f)
        return std::nullopt;
    return Match{s.part.positions[static_cast<std::size_t>(j)], n};
}

// Where the fit starts. With eyeballs, from their centres; otherwise the most forward point of
// the top of the model (its head) is taken for the nose tip, at the imported size.
GlobalParams initial_guess(const FaceModel& target, const MeshPart& skin, const FaceLandmarks& ref,
                           const FaceFrame& ref_frame, bool& eyes_from_parts) {
    GlobalParams g;
    const MeshPart* eye_l = first_part(target, PartKind::eye_left);
    const MeshPart* eye_r = first_part(target, PartKind::eye_right);
    eyes_from_parts = false;
    if (eye_l && eye_r) {
        const vec3 cl = eyeball_centre(*eye_l), cr = eyeball_centre(*eye_r);
        const float d = glm::length(cl - cr);
        if (d > 0.0f && cl.x > cr.x) {
            eyes_from_parts = true;
            g.log_scale[0] = std::log(d / ref_frame.scale);
            const vec3 mid = 0.5f * (cl + cr);
            g.translation[0] = mid.x;
            g.translation[1] = mid.y;
            g.translation[2] = mid.z;
            // Turn the reference's eye axis onto the target's (a head turned or tilted a bit).
            const vec3 a = glm::normalize(ref[L::eye_centre_left] - ref[L::eye_centre_right]);
            const vec3 b = (cl - cr) / d;
            const vec3 axis = glm::cross(a, b);
            const float sin_angle = glm::length(axis);
            if (sin_angle > 1e-6f) {
                const float angle = std::atan2(sin_angle, glm::dot(a, b));
                for (int k = 0; k < 3; ++k)
                    g.rotation[k] = axis[k] / sin_angle * angle;
            }
            return g;
        }
    }
    float top = std::numeric_limits<float>::lowest(), bottom = std::numeric_limits<float>::max();
    for (const vec3& p : skin.positions) {
        top = std::max(top, p.y);
        bottom = std::min(bottom, p.y);
    }
    // Crown to nose tip is about 13 cm on an adult; a mask's top (the forehead) is nearer. The
    // band also keeps a body's chest, which may stand further forward than the nose, out.
    const float reach = std::min(top - bottom, 0.20f);
    vec3 nose(0.0f);
    float best = std::numeric_limits<float>::lowest();
    for (const vec3& p : skin.positions) {
        if (p.y > top - 0.04f || p.y < top - reach)
            continue;
        if (p.z > best) {
            best = p.z;
            nose = p;
        }
    }
    const vec3 ref_nose = ref[L::nose_tip] - ref_frame.origin;
    g.translation[0] = nose.x - ref_nose.x;
    g.translation[1] = nose.y - ref_nose.y;
    g.translation[2] = nose.z - ref_nose.z;
    return g;
}

float lerp(float a, float b, float t) {
    return a + (b - a) * t;
}

}  // namespace

LandmarkFit fit_landmarks(const FaceModel& target, const FaceModel& reference,
                          const FaceLandmarks& reference_landmarks,
                          const LandmarkFitOptions& options) {
    LandmarkFit fit;
    const MeshPart* skin = first_part(target, PartKind::skin);
    const MeshPart* ref_skin = first_part(reference, PartKind::skin);
    if (!skin || skin->indices.empty() || !ref_skin) {
        fit.diagnostics.push_back(
            make_error(nullptr, {}, "cannot find landmarks: the model has no skin part to fit",
                       "give them in a sidecar file (name x y z per line; see docs/face.md)"));
        return fit;
    }
    const FaceFrame ref_frame = face_frame(reference_landmarks);
    const std::vector<Sample> samples = face_samples(*ref_skin, reference_landmarks, ref_frame);
    const Surface surface(*skin);

    GlobalParams g =
        initial_guess(target, *skin, reference_landmarks, ref_frame, fit.report.eyes_from_parts);

    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = 8;
    solver.num_threads = 1;
    solver.logging_type = ceres::SILENT;
    solver.minimizer_progress_to_stdout = false;

    // Rigid rounds: closest points within a reach that shrinks from 4 to 1 cm, scaled with the
    // current size estimate; stretch joins after the face has found its place.
    const int rounds = std::max(1, options.rigid_iterations);
    std::size_t used = 0;
    for (int round = 0; round < rounds; ++round) {
        const float t = rounds > 1 ? static_cast<float>(round) / static_cast<float>(rounds - 1) : 1;
        const float size = static_cast<float>(std::exp(g.log_scale[0]));
        const float reach = lerp(0.04f, 0.01f, t) * size;
        ceres::Problem problem;
        used = 0;
        const glm::mat3 rot = g.rotation_matrix();
        for (const Sample& s : samples) {
            const vec3 y = g.apply(s.position);
            const auto m = match(surface, y, rot * s.normal, reach);
            if (!m)
                continue;
            ++used;
            auto* cost = new ceres::AutoDiffCostFunction<GlobalResidual, 4, 3, 3, 1, 3>(
                new GlobalResidual{{s.position.x, s.position.y, s.position.z},
                                   {m->q.x, m->q.y, m->q.z},
                                   {m->n.x, m->n.y, m->n.z}});
            problem.AddResidualBlock(cost, new ceres::CauchyLoss(0.003 * size), g.rotation,
                                     g.translation, g.log_scale, g.log_stretch);
        }
        if (used < 10)
            break;
        const bool stretch = options.stretch && round >= rounds / 3;
        if (!stretch) {
            problem.SetParameterBlockConstant(g.log_stretch);
        } else {
            // A prior on the stretch: heads differ in proportion by some per cent, not by half.
            const double weight = 0.02 * std::sqrt(static_cast<double>(used)) * 0.063;
            problem.AddResidualBlock(
                new ceres::AutoDiffCostFunction<Damping, 3, 3>(new Damping{weight}), nullptr,
                g.log_stretch);
        }
        ceres::Solver::Summary summary;
        ceres::Solve(solver, &problem, &summary);
    }
    if (used < 10) {
        fit.diagnostics.push_back(make_error(
            nullptr, {},
            "cannot find landmarks: mien's head did not meet this model's surface: it does not "
            "look like a face, upright and looking down +Z",
            "give the landmarks in a sidecar file (name x y z per line; see docs/face.md)"));
        return fit;
    }

    // Local warp rounds.
    std::vector<vec3> nodes;
    for (std::size_t l = 0; l < kLandmarkCount; ++l) {
        if (on_surface(static_cast<L>(l)))
            nodes.push_back(reference_landmarks.position[l] - ref_frame.origin);
    }
    std::vector<std::array<double, 3>> displacement(nodes.size(), {0.0, 0.0, 0.0});
    const float sigma = 0.30f * ref_frame.scale;
    auto weights_of = [&](vec3 x, std::vector<double>& w, std::vector<double*>& blocks) {
        w.clear();
        blocks.clear();
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            const vec3 d = x - nodes[k];
            const float e = std::exp(-glm::dot(d, d) / (2.0f * sigma * sigma));
            if (e < 0.02f)
                continue;
            w.push_back(e);
            blocks.push_back(displacement[k].data());
        }
    };
    auto warped = [&](vec3 x) {
        vec3 y = g.apply(x);
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            const vec3 d = x - nodes[k];
            const float e = std::exp(-glm::dot(d, d) / (2.0f * sigma * sigma));
            if (e < 0.02f)
                continue;
            y += e * vec3(displacement[k][0], displacement[k][1], displacement[k][2]);
        }
        return y;
    };
    const float size = static_cast<float>(std::exp(g.log_scale[0]));
    if (options.nonrigid) {
        std::vector<double> w;
        std::vector<double*> blocks;
        for (int round = 0; round < options.nonrigid_iterations; ++round) {
            ceres::Problem problem;
            const glm::mat3 rot = g.rotation_matrix();
            std::size_t n_used = 0;
            for (const Sample& s : samples) {
                const vec3 y = warped(s.position);
                const auto m = match(surface, y, rot * s.normal, 0.008f * size);
                weights_of(s.position, w, blocks);
                if (!m || blocks.empty())
                    continue;
                ++n_used;
                problem.AddResidualBlock(new WarpResidual(g.apply(s.position), m->q, m->n, w),
                                         new ceres::CauchyLoss(0.002 * size), blocks);
            }
            if (n_used < 10)
                break;
            // Smoothness: neighbouring nodes move alike; and each stays near the global fit.
            const double per_node =
                std::sqrt(static_cast<double>(n_used) / static_cast<double>(nodes.size()));
            for (std::size_t a = 0; a < nodes.size(); ++a) {
                if (!problem.HasParameterBlock(displacement[a].data()))
                    continue;
                problem.AddResidualBlock(
                    new ceres::AutoDiffCostFunction<Damping, 3, 3>(new Damping{0.15 * per_node}),
                    nullptr, displacement[a].data());
                for (std::size_t b = a + 1; b < nodes.size(); ++b) {
                    if (!problem.HasParameterBlock(displacement[b].data()) ||
                        glm::length(nodes[a] - nodes[b]) > 0.8f * ref_frame.scale)
                        continue;
                    problem.AddResidualBlock(
                        new ceres::AutoDiffCostFunction<Tie, 3, 3, 3>(new Tie{0.3 * per_node}),
                        nullptr, displacement[a].data(), displacement[b].data());
                }
            }
            ceres::Solver::Options local = solver;
            local.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
            ceres::Solver::Summary summary;
            ceres::Solve(local, &problem, &summary);
        }
    }

    // How well it fits.
    {
        const glm::mat3 rot = g.rotation_matrix();
        double sum = 0.0;
        std::size_t n = 0;
        for (const Sample& s : samples) {
            const vec3 y = warped(s.position);
            if (!match(surface, y, rot * s.normal, 0.01f * size))
                continue;
            const vec3 q = surface.project(y);
            sum += static_cast<double>(glm::dot(q - y, q - y));
            ++n;
        }
        fit.report.samples = samples.size();
        fit.report.inlier_share =
            samples.empty() ? 0.0f : static_cast<float>(n) / static_cast<float>(samples.size());
        fit.report.rms_distance = n ? static_cast<float>(std::sqrt(sum / static_cast<double>(n)))
                                    : std::numeric_limits<float>::infinity();
    }
    fit.report.similarity.scale = static_cast<float>(std::exp(g.log_scale[0]));
    fit.report.similarity.rotation = g.rotation_matrix();
    fit.report.similarity.translation =
        g.apply(vec3(0.0f)) -
        fit.report.similarity.scale * (g.rotation_matrix() * ref_frame.origin);
    fit.report.stretch =
        vec3(std::exp(g.log_stretch[0]), std::exp(g.log_stretch[1]), std::exp(g.log_stretch[2]));

    FaceLandmarks out;
    for (std::size_t l = 0; l < kLandmarkCount; ++l) {
        const vec3 y = warped(reference_landmarks.position[l] - ref_frame.origin);
        out.position[l] = on_surface(static_cast<L>(l)) ? surface.project(y) : y;
    }
    if (fit.report.eyes_from_parts) {
        out[L::eye_centre_left] = eyeball_centre(*first_part(target, PartKind::eye_left));
        out[L::eye_centre_right] = eyeball_centre(*first_part(target, PartKind::eye_right));
    }
    // The pivots: where they sit on the reference, in face units of the fitted frame.
    const FaceFrame frame = face_frame(out);
    for (const L pivot : {L::jaw_pivot, L::head_pivot})
        out[pivot] = frame.to_model(ref_frame.to_frame(reference_landmarks[pivot]));
    fit.landmarks = out;

    // A face meets mien's almost everywhere (86-94 % on the heads in ../shared); a model that
    // meets it on less than half is not a face seen from the front, and landmarks carried to it
    // would only pretend.
    if (fit.report.inlier_share < 0.75f) {
        std::ostringstream message;
        message << "mien's head met only " << std::lround(fit.report.inlier_share * 100.0f)
                << " % of this model's face";
        const bool fails = fit.report.inlier_share < 0.5f;
        message << (fails ? ": it does not look like a face, upright and looking down +Z"
                          : ": its landmarks may be off");
        const std::string hint =
            fails ? "give its landmarks in a sidecar file (name x y z per line; see docs/face.md)"
                  : "check them with --save-landmarks and correct them in the sidecar file";
        fit.diagnostics.push_back(fails ? make_error(nullptr, {}, message.str(), hint)
                                        : make_warning(nullptr, {}, message.str(), hint));
        if (fails)
            fit.landmarks.reset();
    }
    return fit;
}

LandmarkFit fit_landmarks(const FaceModel& target, const LandmarkFitOptions& options) {
    const DefaultHead& head = default_head();
    return fit_landmarks(target, head.model, head.landmarks, options);
}

FaceLandmarkSource landmarks_for_face(const FaceModel& model, const std::string& model_path,
                                      float metres_per_unit,
                                      const std::optional<std::string>& sidecar) {
    FaceLandmarkSource out;
    LandmarkFile file;
    std::error_code ec;
    const std::string path = sidecar.value_or(sidecar_landmark_path(model_path));
    if (sidecar || std::filesystem::exists(path, ec)) {
        std::string error;
        const SourceFilePtr source = read_source_file(path, input_limits::kLandmarks, error);
        if (!source) {
            out.diagnostics.push_back(
                make_error(make_source(path, ""), {}, "cannot read the landmarks file: " + error));
            out.sidecar_failed = true;
            return out;
        }
        file = parse_landmark_file(source, metres_per_unit);
        out.diagnostics = file.diagnostics;
        if (!file.ok()) {
            out.sidecar_failed = true;
            return out;
        }
        out.sidecar_path = path;
        out.from_sidecar = file.count();
    }
    if (out.from_sidecar == kLandmarkCount) {
        out.landmarks = apply_landmark_file(FaceLandmarks{}, file);
        return out;
    }
    LandmarkFit fit = fit_landmarks(model);
    // The caller can still show the face as modelled: a failed fit is a warning to it.
    for (Diagnostic& d : fit.diagnostics) {
        if (d.severity == Severity::error)
            d.severity = Severity::warning;
        out.diagnostics.push_back(std::move(d));
    }
    if (!fit.ok())
        return out;
    out.fit = fit.report;
    FaceLandmarks merged = apply_landmark_file(*fit.landmarks, file);
    // Pivots the file leaves out follow the frame of the landmarks it moved.
    const FaceLandmarks& ref = default_head().landmarks;
    const FaceFrame ref_frame = face_frame(ref), frame = face_frame(merged);
    for (const L pivot : {L::jaw_pivot, L::head_pivot}) {
        if (!file.given[static_cast<std::size_t>(pivot)])
            merged[pivot] = frame.to_model(ref_frame.to_frame(ref[pivot]));
    }
    out.landmarks = merged;
    return out;
}

}  // namespace mien
