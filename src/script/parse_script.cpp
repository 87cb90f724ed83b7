#include "script/parse_script.h"

#include <charconv>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>

// The only translation unit that sees PEGTL (each one costs seconds of compile time).
#include "grammar/mien_grammar.hpp"
#include "tao/pegtl/contrib/analyze.hpp"

namespace mien {
namespace {

namespace pegtl = tao::pegtl;
namespace g = grammar;

// A binary file would otherwise produce one error per byte.
constexpr std::size_t kMaxSyntaxErrors = 200;

// What the actions build: the Script itself plus the emblem or directive being read. The
// pending nodes are plain values that a rule's final action moves into the Script; after a
// recovered error they are simply reset by the next `{` or `@`.
struct ParseState {
    ParseState(std::string_view source, SourceFilePtr source_file, Script& into,
               std::vector<Diagnostic>& out)
        : base(source.data()),
          text(source),
          file(std::move(source_file)),
          script(into),
          diagnostics(out) {}

    const char* base = nullptr;  // first byte of the source text
    std::string_view text;
    SourceFilePtr file;
    Script& script;
    std::vector<Diagnostic>& diagnostics;
    Emblem pending_emblem;
    std::vector<Modifier> pending_modifiers;  // of pending_emblem; reused, so no allocation
    bool word_has_escape = false;             // set by an escape inside the word being read
    // Unknown modifiers of the pending emblem: reported only if the emblem closes, since in
    // `{smile there.` the real mistake is the missing `}`.
    std::vector<Span> pending_unknown;
    Directive pending_directive;
    std::size_t items_since_break = 0;  // words and emblems since the last paragraph break
    std::size_t suppressed = 0;         // errors past kMaxSyntaxErrors

    std::size_t offset(const char* p) const { return static_cast<std::size_t>(p - base); }

    void report(Span span, std::string message, std::string hint,
                std::vector<RelatedLocation> related = {}) {
        if (diagnostics.size() >= kMaxSyntaxErrors) {
            ++suppressed;
            return;
        }
        diagnostics.push_back(Diagnostic{Severity::error, std::move(message), file, span,
                                         std::move(hint), std::move(related)});
    }
};

// ---- small lexical helpers -------------------------------------------------------------------

bool is_blank_or_end(std::string_view text, std::size_t at) {
    return at >= text.size() || text[at] == ' ' || text[at] == '\t' || text[at] == '\r' ||
           text[at] == '\n';
}

// Length in bytes of the UTF-8 sequence starting at `at` (1 for a stray byte), 0 at the end.
std::size_t char_length(std::string_view text, std::size_t at) {
    if (at >= text.size())
        return 0;
    const unsigned char c = static_cast<unsigned char>(text[at]);
    std::size_t n = c < 0x80             ? 1
                    : (c & 0xE0) == 0xC0 ? 2
                    : (c & 0xF0) == 0xE0 ? 3
                    : (c & 0xF8) == 0xF0 ? 4
                                         : 1;
    if (at + n > text.size())
        return 1;
    for (std::size_t i = 1; i < n; ++i) {
        if ((static_cast<unsigned char>(text[at + i]) & 0xC0) != 0x80)
            return 1;
    }
    return n;
}

// The end of the blank-delimited token starting at `at` (stops at a blank, brace or line end).
std::size_t token_end(std::string_view text, std::size_t at) {
    while (at < text.size() && !is_blank_or_end(text, at) && text[at] != '{' && text[at] != '}') {
        ++at;
    }
    return at;
}

std::string describe_char(std::string_view text, std::size_t at) {
    if (at >= text.size())
        return "the end of the script";
    const unsigned char c = static_cast<unsigned char>(text[at]);
    if (c == '\n' || c == '\r')
        return "the end of the line";
    char buffer[32];
    if (c < 0x20 || c == 0x7F) {
        std::snprintf(buffer, sizeof buffer, "control character U+%04X", c);
        return buffer;
    }
    if (c >= 0x80 && char_length(text, at) == 1) {
        std::snprintf(buffer, sizeof buffer, "invalid UTF-8 byte 0x%02X", c);
        return buffer;
    }
    return "'" + std::string(text.substr(at, char_length(text, at))) + "'";
}

// The `{` that opened the emblem being read: emblem content cannot contain one, so it is the
// last `{` before `at`.
std::size_t emblem_start_before(std::string_view text, std::size_t at) {
    const std::size_t open = text.rfind('{', at == 0 ? 0 : at - 1);
    return open == std::string_view::npos ? at : open;
}

// The grammar's `number` (digits, optionally a point and digits) as a double. from_chars says
// out_of_range for hundreds of digits: a number too large for a double is infinite here, so the
// checker's range checks reject it with its location, and one too small (0.000...1) is 0, which
// is what it means for an intensity or a time.
double parse_number(std::string_view digits) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value,
                                              std::chars_format::fixed);
    if (error == std::errc::result_out_of_range) {
        const std::string_view whole = digits.substr(0, digits.find('.'));
        const bool large = whole.find_first_not_of('0') != std::string_view::npos;
        return large ? std::numeric_limits<double>::infinity() : 0.0;
    }
    return value;
}

// `500ms` or `1.5s` (the grammar guarantees the shape) in milliseconds.
std::chrono::duration<double, std::milli> parse_time(std::string_view text) {
    const bool milliseconds = text.size() >= 2 && text.substr(text.size() - 2) == "ms";
    const double value = parse_number(text.substr(0, text.size() - (milliseconds ? 2 : 1)));
    return std::chrono::duration<double, std::milli>(milliseconds ? value : value * 1000.0);
}

// ---- the error table: one entry per commit point (rules under `must`) --------------------------

struct SyntaxError {
    SyntaxError(Span s, std::string m, std::string h, std::vector<RelatedLocation> r = {})
        : span(s), message(std::move(m)), hint(std::move(h)), related(std::move(r)) {}
    Span span;
    std::string message;
    std::string hint;
    std::vector<RelatedLocation> related;
};

template <typename Rule>
struct syntax_error;  // no entry: a `must` without a message does not compile

template <>
struct syntax_error<g::emblem_head> {
    static SyntaxError describe(const ParseState& s, std::size_t at) {
        const std::size_t open = emblem_start_before(s.text, at);
        if (at < s.text.size() && s.text[at] == '}') {
            return {{open, at + 1},
                    "empty emblem",
                    "write a dictionary name, a symbol or a FACS code inside the braces, as in "
                    "{smile} or {1+2}; write \\{ for a literal brace"};
        }
        if (at < s.text.size() && s.text[at] == '{') {
            return {{at, at + 1},
                    "an emblem cannot start with '{'",
                    "write the name right after '{', as in {smile}; write \\{ for a literal brace"};
        }
        if (is_blank_or_end(s.text, at)) {
            return {{open, open + 1},
                    "'{' with no emblem after it",
                    "emblems end on the line they start, as in {smile}; write \\{ for a literal "
                    "brace"};
        }
        return {{at, at + char_length(s.text, at)},
                "unexpected " + describe_char(s.text, at) + " in an emblem",
                "an emblem holds a name, a symbol or a FACS code, as in {smile}"};
    }
};

template <>
struct syntax_error<g::close_target> {
    static SyntaxError describe(const ParseState& s, std::size_t at) {
        return {{at > 0 ? at - 1 : at, at + (at < s.text.size() && s.text[at] == '}' ? 1 : 0)},
                "expected the name of the span to close after '/'",
                "a span is closed with the name that opened it, right after the '/': "
                "{smile} ... {/smile}"};
    }
};

template <>
struct syntax_error<g::emblem_close> {
    static SyntaxError describe(const ParseState& s, std::size_t at) {
        const std::size_t open = emblem_start_before(s.text, at);
        std::vector<RelatedLocation> opened{{s.file, {open, open + 1}, "the emblem starts here"}};
        if (is_blank_or_end(s.text, at)) {
            return {{at, at},
                    "missing '}' at the end of the emblem",
                    "an emblem ends on the line it starts; write \\{ for a literal brace",
                    std::move(opened)};
        }
        if (s.text[at] == '{') {
            return {{at, at + 1},
                    "an emblem cannot contain '{'",
                    "close the emblem with '}' before opening the next one, as in {smile} "
                    "{nod}",
                    std::move(opened)};
        }
        return {{at, at + char_length(s.text, at)},
                "unexpected " + describe_char(s.text, at) + " in an emblem",
                "remove it, or close the emblem with '}' before it",
                std::move(opened)};
    }
};

SyntaxError missing_number(const ParseState& s, std::size_t at, char sign) {
    const std::string what = sign == '~' ? "a duration" : "a shift";
    std::string hint =
        sign == '~' ? "a duration is written ~2s or ~500ms" : "a shift is written +200ms or -0.1s";
    if (sign == '+')
        hint += "; FACS codes are written without blanks, as in {1+2}";
    const std::size_t end = std::max(token_end(s.text, at), at + (at < s.text.size() ? 1 : 0));
    return {{at > 0 ? at - 1 : at, std::min(end, s.text.size())},
            "expected a number after '" + std::string(1, sign) + "' in " + what,
            hint};
}

SyntaxError bad_unit(const ParseState& s, std::size_t at) {
    const std::size_t end = token_end(s.text, at);
    std::size_t number = at;
    while (number > 0 && (std::isdigit(static_cast<unsigned char>(s.text[number - 1])) ||
                          s.text[number - 1] == '.')) {
        --number;
    }
    const std::string written(s.text.substr(number, at - number));
    // The hint repeats the sign the time was written with: ~2 -> ~2s, +2 -> +2s.
    const std::string sign = number > 0 ? std::string(1, s.text[number - 1]) : "";
    const std::string example = sign + written;
    if (end == at) {
        return {{number, at},
                "missing time unit after " + written,
                "write " + example + "s or " + example + "ms"};
    }
    return {{at, end},
            "unknown time unit '" + std::string(s.text.substr(at, end - at)) + "'",
            "the units are s and ms, as in " + example + "s or " + example + "ms"};
}

template <>
struct syntax_error<g::duration_number> {
    static SyntaxError describe(const ParseState& s, std::size_t at) {
        return missing_number(s, at, '~');
    }
};
template <>
struct syntax_error<g::shift_number> {
    static SyntaxError describe(const ParseState& s, std::size_t at) {
        return missing_number(s, at, at > 0 ? s.text[at - 1] : '+');
    }
};
template <>
struct syntax_error<g::duration_unit> {
    static SyntaxError describe(const ParseState& s, std::size_t at) { return bad_unit(s, at); }
};
template <>
struct syntax_error<g::shift_unit> {
    static SyntaxError describe(const ParseState& s, std::size_t at) { return bad_unit(s, at); }
};

template <>
struct syntax_error<g::modifier_end> {
    static SyntaxError describe(const ParseState& s, std::size_t at) {
        const std::size_t end = std::max(token_end(s.text, at), at + 1);
        return {{at, std::min(end, s.text.size())},
                "unexpected '" + std::string(s.text.substr(at, end - at)) + "' after the time",
                "separate modifiers with blanks, as in {smile 80% ~2s +100ms}"};
    }
};

template <>
struct syntax_error<g::directive_name> {
    static SyntaxError describe(const ParseState&, std::size_t at) {
        return {{at > 0 ? at - 1 : at, at},
                "expected a directive name after '@'",
                "directives are @voice, @rate, @lexicon, @face, @audio, @timing and @idle; to "
                "begin a line of text with '@', write \\@"};
    }
};

template <>
struct syntax_error<g::quote_close> {
    static SyntaxError describe(const ParseState& s, std::size_t at) {
        const std::size_t quote = s.text.rfind('"', at == 0 ? 0 : at - 1);
        const std::size_t begin = quote == std::string_view::npos ? at : quote;
        return {{begin, at},
                "unterminated quoted argument",
                "close the quote with '\"' on the same line"};
    }
};

template <>
struct syntax_error<g::directive_end> {
    static SyntaxError describe(const ParseState& s, std::size_t at) {
        return {{at, at + std::max<std::size_t>(1, char_length(s.text, at))},
                "unexpected " + describe_char(s.text, at) + " in a directive",
                "a directive is a name and blank-separated arguments, as in @voice en 160wpm"};
    }
};

// ---- the control: failed commit points become diagnostics -------------------------------------

template <typename Rule>
struct control : pegtl::normal<Rule> {
    template <typename ParseInput, typename State>
    [[noreturn]] static void raise(const ParseInput& in, State& state) {
        SyntaxError e = syntax_error<Rule>::describe(state, state.offset(in.current()));
        state.report(e.span, std::move(e.message), std::move(e.hint), std::move(e.related));
        throw g::recoverable_error{};
    }
};

// ---- actions: each builds one node from the text its rule matched -------------------------------

template <typename Rule>
struct action : pegtl::nothing<Rule> {};

template <typename Input>
Span span_of(const Input& in, const ParseState& s) {
    const std::size_t begin = s.offset(in.begin());
    return {begin, begin + in.size()};
}

bool is_leading_ascii(char c) {
    return c == '(' || c == '[' || c == '"' || c == '\'';
}
bool is_trailing_ascii(char c) {
    switch (c) {
        case '.':
        case ',':
        case ';':
        case ':':
        case '!':
        case '?':
        case ')':
        case ']':
        case '"':
        case '\'':
        case '-':
            return true;
        default:
            return false;
    }
}

// Multi-byte punctuation that timing cares about (UTF-8).
constexpr std::string_view kTrailingUnicode[] = {"\u2026", "\u2014", "\u2013", "\u201D",
                                                 "\u2019", "\u00BB", "\u203A", "\u3002",
                                                 "\u3001", "\uFF01", "\uFF1F", "\uFF0C"};
constexpr std::string_view kLeadingUnicode[] = {"\u201C", "\u2018", "\u00AB",
                                                "\u2039", "\u00A1", "\u00BF"};

std::size_t trailing_bytes(std::string_view w) {
    std::size_t end = w.size();
    while (end > 0) {
        const char c = w[end - 1];
        if (static_cast<unsigned char>(c) < 0x80) {
            // An escaped character is text, not punctuation: `\)`.
            if (!is_trailing_ascii(c) || (end >= 2 && w[end - 2] == '\\'))
                break;
            --end;
            continue;
        }
        bool found = false;
        for (std::string_view p : kTrailingUnicode) {
            if (end >= p.size() && w.substr(end - p.size(), p.size()) == p) {
                end -= p.size();
                found = true;
                break;
            }
        }
        if (!found)
            break;
    }
    return w.size() - end;
}

std::size_t leading_bytes(std::string_view w) {
    std::size_t begin = 0;
    while (begin < w.size()) {
        const char c = w[begin];
        if (static_cast<unsigned char>(c) < 0x80) {
            if (!is_leading_ascii(c))
                break;
            ++begin;
            continue;
        }
        bool found = false;
        for (std::string_view p : kLeadingUnicode) {
            if (w.substr(begin, p.size()) == p) {
                begin += p.size();
                found = true;
                break;
            }
        }
        if (!found)
            break;
    }
    return begin;
}

template <>
struct action<g::word> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        const std::string_view w(in.begin(), in.size());
        Word word;
        word.span = span_of(in, s);
        const std::size_t trailing = trailing_bytes(w);
        const std::size_t leading = leading_bytes(w.substr(0, w.size() - trailing));
        word.leading = static_cast<std::uint16_t>(std::min<std::size_t>(leading, 0xFFFF));
        word.trailing = static_cast<std::uint16_t>(std::min<std::size_t>(trailing, 0xFFFF));
        word.has_escapes = s.word_has_escape;
        s.word_has_escape = false;
        s.script.words.push_back(word);
        ++s.items_since_break;
    }
};

template <>
struct action<g::escape> {
    template <typename Input>
    static void apply(const Input&, ParseState& s) {
        s.word_has_escape = true;
    }
};

template <>
struct action<g::blank_line> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        if (s.items_since_break == 0)
            return;  // only between text: collapse runs of blank lines
        Span span = span_of(in, s);
        // Without the line end ("\n", "\r\n" or "\r").
        while (span.end > span.begin &&
               (s.text[span.end - 1] == '\n' || s.text[span.end - 1] == '\r')) {
            --span.end;
        }
        s.script.paragraph_breaks.push_back({span, s.script.words.size()});
        s.items_since_break = 0;
    }
};

// Emblems.
template <>
struct action<g::emblem_open> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.pending_emblem.kind = EmblemKind::open;
        s.pending_emblem.head_kind = HeadKind::name;
        s.pending_emblem.span = span_of(in, s);
        s.pending_emblem.head_span = {};
        s.pending_modifiers.clear();
        s.pending_unknown.clear();
    }
};
template <>
struct action<g::close_mark> {
    template <typename Input>
    static void apply(const Input&, ParseState& s) {
        s.pending_emblem.kind = EmblemKind::close;
    }
};
template <>
struct action<g::pause_head> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.pending_emblem.kind = EmblemKind::pause;
        s.pending_emblem.head_kind = HeadKind::keyword;
        s.pending_emblem.head_span = span_of(in, s);
    }
};
template <>
struct action<g::facs_head> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.pending_emblem.head_kind = HeadKind::facs_code;
        s.pending_emblem.head_span = span_of(in, s);
    }
};
template <>
struct action<g::name_head> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.pending_emblem.head_kind = HeadKind::name;
        s.pending_emblem.head_span = span_of(in, s);
    }
};

void add_modifier(ParseState& s, Modifier modifier) {
    s.pending_modifiers.push_back(modifier);
}

template <>
struct action<g::intensity> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        Modifier m{ModifierKind::intensity_percent, span_of(in, s)};
        m.percent = parse_number(std::string_view(in.begin(), in.size() - 1));
        add_modifier(s, m);
    }
};
template <>
struct action<g::intensity_letter> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        Modifier m{ModifierKind::intensity_letter, span_of(in, s)};
        m.letter = *in.begin();
        add_modifier(s, m);
    }
};
template <>
struct action<g::side> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        Modifier m{ModifierKind::side, span_of(in, s)};
        m.side = *in.begin() == 'L' ? Side::left : Side::right;
        add_modifier(s, m);
    }
};
template <>
struct action<g::duration> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        Modifier m{ModifierKind::duration, span_of(in, s)};
        m.time = parse_time(std::string_view(in.begin() + 1, in.size() - 1));
        add_modifier(s, m);
    }
};
template <>
struct action<g::shift> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        Modifier m{ModifierKind::shift, span_of(in, s)};
        m.time = parse_time(std::string_view(in.begin() + 1, in.size() - 1));
        if (*in.begin() == '-')
            m.time = -m.time;
        add_modifier(s, m);
    }
};
template <>
struct action<g::bare_duration> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        Modifier m{ModifierKind::bare_duration, span_of(in, s)};
        m.time = parse_time(std::string_view(in.begin(), in.size()));
        add_modifier(s, m);
    }
};

bool all_digits(std::string_view t) {
    if (t.empty())
        return false;
    for (char c : t) {
        if (!std::isdigit(static_cast<unsigned char>(c)) && c != '.')
            return false;
    }
    return std::isdigit(static_cast<unsigned char>(t.front()));
}

std::string unknown_modifier_hint(std::string_view t) {
    const std::string written(t);
    if (all_digits(t))
        return "an intensity is a percentage: write " + written + "%";
    if (std::isdigit(static_cast<unsigned char>(t.front()))) {
        std::size_t n = 0;
        while (n < t.size() && (std::isdigit(static_cast<unsigned char>(t[n])) || t[n] == '.')) {
            ++n;
        }
        const std::string number(t.substr(0, n));
        return "write ~" + number + "s for a duration or +" + number +
               "s for a shift; the time units are s and ms";
    }
    if (t == "l" || t == "r") {
        return "sides are written in upper case: " + std::string(1, t == "l" ? 'L' : 'R');
    }
    if (t.size() == 1 && t[0] >= 'a' && t[0] <= 'e') {
        return "intensity letters are upper case: " +
               std::string(1, static_cast<char>(t[0] - 'a' + 'A'));
    }
    if (t.size() == 1 && t[0] >= 'F' && t[0] <= 'Z') {
        return "intensity letters go from A (trace) to E (maximum); sides are L and R";
    }
    if (t.size() > 1 && std::isalpha(static_cast<unsigned char>(t.front()))) {
        return "an emblem names one expression; write {smile} {nod} for two, or use a "
               "modifier: 80%, C, ~2s, +200ms, L or R";
    }
    return "modifiers are an intensity (80% or a letter A-E), a duration (~2s), a shift "
           "(+200ms, -0.1s) or a side (L, R)";
}

template <>
struct action<g::unknown_modifier> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.pending_unknown.push_back(span_of(in, s));
    }
};

template <>
struct action<g::emblem_body> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        for (const Span& unknown : s.pending_unknown) {
            const std::string_view t = s.text.substr(unknown.begin, unknown.size());
            s.report(unknown, "unknown modifier '" + std::string(t) + "'",
                     unknown_modifier_hint(t));
        }
        Emblem& e = s.pending_emblem;
        e.span.end = s.offset(in.end());
        e.next_word = s.script.words.size();
        e.first_modifier = static_cast<std::uint32_t>(s.script.modifiers.size());
        e.modifier_count = static_cast<std::uint32_t>(s.pending_modifiers.size());
        s.script.modifiers.insert(s.script.modifiers.end(), s.pending_modifiers.begin(),
                                  s.pending_modifiers.end());
        s.script.emblems.push_back(e);
        ++s.items_since_break;
    }
};

// Bad text.
template <>
struct action<g::stray_close> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.report(span_of(in, s), "unmatched '}'",
                 "emblems open with '{'; write \\} for a literal brace");
    }
};
template <>
struct action<g::lone_backslash> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.report(span_of(in, s), "'\\' with nothing to escape",
                 "a backslash makes the character right after it literal, as in \\{; write \\\\ "
                 "for a backslash");
    }
};
template <>
struct action<g::bad_char> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        const Span span = span_of(in, s);
        // A run of bad bytes is one problem.
        if (!s.diagnostics.empty() && s.diagnostics.back().span.end == span.begin &&
            s.diagnostics.back().message.starts_with("invalid UTF-8")) {
            const unsigned char c = static_cast<unsigned char>(*in.begin());
            if (c >= 0x80) {
                s.diagnostics.back().span.end = span.end;
                return;
            }
        }
        const std::string what = describe_char(s.text, span.begin);
        const bool invalid = what.starts_with("invalid");
        s.report(span, (invalid ? "" : "unexpected ") + what + " in the text",
                 invalid ? "mien reads scripts as UTF-8; save the file in that encoding"
                         : "remove it; only tabs, spaces and line breaks may separate words");
    }
};

// Directives.
template <>
struct action<g::directive_at> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.pending_directive.span = span_of(in, s);
        s.pending_directive.name_span = {};
        s.pending_directive.name = {};
        s.pending_directive.arguments.clear();
    }
};
template <>
struct action<g::directive_name> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        s.pending_directive.name_span = span_of(in, s);
        s.pending_directive.name = std::string_view(in.begin(), in.size());
        s.pending_directive.span.end = s.pending_directive.name_span.end;
    }
};
template <>
struct action<g::quoted_argument> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        const Span span = span_of(in, s);
        s.pending_directive.arguments.push_back(
            {span, std::string_view(in.begin() + 1, in.size() - 2), true});
        s.pending_directive.span.end = span.end;
    }
};
template <>
struct action<g::bare_argument> {
    template <typename Input>
    static void apply(const Input& in, ParseState& s) {
        const Span span = span_of(in, s);
        s.pending_directive.arguments.push_back(
            {span, std::string_view(in.begin(), in.size()), false});
        s.pending_directive.span.end = span.end;
    }
};
template <>
struct action<g::directive_body> {
    template <typename Input>
    static void apply(const Input&, ParseState& s) {
        s.script.directives.push_back(std::move(s.pending_directive));
        s.pending_directive.arguments = {};
    }
};

}  // namespace

ScriptParse parse_script(SourceFilePtr file) {
    ScriptParse result;
    result.script.file = file;
    if (!file)
        return result;
    const std::string_view text = file->text();
    // Typical prose averages six bytes a word; reserving up front keeps push_back from copying.
    result.script.words.reserve(text.size() / 6 + 16);
    result.script.emblems.reserve(text.size() / 40 + 4);
    result.script.modifiers.reserve(text.size() / 200 + 4);
    ParseState state(text, file, result.script, result.diagnostics);
    try {
        pegtl::memory_input<pegtl::tracking_mode::lazy, pegtl::eol::lf, std::string_view> in(
            text.data(), text.size(), file->path());
        if (!pegtl::parse<g::script, action, control>(in, state)) {
            state.report({0, 0}, "internal error: the script grammar did not match",
                         "please report this with the script attached");
        }
    } catch (const g::recoverable_error&) {
        state.report({0, 0}, "internal error: an unrecovered syntax error",
                     "please report this with the script attached");
    } catch (const std::exception& e) {
        state.report({0, 0}, std::string("internal error while parsing: ") + e.what(),
                     "please report this with the script attached");
    }
    // A paragraph break with nothing after it separates nothing.
    if (state.items_since_break == 0 && !result.script.paragraph_breaks.empty() &&
        result.script.paragraph_breaks.back().next_word == result.script.words.size()) {
        result.script.paragraph_breaks.pop_back();
    }
    if (state.suppressed > 0) {
        result.diagnostics.push_back(make_error(
            file, {text.size(), text.size()},
            "too many syntax errors: " + std::to_string(state.suppressed) + " more not shown",
            "is this a mien script? fix the errors above and check again"));
    }
    return result;
}

std::size_t analyze_script_grammar(bool verbose) {
    return pegtl::analyze<g::script>(verbose ? 1 : -1);
}

}  // namespace mien
