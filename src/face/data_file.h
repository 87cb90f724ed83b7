#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "source/diagnostic.h"
#include "source/limits.h"
#include "source/source_file.h"

// What mien's plain face data files (rig, wrinkles, shape mappings, markers, sculpted shapes,
// landmark sidecars) share beyond their words (source/line_words.h): their numbers and how an
// unreadable file is reported.
namespace mien {

// The whole word as a finite float, a leading '+' allowed. from_chars, unlike std::stof, ignores
// the locale: under a locale with a decimal comma, stof reads "0.031" as 0 and stops.
bool finite_float(std::string_view word, float& value);

// The file at `path` (within `limit`), or nullptr with one error "cannot read WHAT 'PATH': why"
// added to `diagnostics`.
SourceFilePtr read_data_file(const std::string& path, InputLimit limit, std::string_view what,
                             std::vector<Diagnostic>& diagnostics);

// Reads a data file and parses it; an unreadable file is one error naming the path.
template <typename Result, typename Parse>
Result load_data_file(const std::string& path, InputLimit limit, std::string_view what,
                      Parse parse) {
    std::vector<Diagnostic> diagnostics;
    const SourceFilePtr source = read_data_file(path, limit, what, diagnostics);
    if (source)
        return parse(source);
    Result result;
    result.diagnostics = std::move(diagnostics);
    return result;
}

}  // namespace mien
