#include "source/source_file.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

TEST(SourceFile, LineColumnCountsCodePointsNotBytes) {
    SourceFile file("a.mien", "first\nS\xC3\xA9verine {smile}\nlast");
    EXPECT_EQ(file.line_column(0), (LineColumn{1, 1}));
    EXPECT_EQ(file.line_column(6), (LineColumn{2, 1}));
    // "Séverine " is 10 bytes but 9 code points, so '{' is column 10.
    const std::size_t brace = std::string_view(file.text()).find('{');
    EXPECT_EQ(file.line_column(brace), (LineColumn{2, 10}));
    EXPECT_EQ(file.line(2), "S\xC3\xA9verine {smile}");
    EXPECT_EQ(file.line(3), "last");
    EXPECT_EQ(file.line(4), "");
    EXPECT_EQ(file.line_count(), 3);
}

TEST(SourceFile, OffsetPastTheEndIsClamped) {
    SourceFile file("a", "ab\n");
    EXPECT_EQ(file.line_column(99), (LineColumn{2, 1}));
}

TEST(SourceFile, CrLfLinesLoseTheirTerminator) {
    SourceFile file("a", "one\r\ntwo\r\n");
    EXPECT_EQ(file.line(1), "one");
    EXPECT_EQ(file.line(2), "two");
}

TEST(SourceFile, MissingFileGivesAReason) {
    std::string error;
    EXPECT_EQ(read_source_file("/nonexistent/mien/file", input_limits::kScript, error), nullptr);
    EXPECT_EQ(error, "No such file or directory");
}

// Old Mac files end lines with a lone CR: each is a line, as an editor shows it.
TEST(SourceFile, ALoneCrEndsALine) {
    SourceFile file("a", "one\rtwo\r\nthree\nfour\r\rsix");
    EXPECT_EQ(file.line_count(), 6);
    EXPECT_EQ(file.line(1), "one");
    EXPECT_EQ(file.line(2), "two");
    EXPECT_EQ(file.line(3), "three");
    EXPECT_EQ(file.line(4), "four");
    EXPECT_EQ(file.line(5), "");
    EXPECT_EQ(file.line(6), "six");
    EXPECT_EQ(file.line_column(4), (LineColumn{2, 1}));
    EXPECT_EQ(file.line_column(file.text().find("six") + 1), (LineColumn{6, 2}));
}

// line_column counts from checkpoints, not from the line's start: on a line of many blocks,
// with multi-byte characters across block edges, it must agree with counting from the start.
TEST(SourceFile, LineColumnOnALongLineAgreesWithCounting) {
    std::string text = "first line\n";
    for (int i = 0; i < 700; ++i)
        text += i % 3 == 0 ? "\xC3\xA9" : (i % 7 == 0 ? "\xE2\x80\xA6" : "ab");
    text += "\nlast";
    SourceFile file("a", text);
    const std::size_t second = file.line_start(2);
    for (std::size_t offset = second; offset <= file.line_start(3); ++offset) {
        const unsigned char c = static_cast<unsigned char>(text[offset]);
        if ((c & 0xC0) == 0x80)
            continue;  // inside a character
        const int expected =
            count_code_points(std::string_view(text).substr(second, offset - second)) + 1;
        const LineColumn at = file.line_column(offset);
        const int line = offset < file.line_start(3) ? 2 : 3;
        ASSERT_EQ(at, (LineColumn{line, line == 2 ? expected : 1})) << offset;
    }
}

}  // namespace
}  // namespace mien
