// BML (docs/bml.md): realised as a script against the dictionary, then checked, timed and
// placed as a script is. Everything that points into the realised script afterwards (the check's
// diagnostics, the draft's instances and words, so `tracks`'s "from" column and the length check)
// is moved back to the BML elements and words: the realised script is not a file the user has.
#include <algorithm>
#include <filesystem>
#include <optional>

#include "bml/realise_bml.h"
#include "perform/source_kinds.h"
#include "perform/speech_channel.h"

namespace mien {
namespace {

// `span` of the realised script, as the place in the BML it came from (the behaviour's start tag,
// the word); the BML file's start when nothing there came from the BML.
Span in_bml(const BmlRealisation& realised, Span span) {
    const BmlOrigin* origin = realised.origin_of(span);
    return origin ? origin->bml : Span{0, 0};
}

void locate_draft_in_bml(const BmlRealisation& realised, PerformanceDraft& draft) {
    const SourceFilePtr& script = realised.script_file;
    if (draft.file == script)
        draft.file = realised.bml_file;
    for (TimedWord& word : draft.timeline.words)
        word.source = in_bml(realised, word.source);
    for (TimedPause& pause : draft.timeline.pauses)
        pause.source = in_bml(realised, pause.source);
    for (ExpressionInstance& instance : draft.instances) {
        if (instance.file != script)
            continue;
        instance.file = realised.bml_file;
        instance.source = in_bml(realised, instance.source);
    }
    for (AuCurve& curve : draft.curves) {
        if (curve.file != script)
            continue;
        curve.file = realised.bml_file;
        curve.source = in_bml(realised, curve.source);
    }
}

// When the word or pause written at `anchor` (in the realised script) starts; the timeline's end
// for an empty anchor or one that nothing was timed at.
Seconds start_of_anchor(const Timeline& timeline, Span anchor) {
    if (anchor.size() == 0)
        return timeline.end;
    const auto inside = [&](Span source) {
        return source.begin >= anchor.begin && source.begin < anchor.end;
    };
    for (const TimedWord& word : timeline.words) {
        if (inside(word.source))
            return word.start;
    }
    for (const TimedPause& pause : timeline.pauses) {
        if (inside(pause.source))
            return pause.start;
    }
    return timeline.end;
}

// `--lips bml`: the mouth follows the file's <lips> visemes, timed from the words they count
// from, instead of the speech's phonemes (the voice, if any, is still the speech's).
bool move_lips_by_bml(Staged& staged, const BmlRealisation& realised, PerformCache& inputs) {
    auto timing = staged.result.speech ? std::make_shared<SpeechTiming>(*staged.result.speech)
                                       : std::make_shared<SpeechTiming>();
    if (!staged.result.speech) {
        // No voice (--no-speech, no espeak-ng): the visemes still move the mouth.
        timing->ok = true;
        timing->origin = SpeechOrigin::recorded;
        timing->timeline = staged.draft->timeline;
    }
    timing->phonemes.clear();
    for (const BmlViseme& v : realised.lips) {
        const Seconds at = start_of_anchor(staged.draft->timeline, v.anchor);
        PhonemeSegment segment;
        segment.start = std::max(Seconds(0), at + Seconds(v.start));
        segment.end = std::max(segment.start, at + Seconds(v.end));
        segment.label = v.label;
        segment.span = v.bml;
        timing->phonemes.push_back(std::move(segment));
    }
    std::stable_sort(
        timing->phonemes.begin(), timing->phonemes.end(),
        [](const PhonemeSegment& a, const PhonemeSegment& b) { return a.start < b.start; });
    timing->alphabet = PhonemeAlphabet::arpabet;
    timing->phoneme_file = realised.bml_file;
    staged.result.lip_sync = nullptr;
    staged.result.speech_source = nullptr;
    return add_speech(staged, std::move(timing), inputs);
}

// When each beat of `realised` (BmlRealisation::beats) starts and ends in `timeline`, the timing
// of its script. A beat that was not written, or not timed, takes no time: it is where the next
// timed beat starts (after the last, where the last one ended).
std::vector<BmlBeatTime> beat_times_of(const BmlRealisation& realised, const Timeline& timeline) {
    const auto timed = [&](Span beat) -> std::optional<BmlBeatTime> {
        if (beat.size() == 0)
            return std::nullopt;
        const auto inside = [&](Span source) {
            return source.begin >= beat.begin && source.begin < beat.end;
        };
        for (const TimedWord& word : timeline.words) {
            if (inside(word.source))
                return BmlBeatTime{word.start.count(), word.end.count()};
        }
        for (const TimedPause& pause : timeline.pauses) {
            if (inside(pause.source))
                return BmlBeatTime{pause.start.count(), pause.end.count()};
        }
        return std::nullopt;
    };
    std::vector<std::optional<BmlBeatTime>> known;
    known.reserve(realised.beats.size());
    for (const Span beat : realised.beats)
        known.push_back(timed(beat));
    std::vector<BmlBeatTime> times(known.size());
    double next = timeline.end.count();
    for (std::size_t i = known.size(); i-- > 0;) {
        times[i] = known[i] ? *known[i] : BmlBeatTime{next, next};
        next = times[i].start;
    }
    return times;
}

}  // namespace

BmlRealisation realise_bml_by_its_speech(Staged staged, const SourceFilePtr& file,
                                         const std::string& directory,
                                         const PerformRequest& request, PerformCache& inputs,
                                         BmlOptions options) {
    const Lexicon& lexicon = staged.result.lexicon->lexicon;
    BmlRealisation realised = realise_bml(file, lexicon, options);
    if (!realised.wants_beat_times || !realised.well_formed || has_errors(realised.diagnostics))
        return realised;
    // The first realisation's script, timed as it would be performed, gives the words' times;
    // the behaviours do not change them (only the speech's words and pauses are timed).
    const Staged timed = draft_checked_script(std::move(staged), realised.script_file,
                                              realised.parse, directory, request, inputs, {});
    if (!timed.draft)
        return realised;
    options.beat_times = beat_times_of(realised, timed.draft->timeline);
    return realise_bml(file, lexicon, options);
}

BmlOptions bml_options_for(const SourceFilePtr& file, const PerformRequest& request) {
    BmlOptions options;
    options.lips = request.lips_from_bml;
    if (request.speech) {
        const BmlRecording recording =
            bml_recording_beside(file->path(), [](const std::string& path) {
                std::error_code error;
                return std::filesystem::is_regular_file(path, error);
            });
        options.audio = recording.audio;
        options.timing = recording.timing;
    }
    return options;
}

Staged draft_bml(Staged staged, const SourceFilePtr& file, const PerformRequest& request,
                 PerformCache& inputs) {
    // BML names no dictionary of its own: the request's, else mien's.
    const std::string directory = request.lexicon_directory.value_or(default_lexicon_directory());
    if (!read_dictionary(staged, directory, inputs))
        return staged;
    const BmlRealisation realised = realise_bml_by_its_speech(
        staged, file, directory, request, inputs, bml_options_for(file, request));
    staged.add(realised.diagnostics);
    if (!realised.well_formed || staged.has_errors())
        return staged;
    staged = draft_checked_script(
        std::move(staged), realised.script_file, realised.parse, directory, request, inputs,
        [&](std::vector<Diagnostic> script) { return realised.located_in_bml(std::move(script)); });
    // Whatever a later pass said about the realised script (its speech, its timing) is said
    // about the BML too.
    staged.result.diagnostics = realised.located_in_bml(std::move(staged.result.diagnostics));
    if (staged.draft && !staged.has_errors() && request.lips_from_bml) {
        if (realised.lips.empty())
            staged.result.diagnostics.push_back(
                make_warning(file, {0, 0}, "--lips bml: this file has no <lips> visemes",
                             "the mouth follows the speech's visemes"));
        else if (!move_lips_by_bml(staged, realised, inputs))
            return staged;
    }
    if (staged.draft)
        locate_draft_in_bml(realised, *staged.draft);
    return staged;
}

BmlRealisation realise_bml_for(const SourceFilePtr& file, const PerformRequest& request) {
    PerformCache inputs;
    Staged staged;
    const std::string directory = request.lexicon_directory.value_or(default_lexicon_directory());
    if (!read_dictionary(staged, directory, inputs)) {
        BmlRealisation unread;
        unread.bml_file = file;
        unread.diagnostics = staged.result.diagnostics;
        return unread;
    }
    return realise_bml_by_its_speech(std::move(staged), file, directory, request, inputs,
                                     bml_options_for(file, request));
}

}  // namespace mien
