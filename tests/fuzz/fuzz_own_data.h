#pragma once

// What the targets that resolve against mien's own data share: the dictionary and the blend
// rules read once (a target that finds neither would only ever report unknown names, so it
// stops), and a built performance sampled and blended as `mien tracks` does.

#include <cstdio>
#include <cstdlib>

#include "blend/blend_rules.h"
#include "blend/performance_sampler.h"
#include "lexicon/lexicon.h"
#include "schedule/performance.h"

namespace mien::fuzz {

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
    static const BlendRulesLoad load = [] {
        BlendRulesLoad read = load_blend_rules(MIEN_SOURCE_DIR "/lexicon/rules/blend.rules");
        if (!read.ok())
            std::abort();  // mien's own rules were not found or do not read
        return read;
    }();
    return load.rules;
}

// Builds a draft that a pass made from the input and samples it (sample_performance). A draft
// too long for mien is refused by the pipeline before it is built (check_length), so it is
// skipped here; any other refusal means a pass let through what Performance::build does not
// take, which is a defect: the target aborts, printing why.
inline void build_and_sample(PerformanceDraft draft);

// Samples `performance` at 33 evenly spaced times from start to end, blending with mien's rules.
inline void sample_performance(const Performance& performance) {
    const PerformanceSampler sampler(performance, own_blend_rules());
    constexpr int kSamples = 32;
    for (int i = 0; i <= kSamples; ++i)
        (void)sampler.sample(performance.duration() * (static_cast<double>(i) / kSamples));
}

inline void build_and_sample(PerformanceDraft draft) {
    if (performance_length_error(draft))
        return;
    const PerformanceBuild built = Performance::build(std::move(draft));
    if (!built.ok()) {
        std::fputs(format_diagnostics(built.diagnostics).c_str(), stderr);
        std::abort();
    }
    sample_performance(*built.performance);
}

}  // namespace mien::fuzz
