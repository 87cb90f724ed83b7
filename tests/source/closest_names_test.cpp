#include "source/closest_names.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace mien {
namespace {

TEST(EditDistance, CountsTranspositionAsOneEdit) {
    EXPECT_EQ(edit_distance("smiel", "smile"), 1);
    EXPECT_EQ(edit_distance("", "abc"), 3);
    EXPECT_EQ(edit_distance("Smile", "smile"), 0);
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
}

TEST(BoundedEditDistance, AgreesWithTheWholeCountUpToItsBound) {
    // Short words over three letters (and a capital) make many near ties and transpositions.
    std::mt19937 random(7);
    const std::string letters = "abcA";
    auto word = [&] {
        std::string w(std::uniform_int_distribution<int>(0, 9)(random), 'a');
        for (char& c : w)
            c = letters[std::uniform_int_distribution<std::size_t>(0, letters.size() - 1)(random)];
        return w;
    };
    int within = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const std::string a = word(), b = word();
        const int bound = std::uniform_int_distribution<int>(0, 5)(random);
        const int whole = edit_distance(a, b);
        ASSERT_EQ(bounded_edit_distance(a, b, bound), std::min(whole, bound + 1))
            << "'" << a << "' '" << b << "' bound " << bound;
        within += whole <= bound;
    }
    EXPECT_GT(within, 2000);  // both sides of the bound were tried
}

TEST(ClosestNames, BestFirstAndOnlyPlausible) {
    const std::vector<std::string> names{"smirk", "smile", "sad", "surprise", "slight_smile"};
    EXPECT_EQ(closest_names("smiel", names), (std::vector<std::string>{"smile"}));
    EXPECT_EQ(closest_names("suprise", names), (std::vector<std::string>{"surprise"}));
    EXPECT_TRUE(closest_names("xyzzy", names).empty());
    EXPECT_EQ(closest_names("smi", names), (std::vector<std::string>{"smirk", "smile"}));
}

TEST(DidYouMean, ListsSuggestionsNaturally) {
    EXPECT_EQ(did_you_mean({}), "");
    EXPECT_EQ(did_you_mean({"a"}), "did you mean 'a'?");
    EXPECT_EQ(did_you_mean({"a", "b", "c"}), "did you mean 'a', 'b' or 'c'?");
}

}  // namespace
}  // namespace mien
