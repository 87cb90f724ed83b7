#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "lexicon/lexicon.h"
#include "schedule/overlap_rule.h"
#include "source/diagnostic.h"
#include "source/source_file.h"
#include "source/span.h"

namespace mien {

// The rules of the Facial Expressions Generator (the seed's text-processing part: from the
// written text and the dictionary it proposes expressions, the user decides), read from
// lexicon/rules/suggest.rules. docs/suggest.md describes every statement. Values are validated
// when read; the entries they name are pointers into the Lexicon they were read against, which
// must outlive them.

enum class SuggestionRuleKind {
    question,     // a sentence ending in '?': its entry on the last stressed word
    exclamation,  // a sentence ending in '!': its entry on the first word
    negation,     // a negation word (no, not, n't ...): its entry on that word
    affirmation,  // an affirmation (yes, of course ...) not negated: its entry on it
    emotive,      // an emotive word of emotive.words not negated: the word's entry
    symbol,       // a dictionary symbol written against a word (`great:-)`): its entry
};

std::string_view suggestion_rule_name(SuggestionRuleKind kind);  // "question", ...

struct SuggestionRule {
    SuggestionRuleKind kind = SuggestionRuleKind::question;
    const LexiconEntry* entry = nullptr;  // null for emotive and symbol, whose words decide
    Span span;                            // the statement in its file
};

// A word of a list, or a phrase of several (`of_course`), or a suffix (`*n't`: any word that
// ends so). Words are compared by word_key().
struct WordPattern {
    std::vector<std::string> words;  // one or more, in order
    bool suffix = false;             // `*n't`: words[0] is the ending
    Span span;
};

struct SuggestionRules {
    SourceFilePtr file;
    // The rules in the order they are written, which is their priority: when two suggestions
    // cannot both be taken (one region, an exclusive AU pair), the earlier rule's wins.
    std::vector<SuggestionRule> rules;
    std::vector<WordPattern> negations;
    // Phrases that begin with a negation word but negate nothing ("never mind", "no doubt"):
    // where one starts, the negation word is not one.
    std::vector<WordPattern> negation_exceptions;
    std::vector<WordPattern> affirmations;
    // Words that are not "content words": a question's brows go on its last word not in here.
    std::unordered_set<std::string> function_words;
    // An emotive word or affirmation is negated when a negation comes at most this many words
    // before it with no punctuation in between ("not happy", "not at all happy").
    int negation_window = 3;
    // How many expressions one region track may hold at once, by the track's overlap rule in the
    // blend rules (index: OverlapRule).
    std::array<int, 3> stack_limit{1, 1, 2};
    // Words per minute when a script sets no rate: how many words a point emblem lasts.
    int default_rate_wpm = 160;

    const SuggestionRule* find(SuggestionRuleKind kind) const;
    int stack_limit_of(OverlapRule rule) const { return stack_limit[static_cast<int>(rule)]; }
};

struct SuggestionRulesLoad {
    SuggestionRules rules;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !has_errors(diagnostics); }
};

// Reads a suggestion rules file against `lexicon` (the entries it names must be in it).
// Statements with errors are reported (several per run) and left out. Never throws.
SuggestionRulesLoad parse_suggestion_rules(const SourceFilePtr& file, const Lexicon& lexicon);
SuggestionRulesLoad load_suggestion_rules(const std::string& path, const Lexicon& lexicon);

// lexicon/rules/suggest.rules of the default lexicon folder.
std::string default_suggestion_rules_path();

// True when `pattern` matches the words starting at keys[at] (keys: word_key of each word).
bool matches_at(const WordPattern& pattern, const std::vector<std::string>& keys, std::size_t at);

}  // namespace mien
