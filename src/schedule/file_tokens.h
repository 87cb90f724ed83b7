#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "source/span.h"

namespace mien {

// One whitespace-separated token of a keyword file (.anim, .rules), with its byte span and the
// 1-based line it starts on. `{` and `}` are tokens of their own even when written against a
// word, as the seed's files do not always space them.
struct FileToken {
    std::string_view text;
    Span span;
    int line = 1;
};

// Splits `text` into tokens. A `#` at the start of a token comments out the rest of its line
// (the seed's formats have no comments; mien's writers never emit any, so files stay the seed's).
std::vector<FileToken> split_file_tokens(std::string_view text);

// Parses a decimal number ("56", "-0.5", "12.25"); false if the token is not one, or is not
// finite ("inf", "nan"), or is too large for a double (hundreds of digits). One too small for a
// double (0.000...1 with hundreds of zeros) is 0.
bool parse_file_number(std::string_view token, double& value);

}  // namespace mien
