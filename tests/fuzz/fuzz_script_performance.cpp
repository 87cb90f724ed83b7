// A script all the way to a sampled performance, as `mien tracks` makes it without speech:
// parse, check, time by the rate model, schedule (with idle life), then sample and blend with
// mien's own rules. Scripts with errors stop after the check, as in mien.

#include <cstdlib>

#include "blend/blend_rules.h"
#include "blend/performance_sampler.h"
#include "fuzz_input.h"
#include "lexicon/lexicon.h"
#include "schedule/script_performance.h"
#include "script/check_script.h"

namespace {
const mien::LexiconLoad* lexicon = nullptr;
const mien::BlendRulesLoad* rules = nullptr;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    lexicon = new mien::LexiconLoad(mien::load_lexicon_directory(mien::fuzz::lexicon_directory()));
    rules = new mien::BlendRulesLoad(mien::load_blend_rules(mien::fuzz::blend_rules_path()));
    if (lexicon->lexicon.entries().empty() || !rules->ok())
        std::abort();  // mien's own data was not found
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const mien::ScriptParse parse =
        mien::parse_script(mien::fuzz::source_of(data, size, "fuzz.mien"));
    mien::CheckOptions check;
    check.directives.check_files = false;
    const mien::CheckedScript checked = mien::check_script(parse.script, lexicon->lexicon, check);
    if (!parse.diagnostics.empty() && mien::has_errors(parse.diagnostics))
        return 0;
    if (!checked.ok())
        return 0;
    const mien::Performance performance = mien::perform_script(checked);
    const mien::PerformanceSampler sampler(performance, rules->rules);
    constexpr int kSamples = 32;
    for (int i = 0; i <= kSamples; ++i)
        (void)sampler.sample(performance.duration() * (static_cast<double>(i) / kSamples));
    return 0;
}
