#pragma once

// What every fuzz target shares: the fuzzer's bytes as the SourceFile a reader takes, and the
// diagnostics formatted as mien prints them (fuzz_own_data.h has mien's dictionary and rules).

#include <cstddef>
#include <cstdint>
#include <string>

#include "source/diagnostic.h"
#include "source/source_file.h"

namespace mien::fuzz {

// The bytes as the text of a file named `path` (the name only chooses how diagnostics read).
inline SourceFilePtr source_of(const std::uint8_t* data, std::size_t size,
                               const std::string& path) {
    return make_source(path, std::string(reinterpret_cast<const char*>(data), size));
}

// Formats every diagnostic as `mien check` prints it (excerpt, caret, hint) and as JSON: the
// locating code runs on every input too, not only the reader.
inline void format_all(const std::vector<Diagnostic>& diagnostics) {
    const std::string text = format_diagnostics(diagnostics);
    const std::string json = diagnostics_to_json(diagnostics);
    // Keeps the formatting from being optimised away.
    if (text.size() + json.size() == 1)
        __builtin_trap();
}

}  // namespace mien::fuzz
