#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "blend/blend_rules.h"
#include "lexicon/lexicon.h"
#include "script/check_script.h"
#include "source/diagnostic.h"
#include "suggest/emotive_words.h"
#include "suggest/suggestion_rules.h"

namespace mien {

// One proposed emblem: what to insert, where, and why. The user decides (the seed's Facial
// Expressions Generator: "rules ... just used as an intuitive support").
struct Suggestion {
    SuggestionRuleKind rule = SuggestionRuleKind::question;
    const LexiconEntry* entry = nullptr;  // what it shows (owned by the Lexicon)
    std::string emblem;                   // the text to insert: "{question_brows}"
    std::size_t offset = 0;               // byte offset in the script: the emblem goes here,
                                          // before the word (its leading punctuation included)
    std::size_t word = 0;                 // index in Script::words of the word it starts at
    Span word_span;                       // that word without its punctuation, for the caret
    std::string reason;                   // "'glad' is an emotive word of small_joy"
    SourceFilePtr rule_file;              // the rules line or word-list word that made it
    Span rule_span;
};

// What was proposed, and how many candidates were held back and why (docs/suggest.md).
struct SuggestionResult {
    std::vector<Suggestion> suggestions;  // in script order (then rule priority at one word)
    int over_existing = 0;  // an emblem already written covers the word on the same region
    int over_stack = 0;     // the region track already holds what the blend rules allow, or an
                            // exclusive AU rule would cancel one of the two
    int negated = 0;        // an emotive word or affirmation after a negation ("not happy")
};

// Proposes emblems for a checked script from its words (docs/suggest.md has every rule). The
// rules and words must have been read against the lexicon `checked` was checked against. Pure:
// the same inputs give the same suggestions.
SuggestionResult suggest_emblems(const CheckedScript& checked, const Lexicon& lexicon,
                                 const SuggestionRules& rules, const EmotiveWords& words,
                                 const BlendRules& blend);

// How many words an expression of `duration` lasts at `rate_wpm` (at least one): the stretch of
// text over which a point emblem occupies its region.
std::size_t words_covered(std::chrono::milliseconds duration, int rate_wpm);

// A suggestion as a located note on its word, as `mien suggest` prints it.
Diagnostic suggestion_note(const Suggestion& suggestion, const SourceFilePtr& script);

}  // namespace mien
