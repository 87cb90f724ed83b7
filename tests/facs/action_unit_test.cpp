#include "facs/action_unit.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>

#include "support/file_text.h"

namespace mien {
namespace {

TEST(AuCatalogue, IsSortedAndSlotsAreDense) {
    const auto catalogue = au_catalogue();
    ASSERT_EQ(catalogue.size(), static_cast<std::size_t>(kAuCount));
    for (std::size_t i = 0; i < catalogue.size(); ++i) {
        EXPECT_EQ(au_slot(catalogue[i].number), static_cast<int>(i));
        if (i > 0) {
            EXPECT_LT(catalogue[i - 1].number, catalogue[i].number);
        }
    }
    EXPECT_EQ(find_au(3), nullptr);
    EXPECT_EQ(find_au(40), nullptr);
    EXPECT_EQ(find_au(-1), nullptr);
    EXPECT_EQ(find_au(1000), nullptr);
}

TEST(AuCatalogue, KnownFacts) {
    EXPECT_EQ(find_au(12)->name, "lip corner puller");
    EXPECT_EQ(find_au(12)->group, SliderGroup::lower_face_linear);
    EXPECT_EQ(find_au(24)->group, SliderGroup::lower_face_orbital);
    EXPECT_TRUE(find_au(26)->is_rotation);
    EXPECT_TRUE(find_au(62)->is_rotation);
    EXPECT_FALSE(find_au(12)->is_rotation);
    EXPECT_TRUE(find_au(46)->can_be_unilateral);
    EXPECT_FALSE(find_au(45)->can_be_unilateral);
    EXPECT_EQ(find_au(54)->region, FaceRegion::head);
    EXPECT_EQ(find_au(43)->region, FaceRegion::eyes);
}

// Every "N name" in the shared FACS fact sheet is in the catalogue with the same name.
TEST(AuCatalogue, MatchesTheSharedFactSheet) {
    const std::string path = MIEN_SHARED_DIR "/data/FACS.md";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "../shared/data/FACS.md not present; skipping the cross-check";
    const std::string all = file_text(path);
    const std::string listing = all.substr(0, all.find("Unilateral actions"));
    std::regex item(R"((\d+) ([a-z][a-z ]+?)\s*(·|\.|\n))");
    std::set<int> seen;
    for (auto it = std::sregex_iterator(listing.begin(), listing.end(), item);
         it != std::sregex_iterator(); ++it) {
        const int number = std::stoi((*it)[1]);
        const std::string name = (*it)[2];
        const ActionUnit* au = find_au(number);
        ASSERT_NE(au, nullptr) << "AU" << number << " missing";
        std::string expected = name;
        if (number >= 51 && number <= 58)
            expected = "head " + name;
        if (number >= 61)
            expected = "eyes " + name;
        EXPECT_EQ(au->name, expected) << "AU" << number;
        seen.insert(number);
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(kAuCount));
}

TEST(AuCatalogue, RegionNamesRoundTrip) {
    for (FaceRegion r :
         {FaceRegion::upper_face, FaceRegion::lower_face, FaceRegion::eyes, FaceRegion::head}) {
        FaceRegion back{};
        ASSERT_TRUE(parse_region(region_name(r), back));
        EXPECT_EQ(back, r);
    }
    FaceRegion unused{};
    EXPECT_FALSE(parse_region("mouth", unused));
}

}  // namespace
}  // namespace mien
