#include "schedule/script_performance.h"

#include <algorithm>
#include <filesystem>

#include "facs/facs_code.h"

namespace mien {
namespace {

const Script& script_of(const CheckedScript& checked) {
    return *checked.script;
}

Span bare_span(const Word& word) {
    return {word.span.begin + word.leading, word.span.end - word.trailing};
}

Span beat_span(const CheckedScript& checked, const Beat& beat) {
    const Script& script = script_of(checked);
    switch (beat.kind) {
        case BeatKind::word:
            return bare_span(script.words[beat.index]);
        case BeatKind::pause:
            return checked.pauses[beat.index].span;
        case BeatKind::paragraph_break:
            return script.paragraph_breaks[beat.index].span;
    }
    return {};
}

// The timeline element a beat became.
TimelineAnchor anchor_of_beat(const CheckedScript& checked, std::size_t beat_index,
                              const Timeline& timeline) {
    if (beat_index >= checked.beats.size())
        return end_anchor();
    const Beat& beat = checked.beats[beat_index];
    const Span span = beat_span(checked, beat);
    // The first word at or after the beat (a word beat: the word itself).
    auto word_from_here = [&] {
        const auto it = std::lower_bound(
            timeline.words.begin(), timeline.words.end(), span.begin,
            [](const TimedWord& w, std::size_t begin) { return w.source.begin < begin; });
        return it != timeline.words.end()
                   ? word_anchor(static_cast<std::size_t>(it - timeline.words.begin()))
                   : end_anchor();
    };
    if (beat.kind == BeatKind::word)
        return word_from_here();
    for (std::size_t p = 0; p < timeline.pauses.size(); ++p) {
        const Span source = timeline.pauses[p].source;
        if (source.begin <= span.begin && span.begin < std::max(source.end, source.begin + 1)) {
            return pause_anchor(p);
        }
    }
    return word_from_here();
}

std::string stem_of(const Script& script) {
    if (!script.file)
        return {};
    return std::filesystem::path(script.file->path()).stem().string();
}

}  // namespace

std::vector<SpeechToken> script_speech_tokens(const CheckedScript& checked) {
    std::vector<SpeechToken> tokens;
    const Script& script = script_of(checked);
    for (const Beat& beat : checked.beats) {
        switch (beat.kind) {
            case BeatKind::word: {
                const Word& word = script.words[beat.index];
                const Span bare = bare_span(word);
                std::string spoken = script.spoken_text(word);
                if (!spoken.empty()) {
                    SpeechToken token;
                    token.text = std::move(spoken);
                    token.source = bare;
                    tokens.push_back(std::move(token));
                }
                // Trailing punctuation ("win?!", "end.\"") makes the pause after the word; a
                // "word" of punctuation alone (a dash between spaces) likewise.
                const std::string_view rest =
                    bare.empty() ? script.text(word) : script.trailing_punctuation(word);
                const std::size_t offset = bare.empty() ? word.span.begin : bare.end;
                for (SpeechToken& pause : split_speech_text(rest, offset)) {
                    if (pause.kind == SpeechToken::Kind::pause)
                        tokens.push_back(std::move(pause));
                }
                break;
            }
            case BeatKind::pause: {
                const CheckedPause& pause = checked.pauses[beat.index];
                SpeechToken token;
                token.kind = SpeechToken::Kind::pause;
                token.pause = PauseKind::explicit_pause;
                token.length = std::chrono::duration_cast<Seconds>(pause.length);
                token.source = pause.span;
                tokens.push_back(std::move(token));
                break;
            }
            case BeatKind::paragraph_break: {
                SpeechToken token;
                token.kind = SpeechToken::Kind::pause;
                token.pause = PauseKind::paragraph;
                token.source = script.paragraph_breaks[beat.index].span;
                tokens.push_back(std::move(token));
                break;
            }
        }
    }
    return tokens;
}

std::vector<EmblemPlacement> script_placements(const CheckedScript& checked,
                                               const Timeline& timeline) {
    std::vector<EmblemPlacement> placements;
    placements.reserve(checked.emblems.size());
    const Script& script = script_of(checked);
    for (const ResolvedEmblem& emblem : checked.emblems) {
        EmblemPlacement p;
        const auto aus = emblem.aus();
        if (emblem.entry) {
            p = placement_for_entry(*emblem.entry);
            p.aus.assign(aus.begin(), aus.end());
        } else {
            p.aus.assign(aus.begin(), aus.end());
            p.name = format_facs_code(p.aus);
            p.region = region_of_activations(p.aus);
            p.duration = kFacsCodeDuration;
            p.onset_percent = kFacsCodeOnsetPercent;
            p.offset_percent = kFacsCodeOffsetPercent;
        }
        p.first = anchor_of_beat(checked, emblem.anchor, timeline);
        if (emblem.shape == EmblemShape::span && emblem.end_beat > emblem.anchor) {
            p.last = anchor_of_beat(checked, emblem.end_beat - 1, timeline);
            p.end_shift = std::chrono::duration_cast<Seconds>(emblem.close_shift);
        }
        if (emblem.explicit_duration && emblem.shape == EmblemShape::point) {
            p.duration_override = std::chrono::duration_cast<Seconds>(emblem.duration);
        }
        p.intensity = emblem.intensity;
        p.shift = std::chrono::duration_cast<Seconds>(emblem.shift);
        p.side = emblem.side;
        p.file = script.file;
        p.source = emblem.span;
        placements.push_back(std::move(p));
    }
    return placements;
}

Timeline script_timeline(const CheckedScript& checked, const ScriptPerformanceOptions& options) {
    RateModel rate = options.rate;
    if (checked.settings.rate_wpm)
        rate.words_per_minute = checked.settings.rate_wpm->value;
    if (options.forced_words_per_minute)
        rate.words_per_minute = *options.forced_words_per_minute;
    const std::vector<SpeechToken> tokens = script_speech_tokens(checked);
    return time_by_rate(tokens, rate);
}

PerformanceDraft draft_from_script(const CheckedScript& checked, Timeline timeline,
                                   const ScriptPerformanceOptions& options) {
    PerformanceDraft draft;
    draft.name = stem_of(script_of(checked));
    draft.file = script_of(checked).file;
    const std::vector<EmblemPlacement> placements = script_placements(checked, timeline);
    draft.instances = schedule_emblems(timeline, placements, options.schedule);
    draft.timeline = std::move(timeline);
    IdleOptions idle = options.idle;
    if (checked.settings.idle)
        idle.enabled = checked.settings.idle->value;
    if (options.forced_idle)
        idle.enabled = *options.forced_idle;
    add_idle_life(draft, idle);
    return draft;
}

PerformanceBuild perform_script(const CheckedScript& checked,
                                const ScriptPerformanceOptions& options) {
    return Performance::build(
        draft_from_script(checked, script_timeline(checked, options), options));
}

}  // namespace mien
