#include "face/rig_fit.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include <ceres/ceres.h>
#include <glm/geometric.hpp>

#include "face/eyeball_guard.h"
#include "face/face_rig_deform.h"
#include "facs/action_unit.h"

namespace mien {
namespace {

// A linear term's parameters in the solver's vector: φ's centre, log radii and scale, ψ's angles
// and gradient (∂α/∂v, ∂β/∂v). Log radii keep the Gaussian's reach positive.
constexpr int kTermSize = 15;
enum TermParam {
    cx,
    cy,
    cz,
    log_rx,
    log_ry,
    log_rz,
    scale,
    alpha,
    beta,
    grad_alpha,
    grad_beta = 12
};
// The non-linear motions after the terms: the jaw's turn (radians) and glide (face units), the
// upper and lower lids' closures, the eyes' yaw and pitch (radians).
constexpr int kMotionSize = 8;
enum MotionParam { jaw_turn, jaw_x, jaw_y, jaw_z, upper_lid, lower_lid, eye_yaw, eye_pitch };
// AUs with more independent terms than this are not fitted (the default rig's largest has 7).
constexpr int kMaxTerms = 8;

bool measured_kind(PartKind kind) {
    return kind == PartKind::skin || kind == PartKind::teeth_lower || kind == PartKind::eye_left ||
           kind == PartKind::eye_right;
}

// What the AU is made of in the rig, fixed during the fit.
struct AuShape {
    int n_terms = 0;
    std::vector<std::size_t> term_index;  // into RigData::terms (the written term, not its copy)
    std::array<bool, kMaxTerms> mirrored{};
    int jaw = -1, lid = -1, eye = -1;  // into RigData::jaw, lids, eyes
    double jaw_turn_factor = 0.0, jaw_x_factor = 0.0, jaw_yz_factor = 0.0;
    double tongue_jaw = 0.0;  // radians of jaw opening from a tongue motion (kept, not fitted)
    std::array<double, 2> lid_intensity{};  // per eye
    double eye_intensity = 0.0;
    double jaw_pivot[3]{};
    double eye_centre[2][3]{};
    double guard_radius[2]{};  // face units; 0: no eyeball (face/eyeball_guard.h)
};

struct Sample {
    double v[3]{};       // face units
    double target[3]{};  // face units
    double weight = 1.0;
    int eye = -1;  // an eyeball's point: 0 the subject's left, 1 the right
    double jaw = 0.0;
    double lid_angle[2][2]{}, lid_weight[2][2]{};         // [eye][0 upper, 1 lower]
    std::array<std::array<double, 2>, kMaxTerms> mask{};  // [term][0 itself, 1 its mirror]
    int guard_eye = -1;       // the eye whose eyeball guard watches this skin point, or -1
    double guard_rest = 0.0;  // its distance from that eye's centre at rest, face units
    bool moving = false;
};

template <typename T>
void add_term(const T* q, const double* v, double mask, bool reflect, T* p) {
    using std::cos;
    using std::exp;
    using std::sin;
    const double vx = reflect ? -v[0] : v[0];
    const T d[3] = {vx - q[cx], v[1] - q[cy], v[2] - q[cz]};
    T e = T(0.0);
    for (int k = 0; k < 3; ++k) {
        const T u = d[k] * exp(-q[log_rx + k]);
        e += u * u;
    }
    const T phi = q[scale] * exp(-e) * mask;
    T a = q[alpha], b = q[beta];
    for (int k = 0; k < 3; ++k) {
        a += q[grad_alpha + k] * d[k];
        b += q[grad_beta + k] * d[k];
    }
    const T cb = cos(b);
    const T x = cos(a) * cb;
    p[0] += phi * (reflect ? -x : x);
    p[1] += phi * sin(b);
    p[2] += phi * sin(a) * cb;
}

// Turns p about the face X axis through `centre` by `angle` (y toward z positive is −, as
// rotation_x and the lids' Rodrigues turn do: + moves the front down).
template <typename T>
void turn_x(T* p, const double* centre, const T& angle) {
    using std::cos;
    using std::sin;
    const T dy = p[1] - centre[1], dz = p[2] - centre[2];
    const T c = cos(angle), s = sin(angle);
    p[1] = centre[1] + c * dy - s * dz;
    p[2] = centre[2] + s * dy + c * dz;
}

// The rig's displacement of one point, exactly as deform() computes it (linear terms added, then
// the jaw, the lids, the eyes), as a function of the AU's parameters x.
template <typename T>
void displaced(const T* x, const AuShape& au, const Sample& s, T* p) {
    using std::cos;
    using std::sin;
    for (int k = 0; k < 3; ++k)
        p[k] = T(s.v[k]);
    for (int t = 0; t < au.n_terms; ++t) {
        const T* q = x + t * kTermSize;
        if (s.mask[static_cast<std::size_t>(t)][0] != 0.0)
            add_term(q, s.v, s.mask[static_cast<std::size_t>(t)][0], false, p);
        if (au.mirrored[static_cast<std::size_t>(t)] &&
            s.mask[static_cast<std::size_t>(t)][1] != 0.0)
            add_term(q, s.v, s.mask[static_cast<std::size_t>(t)][1], true, p);
    }
    if (au.n_terms > 0 && s.guard_eye >= 0) {  // the eyeball guard, as deform() applies it
        using std::sqrt;
        const double* c = au.eye_centre[s.guard_eye];
        const T d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
        const T r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const T kept = guarded_radius(r, s.guard_rest, au.guard_radius[s.guard_eye]);
        if (kept != r && r > T(0.0))
            for (int k = 0; k < 3; ++k)
                p[k] = c[k] + d[k] * (kept / r);
    }
    const T* m = x + au.n_terms * kTermSize;
    if ((au.jaw >= 0 || au.tongue_jaw != 0.0) && s.jaw > 0.0) {
        const T turn = (m[jaw_turn] * au.jaw_turn_factor + au.tongue_jaw) * s.jaw;
        turn_x(p, au.jaw_pivot, turn);
        p[0] += s.jaw * au.jaw_x_factor * m[jaw_x];
        p[1] += s.jaw * au.jaw_yz_factor * m[jaw_y];
        p[2] += s.jaw * au.jaw_yz_factor * m[jaw_z];
    }
    if (au.lid >= 0) {
        for (int e = 0; e < 2; ++e) {
            if (au.lid_intensity[static_cast<std::size_t>(e)] == 0.0)
                continue;
            for (int k : {1, 0}) {  // the lower lid first, as deform() does
                if (s.lid_weight[e][k] <= 0.0)
                    continue;
                const T closure = m[k == 0 ? upper_lid : lower_lid] *
                                  au.lid_intensity[static_cast<std::size_t>(e)];
                turn_x(p, au.eye_centre[e], closure * s.lid_angle[e][k]);
                if (k == 0 && closure > T(0.0)) {
                    const T lift =
                        1.0 + static_cast<double>(kUpperLidLift) * closure * s.lid_weight[e][k];
                    for (int a = 0; a < 3; ++a)
                        p[a] = au.eye_centre[e][a] + (p[a] - au.eye_centre[e][a]) * lift;
                }
            }
        }
    }
    if (au.eye >= 0 && s.eye >= 0) {
        const double* c = au.eye_centre[s.eye];
        const T yaw = m[eye_yaw] * au.eye_intensity, pitch = m[eye_pitch] * au.eye_intensity;
        T d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
        // rotation_x(−pitch), then rotation_y(yaw).
        const T cp = cos(-pitch), sp = sin(-pitch);
        const T y1 = cp * d[1] - sp * d[2], z1 = sp * d[1] + cp * d[2];
        const T cy_ = cos(yaw), sy = sin(yaw);
        p[0] = c[0] + cy_ * d[0] + sy * z1;
        p[1] = c[1] + y1;
        p[2] = c[2] - sy * d[0] + cy_ * z1;
    }
}

template <int N>
struct PointResidual {
    static constexpr int kSize = N * kTermSize + kMotionSize;
    const AuShape* au;
    const Sample* sample;
    template <typename T>
    bool operator()(const T* const x, T* r) const {
        T p[3];
        displaced(x, *au, *sample, p);
        for (int k = 0; k < 3; ++k)
            r[k] = (p[k] - sample->v[k] - sample->target[k]) * sample->weight;
        return true;
    }
};

// Weak priors that keep an under-determined fit near the hand-made start: a term's centre (by
// about a quarter of the interocular distance), its radii (by a factor of two) and ψ's gradient
// (by two radians per face unit) cost as much as a few target points' residual.
template <int N>
struct Prior {
    static constexpr int kSize = N * kTermSize + kMotionSize;
    std::vector<double> start, weight;
    template <typename T>
    bool operator()(const T* const x, T* r) const {
        for (int i = 0; i < kSize; ++i)
            r[i] =
                (x[i] - start[static_cast<std::size_t>(i)]) * weight[static_cast<std::size_t>(i)];
        return true;
    }
};

std::vector<double> parameters_of(const RigData& data, const AuShape& au) {
    std::vector<double> x(static_cast<std::size_t>(au.n_terms * kTermSize + kMotionSize), 0.0);
    for (int t = 0; t < au.n_terms; ++t) {
        const LinearTerm& term = data.terms[au.term_index[static_cast<std::size_t>(t)]];
        double* q = x.data() + t * kTermSize;
        for (int k = 0; k < 3; ++k) {
            q[cx + k] = term.centre[k];
            // A full precision matrix is fitted through its diagonal (the default rig has none).
            q[log_rx + k] = -0.5 * std::log(static_cast<double>(term.precision[k][k]));
            q[grad_alpha + k] = term.gradient[0][k];
            q[grad_beta + k] = term.gradient[1][k];
        }
        q[scale] = term.scale;
        q[alpha] = term.angles.x;
        q[beta] = term.angles.y;
    }
    double* m = x.data() + au.n_terms * kTermSize;
    if (au.jaw >= 0) {
        const JawMotion& j = data.jaw[static_cast<std::size_t>(au.jaw)];
        m[jaw_turn] = j.rotation;
        m[jaw_x] = j.translation.x;
        m[jaw_y] = j.translation.y;
        m[jaw_z] = j.translation.z;
    }
    if (au.lid >= 0) {
        m[upper_lid] = data.lids[static_cast<std::size_t>(au.lid)].upper;
        m[lower_lid] = data.lids[static_cast<std::size_t>(au.lid)].lower;
    }
    if (au.eye >= 0) {
        m[eye_yaw] = data.eyes[static_cast<std::size_t>(au.eye)].yaw;
        m[eye_pitch] = data.eyes[static_cast<std::size_t>(au.eye)].pitch;
    }
    return x;
}

void write_parameters(const std::vector<double>& x, const AuShape& au, RigData& data) {
    for (int t = 0; t < au.n_terms; ++t) {
        const std::size_t index = au.term_index[static_cast<std::size_t>(t)];
        LinearTerm& term = data.terms[index];
        const double* q = x.data() + t * kTermSize;
        term.precision = glm::mat3(1.0f);
        for (int k = 0; k < 3; ++k) {
            term.centre[k] = static_cast<float>(q[cx + k]);
            term.precision[k][k] = static_cast<float>(std::exp(-2.0 * q[log_rx + k]));
            term.gradient[0][k] = static_cast<float>(q[grad_alpha + k]);
            term.gradient[1][k] = static_cast<float>(q[grad_beta + k]);
        }
        term.scale = static_cast<float>(q[scale]);
        // Angles kept within (−180°, 180°], as a person would write them.
        auto wrap = [](double a) {
            a = std::remainder(a, 2.0 * std::numbers::pi);
            return static_cast<float>(a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a);
        };
        term.angles = {wrap(q[alpha]), wrap(q[beta])};
        if (term.mirrored && index + 1 < data.terms.size() && data.terms[index + 1].mirror_copy) {
            LinearTerm copy = mirror_term(term);
            copy.side = data.terms[index + 1].side;
            copy.line = data.terms[index + 1].line;
            copy.mirrored = false;
            copy.mirror_copy = true;
            data.terms[index + 1] = copy;
        }
    }
    const double* m = x.data() + au.n_terms * kTermSize;
    if (au.jaw >= 0) {
        JawMotion& j = data.jaw[static_cast<std::size_t>(au.jaw)];
        j.rotation = static_cast<float>(m[jaw_turn]);
        j.translation = glm::vec3(static_cast<float>(m[jaw_x]), static_cast<float>(m[jaw_y]),
                                  static_cast<float>(m[jaw_z]));
    }
    if (au.lid >= 0) {
        data.lids[static_cast<std::size_t>(au.lid)].upper = static_cast<float>(m[upper_lid]);
        data.lids[static_cast<std::size_t>(au.lid)].lower = static_cast<float>(m[lower_lid]);
    }
    if (au.eye >= 0) {
        data.eyes[static_cast<std::size_t>(au.eye)].yaw = static_cast<float>(m[eye_yaw]);
        data.eyes[static_cast<std::size_t>(au.eye)].pitch = static_cast<float>(m[eye_pitch]);
    }
}

// The AU's structure in the rig; `note` says why it cannot be fitted (empty when it can).
AuShape au_shape(const FaceRig& rig, const DisplacementTarget& target, std::string& note) {
    AuShape au;
    const RigData& data = rig.data;
    const int n = target.au;
    const bool any = target.left || target.right;
    for (std::size_t i = 0; i < data.terms.size(); ++i) {
        const LinearTerm& t = data.terms[i];
        if (t.au != n || t.mirror_copy || t.part != PartKind::skin)
            continue;
        if (au.n_terms == kMaxTerms) {
            note = "more than " + std::to_string(kMaxTerms) + " terms: not fitted";
            return au;
        }
        au.mirrored[static_cast<std::size_t>(au.n_terms)] = t.mirrored;
        au.term_index.push_back(i);
        ++au.n_terms;
    }
    for (std::size_t i = 0; i < data.jaw.size(); ++i) {
        if (data.jaw[i].au != n)
            continue;
        au.jaw = static_cast<int>(i);
        if (n == 30) {  // the side is the direction (face_rig.cpp, frame_motions)
            const double l = target.left ? 1.0 : 0.0, r = target.right ? 1.0 : 0.0;
            au.jaw_turn_factor = l + r;
            au.jaw_x_factor = l - r;
            au.jaw_yz_factor = l + r;
        } else {
            au.jaw_turn_factor = au.jaw_x_factor = au.jaw_yz_factor = any ? 1.0 : 0.0;
        }
    }
    for (const TongueMotion& t : data.tongue)
        if (t.au == n && any)
            au.tongue_jaw += t.jaw_opening;
    for (std::size_t i = 0; i < data.lids.size(); ++i) {
        if (data.lids[i].au != n)
            continue;
        au.lid = static_cast<int>(i);
        au.lid_intensity = {target.left ? 1.0 : 0.0, target.right ? 1.0 : 0.0};
    }
    for (std::size_t i = 0; i < data.eyes.size(); ++i) {
        if (data.eyes[i].au != n)
            continue;
        au.eye = static_cast<int>(i);
        au.eye_intensity = any ? 1.0 : 0.0;
    }
    for (const HeadMotion& h : data.head) {
        if (h.au == n) {
            note =
                "a head motion: not fitted (the head turns on the neck, which targets rarely "
                "measure)";
            return au;
        }
    }
    if (au.n_terms == 0 && au.jaw < 0 && au.lid < 0 && au.eye < 0)
        note = "the rig has no terms or motions for AU" + std::to_string(n);
    const glm::vec3 pivot = rig.frame_landmarks[Landmark::jaw_pivot];
    const glm::vec3 left = rig.frame_landmarks[Landmark::eye_centre_left];
    const glm::vec3 right = rig.frame_landmarks[Landmark::eye_centre_right];
    for (int k = 0; k < 3; ++k) {
        au.jaw_pivot[k] = pivot[k];
        au.eye_centre[0][k] = left[k];
        au.eye_centre[1][k] = right[k];
    }
    for (std::size_t e = 0; e < 2; ++e)
        au.guard_radius[e] = rig.eyes[e].guard_radius / rig.frame.scale;
    return au;
}

double magnitude(const double* v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// The target's points as the fit sees them: in the face frame, with the rig's weights there.
std::vector<Sample> samples_of(const FaceRig& rig, const DisplacementTarget& given,
                               const AuShape& au, const RigFitOptions& options) {
    DisplacementTarget target = given;
    if (target.kinds.size() != target.rest.size())
        match_target_kinds(target, rig, options.match_distance);
    std::vector<Sample> out;
    for (std::size_t i = 0; i < target.rest.size(); ++i) {
        const PartKind kind = target.kinds[i];
        if (!measured_kind(kind))
            continue;
        Sample s;
        const glm::vec3 v = rig.frame.to_frame(target.rest[i]);
        const glm::vec3 d = rig.frame.direction_to_frame(target.displacement[i]) / rig.frame.scale;
        for (int k = 0; k < 3; ++k) {
            s.v[k] = v[k];
            s.target[k] = d[k];
        }
        const RigPointWeights w = rig_point_weights(rig, v, kind);
        s.jaw = w.jaw;
        s.eye = kind == PartKind::eye_left ? 0 : kind == PartKind::eye_right ? 1 : -1;
        for (int e = 0; e < 2; ++e)
            for (int k = 0; k < 2; ++k) {
                s.lid_angle[e][k] =
                    w.lids[static_cast<std::size_t>(e)][static_cast<std::size_t>(k)].angle;
                s.lid_weight[e][k] =
                    w.lids[static_cast<std::size_t>(e)][static_cast<std::size_t>(k)].weight;
            }
        if (kind == PartKind::skin) {
            // The eyeball guard's eye, chosen as FaceRig::build chooses it (in face units).
            double to_eye[2];
            for (int e = 0; e < 2; ++e) {
                const double* c = au.eye_centre[e];
                const double from_centre[3] = {s.v[0] - c[0], s.v[1] - c[1], s.v[2] - c[2]};
                to_eye[e] = magnitude(from_centre);
            }
            const int nearer = to_eye[0] <= to_eye[1] ? 0 : 1;
            if (au.guard_radius[nearer] > 0.0 && to_eye[nearer] < kEyeballGuardReach) {
                s.guard_eye = nearer;
                s.guard_rest = to_eye[nearer];
            }
            for (int t = 0; t < au.n_terms; ++t) {
                const std::size_t index = au.term_index[static_cast<std::size_t>(t)];
                const LinearTerm& term = rig.data.terms[index];
                auto active = [&](RigSide side) {
                    return side == RigSide::left    ? target.left
                           : side == RigSide::right ? target.right
                                                    : (target.left || target.right);
                };
                s.mask[static_cast<std::size_t>(t)][0] =
                    active(term.side) ? w.mask[static_cast<std::size_t>(term.mask)] : 0.0;
                if (term.mirrored && index + 1 < rig.data.terms.size()) {
                    const LinearTerm& copy = rig.data.terms[index + 1];
                    s.mask[static_cast<std::size_t>(t)][1] =
                        active(copy.side) ? w.mask[static_cast<std::size_t>(copy.mask)] : 0.0;
                }
            }
        }
        out.push_back(s);
    }
    return out;
}

// The 99.5th percentile of the target's magnitudes, and the moving region's flags.
double mark_moving(std::vector<Sample>& samples) {
    std::vector<double> m;
    m.reserve(samples.size());
    for (const Sample& s : samples)
        m.push_back(magnitude(s.target));
    if (m.empty())
        return 0.0;
    const std::size_t k = std::min(m.size() - 1, static_cast<std::size_t>(0.995 * m.size()));
    std::nth_element(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(k), m.end());
    const double top = m[k];
    for (Sample& s : samples)
        s.moving = top > 0.0 && magnitude(s.target) >= 0.15 * top;
    return top;
}

FitMeasures measures(const std::vector<double>& x, const AuShape& au,
                     const std::vector<Sample>& samples, double mm_per_unit) {
    FitMeasures f;
    double residual2 = 0.0, target2 = 0.0, cosine = 0.0, rig_length = 0.0, target_length = 0.0;
    std::size_t n = 0;
    for (const Sample& s : samples) {
        if (!s.moving)
            continue;
        double p[3];
        displaced(x.data(), au, s, p);
        const double d[3] = {p[0] - s.v[0], p[1] - s.v[1], p[2] - s.v[2]};
        const double r[3] = {d[0] - s.target[0], d[1] - s.target[1], d[2] - s.target[2]};
        residual2 += r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        const double tl = magnitude(s.target), dl = magnitude(d);
        target2 += tl * tl;
        cosine += dl > 0.0
                      ? (d[0] * s.target[0] + d[1] * s.target[1] + d[2] * s.target[2]) / (dl * tl)
                      : 0.0;
        rig_length += dl;
        target_length += tl;
        ++n;
    }
    if (n == 0)
        return f;
    f.residual_rms_mm = static_cast<float>(std::sqrt(residual2 / n) * mm_per_unit);
    f.residual_fraction = static_cast<float>(target2 > 0.0 ? std::sqrt(residual2 / target2) : 0.0);
    f.direction_cosine = static_cast<float>(cosine / n);
    f.magnitude_ratio = static_cast<float>(target_length > 0.0 ? rig_length / target_length : 0.0);
    return f;
}

template <int N>
void solve(const AuShape& au, std::vector<Sample>& samples, std::vector<double>& x,
           const RigFitOptions& options, double target_rms, ceres::Solver::Summary& summary) {
    constexpr int kSize = N * kTermSize + kMotionSize;
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    problem.AddParameterBlock(x.data(), kSize);
    // Residuals past the target's typical motion count less (Cauchy): a target's wrinkles, folds
    // or a lip the rig cannot separate do not pull the whole term. (A third of it made the rig's
    // first, too small guess look like an outlier everywhere, and the fit stayed small.)
    const double loss_scale = std::max(1e-5, options.robust_scale * target_rms);
    double total_weight = 0.0;
    for (const Sample& s : samples) {
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<PointResidual<N>, 3, kSize>(
                new PointResidual<N>{&au, &s}),
            options.robust_scale > 0.0f ? new ceres::CauchyLoss(loss_scale) : nullptr, x.data());
        total_weight += s.weight * s.weight;
    }
    auto* prior = new Prior<N>;
    prior->start = x;
    prior->weight.assign(kSize, 0.0);
    const double lambda = 0.1 * std::sqrt(total_weight) * target_rms;
    for (int t = 0; t < N; ++t) {
        double* w = prior->weight.data() + t * kTermSize;
        for (int k = 0; k < 3; ++k) {
            w[cx + k] = lambda / 0.25;
            w[log_rx + k] = lambda / std::log(2.0);
            w[grad_alpha + k] = w[grad_beta + k] = lambda / 2.0;
        }
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior<N>, kSize, kSize>(prior),
                             nullptr, x.data());

    // What is held: motions the AU does not have, ψ's gradient when asked.
    std::vector<int> held;
    for (int t = 0; t < N; ++t)
        if (!options.fit_gradient)
            for (int k = 0; k < 6; ++k)
                held.push_back(t * kTermSize + grad_alpha + k);
    const int m = N * kTermSize;
    if (au.jaw < 0)
        for (int k : {jaw_turn, jaw_x, jaw_y, jaw_z})
            held.push_back(m + k);
    if (au.lid < 0)
        for (int k : {upper_lid, lower_lid})
            held.push_back(m + k);
    if (au.eye < 0)
        for (int k : {eye_yaw, eye_pitch})
            held.push_back(m + k);
    if (static_cast<int>(held.size()) == kSize)
        problem.SetParameterBlockConstant(x.data());
    else if (!held.empty())
        problem.SetManifold(x.data(), new ceres::SubsetManifold(kSize, held));
    // Bounds: a Gaussian between 2 mm and 10 cm of reach; closures within what the rig clamps to.
    for (int t = 0; t < N; ++t) {
        for (int k = 0; k < 3; ++k) {
            problem.SetParameterLowerBound(x.data(), t * kTermSize + log_rx + k, std::log(0.03));
            problem.SetParameterUpperBound(x.data(), t * kTermSize + log_rx + k, std::log(1.6));
        }
    }
    if (au.lid >= 0) {
        problem.SetParameterLowerBound(x.data(), m + upper_lid, kUpperClosureMin);
        problem.SetParameterUpperBound(x.data(), m + upper_lid, kUpperClosureMax);
        problem.SetParameterLowerBound(x.data(), m + lower_lid, kLowerClosureMin);
        problem.SetParameterUpperBound(x.data(), m + lower_lid, kLowerClosureMax);
    }
    for (int k = 0; k < 3; ++k)
        for (int t = 0; t < N; ++t)
            x[static_cast<std::size_t>(t * kTermSize + log_rx + k)] =
                std::clamp(x[static_cast<std::size_t>(t * kTermSize + log_rx + k)], std::log(0.03),
                           std::log(1.6));

    ceres::Solver::Options solver;
    // Thousands of points, at most 128 parameters: the normal equations are small and dense.
    solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    solver.max_num_iterations = options.max_iterations;
    solver.num_threads = 1;  // one thread: the same sums in the same order, every run
    solver.function_tolerance = 1e-7;
    solver.parameter_tolerance = 1e-9;
    solver.logging_type = ceres::SILENT;
    solver.minimizer_progress_to_stdout = false;
    ceres::Solve(solver, &problem, &summary);
}

template <int N>
void solve_for(int n, const AuShape& au, std::vector<Sample>& samples, std::vector<double>& x,
               const RigFitOptions& options, double target_rms, ceres::Solver::Summary& summary) {
    if constexpr (N <= kMaxTerms) {
        if (n == N)
            solve<N>(au, samples, x, options, target_rms, summary);
        else
            solve_for<N + 1>(n, au, samples, x, options, target_rms, summary);
    }
}

}  // namespace

RigData with_au_from(const RigData& all, const RigData& fitted, int au) {
    RigData out = all;
    auto copy = [au](auto& to, const auto& from) {
        if (to.size() != from.size())
            return;
        for (std::size_t i = 0; i < to.size(); ++i)
            if (to[i].au == au && from[i].au == au)
                to[i] = from[i];
    };
    copy(out.terms, fitted.terms);
    copy(out.jaw, fitted.jaw);
    copy(out.lids, fitted.lids);
    copy(out.eyes, fitted.eyes);
    return out;
}

FitMeasures measure_fit(const FaceRig& rig, const DisplacementTarget& target,
                        const RigFitOptions& options) {
    std::string note;
    const AuShape au = au_shape(rig, target, note);
    std::vector<Sample> samples = samples_of(rig, target, au, options);
    mark_moving(samples);
    return measures(parameters_of(rig.data, au), au, samples,
                    static_cast<double>(rig.frame.scale) * 1000.0);
}

AuFit fit_au(const FaceRig& rig, const DisplacementTarget& target, const RigFitOptions& options) {
    AuFit fit;
    fit.data = rig.data;
    AuFitReport& report = fit.report;
    report.au = target.au;
    report.source = target.source;
    const AuShape au = au_shape(rig, target, report.note);
    const double mm = static_cast<double>(rig.frame.scale) * 1000.0;
    std::vector<Sample> all = samples_of(rig, target, au, options);
    const double top = mark_moving(all);
    std::vector<double> x = parameters_of(rig.data, au);
    report.start = measures(x, au, all, mm);
    double moving2 = 0.0;
    for (const Sample& s : all) {
        if (!s.moving)
            continue;
        ++report.moving;
        moving2 += magnitude(s.target) * magnitude(s.target);
    }
    const double target_rms = report.moving ? std::sqrt(moving2 / report.moving) : 0.0;
    report.target_rms_mm = static_cast<float>(target_rms * mm);
    report.target_max_mm = static_cast<float>(top * mm);
    if (!report.note.empty())
        return fit;
    if (report.moving < 3) {
        report.note = "the target does not move this head (fewer than 3 moving points matched)";
        return fit;
    }
    // An eye turn is fitted on the eyeballs alone: a target that moves none of their points (ICT's
    // eyeLook shapes move the lids only, its eyes are turned by a transform) leaves it free.
    const bool eyes_only = au.eye >= 0 && au.n_terms == 0 && au.jaw < 0 && au.lid < 0;
    if (eyes_only && std::none_of(all.begin(), all.end(),
                                  [](const Sample& s) { return s.moving && s.eye >= 0; })) {
        report.note = "the target moves no point of the eyeballs: their turn is not fitted";
        return fit;
    }
    // The points the fit uses: everything that moves or that the rig moves now by a tenth of the
    // target's largest motion, and every fifth other point (weighted up to stand for the
    // others), so a term cannot spread unpunished.
    std::vector<Sample> used;
    for (std::size_t i = 0; i < all.size(); ++i) {
        Sample s = all[i];
        double p[3];
        displaced(x.data(), au, s, p);
        const double moved[3] = {p[0] - s.v[0], p[1] - s.v[1], p[2] - s.v[2]};
        const bool relevant = magnitude(s.target) >= 0.1 * top || magnitude(moved) >= 0.1 * top;
        if (relevant) {
            used.push_back(s);
        } else if (i % 5 == 0) {
            s.weight = std::sqrt(5.0);
            used.push_back(s);
        }
    }
    report.points = used.size();
    ceres::Solver::Summary summary;
    solve_for<0>(au.n_terms, au, used, x, options, target_rms, summary);
    report.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
    report.converged = summary.termination_type == ceres::CONVERGENCE;
    report.termination = summary.message;
    report.fitted = measures(x, au, all, mm);
    report.fitted_anything = true;
    write_parameters(x, au, fit.data);
    return fit;
}

}  // namespace mien
