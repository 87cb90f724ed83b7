#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "facs/facs_code.h"
#include "lexicon/lexicon.h"
#include "script/check_directives.h"
#include "script/parse_script.h"
#include "script/script.h"
#include "script/script_settings.h"
#include "source/diagnostic.h"

namespace mien {

// The length of `{pause}` without a length, and the duration of a FACS literal point emblem
// without `~`: a dictionary entry brings its own DURATION.
inline constexpr std::chrono::milliseconds kDefaultPause{500};
inline constexpr std::chrono::milliseconds kDefaultFacsDuration{1000};

enum class BeatKind : std::uint8_t { word, pause, paragraph_break };

// One step of what is said, in order. Timing gives each beat a start and an end; emblems are
// anchored to beats. Bare symbols (`:-)`) are not beats: they are emblems, and are not spoken.
struct Beat {
    BeatKind kind = BeatKind::word;
    std::uint32_t index = 0;  // word: into Script::words; pause: into CheckedScript::pauses;
                              // paragraph_break: into Script::paragraph_breaks
};

struct CheckedPause {
    Span span;                         // the `{pause ...}` emblem
    std::chrono::milliseconds length;  // as written, or kDefaultPause
    bool explicit_length = false;
};

enum class EmblemShape : std::uint8_t {
    point,  // starts at its anchor and runs for its duration
    span,   // holds its apex from its anchor to end_beat
};

// An emblem with its meaning settled: what it shows, how strongly, when and on which side. The
// scheduler turns these into expression instances; `span` lets a player jump back to the text.
struct ResolvedEmblem {
    EmblemShape shape = EmblemShape::point;
    Span span;                 // the `{...}` (a span's opening), or the bare symbol word
    Span head_span;            // its name, symbol or code
    Span close_span;           // spans only: the `{/...}`
    bool from_symbol = false;  // a bare symbol in the text, such as `:-)`

    const LexiconEntry* entry = nullptr;  // the dictionary entry (owned by the Lexicon); null for
                                          // a FACS literal
    // A FACS literal's terms, or an entry's AUs after a side modifier. Empty for an entry used
    // as it is: aus() then returns the entry's own.
    std::vector<AuActivation> activations;

    // Scale applied to every AU intensity: 0.8 for `80%`, the scale's value for a letter, 1 when
    // none is written. Above 1 exaggerates (check_script warns); AU values stay capped at 1.
    double intensity = 1.0;
    // Points: `~2s`, else the entry's DURATION, else kDefaultFacsDuration. Spans: zero (their
    // length comes from the beats they enclose).
    std::chrono::milliseconds duration{0};
    bool explicit_duration = false;
    std::chrono::milliseconds shift{0};        // `+200ms`: start later; `-0.1s`: earlier
    std::chrono::milliseconds close_shift{0};  // spans: the `{/x +200ms}` shift of the end
    Side side = Side::both;                    // `L` / `R`; already applied to aus()

    // Index in CheckedScript::beats of the first beat after the emblem (the word, pause or
    // paragraph break it starts at); beats.size() when nothing follows it.
    std::size_t anchor = 0;
    // Spans: index in beats one past the last beat they enclose.
    std::size_t end_beat = 0;

    std::span<const AuActivation> aus() const {
        if (activations.empty() && entry)
            return entry->aus;
        return activations;
    }
};

// A script checked against a dictionary: what the later stages consume. Indices and Spans refer
// to the Script that was checked, which must outlive this (as must the Lexicon).
struct CheckedScript {
    const Script* script = nullptr;
    ScriptSettings settings;
    std::vector<Beat> beats;
    std::vector<CheckedPause> pauses;
    std::vector<ResolvedEmblem> emblems;  // in source order (a span at its opening)
    std::vector<Diagnostic> diagnostics;  // semantic problems, in source order

    bool ok() const { return !has_errors(diagnostics); }
};

struct CheckOptions {
    IntensityScale scale;  // what the letters A-E mean
    DirectiveCheckOptions directives;
};

// Resolves names and symbols against `lexicon`, parses FACS literals, matches spans, validates
// modifiers and directives, and anchors every emblem to the beat it starts at. Never throws;
// problems are diagnostics (unknown names come with the closest entries).
CheckedScript check_script(const Script& script, const Lexicon& lexicon,
                           const CheckOptions& options = {});

// Every diagnostic of a parse and its check, in source order: what `mien check` prints.
std::vector<Diagnostic> script_diagnostics(const ScriptParse& parse, const CheckedScript& checked);

const char* beat_kind_name(BeatKind kind);  // "word", "pause", "paragraph"

}  // namespace mien
