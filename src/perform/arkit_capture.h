#pragma once

#include "blend/au_capture.h"
#include "face/shape_mapping.h"

namespace mien {

// A Live Link Face take (blend/live_link_csv.h), or an ARKit take as JSON (blend/arkit_json_take.h:
// Audio2Face's export, mien's --arkit-json), read as a performance: each frame's 52 weights
// turned back into AUs through the ARKit mapping (perform/arkit_mapping.h, least squares within
// 0..1), the head's rotation into AUs 51-56 and the eyes' into AUs 61-64 (when the take has
// them; else the eyes come from the look shapes), as key-frame curves on the expression channel,
// like any captured AU table, smoothed by options.smoothing as an AU table's AUs are. Notes name
// the take's shapes that no AU of the mapping reads.
// True for a Live Link Face CSV (by its header), an ARKit JSON take (by its first members) and
// any file named .json (read as such a take, so that a wrong one says why).
bool is_arkit_take(const SourceFile& file);

CaptureRead read_arkit_capture(const SourceFilePtr& file, const ShapeMapping& mapping,
                               const CaptureOptions& options = {});

}  // namespace mien
