#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "facs/facs_code.h"
#include "source/source_file.h"
#include "source/span.h"

namespace mien {

// The syntax tree of one script, as written: nothing here is resolved against the dictionary
// (see check_script.h for that). Every node keeps its Span, a byte range into `Script::file`.
//
// The tree is flat. Words, emblems and paragraph breaks live in three vectors, each in source
// order; their Spans order them against each other (`script_items` merges them). Keeping words
// apart keeps them small (a script is mostly words), and an emblem records which word follows
// it, which is what scheduling needs.

// One whitespace-separated piece of text: `Hello,` or `(aside)` or `don't`. Its text stays in the
// source file (`Script::text(span)`); punctuation stays with it because timing needs it, split off
// by byte counts so that no word owns memory.
struct Word {
    Span span;                   // the whole word as written, escapes and punctuation included
    std::uint16_t leading = 0;   // bytes of opening punctuation: `(` of `(aside`, `"` of `"Oh`
    std::uint16_t trailing = 0;  // bytes of closing punctuation: `?!` of `win?!`, `."` of `end."`
    bool has_escapes = false;    // contains `\x`; Script::spoken_text() removes the backslashes
};

enum class EmblemKind : std::uint8_t {
    open,   // `{smile}`: a point emblem, or the opening of a span if a `{/smile}` closes it
    close,  // `{/smile}`
    pause,  // `{pause}`, `{pause 500ms}`
};

enum class HeadKind : std::uint8_t {
    name,       // a dictionary name, alias or symbol: `smile`, `:-)`
    facs_code,  // `1+2+5B`, `R12A+R14A`, `AU12`: starts with a digit, or L/R/AU and a digit
    keyword,    // `pause`
};

enum class ModifierKind : std::uint8_t {
    intensity_percent,  // `80%`
    intensity_letter,   // `C` (a FACS letter A-E)
    duration,           // `~2s`, `~500ms`
    shift,              // `+200ms`, `-0.1s`: a shift in time
    bare_duration,      // `500ms`: the length of a pause
    side,               // `L`, `R`
};

// One modifier after an emblem's head, with its value as written (validated by check_script).
struct Modifier {
    ModifierKind kind = ModifierKind::intensity_percent;
    Span span;
    double percent = 0.0;                               // intensity_percent: 80 for `80%`
    char letter = 0;                                    // intensity_letter: 'A'..'E'
    std::chrono::duration<double, std::milli> time{0};  // duration, shift (signed), bare_duration
    Side side = Side::both;                             // side: left for `L`, right for `R`
};

struct Emblem {
    EmblemKind kind = EmblemKind::open;
    HeadKind head_kind = HeadKind::name;
    Span span;                  // from `{` to `}` inclusive
    Span head_span;             // the name, symbol or code (without the `/` of a close)
    std::size_t next_word = 0;  // index in Script::words of the first word after the emblem
    // Its modifiers in written order are Script::modifiers[first_modifier, + modifier_count)
    // (Script::modifiers_of); unknown ones are left out (and reported). One shared vector, so
    // that an emblem costs no allocation of its own.
    std::uint32_t first_modifier = 0;
    std::uint32_t modifier_count = 0;
};

// One or more blank lines between text: a paragraph boundary (a longer pause; spans end here).
struct ParagraphBreak {
    Span span;  // the first blank line
    std::size_t next_word = 0;
};

struct DirectiveArgument {
    Span span;              // as written, quotes included
    std::string_view text;  // the value: without the quotes of a quoted argument
    bool quoted = false;
};

// `@voice en 160wpm`: a line of configuration. Which directives exist and what their arguments
// mean is checked by check_script, so the grammar stays open to new ones.
struct Directive {
    Span span;       // from `@` to the end of the last argument
    Span name_span;  // `voice`
    std::string_view name;
    std::vector<DirectiveArgument> arguments;
};

struct Script {
    SourceFilePtr file;  // owns the text every Span and string_view points into
    std::vector<Directive> directives;
    std::vector<Word> words;
    std::vector<Emblem> emblems;      // every `{...}` that parsed, pauses included
    std::vector<Modifier> modifiers;  // of all emblems, in order
    std::vector<ParagraphBreak> paragraph_breaks;

    std::string_view text(Span span) const { return file->text().substr(span.begin, span.size()); }
    std::string_view text(const Word& word) const { return text(word.span); }
    // The word without its leading and trailing punctuation (escapes still in it).
    std::string_view bare_text(const Word& word) const;
    std::string_view leading_punctuation(const Word& word) const;
    std::string_view trailing_punctuation(const Word& word) const;
    // What is spoken: the bare text with escape backslashes removed (`\{x\}` is `{x}`).
    std::string spoken_text(const Word& word) const;
    std::string_view head(const Emblem& emblem) const { return text(emblem.head_span); }
    std::span<const Modifier> modifiers_of(const Emblem& emblem) const {
        return std::span<const Modifier>(modifiers).subspan(emblem.first_modifier,
                                                            emblem.modifier_count);
    }
};

// `\{` -> `{`: removes each escaping backslash.
std::string unescape(std::string_view text);

enum class ItemKind : std::uint8_t { word, emblem, paragraph_break };

// A reference to one node of a Script by kind and index into its vector.
struct ItemRef {
    ItemKind kind;
    std::size_t index;
};

// Every word, emblem and paragraph break in source order.
std::vector<ItemRef> script_items(const Script& script);

// Calls visit(ItemRef) for every node in source order, without allocating. Words are the bulk,
// so the loop compares each word with the next other node only.
template <typename Visit>
void for_each_item(const Script& script, Visit&& visit) {
    std::size_t e = 0, p = 0;
    const auto emblem_begin = [&] {
        return e < script.emblems.size() ? script.emblems[e].span.begin : SIZE_MAX;
    };
    const auto break_begin = [&] {
        return p < script.paragraph_breaks.size() ? script.paragraph_breaks[p].span.begin
                                                  : SIZE_MAX;
    };
    std::size_t next_emblem = emblem_begin();
    std::size_t next_break = break_begin();
    const auto others_before = [&](std::size_t position) {
        while (next_emblem < position || next_break < position) {
            if (next_emblem < next_break) {
                visit(ItemRef{ItemKind::emblem, e++});
                next_emblem = emblem_begin();
            } else {
                visit(ItemRef{ItemKind::paragraph_break, p++});
                next_break = break_begin();
            }
        }
    };
    for (std::size_t w = 0; w < script.words.size(); ++w) {
        const std::size_t begin = script.words[w].span.begin;
        if (next_emblem < begin || next_break < begin)
            others_before(begin);
        visit(ItemRef{ItemKind::word, w});
    }
    others_before(SIZE_MAX);
}

const char* emblem_kind_name(EmblemKind kind);      // "open", "close", "pause"
const char* head_kind_name(HeadKind kind);          // "name", "facs", "keyword"
const char* modifier_kind_name(ModifierKind kind);  // "intensity", "letter", "duration", ...

}  // namespace mien
