#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "script/script_settings.h"
#include "source/diagnostic.h"
#include "speech/text_grid.h"
#include "timing/speech_text.h"
#include "timing/speech_timing.h"
#include "timing/timeline.h"

namespace mien {

// One word of an alignment, in speaking order.
struct AlignedWord {
    std::string text;  // as the alignment writes it ("i'm", "<unk>")
    Seconds start{0};
    Seconds end{0};
    Span span;  // its label in the alignment file
};

// The words of an alignment tier. Silences ("", "sp", "sil", "<sil>") are left out; an interval
// that holds several words (an utterance tier, a subtitle cue) is shared among them by their
// syllables.
std::vector<AlignedWord> aligned_words(const AlignmentTier& tier);

// How a script word and an aligned word are compared: letters and digits only, lower-cased
// ("Don't!" and "dont" are the same).
std::string word_match_key(std::string_view word);

// Where the words to match come from and where to report what does not match.
struct AlignmentSource {
    SourceFilePtr script;     // the script, for diagnostics at its words
    SourceFilePtr alignment;  // the alignment file, for notes at its labels
    Span directive;           // the script's `@timing` argument, for what belongs to no word
    Seconds end{0};           // where the recording ends
};

struct AlignmentMatch {
    Timeline timeline;  // complete only when there are no errors
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !has_errors(diagnostics); }
};

// Times the script's tokens by an alignment: each word token takes the time of its aligned word.
// Words match by word_match_key; a script word may also match two or three aligned words that
// spell it ("New-York" against "new" "york"), or two or three script words one aligned word.
// "<unk>" (an aligner's out-of-vocabulary word) matches any one word, and fillers the script does
// not have ("uh", "um", "er", "ah", "hmm", "mm") are skipped. Anything else that differs is an
// error at the script's word: "script says 'X', the alignment has 'Y' at 1.23 s", with a note
// at the alignment's label; matching then resynchronises and reports up to ten mismatches.
// Pauses fill the gaps between the words around them, as with synthesised speech.
AlignmentMatch time_by_alignment(std::span<const SpeechToken> tokens,
                                 const std::vector<AlignedWord>& words,
                                 const AlignmentSource& source);

struct RecordedTiming {
    SpeechTiming timing;  // origin recorded; ok when there are no errors
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !has_errors(diagnostics); }
};

// A script's `@audio` and `@timing` (paths already resolved against the script's folder): reads
// the alignment (Praat TextGrid, long or short format; SubRip .srt or WebVTT .vtt) and the WAVE
// file, matches the script's words to the alignment's, and takes the phone tier (if the TextGrid
// has one) as the phonemes that drive the visemes. Unreadable files are errors at their
// directive; so is `@audio` without `@timing`, and an alignment that runs past the audio's end.
// `@timing` without `@audio` times the script by the alignment and gives no samples.
RecordedTiming time_by_recording(std::span<const SpeechToken> tokens,
                                 const ScriptSettings& settings, const SourceFilePtr& script);

// The phonemes of `spoken` (a synthesis of the same words) moved onto `recorded`'s word times:
// time is mapped piecewise linearly so that each word's synthesised phonemes fill that word's
// recorded interval and pauses fill the gaps. For recordings whose alignment has no phone tier.
std::vector<PhonemeSegment> fit_phonemes(const SpeechTiming& spoken, const Timeline& recorded);

}  // namespace mien
