#include "suggest/suggest_emblems.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "facs/action_unit.h"
#include "facs/facs_code.h"
#include "suggest/word_key.h"

namespace mien {

std::size_t words_covered(std::chrono::milliseconds duration, int rate_wpm) {
    const double words = duration.count() / 1000.0 * rate_wpm / 60.0;
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(words)));
}

namespace {

// An expression on the face over a stretch of words: an emblem already written, or a
// suggestion taken. Words are indices into Script::words, [first, end).
struct Occupant {
    FaceRegion region = FaceRegion::upper_face;
    std::vector<int> aus;
    std::size_t first = 0;
    std::size_t end = 0;
    bool overlaps(std::size_t a, std::size_t b) const { return first < b && a < end; }
};

struct Candidate {
    SuggestionRuleKind rule = SuggestionRuleKind::question;
    std::size_t priority = 0;  // the rule's place in the rules file
    const LexiconEntry* entry = nullptr;
    std::size_t word = 0;
    std::string reason;
    SourceFilePtr rule_file;
    Span rule_span;
};

std::vector<int> au_numbers(std::span<const AuActivation> aus) {
    std::vector<int> numbers;
    for (const AuActivation& a : aus)
        numbers.push_back(a.au);
    return numbers;
}

bool any_of_in(const std::vector<int>& group, const std::vector<int>& aus) {
    return std::any_of(group.begin(), group.end(),
                       [&](int au) { return std::find(aus.begin(), aus.end(), au) != aus.end(); });
}

// True when an exclusive AU rule of the blend rules puts `a` and `b` against each other: the
// blender would let only the stronger show, so proposing both is proposing one.
bool exclusive_pair(const BlendRules& blend, const std::vector<int>& a, const std::vector<int>& b) {
    for (const AuRule& rule : blend.rules()) {
        if (rule.kind != AuRuleKind::exclusive)
            continue;
        if ((any_of_in(rule.first, a) && any_of_in(rule.second, b)) ||
            (any_of_in(rule.second, a) && any_of_in(rule.first, b)))
            return true;
    }
    return false;
}

bool ends_sentence(std::string_view trailing) {
    for (const std::string_view mark :
         {".", "!", "?", "\xE2\x80\xA6", "\xE3\x80\x82", "\xEF\xBC\x81", "\xEF\xBC\x9F"}) {
        if (trailing.find(mark) != std::string_view::npos)
            return true;
    }
    return false;
}
bool has_question_mark(std::string_view trailing) {
    return trailing.find('?') != std::string_view::npos ||
           trailing.find("\xEF\xBC\x9F") != std::string_view::npos;
}
bool has_exclamation_mark(std::string_view trailing) {
    return trailing.find('!') != std::string_view::npos ||
           trailing.find("\xEF\xBC\x81") != std::string_view::npos;
}

bool alnum(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

class Suggester {
  public:
    Suggester(const CheckedScript& checked, const Lexicon& lexicon, const SuggestionRules& rules,
              const EmotiveWords& words, const BlendRules& blend)
        : checked_(checked),
          script_(*checked.script),
          lexicon_(lexicon),
          rules_(rules),
          words_(words),
          blend_(blend) {
        rate_ =
            checked.settings.rate_wpm ? checked.settings.rate_wpm->value : rules.default_rate_wpm;
    }

    SuggestionResult run() {
        read_words();
        read_existing();
        for (std::size_t p = 0; p < rules_.rules.size(); ++p)
            propose(rules_.rules[p], p);
        std::stable_sort(
            candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
                return a.priority != b.priority ? a.priority < b.priority : a.word < b.word;
            });
        for (const Candidate& c : candidates_)
            take(c);
        std::stable_sort(result_.suggestions.begin(), result_.suggestions.end(),
                         [](const Suggestion& a, const Suggestion& b) { return a.word < b.word; });
        return std::move(result_);
    }

  private:
    // The words as the rules see them: their keys, whether they are spoken (a bare symbol is an
    // emblem, not a word), the sentence they belong to, and whether punctuation ends them.
    void read_words() {
        const std::size_t n = script_.words.size();
        keys_.resize(n);
        spoken_.assign(n, false);
        sentence_.assign(n, 0);
        for (const Beat& beat : checked_.beats) {
            if (beat.kind == BeatKind::word)
                spoken_[beat.index] = true;
        }
        std::size_t next_break = 0;
        std::size_t sentence = 0;
        for (std::size_t w = 0; w < n; ++w) {
            while (next_break < script_.paragraph_breaks.size() &&
                   script_.paragraph_breaks[next_break].next_word <= w) {
                if (script_.paragraph_breaks[next_break].next_word == w)
                    ++sentence;  // a paragraph ends a sentence that had no full stop
                ++next_break;
            }
            const Word& word = script_.words[w];
            keys_[w] = word_key(script_.bare_text(word));
            sentence_[w] = sentence;
            if (spoken_[w] && ends_sentence(script_.trailing_punctuation(word)))
                ++sentence;
        }
    }

    // The words a beat index starts at: the first spoken word at or after it.
    std::size_t word_at_beat(std::size_t beat) const {
        for (std::size_t b = beat; b < checked_.beats.size(); ++b) {
            if (checked_.beats[b].kind == BeatKind::word)
                return checked_.beats[b].index;
        }
        return script_.words.size();
    }

    void read_existing() {
        for (const ResolvedEmblem& e : checked_.emblems) {
            Occupant o;
            o.region = e.entry ? e.entry->effective_region()
                               : region_of_activations(
                                     std::vector<AuActivation>(e.aus().begin(), e.aus().end()));
            o.aus = au_numbers(e.aus());
            o.first = word_at_beat(e.anchor);
            o.end = e.shape == EmblemShape::span ? std::max(o.first + 1, word_at_beat(e.end_beat))
                                                 : o.first + words_covered(e.duration, rate_);
            existing_.push_back(std::move(o));
        }
    }

    bool is_negation_at(std::size_t w) const {
        for (const WordPattern& p : rules_.negation_exceptions) {
            if (matches_at(p, keys_, w))
                return false;
        }
        for (const WordPattern& p : rules_.negations) {
            if (matches_at(p, keys_, w))
                return true;
        }
        return false;
    }

    // A negation at most negation_window words before `w`, in its sentence, with no punctuation
    // in between: "not happy", "not at all happy", but not "No, I am happy".
    std::optional<std::size_t> negation_before(std::size_t w) const {
        std::size_t seen = 0;
        for (std::size_t j = w;
             j-- > 0 && seen < static_cast<std::size_t>(rules_.negation_window);) {
            if (!spoken_[j])
                continue;
            if (sentence_[j] != sentence_[w] ||
                !script_.trailing_punctuation(script_.words[j]).empty())
                return std::nullopt;
            if (is_negation_at(j))
                return j;
            ++seen;
        }
        return std::nullopt;
    }

    std::string quoted(std::size_t w) const {
        return "'" + std::string(script_.bare_text(script_.words[w])) + "'";
    }

    // "'Of course'": the words of a phrase starting at `w`, as written.
    std::string phrase(std::size_t w, std::size_t count) const {
        const std::size_t end = std::min(w + count, script_.words.size());
        const std::size_t begin = script_.words[w].span.begin + script_.words[w].leading;
        const Word& last = script_.words[end - 1];
        return "'" + std::string(script_.text(Span{begin, last.span.end - last.trailing})) + "'";
    }

    void add(const SuggestionRule& rule, std::size_t priority, const LexiconEntry* entry,
             std::size_t word, std::string reason, SourceFilePtr file, Span span) {
        candidates_.push_back(
            {rule.kind, priority, entry, word, std::move(reason), std::move(file), span});
    }

    void propose(const SuggestionRule& rule, std::size_t priority) {
        const std::size_t n = script_.words.size();
        switch (rule.kind) {
            case SuggestionRuleKind::question:
            case SuggestionRuleKind::exclamation:
                for (std::size_t first = 0; first < n;) {
                    std::size_t end = first;
                    while (end < n && sentence_[end] == sentence_[first])
                        ++end;
                    sentence(rule, priority, first, end);
                    first = end;
                }
                break;
            case SuggestionRuleKind::negation:
                for (std::size_t w = 0; w < n; ++w) {
                    if (spoken_[w] && is_negation_at(w))
                        add(rule, priority, rule.entry, w, quoted(w) + " is a negation",
                            rules_.file, rule.span);
                }
                break;
            case SuggestionRuleKind::affirmation:
                for (std::size_t w = 0; w < n; ++w) {
                    if (!spoken_[w])
                        continue;
                    for (const WordPattern& p : rules_.affirmations) {
                        if (!matches_at(p, keys_, w))
                            continue;
                        if (negation_before(w)) {
                            ++result_.negated;
                        } else {
                            add(rule, priority, rule.entry, w,
                                phrase(w, p.words.size()) + " is an affirmation", rules_.file,
                                p.span);
                        }
                        break;
                    }
                }
                break;
            case SuggestionRuleKind::emotive:
                for (std::size_t w = 0; w < n; ++w) {
                    if (!spoken_[w])
                        continue;
                    const EmotiveWord* found = words_.find(keys_[w]);
                    if (!found)
                        continue;
                    if (negation_before(w)) {
                        ++result_.negated;
                        continue;
                    }
                    add(rule, priority, found->entry, w,
                        quoted(w) + " is an emotive word of " + found->entry->name, words_.file,
                        found->span);
                }
                break;
            case SuggestionRuleKind::symbol:
                glued_symbols(rule, priority);
                break;
        }
    }

    // One sentence, words [first, end): a question's brows on its last stressed word (the last
    // word that is not a function word), an exclamation's flash on the first word of its last
    // clause (after the last word with punctuation).
    void sentence(const SuggestionRule& rule, std::size_t priority, std::size_t first,
                  std::size_t end) {
        std::size_t last = end;
        for (std::size_t w = end; w-- > first;) {
            if (spoken_[w]) {
                last = w;
                break;
            }
        }
        if (last == end)
            return;
        const std::string_view trailing = script_.trailing_punctuation(script_.words[last]);
        if (rule.kind == SuggestionRuleKind::exclamation) {
            if (!has_exclamation_mark(trailing))
                return;
            // The exclaimed part is the last clause: "And then we found it, right side up!"
            // flashes at "right", "Oh, how lovely!" at "how".
            std::size_t w = first;
            for (std::size_t j = first; j < last; ++j) {
                if (spoken_[j] && !script_.trailing_punctuation(script_.words[j]).empty())
                    w = j + 1;
            }
            while (!spoken_[w])
                ++w;
            add(rule, priority, rule.entry, w, quoted(w) + " begins an exclamation", rules_.file,
                rule.span);
            return;
        }
        if (!has_question_mark(trailing))
            return;
        std::size_t stressed = last;
        for (std::size_t w = last + 1; w-- > first;) {
            if (spoken_[w] && !keys_[w].empty() && !rules_.function_words.contains(keys_[w])) {
                stressed = w;
                break;
            }
        }
        add(rule, priority, rule.entry, stressed,
            quoted(stressed) + " is the last stressed word of a question", rules_.file, rule.span);
    }

    // A dictionary symbol written against a word (`great:-)`, `thanks😊`) is read as part of
    // the word, not as the symbol: propose its entry at that word. The symbol must start with a
    // character that is not a letter or digit at the word's end (so `D:` is not found in `AND:`),
    // and end with one at its start.
    void glued_symbols(const SuggestionRule& rule, std::size_t priority) {
        const std::vector<std::string> symbols = lexicon_.symbols();  // longest first
        for (std::size_t w = 0; w < script_.words.size(); ++w) {
            if (!spoken_[w])
                continue;
            const std::string_view text = script_.text(script_.words[w]);
            for (const std::string& symbol : symbols) {
                if (text.size() <= symbol.size())
                    continue;
                const bool at_end = !alnum(symbol.front()) && text.ends_with(symbol);
                const bool at_start = !alnum(symbol.back()) && text.starts_with(symbol);
                if (!at_end && !at_start)
                    continue;
                const LexiconEntry* entry = lexicon_.find_symbol(symbol);
                const std::string_view rest = at_end ? text.substr(0, text.size() - symbol.size())
                                                     : text.substr(symbol.size());
                add(rule, priority, entry, w,
                    "'" + symbol + "' against '" + std::string(rest) + "'" +
                        " is read as a word, not as the symbol of " + entry->name +
                        " (a blank before it makes it the symbol)",
                    entry->file, entry->name_span);
                break;
            }
        }
    }

    // True when `{entry}` inserted at `offset` would be taken by a `{/entry}` written after it:
    // a close pairs with the nearest open emblem of its entry before it, so the insertion would
    // steal the author's span (its opening is before `offset`), or give a stray close an
    // opening, perhaps in an earlier paragraph (an error). Safe only when every such close has
    // its own opening after `offset`.
    bool would_take_a_close(const LexiconEntry* entry, std::size_t offset) const {
        for (const Emblem& e : script_.emblems) {
            if (e.kind != EmblemKind::close || e.span.begin < offset ||
                e.head_kind != HeadKind::name || lexicon_.find(script_.head(e)) != entry)
                continue;
            const bool opened_after = std::any_of(
                checked_.emblems.begin(), checked_.emblems.end(), [&](const ResolvedEmblem& r) {
                    return r.shape == EmblemShape::span && r.close_span == e.span &&
                           r.span.begin >= offset;
                });
            if (!opened_after)
                return true;
        }
        return false;
    }

    void take(const Candidate& c) {
        const FaceRegion region = c.entry->effective_region();
        const std::size_t end = c.word + words_covered(c.entry->duration, rate_);
        const std::vector<int> aus = au_numbers(c.entry->aus);
        if (would_take_a_close(c.entry, script_.words[c.word].span.begin)) {
            ++result_.over_existing;
            return;
        }
        int on_track = 0;
        for (const Occupant& o : existing_) {
            if (!o.overlaps(c.word, end))
                continue;
            if (o.region == region) {
                ++result_.over_existing;
                return;
            }
            if (exclusive_pair(blend_, aus, o.aus)) {
                ++result_.over_stack;
                return;
            }
        }
        for (const Occupant& o : taken_) {
            if (!o.overlaps(c.word, end))
                continue;
            if (o.region == region)
                ++on_track;
            if (exclusive_pair(blend_, aus, o.aus)) {
                ++result_.over_stack;
                return;
            }
        }
        const int limit = rules_.stack_limit_of(blend_.tracks().of(Channel::expression, region));
        if (on_track >= limit) {
            ++result_.over_stack;
            return;
        }
        taken_.push_back({region, aus, c.word, end});
        const Word& word = script_.words[c.word];
        Suggestion s;
        s.rule = c.rule;
        s.entry = c.entry;
        s.emblem = "{" + c.entry->name + "}";
        s.offset = word.span.begin;
        s.word = c.word;
        s.word_span = {word.span.begin + word.leading, word.span.end - word.trailing};
        s.reason = c.reason;
        s.rule_file = c.rule_file;
        s.rule_span = c.rule_span;
        result_.suggestions.push_back(std::move(s));
    }

    const CheckedScript& checked_;
    const Script& script_;
    const Lexicon& lexicon_;
    const SuggestionRules& rules_;
    const EmotiveWords& words_;
    const BlendRules& blend_;
    int rate_ = 160;
    std::vector<std::string> keys_;
    std::vector<bool> spoken_;
    std::vector<std::size_t> sentence_;
    std::vector<Occupant> existing_;
    std::vector<Occupant> taken_;
    std::vector<Candidate> candidates_;
    SuggestionResult result_;
};

}  // namespace

SuggestionResult suggest_emblems(const CheckedScript& checked, const Lexicon& lexicon,
                                 const SuggestionRules& rules, const EmotiveWords& words,
                                 const BlendRules& blend) {
    return Suggester(checked, lexicon, rules, words, blend).run();
}

Diagnostic suggestion_note(const Suggestion& suggestion, const SourceFilePtr& script) {
    Diagnostic d;
    d.severity = Severity::note;
    d.file = script;
    d.span = suggestion.word_span.empty() ? Span{suggestion.offset, suggestion.offset}
                                          : suggestion.word_span;
    d.message = "suggest " + suggestion.emblem + ": " + suggestion.reason;
    if (suggestion.rule_file) {
        const LineColumn at = suggestion.rule_file->line_column(suggestion.rule_span.begin);
        d.hint = "from " + suggestion.rule_file->path() + ":" + std::to_string(at.line) + ":" +
                 std::to_string(at.column) + " (" +
                 std::string(suggestion_rule_name(suggestion.rule)) + " rule)";
    }
    return d;
}

}  // namespace mien
