#include "source/json_string.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

TEST(JsonString, DecodesEscapesAndSurrogatePairsToTheClosingQuote) {
    std::string out;
    const std::string_view body = R"(a\"b\\\/\t\u00e9\ud83d\ude00" tail)";
    const JsonStringRead read = read_json_string(body, out);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(out, "a\"b\\/\t\xC3\xA9\xF0\x9F\x98\x80");
    EXPECT_EQ(body.substr(read.close), "\" tail");
}

TEST(JsonString, MistakesAreLocatedInTheBody) {
    std::string out;
    JsonStringRead read = read_json_string("ab\\qc\"", out);
    EXPECT_FALSE(read.ok);
    EXPECT_EQ(read.error, "an unknown escape in a string");
    EXPECT_EQ(read.error_span.begin, 2u);
    read = read_json_string("x\\u12G4\"", out);
    EXPECT_EQ(read.error, "\\u wants four hexadecimal digits");
    EXPECT_EQ(read.error_span.begin, 3u);
    read = read_json_string("a\tb\"", out);
    EXPECT_EQ(read.error, "a control character inside a string");
    EXPECT_EQ(read.error_span.begin, 1u);
    read = read_json_string("never closed \\", out);
    EXPECT_TRUE(read.unclosed);
    // A lone high surrogate is kept as it is, the escape after it read on its own.
    out.clear();
    read = read_json_string(R"(\ud83d\u0041")", out);
    ASSERT_TRUE(read.ok);
    EXPECT_EQ(out.back(), 'A');
}

}  // namespace
}  // namespace mien
