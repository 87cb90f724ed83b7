#include "edit/script_edit.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

#include "schedule/script_performance.h"

namespace mien {
namespace {

// No edit makes a point shorter than this: a block one can still see and take hold of.
constexpr Seconds kShortestPoint{0.1};

// The marker of an edit that leaves no emblem to point at (a removal).
constexpr std::size_t kNoMarker = std::numeric_limits<std::size_t>::max();

bool is_blank(char c) {
    return c == ' ' || c == '\t';
}
bool is_line_end(std::string_view text, std::size_t at) {
    return at >= text.size() || text[at] == '\n' || text[at] == '\r';
}
bool at_line_start(std::string_view text, std::size_t at) {
    return at == 0 || text[at - 1] == '\n' || text[at - 1] == '\r';
}

// The bytes to take out with `span` so that what was on either side keeps one blank between:
// the blank after it (or, at the end of a line, the one before it); a line left with nothing but
// blanks goes whole, terminator included, so that no paragraph break appears.
Span removal_of(std::string_view text, Span span) {
    std::size_t line_begin = span.begin, line_end = span.end;
    while (line_begin > 0 && is_blank(text[line_begin - 1]))
        --line_begin;
    while (!is_line_end(text, line_end) && is_blank(text[line_end]))
        ++line_end;
    if (at_line_start(text, line_begin) && is_line_end(text, line_end)) {
        // Alone on its line: the line goes, with its terminator (or the one before it, on the last
        // line without one).
        if (line_end < text.size()) {
            line_end +=
                text[line_end] == '\r' && line_end + 1 < text.size() && text[line_end + 1] == '\n'
                    ? 2
                    : 1;
        } else if (line_begin > 0) {
            --line_begin;
            if (line_begin > 0 && text[line_begin] == '\n' && text[line_begin - 1] == '\r')
                --line_begin;
        }
        return {line_begin, line_end};
    }
    const bool blank_before = span.begin > 0 && is_blank(text[span.begin - 1]);
    const bool blank_after = span.end < text.size() && is_blank(text[span.end]);
    if (blank_after && (blank_before || at_line_start(text, span.begin)))
        return {span.begin, span.end + 1};
    if (blank_before && is_line_end(text, span.end))
        return {span.begin - 1, span.end};
    return span;
}

std::string milliseconds_text(long long ms, const char* sign_for_positive) {
    return (ms >= 0 ? std::string(sign_for_positive) : std::string("-")) +
           std::to_string(std::llabs(ms)) + "ms";
}
long long rounded_ms(Seconds t) {
    return std::llround(t.count() * 1000.0);
}
std::string shift_text(long long ms) {
    return ms == 0 ? std::string() : milliseconds_text(ms, "+");
}

// What an edit does to an emblem's modifiers, by kind: keep (nullopt), take away (""), or write.
struct ModifierChanges {
    std::optional<std::string> intensity;  // `60%`; replaces a letter too
    std::optional<std::string> duration;   // `~800ms`
    std::optional<std::string> shift;      // `+200ms`
};

enum class ModifierGroup { intensity, duration, shift, other };
ModifierGroup group_of(ModifierKind kind) {
    switch (kind) {
        case ModifierKind::intensity_percent:
        case ModifierKind::intensity_letter:
            return ModifierGroup::intensity;
        case ModifierKind::duration:
            return ModifierGroup::duration;
        case ModifierKind::shift:
            return ModifierGroup::shift;
        default:
            return ModifierGroup::other;
    }
}

struct LocalEdit {
    std::size_t begin, end;  // relative to the emblem's text
    std::string text;
};

std::string with_local_edits(std::string_view text, std::vector<LocalEdit> edits) {
    std::sort(edits.begin(), edits.end(), [](const LocalEdit& a, const LocalEdit& b) {
        return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
    });
    std::string out;
    std::size_t cursor = 0;
    for (const LocalEdit& e : edits) {
        out.append(text.substr(cursor, e.begin - cursor));
        out += e.text;
        cursor = e.end;
    }
    out.append(text.substr(cursor));
    return out;
}

// The emblem's text with `changes` made to its modifiers, everything else inside its braces
// (blanks, the other modifiers, their order) as written. `emblem` is null for a bare symbol,
// which becomes `{symbol ...}` only when it gains a modifier.
std::string rewritten(const Script& script, const Emblem* emblem, Span span,
                      const ModifierChanges& changes) {
    const std::string_view text = script.text(span);
    const std::optional<std::string>* wanted[3] = {&changes.intensity, &changes.duration,
                                                   &changes.shift};
    if (!emblem) {
        std::string added;
        for (const auto* w : wanted)
            if (*w && !(*w)->empty())
                added += " " + **w;
        return added.empty() ? std::string(text) : "{" + std::string(text) + added + "}";
    }
    std::vector<LocalEdit> edits;
    bool written[3] = {false, false, false};
    std::size_t last_end = emblem->head_span.end;
    for (const Modifier& m : script.modifiers_of(*emblem)) {
        last_end = std::max(last_end, m.span.end);
        const ModifierGroup g = group_of(m.kind);
        if (g == ModifierGroup::other)
            continue;
        const auto& change = *wanted[static_cast<int>(g)];
        if (!change)
            continue;
        const std::size_t begin = m.span.begin - span.begin, end = m.span.end - span.begin;
        if (!change->empty() && !written[static_cast<int>(g)]) {
            edits.push_back({begin, end, *change});
            written[static_cast<int>(g)] = true;
        } else {
            // Taken away with the blanks before it.
            std::size_t from = begin;
            while (from > 0 && is_blank(text[from - 1]))
                --from;
            edits.push_back({from, end, ""});
        }
    }
    std::string appended;
    for (int g = 0; g < 3; ++g)
        if (*wanted[g] && !(*wanted[g])->empty() && !written[g])
            appended += " " + **wanted[g];
    if (!appended.empty())
        edits.push_back({last_end - span.begin, last_end - span.begin, appended});
    return with_local_edits(text, std::move(edits));
}

bool head_is_one_token(std::string_view head) {
    if (head.empty())
        return false;
    for (const char c : head) {
        if (is_blank(c) || c == '{' || c == '}' || c == '\\' || c == '#' || c == '\n' ||
            c == '\r' || c == '/')
            return false;
        if (static_cast<unsigned char>(c) < 0x20)
            return false;
    }
    return true;
}

}  // namespace

ScriptEditor::ScriptEditor(SourceFilePtr file, const Lexicon& lexicon, CheckOptions check,
                           Timeline timeline, ScheduleOptions schedule)
    : file_(std::move(file)),
      lexicon_(lexicon),
      check_(std::move(check)),
      timeline_(std::move(timeline)),
      schedule_(schedule),
      parse_(std::make_unique<ScriptParse>(parse_script(file_))) {
    checked_ = check_script(parse_->script, lexicon_, check_);
    for (const Diagnostic& d : script_diagnostics(*parse_, checked_))
        errors_ += d.severity == Severity::error ? 1 : 0;
    if (errors_ > 0) {
        problem_ = "the script has " + std::to_string(errors_) +
                   (errors_ == 1 ? " error" : " errors") + ": correct it in the text first";
    }
    const Script& script = parse_->script;
    std::size_t paragraph = 0;
    for (const TimedWord& word : timeline_.words) {
        while (paragraph < script.paragraph_breaks.size() &&
               script.paragraph_breaks[paragraph].span.begin < word.source.begin)
            ++paragraph;
        // The timeline's word may leave out the punctuation: edits go around the whole word.
        Span whole = word.source;
        const auto it =
            std::upper_bound(script.words.begin(), script.words.end(), word.source.begin,
                             [](std::size_t at, const Word& w) { return at < w.span.begin; });
        if (it != script.words.begin() && std::prev(it)->span.end >= word.source.end)
            whole = std::prev(it)->span;
        words_.push_back({word.start, word.end, whole, paragraph});
    }
    const std::vector<EmblemPlacement> placements = script_placements(checked_, timeline_);
    for (std::size_t i = 0; i < placements.size(); ++i) {
        const EmblemPlacement& p = placements[i];
        const ResolvedEmblem& r = checked_.emblems[i];
        EditableEmblem e;
        e.name = p.name;
        e.span = r.span;
        e.close_span = r.close_span;
        e.from_symbol = r.from_symbol;
        e.intensity = p.intensity;
        e.start = timeline_.start_of(p.first) - schedule_.anticipation + p.shift;
        const bool is_span = p.last && p.first.kind != TimelineAnchor::Kind::end &&
                             timeline_.end_of(*p.last) >= timeline_.start_of(p.first);
        if (p.first.kind == TimelineAnchor::Kind::word)
            e.first_word = p.first.index;
        if (is_span) {
            e.shape = EmblemShape::span;
            e.end = timeline_.end_of(*p.last) + p.end_shift;
            if (p.last->kind == TimelineAnchor::Kind::word)
                e.last_word = p.last->index;
        } else {
            e.shape = EmblemShape::point;
            e.end =
                e.start + (p.duration_override ? *p.duration_override
                                               : std::chrono::duration_cast<Seconds>(p.duration));
            e.last_word = e.first_word;
        }
        emblems_.push_back(std::move(e));
    }
}

std::optional<std::size_t> ScriptEditor::emblem_at(std::size_t begin) const {
    for (std::size_t i = 0; i < emblems_.size(); ++i)
        if (emblems_[i].span.begin == begin)
            return i;
    return std::nullopt;
}

const Emblem* ScriptEditor::ast_emblem(Span span) const {
    for (const Emblem& e : parse_->script.emblems)
        if (e.span == span)
            return &e;
    return nullptr;
}

Seconds ScriptEditor::word_start_time(std::size_t word) const {
    return words_[word].start - schedule_.anticipation;
}

std::size_t ScriptEditor::nearest_start(Seconds start, std::size_t from, std::size_t to) const {
    std::size_t best = from;
    for (std::size_t w = from; w <= to; ++w)
        if (std::abs((word_start_time(w) - start).count()) <
            std::abs((word_start_time(best) - start).count()))
            best = w;
    return best;
}

std::size_t ScriptEditor::nearest_end(Seconds end, std::size_t from, std::size_t to) const {
    std::size_t best = from;
    for (std::size_t w = from; w <= to; ++w)
        if (std::abs((words_[w].end - end).count()) < std::abs((words_[best].end - end).count()))
            best = w;
    return best;
}

std::pair<std::size_t, std::size_t> ScriptEditor::paragraph_words(std::size_t paragraph) const {
    std::size_t first = words_.size(), last = 0;
    for (std::size_t w = 0; w < words_.size(); ++w) {
        if (words_[w].paragraph == paragraph) {
            first = std::min(first, w);
            last = w;
        }
    }
    return {first, last};
}

EditOutcome ScriptEditor::refuse(std::string why) const {
    EditOutcome outcome;
    outcome.text = std::string(text());
    outcome.error = std::move(why);
    return outcome;
}

std::optional<std::size_t> ScriptEditor::placed_words(std::size_t emblem, std::size_t& first,
                                                      std::size_t& last) const {
    const EditableEmblem& e = emblems_[emblem];
    if (!e.first_word || !e.last_word)
        return std::nullopt;
    first = *e.first_word;
    last = *e.last_word;
    return last - first;
}

// Applies the replacements (spans of the old text, none overlapping but removals) and checks the
// result: it must parse and check with no error, and every emblem keep its shape. The edited
// emblem is the text of replacement `marker`; its times are read from the new text placed on the
// same words.
EditOutcome ScriptEditor::finish(std::vector<Replacement> replacements, int point_delta,
                                 int span_delta, std::size_t marker,
                                 std::optional<std::size_t> close_marker) const {
    const std::string_view old_text = text();
    std::vector<std::size_t> order(replacements.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const Span& x = replacements[a].span;
        const Span& y = replacements[b].span;
        return x.begin != y.begin ? x.begin < y.begin : x.end < y.end;
    });
    // In text order, with removals that share a blank (`{smile} {/smile}`: each takes the blank
    // between) made one.
    std::vector<Replacement> merged;
    std::optional<std::size_t> merged_marker, merged_close;
    for (const std::size_t i : order) {
        Replacement& r = replacements[i];
        if (!merged.empty() && r.span.begin < merged.back().span.end) {
            if (!r.text.empty() || !merged.back().text.empty() || i == marker)
                return refuse("the edit overlaps itself (an internal error)");
            merged.back().span.end = std::max(merged.back().span.end, r.span.end);
            continue;
        }
        if (i == marker)
            merged_marker = merged.size();
        if (close_marker && i == *close_marker)
            merged_close = merged.size();
        merged.push_back(std::move(r));
    }
    replacements = std::move(merged);
    std::string out;
    std::size_t cursor = 0;
    std::size_t marker_at = std::numeric_limits<std::size_t>::max();
    std::size_t close_at = std::numeric_limits<std::size_t>::max();
    for (std::size_t i = 0; i < replacements.size(); ++i) {
        const Replacement& r = replacements[i];
        out.append(old_text.substr(cursor, r.span.begin - cursor));
        if (merged_marker && i == *merged_marker)
            marker_at = out.size();
        if (merged_close && i == *merged_close)
            close_at = out.size() + (!r.text.empty() && r.text[0] == ' ' ? 1 : 0);
        out += r.text;
        cursor = r.span.end;
    }
    out.append(old_text.substr(cursor));

    // Where a word or pause of the old text (no replacement touches one) is in the new text.
    auto moved_span = [&](Span s) {
        if (s.empty() && s.begin == 0)
            return s;
        // An insertion at a word's start goes before the word; one at its end after it.
        std::ptrdiff_t begin_delta = 0, end_delta = 0;
        for (const Replacement& r : replacements) {
            const auto d = static_cast<std::ptrdiff_t>(r.text.size()) -
                           static_cast<std::ptrdiff_t>(r.span.size());
            if (r.span.end <= s.begin)
                begin_delta += d;
            if (r.span.end < s.end || (r.span.end == s.end && !r.span.empty()))
                end_delta += d;
        }
        return Span{static_cast<std::size_t>(static_cast<std::ptrdiff_t>(s.begin) + begin_delta),
                    static_cast<std::size_t>(static_cast<std::ptrdiff_t>(s.end) + end_delta)};
    };
    Timeline timeline = timeline_;
    for (TimedWord& w : timeline.words)
        w.source = moved_span(w.source);
    for (TimedPause& p : timeline.pauses)
        p.source = moved_span(p.source);

    ScriptEditor edited(make_source(file_->path(), out), lexicon_, check_, std::move(timeline),
                        schedule_);
    if (!edited.ok()) {
        // The first error, to say why.
        std::string why = "the edit would leave an error";
        for (const Diagnostic& d : script_diagnostics(*edited.parse_, edited.checked_)) {
            if (d.severity == Severity::error) {
                why += ": " + d.message;
                break;
            }
        }
        return refuse(why);
    }
    // Every emblem keeps its shape: a close tag moved past another opening of the same entry
    // would pair with that one instead.
    auto count = [](const std::vector<EditableEmblem>& emblems, EmblemShape shape) {
        return static_cast<int>(std::count_if(emblems.begin(), emblems.end(),
                                              [&](const auto& e) { return e.shape == shape; }));
    };
    if (count(edited.emblems_, EmblemShape::point) !=
            count(emblems_, EmblemShape::point) + point_delta ||
        count(edited.emblems_, EmblemShape::span) !=
            count(emblems_, EmblemShape::span) + span_delta)
        return refuse(
            "the edit would pair a span's close tag with another opening of the same "
            "expression");
    EditOutcome outcome;
    if (!merged_marker) {  // a removal: nothing left to point at
        outcome.text = std::move(out);
        return outcome;
    }
    const auto i = edited.emblem_at(marker_at);
    if (!i)
        return refuse("the edit would leave no emblem where it was made (an internal error)");
    if (close_marker && edited.emblems_[*i].close_span.begin != close_at)
        return refuse(
            "the edit would pair a span's close tag with another opening of the same "
            "expression");
    outcome.text = std::move(out);
    outcome.emblem = marker_at;
    outcome.start = edited.emblems_[*i].start;
    outcome.end = edited.emblems_[*i].end;
    return outcome;
}

std::vector<ScriptEditor::Replacement> ScriptEditor::opening_before_word(
    const EditableEmblem& e, std::size_t word, const std::string& opening) const {
    if (e.first_word && *e.first_word == word)
        return {{e.span, opening}};
    return {{Span{words_[word].source.begin, words_[word].source.begin}, opening + " "},
            {removal_of(text(), e.span), ""}};
}

EditOutcome ScriptEditor::finish_keeping_close_tag(const EditableEmblem& e,
                                                   std::vector<Replacement> replacements) const {
    replacements.push_back({e.close_span, std::string(parse_->script.text(e.close_span))});
    // Named before the vector is moved: the order in which arguments are evaluated is the
    // compiler's (g++ and clang differ), so `replacements.size()` beside `std::move(replacements)`
    // would read a moved-from vector under clang.
    const std::size_t close_marker = replacements.size() - 1;
    return finish(std::move(replacements), 0, 0, 0, close_marker);
}

EditOutcome ScriptEditor::move(std::size_t emblem, Seconds start, Snap snap) const {
    if (!ok())
        return refuse(problem_);
    if (emblem >= emblems_.size() || words_.empty())
        return refuse("no such emblem");
    const EditableEmblem& e = emblems_[emblem];
    const Script& script = parse_->script;
    const std::string_view old_text = text();
    const std::size_t to = nearest_start(start, 0, words_.size() - 1);
    const long long shift = snap == Snap::free ? rounded_ms(start - word_start_time(to)) : 0;
    const std::string opening = rewritten(script, ast_emblem(e.span), e.span,
                                          {std::nullopt, std::nullopt, shift_text(shift)});
    std::vector<Replacement> replacements = opening_before_word(e, to, opening);
    if (e.shape == EmblemShape::span) {
        std::size_t first = 0, last = 0;
        const auto length = placed_words(emblem, first, last);
        if (!length)
            return refuse("this span starts or ends at a pause: move it in the text");
        const std::size_t paragraph_end = paragraph_words(words_[to].paragraph).second;
        const std::size_t new_last = std::min(to + *length, paragraph_end);
        if (new_last != last) {
            replacements.push_back({Span{words_[new_last].source.end, words_[new_last].source.end},
                                    " " + std::string(script.text(e.close_span))});
            replacements.push_back({removal_of(old_text, e.close_span), ""});
            const std::size_t close_marker = replacements.size() - 2;
            return finish(std::move(replacements), 0, 0, 0, close_marker);
        }
        return finish_keeping_close_tag(e, std::move(replacements));
    }
    return finish(std::move(replacements), 0, 0, 0);
}

EditOutcome ScriptEditor::set_start(std::size_t emblem, Seconds start, Snap snap) const {
    if (!ok())
        return refuse(problem_);
    if (emblem >= emblems_.size() || words_.empty())
        return refuse("no such emblem");
    const EditableEmblem& e = emblems_[emblem];
    const Script& script = parse_->script;
    std::size_t from = 0, to_word = words_.size() - 1;
    if (e.shape == EmblemShape::span) {
        std::size_t first = 0, last = 0;
        if (!placed_words(emblem, first, last))
            return refuse("this span starts or ends at a pause: change it in the text");
        from = paragraph_words(words_[last].paragraph).first;
        to_word = last;
    } else {
        start = std::min(start, e.end - kShortestPoint);
        while (to_word > 0 && word_start_time(to_word) > e.end - kShortestPoint)
            --to_word;
    }
    const std::size_t to = nearest_start(start, from, to_word);
    const Seconds placed = snap == Snap::free ? start : word_start_time(to);
    const long long shift = rounded_ms(placed - word_start_time(to));
    ModifierChanges changes{std::nullopt, std::nullopt, shift_text(shift)};
    if (e.shape == EmblemShape::point) {
        const long long length = rounded_ms(e.end - placed);
        if (length < rounded_ms(kShortestPoint))
            return refuse("the start would come after the end");
        changes.duration = milliseconds_text(length, "~");
    }
    const std::string opening = rewritten(script, ast_emblem(e.span), e.span, changes);
    std::vector<Replacement> replacements = opening_before_word(e, to, opening);
    if (e.shape == EmblemShape::span)
        return finish_keeping_close_tag(e, std::move(replacements));
    return finish(std::move(replacements), 0, 0, 0);
}

EditOutcome ScriptEditor::set_end(std::size_t emblem, Seconds end, Snap snap) const {
    if (!ok())
        return refuse(problem_);
    if (emblem >= emblems_.size() || words_.empty())
        return refuse("no such emblem");
    const EditableEmblem& e = emblems_[emblem];
    const Script& script = parse_->script;
    if (e.shape == EmblemShape::point) {
        Seconds placed = std::max(end, e.start + kShortestPoint);
        if (snap == Snap::to_words) {
            std::size_t from = 0;
            while (from + 1 < words_.size() && words_[from].end < e.start + kShortestPoint)
                ++from;
            placed = std::max(words_[nearest_end(end, from, words_.size() - 1)].end,
                              e.start + kShortestPoint);
        }
        const std::string opening = rewritten(
            script, ast_emblem(e.span), e.span,
            {std::nullopt, milliseconds_text(rounded_ms(placed - e.start), "~"), std::nullopt});
        return finish({{e.span, opening}}, 0, 0, 0);
    }
    std::size_t first = 0, last = 0;
    if (!placed_words(emblem, first, last))
        return refuse("this span starts or ends at a pause: change it in the text");
    const std::size_t to = nearest_end(end, first, paragraph_words(words_[first].paragraph).second);
    const long long shift = snap == Snap::free ? rounded_ms(end - words_[to].end) : 0;
    const std::string close = rewritten(script, ast_emblem(e.close_span), e.close_span,
                                        {std::nullopt, std::nullopt, shift_text(shift)});
    std::vector<Replacement> replacements;
    replacements.push_back({e.span, std::string(script.text(e.span))});  // the marker
    if (to == last) {
        replacements.push_back({e.close_span, close});
    } else {
        replacements.push_back({Span{words_[to].source.end, words_[to].source.end}, " " + close});
        replacements.push_back({removal_of(text(), e.close_span), ""});
    }
    return finish(std::move(replacements), 0, 0, 0, 1);
}

EditOutcome ScriptEditor::set_intensity(std::size_t emblem, double percent) const {
    if (!ok())
        return refuse(problem_);
    if (emblem >= emblems_.size())
        return refuse("no such emblem");
    if (!(percent >= 0.0))
        percent = 0.0;
    const long long whole = std::clamp<long long>(std::llround(percent), 1, 1000);
    const EditableEmblem& e = emblems_[emblem];
    const std::string opening = rewritten(
        parse_->script, ast_emblem(e.span), e.span,
        {whole == 100 ? std::string() : std::to_string(whole) + "%", std::nullopt, std::nullopt});
    return finish({{e.span, opening}}, 0, 0, 0);
}

EditOutcome ScriptEditor::insert(std::string_view head, Seconds start, Snap snap) const {
    if (!ok())
        return refuse(problem_);
    if (words_.empty())
        return refuse("the script has no word to place an emblem at");
    if (!head_is_one_token(head))
        return refuse(
            "'" + std::string(head) +
            "' is not one name, symbol or FACS code (no blanks, braces, '#', '/' or '\\')");
    const std::size_t to = nearest_start(start, 0, words_.size() - 1);
    const long long shift = snap == Snap::free ? rounded_ms(start - word_start_time(to)) : 0;
    std::string emblem = "{" + std::string(head);
    if (shift != 0)
        emblem += " " + shift_text(shift);
    emblem += "}";
    return finish({{Span{words_[to].source.begin, words_[to].source.begin}, emblem + " "}}, 1, 0,
                  0);
}

EditOutcome ScriptEditor::insert_points(std::span<const PointInsertion> insertions) const {
    if (!ok())
        return refuse(problem_);
    if (insertions.empty())
        return refuse("nothing to insert");
    // One replacement an offset, its emblems in their order: finish() orders replacements by
    // place alone.
    std::vector<Replacement> replacements;
    std::size_t first_marker = 0;
    for (const PointInsertion& p : insertions) {
        if (p.offset > text().size())
            return refuse("an insertion lies past the end of the text (an internal error)");
        auto same = std::find_if(replacements.begin(), replacements.end(),
                                 [&](const Replacement& r) { return r.span.begin == p.offset; });
        if (same == replacements.end()) {
            replacements.push_back({Span{p.offset, p.offset}, p.emblem + " "});
        } else {
            same->text += p.emblem + " ";
        }
        if (&p == &insertions.front())
            first_marker = replacements.size() - 1;
    }
    return finish(std::move(replacements), static_cast<int>(insertions.size()), 0, first_marker);
}

EditOutcome ScriptEditor::remove(std::size_t emblem) const {
    if (!ok())
        return refuse(problem_);
    if (emblem >= emblems_.size())
        return refuse("no such emblem");
    const EditableEmblem& e = emblems_[emblem];
    std::vector<Replacement> replacements{{removal_of(text(), e.span), ""}};
    if (!e.close_span.empty())
        replacements.push_back({removal_of(text(), e.close_span), ""});
    const bool span = e.shape == EmblemShape::span;
    return finish(std::move(replacements), span ? 0 : -1, span ? -1 : 0, kNoMarker);
}

EditOutcome ScriptEditor::duplicate(std::size_t emblem, Seconds start, Snap snap) const {
    if (!ok())
        return refuse(problem_);
    if (emblem >= emblems_.size() || words_.empty())
        return refuse("no such emblem");
    const EditableEmblem& e = emblems_[emblem];
    const Script& script = parse_->script;
    const std::size_t to = nearest_start(start, 0, words_.size() - 1);
    const long long shift = snap == Snap::free ? rounded_ms(start - word_start_time(to)) : 0;
    const std::string opening = rewritten(script, ast_emblem(e.span), e.span,
                                          {std::nullopt, std::nullopt, shift_text(shift)});
    std::vector<Replacement> replacements{
        {Span{words_[to].source.begin, words_[to].source.begin}, opening + " "}};
    if (e.shape == EmblemShape::span) {
        std::size_t first = 0, last = 0;
        const auto length = placed_words(emblem, first, last);
        if (!length)
            return refuse("this span starts or ends at a pause: copy it in the text");
        const std::size_t new_last =
            std::min(to + *length, paragraph_words(words_[to].paragraph).second);
        replacements.push_back({Span{words_[new_last].source.end, words_[new_last].source.end},
                                " " + std::string(script.text(e.close_span))});
        return finish(std::move(replacements), 0, 1, 0, 1);
    }
    return finish(std::move(replacements), 1, 0, 0);
}

EditOutcome ScriptEditor::split(std::size_t emblem, Seconds at) const {
    if (!ok())
        return refuse(problem_);
    if (emblem >= emblems_.size())
        return refuse("no such emblem");
    const EditableEmblem& e = emblems_[emblem];
    std::size_t first = 0, last = 0;
    if (e.shape != EmblemShape::span || !placed_words(emblem, first, last) || last == first)
        return refuse("only a span over two words or more can be split");
    const Script& script = parse_->script;
    const Emblem* opening_node = ast_emblem(e.span);
    const std::string head(opening_node ? script.head(*opening_node) : script.text(e.span));
    const std::size_t cut = nearest_start(at, first + 1, last);
    const std::string second =
        rewritten(script, opening_node, e.span, {std::nullopt, std::nullopt, std::string()});
    std::vector<Replacement> replacements{
        {Span{words_[cut].source.begin, words_[cut].source.begin}, second + " "},
        {Span{words_[cut - 1].source.end, words_[cut - 1].source.end}, " {/" + head + "}"}};
    replacements.push_back({e.close_span, std::string(script.text(e.close_span))});
    return finish(std::move(replacements), 0, 1, 0, 2);
}

}  // namespace mien
