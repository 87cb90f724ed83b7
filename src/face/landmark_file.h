#pragma once

#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "face/landmarks.h"
#include "source/diagnostic.h"

// The sidecar landmarks file (docs/face.md, "Loading other faces"):
//
//   mien-landmarks 1
//   # comments
//   nose_tip 0.0 1.62 0.11
//   ...
//
// One landmark per line, `name x y z`, in the model file's units along mien's axes after import
// (+Y up, +Z out of the face; for OBJ, PLY and glTF the file's own axes). Landmarks it does not
// name come from the fit (face/landmark_fit.h, landmarks_for_face).
namespace mien {

struct LandmarkFile {
    std::array<std::optional<glm::vec3>, kLandmarkCount> given;  // metres
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !has_errors(diagnostics); }
    std::size_t count() const;
};

// Parses a sidecar's text; `metres_per_unit` converts its numbers.
LandmarkFile parse_landmark_file(const SourceFilePtr& source, float metres_per_unit);

// Writes `landmarks` (metres) in the sidecar format, in file units.
void write_landmark_file(std::ostream& out, const FaceLandmarks& landmarks, float metres_per_unit,
                         const std::string& comment);

// "head.obj" → "head.landmarks", beside the model.
std::string sidecar_landmark_path(const std::string& model_path);

// `fitted` with every landmark the file gives replaced by the file's.
FaceLandmarks apply_landmark_file(const FaceLandmarks& fitted, const LandmarkFile& file);

}  // namespace mien
