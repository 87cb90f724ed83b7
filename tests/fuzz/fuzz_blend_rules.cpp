// A blend rules file (lexicon/rules/*.rules, `--rules`): tracks, overrides, co-occurrence rules
// and the mixer order.

#include "blend/blend_rules.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::BlendRulesLoad load =
        mien::parse_blend_rules(mien::fuzz::source_of(data, size, "fuzz.rules"));
    mien::fuzz::format_all(load.diagnostics);
    if (load.ok())
        (void)load.rules.blink_suppressors();
    return 0;
}
