#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "source/span.h"

namespace mien {

// The body of a JSON string (RFC 8259), from just after its opening quote: its escapes decoded
// into `out` (a \uXXXX surrogate pair as one code point, in UTF-8), up to its closing quote. The
// one reader of JSON strings for mien's JSON inputs (the batch manifest's JSON Lines, ARKit takes).
struct JsonStringRead {
    bool ok = false;
    std::size_t close = 0;  // ok: where the closing quote is, in `body`
    // Not ok: what is wrong and where, in `body`. `unclosed`: the text ends first (the caller
    // names the opening quote).
    bool unclosed = false;
    Span error_span{};
    std::string error;
    std::string hint;
};
JsonStringRead read_json_string(std::string_view body, std::string& out);

}  // namespace mien
