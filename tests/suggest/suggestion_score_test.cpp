#include "suggest/suggestion_score.h"

#include <gtest/gtest.h>

#include "suggest_fixture.h"

namespace mien {
namespace {

Suggestion at(const char* entry, std::size_t word) {
    Suggestion s;
    s.entry = test::shipped_lexicon().find(entry);
    s.word = word;
    return s;
}

AuthoredEmblem authored(const char* entry, std::size_t first, std::size_t last) {
    const LexiconEntry* e = test::shipped_lexicon().find(entry);
    return {e, e->effective_region(), first, last};
}

TEST(SuggestionScore, AuthoredEmblemsAreReadWithTheirWords) {
    const test::CheckedText c = test::check_text("{smile} a b {/smile} c {nod} d :-) e {4C} f");
    const std::vector<AuthoredEmblem> with = authored_emblems(c.checked, true);
    ASSERT_EQ(with.size(), 4u);
    EXPECT_EQ(with[0].entry->name, "smile");
    EXPECT_EQ(with[0].first_word, 0u);
    EXPECT_EQ(with[0].last_word, 1u);
    EXPECT_EQ(with[1].first_word, 3u);  // {nod} at d
    EXPECT_EQ(with[1].last_word, 3u);
    EXPECT_EQ(with[2].first_word, 5u);  // :-) at e (the symbol is word 4)
    EXPECT_EQ(with[3].entry, nullptr);  // a FACS code: its region only
    EXPECT_EQ(with[3].region, FaceRegion::upper_face);
    EXPECT_EQ(authored_emblems(c.checked, false).size(), 3u);
}

TEST(SuggestionScore, PairsOneToOneWithinTheWindow) {
    const std::vector<Suggestion> s = {at("smile", 2), at("nod", 9), at("smile", 3)};
    const std::vector<AuthoredEmblem> a = {authored("smile", 0, 1), authored("shake", 8, 8)};
    const SuggestionScore entry = score_suggestions(s, a, SuggestionMatch::same_entry, 2);
    EXPECT_EQ(entry.matched_suggestions, 1u);  // one smile for the one authored smile
    EXPECT_DOUBLE_EQ(entry.precision(), 1.0 / 3.0);
    EXPECT_DOUBLE_EQ(entry.recall(), 0.5);
    // nod and shake are both on the head.
    const SuggestionScore region = score_suggestions(s, a, SuggestionMatch::same_region, 2);
    EXPECT_EQ(region.matched_authored, 2u);
    EXPECT_DOUBLE_EQ(region.recall(), 1.0);
    // Out of the window: nothing.
    EXPECT_EQ(score_suggestions(s, a, SuggestionMatch::same_entry, 0).matched_authored, 0u);
    // Nothing to score: zeros, no division by zero.
    EXPECT_EQ(score_suggestions({}, {}, SuggestionMatch::same_entry, 2).precision(), 0.0);
}

}  // namespace
}  // namespace mien
