#pragma once

#include <optional>
#include <string>
#include <vector>

#include "schedule/emblem_placement.h"
#include "schedule/idle_life.h"
#include "schedule/performance.h"
#include "schedule/scheduler.h"
#include "script/check_script.h"
#include "timing/rate_model.h"
#include "timing/speech_text.h"
#include "timing/timeline.h"

namespace mien {

// Script -> Timeline -> Performance, the passes in order:
//   script_speech_tokens   what the rate model times (words, punctuation pauses, {pause}s)
//   time_by_rate           (timing/) or any other Timeline whose words and pauses carry the
//                          script's Spans as `source` (speech synthesis, an aligned recording)
//   script_placements      the checked emblems, anchored to that Timeline's words and pauses
//   schedule_emblems       instances with envelopes
//   add_idle_life          blinks and drift
//   Performance::build     the immutable, sampled object

// Words (their spoken text, without punctuation), the pauses their punctuation makes, explicit
// pauses and paragraph breaks, each with its Span in the script.
std::vector<SpeechToken> script_speech_tokens(const CheckedScript& checked);

// One placement per resolved emblem. Anchors are found in `timeline` by the Spans of the beats:
// a word beat is the timeline word with the same start; a pause or paragraph beat is the pause
// whose source covers it, else the first word after it. A span's last anchor is its last
// enclosed beat; a span that encloses nothing is placed as a point.
std::vector<EmblemPlacement> script_placements(const CheckedScript& checked,
                                               const Timeline& timeline);

struct ScriptPerformanceOptions {
    RateModel rate;  // words_per_minute is replaced by the script's @rate, if any
    ScheduleOptions schedule;
    IdleOptions idle;  // enabled is replaced by the script's @idle, if any
    // Set from a command line: these win over the script's @rate and @idle.
    std::optional<double> forced_words_per_minute;
    std::optional<bool> forced_idle;
};

// The rate model's timeline for the script (with its @rate).
Timeline script_timeline(const CheckedScript& checked, const ScriptPerformanceOptions& options);

// A draft for `timeline` (from the rate model or elsewhere), with idle life per the options and
// the script's @idle. Named after the script file's stem.
PerformanceDraft draft_from_script(const CheckedScript& checked, Timeline timeline,
                                   const ScriptPerformanceOptions& options);

// All passes with the rate model.
PerformanceBuild perform_script(const CheckedScript& checked,
                                const ScriptPerformanceOptions& options = {});

}  // namespace mien
