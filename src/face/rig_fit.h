#pragma once

#include <string>
#include <vector>

#include "face/displacement_target.h"
#include "face/face_rig.h"
#include "face/rig_data.h"

// The seed's "semi-automatic muscles" (section 3.2.6.2 of the 2004 report): an AU's parameters
// fitted to a measured displacement field. The AU keeps the generic form the rig gives it (its
// terms, masks and motions: the seed's "hypothesis on the generic form of ψ and φ"); the fit
// changes its numbers — for each linear term φ's centre, radii and scale and ψ's angles and their
// gradient; for the non-linear AUs the jaw's turn and glide, the lids' closures and the eyes'
// turns — by least squares over the target's points (Ceres, automatic derivatives, a Cauchy loss,
// one thread: the same target always gives the same numbers). Head and tongue motions are kept
// as they are. Ceres stays inside rig_fit.cpp.
namespace mien {

struct RigFitOptions {
    int max_iterations = 60;
    bool fit_gradient = true;  // false: ψ's angles only, its gradient kept
    // Target points farther than this (metres) from every vertex of the head are left out (a
    // target measured on another mesh; markers off the skin).
    float match_distance = 0.003f;
    // The Cauchy loss's scale, in multiples of the target's rms motion over its moving region:
    // residuals beyond it count less (a target's wrinkles and folds, which no Gaussian follows).
    // 0: plain least squares.
    float robust_scale = 1.0f;
};

// How well an AU's rig follows its target, over the moving region: the target's points that move
// at least 15 % as far as its 99.5th percentile (so a few outliers do not set the bar).
struct FitMeasures {
    float residual_rms_mm = 0.0f;    // √mean |rig − target|², millimetres of the head
    float residual_fraction = 0.0f;  // that over the target's rms magnitude
    float direction_cosine = 0.0f;   // mean cos between rig and target displacement
    float magnitude_ratio = 0.0f;    // mean |rig| over mean |target|
};

struct AuFitReport {
    int au = 0;
    std::string source;          // the target's description
    std::size_t points = 0;      // target points used by the fit
    std::size_t moving = 0;      // of which in the moving region
    float target_rms_mm = 0.0f;  // the target's rms magnitude over the moving region
    float target_max_mm = 0.0f;
    FitMeasures start, fitted;  // the rig before and after
    int iterations = 0;
    bool converged = false;
    std::string termination;  // Ceres's reason for stopping, in its words
    std::string note;         // why nothing was fitted, or what was left out
    bool fitted_anything = false;
};

struct AuFit {
    RigData data;  // the whole rig, with this AU's numbers replaced
    AuFitReport report;
};

// Fits AU `target.au` of `rig` (whose data is the start) to `target`, measured on the head `rig`
// is bound to. An AU the rig has no terms or motions for, or whose target does not reach the
// head, is returned unchanged with a note.
AuFit fit_au(const FaceRig& rig, const DisplacementTarget& target,
             const RigFitOptions& options = {});

// The measures of `rig` as it is against `target` (nothing fitted).
FitMeasures measure_fit(const FaceRig& rig, const DisplacementTarget& target,
                        const RigFitOptions& options = {});

// `all` with the numbers of AU `au` taken from `fitted` (same structure).
RigData with_au_from(const RigData& all, const RigData& fitted, int au);

}  // namespace mien
