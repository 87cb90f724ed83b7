// An `.anim` file all the way to a sampled performance, as `mien tracks x.anim` makes it: read,
// resolved against mien's dictionary, idle life added, built, sampled and blended.

#include <cstdlib>

#include "blend/blend_rules.h"
#include "blend/performance_sampler.h"
#include "fuzz_input.h"
#include "lexicon/lexicon.h"
#include "schedule/animation_file.h"
#include "schedule/animation_performance.h"
#include "schedule/idle_life.h"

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
    const mien::AnimationRead read =
        mien::read_animation(mien::fuzz::source_of(data, size, "fuzz.anim"));
    if (!read.animation)
        return 0;
    mien::AnimationDraft draft = mien::draft_from_animation(*read.animation, lexicon->lexicon);
    if (mien::has_errors(draft.diagnostics))
        return 0;
    mien::IdleOptions idle;
    idle.blink_suppressors = rules->rules.blink_suppressors();
    mien::add_idle_life(draft.draft, idle);
    const mien::Performance performance = mien::Performance::build(std::move(draft.draft));
    const mien::PerformanceSampler sampler(performance, rules->rules);
    constexpr int kSamples = 32;
    for (int i = 0; i <= kSamples; ++i)
        (void)sampler.sample(performance.duration() * (static_cast<double>(i) / kSamples));
    return 0;
}
