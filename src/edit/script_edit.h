#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lexicon/lexicon.h"
#include "schedule/emblem_placement.h"
#include "schedule/scheduler.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "timing/timeline.h"

namespace mien {

// Timeline edits made on a script's TEXT (docs/manual.md, "Editing in the timeline"). An edit
// changes only the emblem it is about: its place in the text (cut, with one blank beside it, and
// written again before another word), its own modifiers (`60%`, `~800ms`, `-200ms`) and, for a
// span, its close tag (`{/smile +300ms}`), which moves with the span's last word. Comments,
// spacing, words and every other emblem stay byte for byte. Every edit is parsed and checked
// again before it is given back: one that would add an error (a span closed across a paragraph,
// a head the dictionary does not know) is refused with the reason, and the text is unchanged.
//
// Times are the scheduler's (schedule/scheduler.h), before the envelope's ramps are evened out:
//   start  where the emblem starts: a point's rise begins there, a span's apex (its rise comes
//          before it); = start of its word - anticipation + its shift modifier
//   end    a point's end (start + its duration), a span's apex end (end of its last word + the
//          close tag's shift)
// The entry's ONSET and OFFSET percentages (where a point reaches and leaves its apex) are the
// dictionary's and have no modifier in the language, so an edit moves them with the start and
// end and cannot set them apart.

// Whether a time given to an edit is taken as it is (written as a shift from the nearest word)
// or moved to the nearest word start (a start) or word end (an end).
enum class Snap : bool { free, to_words };

// A spoken word of the timeline, as an edit sees it.
struct EditableWord {
    Seconds start{0};
    Seconds end{0};
    Span source;                // the word in the text, punctuation included
    std::size_t paragraph = 0;  // spans stay inside one paragraph
};

// An emblem the timeline shows as a block, with the times above.
struct EditableEmblem {
    std::string name;  // the entry's name or the FACS code, as the performance names it
    EmblemShape shape = EmblemShape::point;
    Span span;        // the `{...}` (a span's opening) or the bare symbol
    Span close_span;  // spans: the `{/...}`
    bool from_symbol = false;
    Seconds start{0};
    Seconds end{0};
    double intensity = 1.0;  // 0.6 for `60%`
    // Timeline words it is anchored to (a span: its first and last enclosed word); none when it
    // starts at a pause or the end.
    std::optional<std::size_t> first_word;
    std::optional<std::size_t> last_word;
};

// What an edit gives back: the whole new text, or why nothing was changed. `emblem` is where the
// edited (or inserted) emblem now begins in `text`, and start/end its times as placed there.
struct EditOutcome {
    std::string text;
    std::string error;
    std::size_t emblem = 0;
    Seconds start{0};
    Seconds end{0};
    bool ok() const { return error.empty(); }
};

// A point emblem written out (`{question_brows}`) and the byte before which it goes, with a
// blank after it: where a suggestion places one (src/suggest).
struct PointInsertion {
    std::size_t offset = 0;
    std::string emblem;
};

// One script's text, parsed and checked, with the times its words are said (the Timeline of its
// performance). Each edit returns a new text and leaves this as it was: make a new ScriptEditor
// from the new text and its new performance to edit again.
class ScriptEditor {
  public:
    ScriptEditor(SourceFilePtr file, const Lexicon& lexicon, CheckOptions check, Timeline timeline,
                 ScheduleOptions schedule = {});
    ScriptEditor(const ScriptEditor&) = delete;
    ScriptEditor& operator=(const ScriptEditor&) = delete;

    // False when the text has errors: it cannot be edited then (`problem()` says why).
    bool ok() const { return problem_.empty(); }
    const std::string& problem() const { return problem_; }
    std::string_view text() const { return file_->text(); }
    const std::vector<EditableWord>& words() const { return words_; }
    // Every emblem but pauses, in text order.
    const std::vector<EditableEmblem>& emblems() const { return emblems_; }
    // The text as the pipeline checked it (what suggestions are made from).
    const CheckedScript& checked() const { return checked_; }
    // The emblem whose text begins at byte `begin` (an instance's `source.begin`).
    std::optional<std::size_t> emblem_at(std::size_t begin) const;

    // Moves the emblem so that it starts at `start`: to the word whose start is nearest (the
    // shift modifier then says the rest, or is taken away with Snap::to_words). A span keeps
    // its number of words (fewer at a paragraph's end) and its close tag's shift.
    EditOutcome move(std::size_t emblem, Seconds start, Snap snap) const;
    // The start alone, the end staying where it is: a point's duration (`~`) changes with it; a
    // span's opening moves to another of its words or before them.
    EditOutcome set_start(std::size_t emblem, Seconds start, Snap snap) const;
    // The end alone: a point's duration (`~`), a span's close tag (to the word whose end is
    // nearest, in its paragraph, and its shift).
    EditOutcome set_end(std::size_t emblem, Seconds end, Snap snap) const;
    // `60%`, rounded to a whole percent (a letter A-E is replaced); 100 % takes it away.
    EditOutcome set_intensity(std::size_t emblem, double percent) const;
    // A new point emblem `{head}` (a dictionary name, alias or symbol, or a FACS code) that
    // starts at `start`.
    EditOutcome insert(std::string_view head, Seconds start, Snap snap) const;
    // Point emblems as written, in one edit; several at one offset go in their order. The
    // outcome's emblem is the first one's.
    EditOutcome insert_points(std::span<const PointInsertion> insertions) const;
    EditOutcome remove(std::size_t emblem) const;
    // A copy that starts at `start` (a span: over as many words).
    EditOutcome duplicate(std::size_t emblem, Seconds start, Snap snap) const;
    // A span cut in two before the enclosed word whose start is nearest `at`: `{smile 60%} a b
    // {/smile} {smile 60%} c d {/smile}`; the first keeps the shift, the second the close tag.
    EditOutcome split(std::size_t emblem, Seconds at) const;

  private:
    struct Replacement {
        Span span;
        std::string text;
    };
    // Applies and checks an edit that adds `point_delta` points and `span_delta` spans; the
    // edited emblem is replacement `marker`'s text, and its close tag `close_marker`'s.
    EditOutcome finish(std::vector<Replacement> replacements, int point_delta, int span_delta,
                       std::size_t marker,
                       std::optional<std::size_t> close_marker = std::nullopt) const;
    // The emblem's opening `opening` before word `word`: rewritten in place when it stays before
    // the same word, else inserted there and removed from where it was.
    std::vector<Replacement> opening_before_word(const EditableEmblem& e, std::size_t word,
                                                 const std::string& opening) const;
    // finish() for a span whose close tag stays where it is (its text is the close marker).
    EditOutcome finish_keeping_close_tag(const EditableEmblem& e,
                                         std::vector<Replacement> replacements) const;
    EditOutcome refuse(std::string why) const;
    // The word whose (start - anticipation) is nearest `start`, among words [from, to].
    std::size_t nearest_start(Seconds start, std::size_t from, std::size_t to) const;
    std::size_t nearest_end(Seconds end, std::size_t from, std::size_t to) const;
    std::pair<std::size_t, std::size_t> paragraph_words(std::size_t paragraph) const;
    Seconds word_start_time(std::size_t word) const;  // the start of an emblem on it
    const Emblem* ast_emblem(Span span) const;
    std::optional<std::size_t> placed_words(std::size_t emblem, std::size_t& first,
                                            std::size_t& last) const;

    SourceFilePtr file_;
    const Lexicon& lexicon_;
    CheckOptions check_;
    Timeline timeline_;
    ScheduleOptions schedule_;
    std::unique_ptr<ScriptParse> parse_;  // checked_ points into it
    CheckedScript checked_;
    std::size_t errors_ = 0;
    std::string problem_;
    std::vector<EditableWord> words_;
    std::vector<EditableEmblem> emblems_;
    std::vector<std::size_t> resolved_;  // index in checked_.emblems of each of emblems_
};

}  // namespace mien
