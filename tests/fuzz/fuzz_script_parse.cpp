// The script parser alone (parse_script promises to terminate and never throw, whatever the
// bytes), with its syntax errors formatted as `mien check` prints them.

#include "fuzz_input.h"
#include "script/parse_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::ScriptParse parse =
        mien::parse_script(mien::fuzz::source_of(data, size, "fuzz.mien"));
    mien::fuzz::format_all(parse.diagnostics);
    return 0;
}
