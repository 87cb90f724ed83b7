#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "blend/blend_rules.h"
#include "blend/performance_sampler.h"
#include "lexicon/lexicon.h"
#include "schedule/performance.h"
#include "schedule/script_performance.h"
#include "source/diagnostic.h"
#include "speech/lip_sync.h"
#include "timing/speech_timing.h"

namespace mien {

// What `mien tracks` and `mien convert` do before they write anything: read a script (.mien) or
// an animation (.anim), resolve it against a dictionary and the blend rules, and schedule it.
struct PerformanceFileOptions {
    std::optional<std::string> lexicon_directory;  // default: the script's @lexicon, else mien's
    std::optional<std::string> rules_path;         // default: lexicon/rules/blend.rules
    std::optional<bool> idle;                      // overrides the script's @idle (and the
                                                   // default, on)
    std::uint64_t seed = 1;                        // idle life's seed
    std::optional<double> words_per_minute;        // overrides the script's @rate
    // Speak the script with espeak-ng and time it by the speech (words, pauses, visemes), or,
    // when the script gives `@audio`/`@timing`, time it by its recording's alignment. Off, or
    // without espeak-ng data and a recording, the rate model times it and the mouth does not
    // speak.
    bool speech = true;
    // Folders the script may read under besides its own, its dictionary and mien's data
    // (`--allow-path DIR`; the path policy of docs/limits.md).
    std::vector<std::string> allowed_paths;
};

// Sets one option from its text form, as command lines and editors give them: "lexicon" and
// "rules" (paths), "idle" (on|off), "seed" (a whole number), "rate" (words per minute, 40..600),
// "speech" (on|off).
// Returns an empty string, or why the value is not accepted.
std::string set_performance_option(std::string_view name, std::string_view value,
                                   PerformanceFileOptions& options);

struct PerformanceFile {
    bool readable = true;                 // false: a file could not be read (diagnostics say which)
    std::vector<Diagnostic> diagnostics;  // of the script or animation, and of the rules
    // Valid when readable and without errors.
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

    // A sampler of the performance with the speech channel attached. The file must outlive it.
    PerformanceSampler sampler() const;

    bool ok() const { return readable && !has_errors(diagnostics); }
};

// True for names ending in .anim (either variant); anything else is read as a script.
bool is_animation_path(const std::string& path);

PerformanceFile load_performance_file(const std::string& path,
                                      const PerformanceFileOptions& options = {});

// The same for text already in memory (an editor's buffer), read as if it were the file at
// file->path(): relative paths in it resolve against that file's folder.
PerformanceFile load_performance_source(const SourceFilePtr& file,
                                        const PerformanceFileOptions& options = {});

}  // namespace mien
