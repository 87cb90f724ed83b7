#include "timing/number_words.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace mien {
namespace {

bool said_as(const std::string& digits, const std::string& key) {
    const std::vector<std::string> forms = spoken_number_forms(digits);
    return std::find(forms.begin(), forms.end(), key) != forms.end();
}

TEST(NumberWords, CardinalsInAmericanAndBritishEnglish) {
    EXPECT_EQ(spoken_number_forms("0").front(), "zero");
    EXPECT_EQ(spoken_number_forms("7").front(), "seven");
    EXPECT_EQ(spoken_number_forms("13").front(), "thirteen");
    EXPECT_EQ(spoken_number_forms("40").front(), "forty");
    EXPECT_EQ(spoken_number_forms("42").front(), "fortytwo");
    EXPECT_TRUE(said_as("105", "onehundredfive"));
    EXPECT_TRUE(said_as("105", "onehundredandfive"));
    EXPECT_TRUE(said_as("2005", "twothousandfive"));
    EXPECT_TRUE(said_as("2005", "twothousandandfive"));
    EXPECT_TRUE(said_as("1000000", "onemillion"));
    EXPECT_TRUE(said_as("123456789",
                        "onehundredtwentythreemillionfourhundredfiftysixthousand"
                        "sevenhundredeightynine"));
}

TEST(NumberWords, FourDigitsAreAlsoSaidAsAYear) {
    EXPECT_EQ(spoken_number_forms("1971").front(), "nineteenseventyone");
    EXPECT_TRUE(said_as("1971", "onethousandninehundredseventyone"));
    EXPECT_TRUE(said_as("1905", "nineteenohfive"));
    EXPECT_TRUE(said_as("1900", "nineteenhundred"));
    EXPECT_TRUE(said_as("2024", "twentytwentyfour"));
    // 2005 is "two thousand five", not "twenty oh five".
    EXPECT_FALSE(said_as("2005", "twentyohfive"));
}

TEST(NumberWords, CodesAreSaidDigitByDigit) {
    EXPECT_TRUE(said_as("007", "ohohseven"));
    EXPECT_TRUE(said_as("007", "zerozeroseven"));
    EXPECT_FALSE(said_as("007", "seven"));  // a leading zero: a code, not a quantity
    EXPECT_TRUE(said_as("1971", "oneninesevenone"));
    // Too long for a cardinal: digit by digit only.
    const std::vector<std::string> long_number = spoken_number_forms("12345678901");
    ASSERT_EQ(long_number.size(), 2u);
    EXPECT_EQ(long_number[0], "onetwothreefourfivesixseveneightnineohone");
}

TEST(NumberWords, OnlyDigitsAreNumbers) {
    EXPECT_TRUE(spoken_number_forms("").empty());
    EXPECT_TRUE(spoken_number_forms("3rd").empty());
    EXPECT_TRUE(spoken_number_forms("twelve").empty());
    EXPECT_TRUE(spoken_number_forms("1,000").empty());
}

}  // namespace
}  // namespace mien
