#pragma once

#include "perform/staged.h"
#include "timing/speech_timing.h"

namespace mien {

// The speech channel of `timing`'s phonemes: their coarticulated lip sync (through the viseme
// table, lexicon/speech/visemes.txt) into staged.result.lip_sync and speech_source, the timing
// into staged.result.speech. False (with the reason in the diagnostics) when the viseme table
// cannot be read. Timing without phonemes is kept, and moves no lips.
bool add_speech(Staged& staged, std::shared_ptr<const SpeechTiming> timing, PerformCache& inputs);

}  // namespace mien
