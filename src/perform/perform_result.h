#pragma once

#include <memory>
#include <vector>

#include "blend/blend_rules.h"
#include "blend/performance_sampler.h"
#include "lexicon/lexicon.h"
#include "schedule/performance.h"
#include "source/diagnostic.h"
#include "speech/lip_sync.h"
#include "timing/speech_timing.h"

namespace mien {

// What the pipeline (perform/perform.h) makes of a source: the performance and all it is played
// with (the blend rules, the speech and its channel), the dictionary it was resolved in, and the
// diagnostics of the source and of every file it read.
struct PerformResult {
    bool readable = true;                 // false: a file could not be read (diagnostics say which)
    std::vector<Diagnostic> diagnostics;  // of the source, the rules, the viseme table
    // Valid when ok().
    std::shared_ptr<const LexiconLoad> lexicon;
    BlendRules rules;
    Performance performance;
    // When the script was spoken, or recorded (`@audio`, `@timing`; speech->origin says which):
    // the audio and the timing it gave, and the coarticulated visemes that drive the speech
    // channel. The audio to play or mux is speech->speech: mono 16-bit `samples` at
    // `sample_rate` Hz, sample 0 at performance time 0 (empty for `@timing` without `@audio`).
    // Null otherwise (no speech asked, an animation, no espeak-ng). lip_sync is null when there
    // are no phonemes (an alignment without a phone tier, and no espeak-ng to supply them).
    std::shared_ptr<const SpeechTiming> speech;
    std::shared_ptr<const LipSync> lip_sync;
    std::shared_ptr<const ChannelSource> speech_source;

    // A sampler of the performance with the speech channel attached. The result must outlive it.
    PerformanceSampler sampler() const;

    bool ok() const { return readable && !has_errors(diagnostics); }
};

}  // namespace mien
