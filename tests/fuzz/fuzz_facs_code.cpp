// A FACS code as `mien aus`, `mien pose` and a script's `{1+2+5B+26}` give it, with its issues
// located in the text, and the canonical form of what it parses to.

#include <string_view>

#include "facs/facs_code.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const mien::FacsCode code = mien::parse_facs_code(text);
    for (const mien::FacsCodeIssue& issue : code.issues) {
        // Every issue points inside the text it was found in.
        if (issue.begin > issue.end || issue.end > text.size())
            __builtin_trap();
    }
    (void)mien::format_facs_code(code.activations);
    (void)mien::looks_like_facs_code(text);
    return 0;
}
