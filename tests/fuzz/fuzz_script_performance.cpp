// A script all the way to a sampled performance, as `mien tracks` makes it without speech:
// parse, check, time by the rate model, schedule (with idle life), then sample and blend with
// mien's own rules. Scripts with errors stop after the check, as in mien.

#include "fuzz_input.h"
#include "fuzz_own_data.h"
#include "schedule/script_performance.h"
#include "script/check_script.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    (void)mien::fuzz::own_lexicon();  // read before the first input, or stop
    (void)mien::fuzz::own_blend_rules();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::ScriptParse parse =
        mien::parse_script(mien::fuzz::source_of(data, size, "fuzz.mien"));
    mien::CheckOptions check;
    check.directives.check_files = false;
    const mien::CheckedScript checked =
        mien::check_script(parse.script, mien::fuzz::own_lexicon(), check);
    if (mien::has_errors(parse.diagnostics) || !checked.ok())
        return 0;
    const mien::ScriptPerformanceOptions options;
    mien::fuzz::build_and_sample(
        mien::draft_from_script(checked, mien::script_timeline(checked, options), options));
    return 0;
}
