#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "source/diagnostic.h"
#include "source/source_file.h"

namespace mien {

// A data file read for its parser (the blend rules, a word list, the viseme table, a manifest):
// the file, or null with "cannot read the WHAT 'PATH': WHY" appended to `diagnostics` as an
// error without a place (there is no text to point into).
SourceFilePtr read_data_file(const std::string& path, InputLimit limit, std::string_view what,
                             std::vector<Diagnostic>& diagnostics);

}  // namespace mien
