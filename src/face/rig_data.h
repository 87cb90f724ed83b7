#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/mat2x3.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "face/face_model.h"
#include "source/diagnostic.h"

namespace mien {

// Which side of a slit a linear term may move. The seed's model is continuous, but the two lips
// (and the two lids) touch at rest, so "upper lip down, lower lip up" needs to know which lip a
// point belongs to; the mask says so, and is soft away from the slit (see docs/face.md).
enum class RigMask { all, above_mouth, below_mouth, upper_lids, lower_lids };

// Which intensity of the AuFrame drives a term.
enum class RigSide {
    left,   // the subject's left intensity
    right,  // the subject's right intensity
    both,   // the larger of the two (midline terms, bilateral AUs)
};

// One linear term of an AU (the seed's Δ(v) = ψ(v)·φ(v)·τ), in the landmark-normalised face
// frame (face/landmarks.h: one unit = the interocular distance):
//   φ(v) = scale · exp(−(v − centre)ᵀ B (v − centre)),  B = diag(1/radii²) unless given whole;
//   [α, β] = angles + gradient · (v − centre)           (radians; gradient is A of the seed);
//   ψ(v) = [cos α cos β, sin β, sin α cos β]          (α = 90° is +Z, β = 90° is +Y).
// So displacement = scale face units at the centre, falling off with the Gaussian.
struct LinearTerm {
    int au = 0;
    RigSide side = RigSide::both;
    glm::vec3 centre{0.0f};
    glm::mat3 precision{1.0f};  // B
    float scale = 0.0f;
    glm::vec2 angles{0.0f};      // α, β at the centre (radians)
    glm::mat2x3 gradient{0.0f};  // column 0: ∂α/∂v, column 1: ∂β/∂v (radians per face unit)
    RigMask mask = RigMask::all;
    PartKind part = PartKind::skin;
    int line = 0;  // where it was written, for messages
    // Written `mirror`: this is the left term, and the next one in RigData::terms is its mirror
    // image (mirror_copy), made by the parser. A writer prints the pair as one `mirror` line.
    bool mirrored = false;
    bool mirror_copy = false;
};

// Non-linear AUs: the seed's generic Δ(v) = ψ(v, φ(v), τ), one motion per AU per unit intensity.
struct JawMotion {
    int au = 0;
    int line = 0;                 // where it was written (0: made by a program)
    float rotation = 0.0f;        // radians about the jaw axis (face X), positive opens
    glm::vec3 translation{0.0f};  // face units (for AU30: toward the subject's left)
};
struct LidMotion {
    int au = 0;
    int line = 0;
    float upper = 0.0f;  // closure of the upper lid: 1 meets the lower lid, negative opens wider
    float lower = 0.0f;  // closure of the lower lid: 1 meets the upper lid
};
struct EyeMotion {
    int au = 0;
    int line = 0;
    float yaw = 0.0f;    // radians, positive toward the subject's left
    float pitch = 0.0f;  // radians, positive up
};
struct HeadMotion {
    int au = 0;
    int line = 0;
    float yaw = 0.0f, pitch = 0.0f,
          roll = 0.0f;            // radians: left, up, tilt toward the left shoulder
    glm::vec3 translation{0.0f};  // face units
};
struct TongueMotion {
    int au = 0;
    int line = 0;
    glm::vec3 translation{0.0f};  // face units
    float jaw_opening = 0.0f;     // radians of jaw rotation that come with it
};

// The parameters of the whole rig, as read from a rig file (assets/rig/default_rig.txt; the
// format is documented there and in docs/face.md). Right-side terms written as `mirror` are
// already expanded: the mirrored term has centre.x, α and the gradients reflected.
struct RigData {
    std::vector<LinearTerm> terms;
    std::vector<JawMotion> jaw;
    std::vector<LidMotion> lids;
    std::vector<EyeMotion> eyes;
    std::vector<HeadMotion> head;
    std::vector<TongueMotion> tongue;
};

struct RigDataResult {
    RigData data;
    std::vector<Diagnostic>
        diagnostics;  // errors make `data` incomplete: do not build a rig from it
    bool ok() const { return !has_errors(diagnostics); }
};

// Parses rig text. Every problem is a Diagnostic located at the offending word.
RigDataResult parse_rig_data(const SourceFilePtr& source);

// Reads and parses a rig file; a missing file is one error naming the path.
RigDataResult load_rig_data(const std::string& path);

// The mirror image of a left term, for the right side.
LinearTerm mirror_term(const LinearTerm& term);

// The text of mien's default rig (assets/rig/default_rig.txt, compiled into mien at build time so
// that the binary works wherever it is installed).
std::string_view default_rig_text();

// The default rig, parsed once per process. Its diagnostics are empty unless mien's own file is
// broken (a build defect that the tests catch).
const RigDataResult& default_rig_data();

}  // namespace mien
