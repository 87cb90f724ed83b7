#include "blend/blend_rules.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

BlendRulesLoad parse(std::string_view text) {
    return parse_blend_rules(make_source("test.rules", std::string(text)));
}

std::string first_error(std::string_view text) {
    const BlendRulesLoad load = parse(text);
    if (load.diagnostics.empty())
        return "(no diagnostic)";
    return format_diagnostic(load.diagnostics.front(), {false, false});
}

TEST(BlendRules, TheShippedRulesParseCleanly) {
    const BlendRulesLoad load =
        load_blend_rules(std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/blend.rules");
    EXPECT_TRUE(load.diagnostics.empty()) << format_diagnostics(load.diagnostics);
    EXPECT_FALSE(load.rules.rules().empty());
    EXPECT_FALSE(load.rules.overrides().empty());
    EXPECT_EQ(load.rules.tracks().of(Channel::speech, FaceRegion::lower_face),
              OverlapRule::replace);
    const std::vector<int> suppressors = load.rules.blink_suppressors();
    for (int au : {5, 43, 45, 46}) {
        EXPECT_NE(std::find(suppressors.begin(), suppressors.end(), au), suppressors.end()) << au;
    }
}

TEST(BlendRules, StatementsAreRead) {
    const BlendRulesLoad load = parse(
        "track expression head replace   # comment\n"
        "override expression blend idle 61 62 when 61 62 63\n"
        "override speech block expression 25\n"
        "exclusive 26 vs 27 margin 10%\n"
        "exclusive 24 vs 25\n"
        "opposite 51 vs 52\n"
        "antagonist AU12 vs AU15 reduce 50%\n"
        "implies 27 -> 25\n"
        "implies 26 -> 25 at 40%\n"
        "cap 61 62 at 80%\n"
        "order 26 1 2\n");
    ASSERT_TRUE(load.ok()) << format_diagnostics(load.diagnostics);
    const BlendRules& r = load.rules;
    EXPECT_EQ(r.tracks().of(Channel::expression, FaceRegion::head), OverlapRule::replace);
    ASSERT_EQ(r.overrides().size(), 2u);
    EXPECT_EQ(r.overrides()[0].when, (std::vector<int>{61, 62, 63}));
    EXPECT_EQ(r.overrides()[1].mode, OverrideMode::block);
    EXPECT_EQ(r.overrides()[1].when, (std::vector<int>{25}));  // defaults to the targets
    ASSERT_EQ(r.rules().size(), 7u);
    EXPECT_DOUBLE_EQ(r.rules()[0].amount, 0.1);
    EXPECT_DOUBLE_EQ(r.rules()[1].amount, 0.2);  // default margin
    EXPECT_EQ(r.rules()[3].first, (std::vector<int>{12}));
    EXPECT_DOUBLE_EQ(r.rules()[4].amount, 1.0);  // implies defaults to 100 %
    EXPECT_DOUBLE_EQ(r.rules()[5].amount, 0.4);
    ASSERT_EQ(r.treatment_order().size(), static_cast<std::size_t>(kAuCount));
    EXPECT_EQ(r.treatment_order()[0], 26);
    EXPECT_EQ(r.treatment_order()[1], 1);
    EXPECT_EQ(r.treatment_order()[3], 4);  // then the catalogue order, without repeats
}

TEST(BlendRules, DefaultOrderIsTheCatalogue) {
    const BlendRules rules;
    ASSERT_EQ(rules.treatment_order().size(), static_cast<std::size_t>(kAuCount));
    EXPECT_EQ(rules.treatment_order().front(), 1);
    EXPECT_EQ(rules.treatment_order().back(), 64);
}

TEST(BlendRules, ErrorsAreLocatedWithSuggestions) {
    EXPECT_EQ(
        first_error("exclusiv 26 vs 27\n"),
        "test.rules:1:1: error: unknown statement 'exclusiv'\n  hint: did you mean 'exclusive'?\n");
    EXPECT_EQ(
        first_error("\ntrack expresion head blend\n"),
        "test.rules:2:7: error: unknown channel 'expresion'\n  hint: did you mean 'expression'?\n");
    EXPECT_EQ(first_error("track expression hed blend\n"),
              "test.rules:1:18: error: unknown region 'hed'\n  hint: did you mean 'head'?\n");
    EXPECT_EQ(first_error("track idle eyes maxx\n"),
              "test.rules:1:17: error: unknown overlap rule 'maxx'\n  hint: did you mean 'max'?\n");
    EXPECT_EQ(first_error("exclusive 26 vs 40\n"),
              "test.rules:1:17: error: unknown action unit 40\n"
              "  hint: `mien aus` lists the action units mien knows\n");
    EXPECT_EQ(first_error("antagonist 12 vs 15\n"),
              "test.rules:1:18: error: 'antagonist' needs 'reduce P%' at the end\n");
    EXPECT_EQ(first_error("cap 12 at 120%\n"),
              "test.rules:1:11: error: percentage 120% is outside 0%..100%\n");
    EXPECT_EQ(first_error("exclusive 12 vs 12\n"),
              "test.rules:1:1: error: AU12 is on both sides\n");
    EXPECT_EQ(first_error("override idle blend idle 45\n"),
              "test.rules:1:21: error: a channel cannot override itself\n");
    EXPECT_EQ(first_error("exclusive 26 27\n"),
              "test.rules:1:14: error: 'exclusive' needs 'vs' here\n");
    EXPECT_EQ(first_error("order 1 2\norder 4\n"),
              "test.rules:2:1: error: a second 'order' statement\n"
              "  hint: list the whole treatment order in one statement\n"
              "test.rules:1:1: note: the first one is here\n");
}

// Found by tests/fuzz (blend_rules): an AU number too large for an int was converted to one,
// which is undefined behaviour; it names no AU.
TEST(BlendRules, AuNumbersBeyondAnyIntAreUnknown) {
    EXPECT_EQ(first_error("cap 61111111111111111111111111111 at 50%\n"),
              "test.rules:1:5: error: unknown action unit 61111111111111111111111111111\n"
              "  hint: `mien aus` lists the action units mien knows\n");
    EXPECT_EQ(first_error("exclusive 26 vs AU-4294967308\n"),
              "test.rules:1:17: error: unknown action unit AU-4294967308\n"
              "  hint: `mien aus` lists the action units mien knows\n");
}

TEST(BlendRules, BadStatementsAreLeftOutAndTheRestKept) {
    const BlendRulesLoad load = parse("cap 12 at 50%\ncap 99 at 50%\nopposite 51 vs 52\nfoo\n");
    EXPECT_EQ(load.diagnostics.size(), 2u);
    EXPECT_EQ(load.rules.rules().size(), 2u);
}

}  // namespace
}  // namespace mien
