#pragma once

// What the targets that resolve against mien's own data share: the dictionary and the blend
// rules read once (a target that finds neither would only ever report unknown names, so it
// stops), and a draft built (a refusal is a defect) and sampled, blended as `mien tracks` does
// or by its channels alone.

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "blend/blend_rules.h"
#include "blend/performance_sampler.h"
#include "lexicon/lexicon.h"
#include "schedule/performance.h"

namespace mien::fuzz {

// `load` as read from mien's own data, which must read without errors: the target aborts
// otherwise (a target that cannot read them would only ever report unknown names). Called in
// the initialiser of a function-local static, so each is read once.
template <typename Load>
Load own_or_abort(Load load) {
    if (!load.ok())
        std::abort();
    return load;
}

// mien's lexicon/ folder, read on the first call; aborts when it has no entries.
inline const Lexicon& own_lexicon() {
    static const LexiconLoad load = [] {
        LexiconLoad read = load_lexicon_directory(MIEN_SOURCE_DIR "/lexicon");
        if (read.lexicon.entries().empty())
            std::abort();  // the dictionary was not found: every name would be unknown
        return read;
    }();
    return load.lexicon;
}

// mien's lexicon/rules/blend.rules, read on the first call; aborts when it has errors.
inline const BlendRules& own_blend_rules() {
    static const BlendRulesLoad load =
        own_or_abort(load_blend_rules(MIEN_SOURCE_DIR "/lexicon/rules/blend.rules"));
    return load.rules;
}

// The performance of a draft that a pass or a reader made from the input. A draft too long for
// mien is refused by the pipeline before it is built (check_length): none then. Any other
// refusal means a pass let through what Performance::build does not take (they refuse, never
// mend), which is a defect: the target aborts, printing why.
inline std::optional<Performance> build_or_abort(PerformanceDraft draft) {
    if (performance_length_error(draft))
        return std::nullopt;
    PerformanceBuild built = Performance::build(std::move(draft));
    if (!built.ok()) {
        std::fputs(format_diagnostics(built.diagnostics).c_str(), stderr);
        std::abort();
    }
    return std::move(built.performance);
}

// Builds the draft (build_or_abort) and samples it (sample_performance).
inline void build_and_sample(PerformanceDraft draft);

// Builds the draft (build_or_abort) and samples its channels at its start, middle and end,
// unblended: what a reader of curves makes, looked at without the rules.
inline void build_and_sample_channels(PerformanceDraft draft) {
    const std::optional<Performance> performance = build_or_abort(std::move(draft));
    if (!performance)
        return;
    ChannelFrames frames;
    for (double t : {0.0, performance->duration().count() / 2, performance->duration().count()})
        performance->sample_channels(Seconds{t}, TrackRules{}, frames);
}

// Samples `performance` at 33 evenly spaced times from start to end, blending with mien's rules.
inline void sample_performance(const Performance& performance) {
    const PerformanceSampler sampler(performance, own_blend_rules());
    constexpr int kSamples = 32;
    for (int i = 0; i <= kSamples; ++i)
        (void)sampler.sample(performance.duration() * (static_cast<double>(i) / kSamples));
}

inline void build_and_sample(PerformanceDraft draft) {
    if (const std::optional<Performance> performance = build_or_abort(std::move(draft)))
        sample_performance(*performance);
}

}  // namespace mien::fuzz
