#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "face/face_model.h"
#include "face/landmarks.h"
#include "face/rig_data.h"
#include "facs/au_frame.h"
#include "source/diagnostic.h"

// The wrinkles action units make (forehead lines for AU1 and AU2, glabella furrows for AU4,
// crow's feet for AU6, the nasolabial fold for 6, 10 and 12, nose lines for AU9, the chin boss
// for AU17, dimples for AU14...), as data: assets/face/wrinkles.txt, documented there and in
// docs/face.md. A wrinkle is placed by landmarks in the landmark-normalised face frame, so the
// same file fits any head the rig fits; the renderer draws it as relief shading
// (WrinkleShape, face/face_model.h).
namespace mien {

enum class WrinklePattern {
    lines,    // parallel creases (one furrow without a spacing)
    dimples,  // pits on a grid
};

struct WrinkleDrive {
    int au = 0;
    float weight = 1.0f;  // drive += weight × intensity
};

// One wrinkle as written (face units, degrees turned into radians). A `mirror` line is already
// expanded into its left and right wrinkles.
struct WrinkleSpec {
    std::string name;
    RigSide side = RigSide::both;
    Landmark at[2]{Landmark::nose_tip, Landmark::nose_tip};  // centre: midpoint of the two
    glm::vec3 offset{0.0f};    // face units, added to the landmarks' midpoint
    float facing = 0.0f;       // radians about the frame's Y, positive toward the subject's left
    float direction = 0.0f;    // radians from the patch's X toward +Y: which way creases run
    float half_length = 0.0f;  // face units along the creases
    float half_width = 0.0f;   // face units across them
    float reach = 0.3f;        // face units out of the patch's plane
    float spacing = 0.0f;      // face units between creases; 0: one furrow
    WrinklePattern pattern = WrinklePattern::lines;
    float depth_mm = 0.0f;  // at full drive, on a 63 mm face; negative raises a ridge
    float onset = 0.0f;     // drive below which nothing shows (0..1)
    std::vector<WrinkleDrive> drives;
    int line = 0;  // where it was written, for messages
};

struct WrinkleData {
    std::vector<WrinkleSpec> wrinkles;
};

struct WrinkleDataResult {
    WrinkleData data;
    std::vector<Diagnostic> diagnostics;  // errors make `data` incomplete
    bool ok() const { return !has_errors(diagnostics); }
};

// Parses wrinkle text. Every problem is a Diagnostic located at the offending word.
WrinkleDataResult parse_wrinkle_data(const SourceFilePtr& source);
// Reads and parses a wrinkle file; a missing file is one error naming the path.
WrinkleDataResult load_wrinkle_data(const std::string& path);

// The text of assets/face/wrinkles.txt, compiled into mien at build time.
std::string_view default_wrinkle_text();
// mien's wrinkles, parsed once per process (diagnostics empty unless its own file is broken).
const WrinkleDataResult& default_wrinkle_data();

// The wrinkles bound to one head: placed on its skin at rest, in model units, ready to be
// shaped by a frame. Immutable once built.
struct WrinkleRig {
    struct Drive {
        int slot = 0;  // AU slot in the catalogue
        float weight = 1.0f;
    };
    struct Placed {
        WrinkleShape shape;  // depth 1 face unit's worth: scaled per frame
        RigSide side = RigSide::both;
        float onset = 0.0f;
        std::vector<Drive> drives;
    };
    std::vector<Placed> wrinkles;

    // `landmarks` in model units; the centres are carried onto the model's first skin part.
    static WrinkleRig build(const FaceModel& model, const FaceLandmarks& landmarks,
                            const WrinkleData& data);
};

// How far a wrinkle is driven by a frame: 0 (not at all) to 1 (its full depth).
float wrinkle_drive(const WrinkleRig::Placed& wrinkle, const AuFrame& frame);

// The wrinkles with depth in this frame, in the order of the file, into `out` (cleared first;
// reserve rig.wrinkles.size() and nothing is allocated).
void shape_wrinkles(const WrinkleRig& rig, const AuFrame& frame, std::vector<WrinkleShape>& out);

}  // namespace mien
