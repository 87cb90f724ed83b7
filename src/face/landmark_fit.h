#pragma once

#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "face/face_model.h"
#include "face/landmarks.h"
#include "source/diagnostic.h"

// Landmarks for heads made elsewhere, so the AU rig (written in the landmark-normalised face
// frame) can be carried to them: mien's default head, whose landmarks are known by construction,
// is fitted to the other head's skin and its landmarks are carried across. A sidecar file beside
// the model (face/landmark_file.h) can give some or all of them instead. Ceres and Eigen stay
// inside landmark_fit.cpp.
namespace mien {

// y = translation + scale · rotation · x (model units, metres after import).
struct Similarity {
    float scale = 1.0f;
    glm::mat3 rotation{1.0f};
    glm::vec3 translation{0.0f};

    glm::vec3 apply(glm::vec3 x) const { return translation + scale * (rotation * x); }
};

struct LandmarkFitOptions {
    int rigid_iterations = 12;    // closest-point rounds of the similarity (+ stretch) fit
    int nonrigid_iterations = 6;  // rounds of the smooth local warp
    bool nonrigid = true;         // false: similarity and stretch only
    bool stretch = true;          // allow a different scale along each of the face's axes
};

struct LandmarkFitReport {
    // The rigid part, reference (default head) to target; the full map is similarity ∘ stretch
    // plus the local warp.
    Similarity similarity;
    glm::vec3 stretch{1.0f};       // extra scale along the reference's X, Y, Z (about mid-eyes)
    float rms_distance = 0.0f;     // metres: matched face samples to the target's surface
    float inlier_share = 0.0f;     // 0..1: face samples matched (within 1 cm, normals agreeing)
    std::size_t samples = 0;       // face samples of the reference used
    bool eyes_from_parts = false;  // eye centres from the model's eyeball parts
};

struct LandmarkFit {
    std::optional<FaceLandmarks> landmarks;  // unset when the fit failed or refused (diagnostics)
    LandmarkFitReport report;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return landmarks.has_value(); }
};

// Fits `reference` (a head with known landmarks, normally mien's default head) to the first skin
// part of `target` and returns the target's landmarks: surface landmarks (brows, eye corners and
// lids, nose, lips, chin) on the target's surface; eye centres from its eyeball parts when it has
// them; the jaw and head pivots, which no surface shows, where they sit on the reference in
// face-frame units. The target must be roughly upright and facing +Z (what import produces);
// its position, size and a tilt of some degrees are found by the fit.
LandmarkFit fit_landmarks(const FaceModel& target, const FaceModel& reference,
                          const FaceLandmarks& reference_landmarks,
                          const LandmarkFitOptions& options = {});

// The same with mien's default head as the reference.
LandmarkFit fit_landmarks(const FaceModel& target, const LandmarkFitOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Both together, for the verbs that take --face: the sidecar (an explicit path, or
// sidecar_landmark_path(model_path) when that file exists) and the fit for what it leaves out.

struct FaceLandmarkSource {
    std::optional<FaceLandmarks> landmarks;  // unset: neither the file nor the fit gave them
    std::vector<Diagnostic> diagnostics;
    std::string sidecar_path;      // the file read, or empty
    bool sidecar_failed = false;   // the file could not be read or has errors (no landmarks)
    std::size_t from_sidecar = 0;  // landmarks the file gave
    std::optional<LandmarkFitReport> fit;  // set when the fit ran
};

FaceLandmarkSource landmarks_for_face(const FaceModel& model, const std::string& model_path,
                                      float metres_per_unit,
                                      const std::optional<std::string>& sidecar = std::nullopt);

}  // namespace mien
