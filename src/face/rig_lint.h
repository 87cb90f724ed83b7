#pragma once

#include <vector>

#include "face/rig_data.h"
#include "source/diagnostic.h"

namespace mien {

// What a rig file says that parses but is probably not what its author meant: a term that moves
// nothing, a centre far outside the face, a one-sided term on the other side of the face, two
// motions of one kind for one AU (they add). Warnings located at the line that says it, plus
// one note naming the catalogue's AUs the rig does not move at all. `source` is the text
// `data` was parsed from (parse_rig_data), so that lines can be shown.
std::vector<Diagnostic> lint_rig_data(const RigData& data, const SourceFilePtr& source);

}  // namespace mien
