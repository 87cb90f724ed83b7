#include "suggest/suggestion_rules.h"

#include <gtest/gtest.h>

#include "suggest/word_key.h"
#include "suggest_fixture.h"

namespace mien {
namespace {

SuggestionRulesLoad parse(std::string_view text) {
    return parse_suggestion_rules(make_source("test.rules", std::string(text)),
                                  test::shipped_lexicon());
}

// The first diagnostic as `mien` prints it, without the excerpt.
std::string first_error(std::string_view text) {
    const SuggestionRulesLoad load = parse(text);
    if (load.diagnostics.empty())
        return "(no diagnostic)";
    return format_diagnostic(load.diagnostics.front(), {false, false});
}

TEST(SuggestionRules, TheShippedRulesParseCleanly) {
    const SuggestionRulesLoad load = load_suggestion_rules(
        std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/suggest.rules", test::shipped_lexicon());
    EXPECT_TRUE(load.diagnostics.empty()) << format_diagnostics(load.diagnostics);
    EXPECT_EQ(load.rules.rules.size(), 6u);
    ASSERT_TRUE(load.rules.find(SuggestionRuleKind::question));
    EXPECT_EQ(load.rules.find(SuggestionRuleKind::question)->entry->name, "question_brows");
    EXPECT_EQ(load.rules.find(SuggestionRuleKind::negation)->entry->name, "shake");
    EXPECT_EQ(load.rules.find(SuggestionRuleKind::affirmation)->entry->name, "nod");
    EXPECT_TRUE(load.rules.function_words.contains("the"));
}

TEST(SuggestionRules, StatementsAreRead) {
    const SuggestionRulesLoad load = parse(
        "exclamation eyebrow_flash  # first: the highest priority\n"
        "question question_brows\n"
        "negation_words not *n't no_one\n"
        "function_words the a\n"
        "negation_window 2\n"
        "stack max 3\n"
        "rate 120\n");
    ASSERT_TRUE(load.ok()) << format_diagnostics(load.diagnostics);
    ASSERT_EQ(load.rules.rules.size(), 2u);
    EXPECT_EQ(load.rules.rules[0].kind, SuggestionRuleKind::exclamation);
    ASSERT_EQ(load.rules.negations.size(), 3u);
    EXPECT_TRUE(load.rules.negations[1].suffix);
    EXPECT_EQ(load.rules.negations[2].words, (std::vector<std::string>{"no", "one"}));
    EXPECT_EQ(load.rules.negation_window, 2);
    EXPECT_EQ(load.rules.stack_limit_of(OverlapRule::max), 3);
    EXPECT_EQ(load.rules.default_rate_wpm, 120);
}

TEST(SuggestionRules, PatternsMatchWordsPhrasesAndEndings) {
    const SuggestionRulesLoad load = parse("negation_words not *n't no_one\n");
    ASSERT_TRUE(load.ok());
    const std::vector<std::string> keys = {word_key("No"), "one", word_key("Don’t"), "n't"};
    EXPECT_FALSE(matches_at(load.rules.negations[0], keys, 0));
    EXPECT_TRUE(matches_at(load.rules.negations[2], keys, 0));
    EXPECT_FALSE(matches_at(load.rules.negations[2], keys, 1));
    EXPECT_TRUE(matches_at(load.rules.negations[1], keys, 2));
    EXPECT_FALSE(matches_at(load.rules.negations[1], keys, 3));  // an ending is not a word
}

TEST(SuggestionRules, BadLinesAreLocatedWithAHint) {
    EXPECT_EQ(first_error("# rules\nquestoin question_brows\n"),
              "test.rules:2:1: error: unknown statement 'questoin'\n"
              "  hint: did you mean 'question'?\n");
    EXPECT_EQ(first_error("question question_brow\n"),
              "test.rules:1:10: error: no dictionary entry 'question_brow'\n"
              "  hint: did you mean 'question_brows'?\n");
    EXPECT_EQ(first_error("negation\n"),
              "test.rules:1:1: error: 'negation' needs the dictionary entry it suggests\n"
              "  hint: such as: negation shake\n");
    EXPECT_EQ(first_error("negation shake no\n"),
              "test.rules:1:16: error: unexpected 'no'\n"
              "  hint: a rule names one entry; its words are listed by 'negation_words'\n");
    EXPECT_EQ(first_error("negation_words not Never\n"),
              "test.rules:1:20: error: 'Never' is not a list word: upper case\n"
              "  hint: words are written in lower case; '_' joins the words of a phrase "
              "(of_course), a leading '*' makes an ending (*n't)\n");
    EXPECT_EQ(first_error("function_words of_course\n"),
              "test.rules:1:16: error: a function word is one word\n"
              "  hint: phrases and endings belong in negation_words or affirmation_words\n");
    EXPECT_EQ(first_error("negation_window 40\n"),
              "test.rules:1:17: error: '40' is not a whole number from 0 to 20\n"
              "  hint: the negation_window in words\n");
    EXPECT_EQ(first_error("stack blnd 1\n"),
              "test.rules:1:7: error: unknown overlap rule 'blnd'\n"
              "  hint: did you mean 'blend'?\n");
    EXPECT_EQ(first_error("emotive happy\n"),
              "test.rules:1:9: error: unexpected 'happy'\n"
              "  hint: the emotive words and their entries are in emotive.words\n");
    const SuggestionRulesLoad twice = parse("symbol\nnegation shake\nsymbol\n");
    ASSERT_EQ(twice.diagnostics.size(), 1u);
    EXPECT_EQ(format_diagnostic(twice.diagnostics[0], {false, false}),
              "test.rules:3:1: error: a second 'symbol' rule\n"
              "  hint: each rule is written once; its line's place is its priority\n"
              "test.rules:1:1: note: the first one is here\n");
    EXPECT_EQ(twice.rules.rules.size(), 2u);  // the good lines are kept
}

TEST(SuggestionRules, SeveralErrorsAreReportedInOneRun) {
    const SuggestionRulesLoad load =
        parse("bogus\nquestion nope\nrate x\nexclamation eyebrow_flash\n");
    EXPECT_EQ(count_severity(load.diagnostics, Severity::error), 3);
    EXPECT_EQ(load.rules.rules.size(), 1u);
}

}  // namespace
}  // namespace mien
