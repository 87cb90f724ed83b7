#pragma once

#include "blend/au_capture.h"
#include "face/shape_mapping.h"

namespace mien {

// A Live Link Face take (blend/live_link_csv.h) read as a performance: each frame's 52 weights
// turned back into AUs through the ARKit mapping (perform/arkit_mapping.h, least squares within
// 0..1), the head's rotation into AUs 51-56 and the eyes' into AUs 61-64 (when the take has
// them; else the eyes come from the look shapes), as key-frame curves on the expression channel,
// like any captured AU table. Notes name the take's shapes that no AU of the mapping reads.
CaptureRead read_arkit_capture(const SourceFilePtr& file, const ShapeMapping& mapping,
                               const CaptureOptions& options = {});

}  // namespace mien
