#pragma once

#include <string_view>

#include "blend/live_link_csv.h"

namespace mien {

// An ARKit take written as JSON (docs/arkit.md), read into the same table as a Live Link Face
// CSV, in either of the two layouts that exist:
// - NVIDIA Audio2Face's blend-shape export (its "Export to JSON" of a blendshape solve, which
//   Blender add-ons and Babylon.js loaders read):
//     {"exportFps": 60, "trackPath": "...", "numPoses": 52, "numFrames": N,
//      "facsNames": ["eyeBlinkLeft", ...], "weightMat": [[w, ...], ...], "joints": [...], ...}
//   a row of weightMat per frame, one weight per facsNames entry, frame i at i / exportFps s;
//   its joints' rotations and translations are not read (a note says so).
// - mien's own `tracks --arkit-json`:
//     {"format": "mien-arkit 1", "fps": 60, "shapes": [52 names], "rotations": [9 names],
//      "frames": [{"time": 0, "timecode": "...", "shapes": [...], "rotations": [...]}, ...]}
// Names are read as arkit_shape_index reads them (any case, Left/_L); a name that is no ARKit
// shape (or rotation) is an error with "did you mean". Errors (file:line:col): malformed JSON,
// a missing or mistyped member, a row of another width than the names, weights that are not
// finite numbers, times that do not increase, a rate not in (0, 1000], rotations beyond ±π;
// warnings: weights outside 0..1 (held at the nearer end), a numFrames or numPoses that is not
// the count found.
LiveLinkRead read_arkit_json_take(const SourceFilePtr& file);

// True when the text is a JSON object (after blanks and a byte-order mark) whose beginning names
// one of the two layouts: a "facsNames" member, or "format": "mien-arkit 1". Only the first
// 64 KiB are looked at.
bool is_arkit_json_take(std::string_view text);

}  // namespace mien
