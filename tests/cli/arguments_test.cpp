#include "cli/arguments.h"

#include <gtest/gtest.h>

namespace mien::cli {
namespace {

constexpr OptionSpec kSpecs[] = {{"--fps", true}, {"--json", false}, {"--output", true, "-o"}};

TEST(Arguments, ParsesValuesFlagsAndPositionals) {
    std::string error;
    const std::vector<std::string> args{"a.mien", "--fps", "30", "--json", "-o", "x.csv", "b"};
    auto parsed = parse_arguments(args, kSpecs, error);
    ASSERT_TRUE(parsed) << error;
    EXPECT_EQ(parsed->positional, (std::vector<std::string>{"a.mien", "b"}));
    EXPECT_EQ(parsed->value("--fps"), "30");
    EXPECT_EQ(parsed->value("--output"), "x.csv");
    EXPECT_TRUE(parsed->has("--json"));
}

TEST(Arguments, EqualsFormAndNegativeNumbers) {
    std::string error;
    const std::vector<std::string> args{"--fps=60", "-3"};
    auto parsed = parse_arguments(args, kSpecs, error);
    ASSERT_TRUE(parsed) << error;
    EXPECT_EQ(parsed->value("--fps"), "60");
    EXPECT_EQ(parsed->positional, (std::vector<std::string>{"-3"}));
}

TEST(Arguments, RepeatedOptionsKeepEveryValue) {
    std::string error;
    const std::vector<std::string> args{"--output", "a", "-o", "b", "--output=c"};
    auto parsed = parse_arguments(args, kSpecs, error);
    ASSERT_TRUE(parsed) << error;
    EXPECT_EQ(parsed->value("--output"), "c");
    EXPECT_EQ(parsed->values_of("--output"), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_TRUE(parsed->values_of("--fps").empty());
}

TEST(Arguments, UnknownOptionSuggests) {
    std::string error;
    const std::vector<std::string> args{"--fsp", "3"};
    EXPECT_FALSE(parse_arguments(args, kSpecs, error));
    EXPECT_EQ(error, "unknown option '--fsp'; did you mean '--fps'?");
}

TEST(Arguments, MissingValue) {
    std::string error;
    const std::vector<std::string> args{"--fps"};
    EXPECT_FALSE(parse_arguments(args, kSpecs, error));
    EXPECT_EQ(error, "option '--fps' needs a value");
}

TEST(Arguments, Sizes) {
    int w = 0, h = 0;
    EXPECT_TRUE(parse_size("1280x720", 16, 8192, w, h));
    EXPECT_EQ(w, 1280);
    EXPECT_EQ(h, 720);
    EXPECT_TRUE(parse_size("64X48", 16, 8192, w, h));
    EXPECT_EQ(w, 64);
    for (const char* bad :
         {"1280", "1280x", "x720", "12a0x720", "1280x720px", "8x8", "9000x10", "-5x100", ""})
        EXPECT_FALSE(parse_size(bad, 16, 8192, w, h)) << bad;
    EXPECT_EQ(w, 64);  // untouched by a failure
}

TEST(Arguments, Times) {
    double t = -1.0;
    EXPECT_TRUE(parse_time("2.5", t));
    EXPECT_DOUBLE_EQ(t, 2.5);
    EXPECT_TRUE(parse_time("2.5s", t));
    EXPECT_DOUBLE_EQ(t, 2.5);
    EXPECT_TRUE(parse_time("2500ms", t));
    EXPECT_DOUBLE_EQ(t, 2.5);
    EXPECT_TRUE(parse_time("1:02.5", t));
    EXPECT_DOUBLE_EQ(t, 62.5);
    for (const char* bad : {"", "s", "-1", "2.5 s", "2.5min", "abc", "1:-2", "inf"})
        EXPECT_FALSE(parse_time(bad, t)) << bad;
}

TEST(Arguments, Counts) {
    int n = 0;
    EXPECT_TRUE(parse_count("30", 1, 240, n));
    EXPECT_EQ(n, 30);
    for (const char* bad : {"0", "241", "3.5", "", "30fps"})
        EXPECT_FALSE(parse_count(bad, 1, 240, n)) << bad;
}

}  // namespace
}  // namespace mien::cli
