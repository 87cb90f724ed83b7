#include "facs/facs_code.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

TEST(FacsCode, SurprisePrototype) {
    const FacsCode code = parse_facs_code("1+2+5B+26");
    ASSERT_TRUE(code.ok());
    ASSERT_EQ(code.activations.size(), 4u);
    EXPECT_EQ(code.activations[0].au, 1);
    EXPECT_DOUBLE_EQ(code.activations[0].intensity, 1.0);
    EXPECT_EQ(code.activations[2].au, 5);
    EXPECT_EQ(code.activations[2].letter, 'B');
    EXPECT_DOUBLE_EQ(code.activations[2].intensity, 0.30);
    EXPECT_EQ(code.activations[2].begin, 4u);
    EXPECT_EQ(code.activations[2].end, 6u);
}

TEST(FacsCode, SidesPrefixesAndCase) {
    const FacsCode code = parse_facs_code("R12A+R14A + L7 + AU12C+au6");
    ASSERT_TRUE(code.ok());
    ASSERT_EQ(code.activations.size(), 5u);
    EXPECT_EQ(code.activations[0].side, Side::right);
    EXPECT_DOUBLE_EQ(code.activations[0].intensity, 0.15);
    EXPECT_EQ(code.activations[2].side, Side::left);
    EXPECT_EQ(code.activations[2].au, 7);
    EXPECT_EQ(code.activations[3].au, 12);
    EXPECT_DOUBLE_EQ(code.activations[3].intensity, 0.55);
    EXPECT_EQ(code.activations[4].au, 6);
}

TEST(FacsCode, PercentIntensity) {
    const FacsCode code = parse_facs_code("12@80+6@35%");
    ASSERT_TRUE(code.ok());
    EXPECT_DOUBLE_EQ(code.activations[0].intensity, 0.80);
    EXPECT_DOUBLE_EQ(code.activations[1].intensity, 0.35);
    EXPECT_FALSE(parse_facs_code("12@150").ok());
    EXPECT_FALSE(parse_facs_code("12@").ok());
}

TEST(FacsCode, ConfigurableLetterScale) {
    IntensityScale scale;
    scale.letters = {0.2, 0.4, 0.6, 0.8, 1.0};
    EXPECT_DOUBLE_EQ(parse_facs_code("4C", scale).activations[0].intensity, 0.6);
}

struct BadCode {
    const char* text;
    std::size_t begin;
    std::size_t end;
    const char* message;
};

class FacsCodeErrors : public ::testing::TestWithParam<BadCode> {};

TEST_P(FacsCodeErrors, AreLocated) {
    const BadCode& bad = GetParam();
    const FacsCode code = parse_facs_code(bad.text);
    ASSERT_FALSE(code.ok()) << bad.text;
    ASSERT_FALSE(code.issues.empty());
    EXPECT_EQ(code.issues[0].message, bad.message);
    EXPECT_EQ(code.issues[0].begin, bad.begin);
    EXPECT_EQ(code.issues[0].end, bad.end);
}

INSTANTIATE_TEST_SUITE_P(
    All, FacsCodeErrors,
    ::testing::Values(BadCode{"1+3", 2, 3, "unknown action unit 3"},
                      BadCode{"1+2+", 3, 4, "'+' with no action unit after it"},
                      BadCode{"L26", 0, 1, "AU26 (jaw drop) cannot be unilateral"},
                      BadCode{"12F", 2, 3, "unexpected 'F' after action unit 12"},
                      BadCode{"1 2", 2, 3, "expected '+' between action units"},
                      BadCode{"", 0, 0, "empty FACS code"},
                      BadCode{"+1", 0, 1, "expected an action unit number"},
                      BadCode{"99B", 0, 2, "unknown action unit 99"},
                      // Numbers after '@' are the whole run of digits and points or nothing:
                      // std::stod threw on these and read "1.2.3" as 1.2.
                      BadCode{"12@.", 3, 4, "'.' is not a number"},
                      BadCode{"12@1.2.3", 3, 8, "'1.2.3' is not a number"},
                      BadCode{"12@1..", 3, 6, "'1..' is not a number"}));

// 310 nines are more than a double holds: out of 0-100, located, not an exception.
TEST(FacsCode, HundredsOfDigitsAreOutOfRange) {
    const std::string nines(310, '9');
    const FacsCode code = parse_facs_code("12@" + nines);
    ASSERT_FALSE(code.ok());
    EXPECT_EQ(code.issues[0].message, "intensity 999999999999\u2026% is outside 0-100%");
    EXPECT_EQ(code.issues[0].begin, 2u);
    EXPECT_EQ(code.issues[0].end, 3u + nines.size());
}

// 0.000...1 with hundreds of zeros is below what a double holds: it is 0%, as written.
TEST(FacsCode, ATinyIntensityIsZero) {
    const FacsCode code = parse_facs_code("12@0." + std::string(400, '0') + "1");
    ASSERT_TRUE(code.ok());
    EXPECT_DOUBLE_EQ(code.activations[0].intensity, 0.0);
}

TEST(FacsCode, AnActionUnitOfManyDigitsIsUnknown) {
    const FacsCode code = parse_facs_code(std::string(400, '9'));
    ASSERT_FALSE(code.ok());
    EXPECT_EQ(code.issues[0].message, "unknown action unit " + std::string(400, '9'));
}

TEST(FacsCode, DuplicateIsAWarning) {
    const FacsCode code = parse_facs_code("12+12B");
    EXPECT_TRUE(code.ok());
    ASSERT_EQ(code.issues.size(), 1u);
    EXPECT_FALSE(code.issues[0].is_error);
}

TEST(FacsCode, LooksLikeCode) {
    EXPECT_TRUE(looks_like_facs_code("12"));
    EXPECT_TRUE(looks_like_facs_code("R12A"));
    EXPECT_TRUE(looks_like_facs_code("AU6"));
    EXPECT_FALSE(looks_like_facs_code("smile"));
    EXPECT_FALSE(looks_like_facs_code("Relief"));
}

TEST(FacsCode, FormatIsCanonical) {
    EXPECT_EQ(format_facs_code(parse_facs_code("au1+2+5b+26").activations), "1+2+5B+26");
    EXPECT_EQ(format_facs_code(parse_facs_code("R12A+R14A").activations), "R12A+R14A");
    EXPECT_EQ(format_facs_code(parse_facs_code("12@80").activations), "12@80");
    EXPECT_EQ(format_facs_code(parse_facs_code("12@55").activations), "12C");
}

}  // namespace
}  // namespace mien
