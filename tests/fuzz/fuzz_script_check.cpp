// The script parser and checker together, as `mien check` runs them: emblems resolved against
// mien's own dictionary, FACS literals, modifiers, spans and directives. Directives that name
// files are checked for form only (check_files off): the fuzzer's bytes must not make it touch
// arbitrary paths.

#include "fuzz_input.h"
#include "fuzz_own_data.h"
#include "script/check_script.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    (void)mien::fuzz::own_lexicon();  // read before the first input, or stop
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::ScriptParse parse =
        mien::parse_script(mien::fuzz::source_of(data, size, "fuzz.mien"));
    mien::CheckOptions options;
    options.directives.check_files = false;
    const mien::CheckedScript checked =
        mien::check_script(parse.script, mien::fuzz::own_lexicon(), options);
    mien::fuzz::format_all(mien::script_diagnostics(parse, checked));
    return 0;
}
