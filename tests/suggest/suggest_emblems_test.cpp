#include "suggest/suggest_emblems.h"

#include <gtest/gtest.h>

#include <random>

#include "suggest/apply_suggestions.h"
#include "suggest_fixture.h"

namespace mien {
namespace {

using test::check_text;
using test::shipped_rules;
using test::summary;
using Strings = std::vector<std::string>;

// The shipped rules with only `kinds` on, so that each test sees one rule at work.
SuggestionRules only(std::initializer_list<SuggestionRuleKind> kinds) {
    SuggestionRules rules = shipped_rules();
    std::erase_if(rules.rules, [&](const SuggestionRule& r) {
        return std::find(kinds.begin(), kinds.end(), r.kind) == kinds.end();
    });
    return rules;
}

Strings run(std::string_view text, std::initializer_list<SuggestionRuleKind> kinds) {
    const test::CheckedText c = check_text(text);
    EXPECT_TRUE(c.checked.ok());
    return summary(c, test::suggest_text(c, only(kinds)));
}

using K = SuggestionRuleKind;

TEST(SuggestEmblems, AQuestionRaisesTheBrowsOnItsLastStressedWord) {
    EXPECT_EQ(run("Did you see the boat? It sank.", {K::question}),
              Strings{"{question_brows}@boat"});
    // The last content word, not the last word: "it" is a function word.
    EXPECT_EQ(run("Why did you do it?", {K::question}), Strings{"{question_brows}@Why"});
    // Only function words: the last of them.
    EXPECT_EQ(run("Is it?", {K::question}), Strings{"{question_brows}@it"});
    // A statement is no question; a paragraph ends a sentence without a full stop.
    EXPECT_EQ(run("It sank\n\nreally?", {K::question}), Strings{"{question_brows}@really"});
    EXPECT_TRUE(run("It sank.", {K::question}).empty());
}

TEST(SuggestEmblems, AnExclamationFlashesTheBrowsAsItBegins) {
    EXPECT_EQ(run("Well. What a day! Go home.", {K::exclamation}), Strings{"{eyebrow_flash}@What"});
    EXPECT_TRUE(run("What a day.", {K::exclamation}).empty());
    // Its last clause is what is exclaimed.
    EXPECT_EQ(run("We found it, floating, right side up!", {K::exclamation}),
              Strings{"{eyebrow_flash}@right"});
}

TEST(SuggestEmblems, ANegationShakesTheHead) {
    EXPECT_EQ(run("I do not know.", {K::negation}), Strings{"{shake}@not"});
    EXPECT_EQ(run("I don’t know. Never!", {K::negation}),
              (Strings{"{shake}@don’t", "{shake}@Never"}));
    EXPECT_TRUE(run("I know.", {K::negation}).empty());
    // An idiom that starts with a negation word negates nothing.
    EXPECT_TRUE(run("But never mind. No doubt.", {K::negation}).empty());
}

TEST(SuggestEmblems, AnAffirmationNodsUnlessItIsNegated) {
    EXPECT_EQ(run("Yes, I will.", {K::affirmation}), Strings{"{nod}@Yes"});
    EXPECT_EQ(run("Of course I will.", {K::affirmation}), Strings{"{nod}@Of"});
    const test::CheckedText c = check_text("I am not sure.");
    const SuggestionResult r = test::suggest_text(c, only({K::affirmation}));
    EXPECT_TRUE(r.suggestions.empty());
    EXPECT_EQ(r.negated, 1);
}

TEST(SuggestEmblems, AnEmotiveWordShowsItsEntryByIntensity) {
    EXPECT_EQ(run("I was glad.", {K::emotive}), Strings{"{small_joy}@glad"});
    EXPECT_EQ(run("I was happy.", {K::emotive}), Strings{"{happy}@happy"});
    EXPECT_EQ(run("I was ECSTATIC!", {K::emotive}), Strings{"{strong_joy}@ECSTATIC"});
    EXPECT_EQ(run("He was furious.", {K::emotive}), Strings{"{strong_anger}@furious"});
    EXPECT_EQ(run("We were scared.", {K::emotive}), Strings{"{fear}@scared"});
}

TEST(SuggestEmblems, ANegatedEmotiveWordIsNoExpression) {
    EXPECT_TRUE(run("I am not happy.", {K::emotive}).empty());
    EXPECT_TRUE(run("I am not at all happy.", {K::emotive}).empty());  // 3 words before
    EXPECT_TRUE(run("It isn't funny.", {K::emotive}).empty());
    // Punctuation ends the window: the "no" belongs to another clause.
    EXPECT_EQ(run("No, I am happy.", {K::emotive}), Strings{"{happy}@happy"});
    // Past the window (3 words) the negation no longer counts.
    EXPECT_EQ(run("Not that I was ever happy.", {K::emotive}), Strings{"{happy}@happy"});
    // A sentence ends it too.
    EXPECT_EQ(run("I did not. Happy now.", {K::emotive}), Strings{"{happy}@Happy"});
}

TEST(SuggestEmblems, ASymbolWrittenAgainstAWordSuggestsItsEntry) {
    EXPECT_EQ(run("That is great:-) really.", {K::symbol}), Strings{"{smile}@great"});
    EXPECT_EQ(run("Thanks😊", {K::symbol}).size(), 1u);
    // A bare symbol is an emblem already; a letter-led symbol is not looked for at a word's end.
    EXPECT_TRUE(run("That is great :-) really.", {K::symbol}).empty());
    EXPECT_TRUE(run("AND: go.", {K::symbol}).empty());
}

TEST(SuggestEmblems, NothingOverAnEmblemOfTheSameRegion) {
    const test::CheckedText c = check_text("{smile} I was so glad.");
    const SuggestionResult r = test::suggest_text(c, only({K::emotive}));
    EXPECT_TRUE(r.suggestions.empty());
    EXPECT_EQ(r.over_existing, 1);
    // Another region is free: brows over a smile.
    EXPECT_EQ(run("{smile} Were you glad?", {K::question}), Strings{"{question_brows}@glad"});
    // A span covers its words, and only them.
    EXPECT_EQ(run("{happy} I was {/happy} so very very very very glad.", {K::emotive}),
              Strings{"{small_joy}@glad"});
    EXPECT_TRUE(run("{happy} I was so glad. {/happy}", {K::emotive}).empty());
}

// Found by the fuzz target `suggest`: {happy} inserted before "happy" became the opening of a
// stray {/happy} in the next paragraph, an error. (Inside an author's span of the entry, which
// it would steal the close of, the region rule holds it back already: checked here too.)
TEST(SuggestEmblems, NoSuggestionIsTakenByAClosingWrittenAfterIt) {
    EXPECT_TRUE(run("Are you happy?\n\nIt is {/happy} so.", {K::emotive}).empty());
    const test::CheckedText c =
        check_text("{happy} It was. Happy and well, and on and on and on we go {/happy} now.");
    const SuggestionResult r = test::suggest_text(c, only({K::emotive}));
    EXPECT_TRUE(r.suggestions.empty());
    EXPECT_EQ(r.over_existing, 1);
    // A close whose own opening comes after the word is no danger.
    EXPECT_EQ(run("So happy, and on and on and on and on. {happy} Yes. {/happy}", {K::emotive}),
              Strings{"{happy}@happy"});
}

TEST(SuggestEmblems, ARegionHoldsNoMoreThanTheBlendRulesAllow) {
    // small_joy lasts 2 s, six words at 160 wpm: "happy" would share the lower face with it.
    const test::CheckedText c = check_text("I was glad and happy.");
    const SuggestionResult r = test::suggest_text(c, only({K::emotive}));
    EXPECT_EQ(summary(c, r), Strings{"{small_joy}@glad"});
    EXPECT_EQ(r.over_stack, 1);
    // A lower-face track that keeps the larger value of each AU holds two (stack max 2).
    const BlendRulesLoad max =
        parse_blend_rules(make_source("max.rules", "track expression lower_face max\n"));
    ASSERT_TRUE(max.ok());
    EXPECT_EQ(summary(c, test::suggest_text(c, only({K::emotive}), max.rules)),
              (Strings{"{small_joy}@glad", "{happy}@happy"}));
    // Further words on: both.
    EXPECT_EQ(run("I was glad, and then after a long long while happy.", {K::emotive}),
              (Strings{"{small_joy}@glad", "{happy}@happy"}));
}

TEST(SuggestEmblems, AnExclusiveAuRuleKeepsTheEarlierRulesSuggestion) {
    // Made-up rule: the brow raiser cannot go with the smile's lip corner puller.
    const BlendRulesLoad exclusive =
        parse_blend_rules(make_source("x.rules", "exclusive 1 2 vs 12 margin 20%\n"));
    ASSERT_TRUE(exclusive.ok());
    const test::CheckedText c = check_text("Were you glad?");
    // question comes before emotive in the shipped rules: the brows stay.
    const SuggestionResult r =
        test::suggest_text(c, only({K::emotive, K::question}), exclusive.rules);
    EXPECT_EQ(summary(c, r), Strings{"{question_brows}@glad"});
    EXPECT_EQ(r.over_stack, 1);
    EXPECT_EQ(summary(c, test::suggest_text(c, only({K::emotive, K::question}))),
              (Strings{"{question_brows}@glad", "{small_joy}@glad"}));
}

TEST(SuggestEmblems, ASuggestionSaysWhereAndWhy) {
    const test::CheckedText c = check_text("So \"were you glad?\"");
    const SuggestionResult r = test::suggest_text(c, only({K::emotive}));
    ASSERT_EQ(r.suggestions.size(), 1u);
    const Suggestion& s = r.suggestions[0];
    EXPECT_EQ(s.entry->name, "small_joy");
    EXPECT_EQ(s.word, 3u);
    EXPECT_EQ(s.offset, 13u);  // before the word, its punctuation included
    EXPECT_EQ(c.parse.script.text(s.word_span), "glad");
    EXPECT_NE(s.reason.find("'glad'"), std::string::npos);
    ASSERT_TRUE(s.rule_file);
    EXPECT_EQ(s.rule_file->text().substr(s.rule_span.begin, s.rule_span.size()), "glad");
    const Diagnostic note = suggestion_note(s, c.parse.script.file);
    EXPECT_EQ(note.severity, Severity::note);
    EXPECT_EQ(format_diagnostic(note, {false, true}).substr(0, 38),
              "test.mien:1:14: note: suggest {small_j");
}

TEST(SuggestEmblems, AppliedSuggestionsMakeAScriptThatChecks) {
    const std::string text =
        "# a comment stays\n@voice en 150wpm\nAre you happy? No, I am not! Of course:-) not.\n";
    const test::CheckedText c = check_text(text);
    const SuggestionResult r = test::suggest_text(c, shipped_rules());
    ASSERT_GE(r.suggestions.size(), 4u);
    const std::string applied = apply_suggestions(text, r.suggestions);
    const test::CheckedText again = check_text(applied);
    EXPECT_TRUE(again.parse.diagnostics.empty()) << format_diagnostics(again.parse.diagnostics);
    EXPECT_TRUE(again.checked.diagnostics.empty()) << format_diagnostics(again.checked.diagnostics);
    EXPECT_EQ(again.checked.emblems.size(), r.suggestions.size());
    EXPECT_EQ(applied.substr(0, 35), "# a comment stays\n@voice en 150wpm\n");
    // Suggested again, the applied script gets nothing on the regions it now holds.
    const SuggestionResult second = test::suggest_text(again, shipped_rules());
    EXPECT_TRUE(second.suggestions.empty()) << summary(again, second).front();
}

TEST(SuggestEmblems, AWordCoversItsDurationAtTheRate) {
    EXPECT_EQ(words_covered(std::chrono::milliseconds(2000), 160), 6u);
    EXPECT_EQ(words_covered(std::chrono::milliseconds(400), 160), 2u);
    EXPECT_EQ(words_covered(std::chrono::milliseconds(0), 160), 1u);
}

}  // namespace
}  // namespace mien

namespace mien {
namespace {

// Property: for any script that checks, the suggestions applied give a script that checks
// (no error, no new warning), holding one emblem more per suggestion, and suggesting again on it
// proposes nothing. Scripts are drawn from words every rule reads, emblems, spans (some stray),
// symbols and paragraph breaks, with a fixed seed.
TEST(SuggestEmblems, AppliedToAnyScriptThatChecksTheResultChecksAndIsComplete) {
    const std::vector<std::string> pieces = {"happy",
                                             "not",
                                             "glad",
                                             "never",
                                             "Yes,",
                                             "of",
                                             "course",
                                             "sad.",
                                             "furious!",
                                             "really?",
                                             "the",
                                             "boat?",
                                             "don't",
                                             "scared",
                                             "No!",
                                             "I",
                                             "am",
                                             "you",
                                             "great:-)",
                                             ":-)",
                                             "{smile}",
                                             "{/smile}",
                                             "{happy}",
                                             "{/happy}",
                                             "{nod}",
                                             "{4C}",
                                             "{pause}",
                                             "\n\n",
                                             "well,",
                                             "at",
                                             "all",
                                             "sure.",
                                             "never",
                                             "mind",
                                             "wow",
                                             "thanks😊",
                                             "{question_brows}",
                                             "{/question_brows}",
                                             "!"};
    std::mt19937 random(15);
    int checked_scripts = 0;
    for (int n = 0; n < 3000; ++n) {
        std::string text;
        const int length = 1 + static_cast<int>(random() % 24);
        for (int i = 0; i < length; ++i)
            text += pieces[random() % pieces.size()] + " ";
        const test::CheckedText c = check_text(text);
        if (has_errors(script_diagnostics(c.parse, c.checked)))
            continue;
        ++checked_scripts;
        const SuggestionResult r = test::suggest_text(c, shipped_rules());
        const std::string applied = apply_suggestions(text, r.suggestions);
        const test::CheckedText again = check_text(applied);
        const std::vector<Diagnostic> problems = script_diagnostics(again.parse, again.checked);
        ASSERT_FALSE(has_errors(problems)) << text << "\n->\n"
                                           << applied << "\n"
                                           << format_diagnostics(problems);
        ASSERT_EQ(count_severity(problems, Severity::warning),
                  count_severity(script_diagnostics(c.parse, c.checked), Severity::warning))
            << text << "\n->\n"
            << applied;
        ASSERT_EQ(again.checked.emblems.size(), c.checked.emblems.size() + r.suggestions.size())
            << text << "\n->\n"
            << applied;
        const SuggestionResult second = test::suggest_text(again, shipped_rules());
        ASSERT_TRUE(second.suggestions.empty()) << applied << "\n" << second.suggestions[0].emblem;
    }
    EXPECT_GT(checked_scripts, 1000);
}

}  // namespace
}  // namespace mien
