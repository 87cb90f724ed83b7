#include "speech/text_grid.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace mien {
namespace {

const std::string kShared = MIEN_SHARED_DIR "/data/textgrid/";

bool shared_present() {
    return std::filesystem::exists(kShared);
}

TEST(TextGrid, LongFormatWithWordAndPhoneTiers) {
    if (!shared_present())
        GTEST_SKIP() << "../shared/data/textgrid absent";
    const TextGridRead read = read_text_grid(kShared + "mfa_tests_mfa_michael.TextGrid");
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics);
    EXPECT_DOUBLE_EQ(read.grid.end.count(), 1.358685);
    ASSERT_NE(read.grid.word_tier(), nullptr);
    const AlignmentTier& words = *read.grid.word_tier();
    ASSERT_EQ(words.intervals.size(), 3u);
    EXPECT_EQ(words.intervals[0].text, "montreal");
    EXPECT_DOUBLE_EQ(words.intervals[1].start.count(), 0.55);
    EXPECT_DOUBLE_EQ(words.intervals[1].end.count(), 0.91);
    ASSERT_NE(read.grid.phone_tier(), nullptr);
    EXPECT_EQ(read.grid.phone_tier()->intervals.size(), 18u);
    EXPECT_EQ(read.grid.phone_tier()->intervals[1].text, "\xC9\x91");  // ɑ, UTF-8
}

TEST(TextGrid, ShortFormat) {
    if (!shared_present())
        GTEST_SKIP() << "../shared/data/textgrid absent";
    const TextGridRead read = read_text_grid(kShared + "mfa_tests_61-70968-0000.TextGrid");
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics);
    ASSERT_EQ(read.grid.tiers.size(), 1u);
    EXPECT_EQ(read.grid.tiers[0].name, "61");
    ASSERT_EQ(read.grid.tiers[0].intervals.size(), 1u);
    EXPECT_EQ(read.grid.tiers[0].intervals[0].text.substr(0, 9), "HE BEGAN ");
    EXPECT_DOUBLE_EQ(read.grid.tiers[0].intervals[0].end.count(), 4.905);
}

// Every shared TextGrid loads, and within each tier intervals are ordered and contiguous as
// Praat requires of interval tiers.
TEST(TextGrid, EverySharedFileLoadsWithOrderedIntervals) {
    if (!shared_present())
        GTEST_SKIP() << "../shared/data/textgrid absent";
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kShared)) {
        if (entry.path().extension() != ".TextGrid")
            continue;
        ++files;
        const TextGridRead read = read_text_grid(entry.path().string());
        ASSERT_TRUE(read.ok()) << entry.path() << "\n" << format_diagnostics(read.diagnostics);
        ASSERT_FALSE(read.grid.tiers.empty()) << entry.path();
        for (const AlignmentTier& tier : read.grid.tiers) {
            ASSERT_FALSE(tier.intervals.empty());
            for (std::size_t i = 1; i < tier.intervals.size(); ++i) {
                EXPECT_NEAR(tier.intervals[i].start.count(), tier.intervals[i - 1].end.count(),
                            1e-9)
                    << entry.path() << " tier " << tier.name << " interval " << i;
            }
            EXPECT_LE(tier.intervals.back().end.count(), read.grid.end.count() + 1e-9);
        }
    }
    EXPECT_EQ(files, 6);
}

TEST(TextGrid, LongAndShortFormatsReadTheSame) {
    const std::string long_form =
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = 1.5\n"
        "tiers? <exists>\nsize = 1\nitem []:\n    item [1]:\n        class = \"IntervalTier\"\n"
        "        name = \"words\"\n        xmin = 0\n        xmax = 1.5\n"
        "        intervals: size = 2\n        intervals [1]:\n            xmin = 0\n"
        "            xmax = 0.5\n            text = \"say \"\"hi\"\"\"\n        intervals [2]:\n"
        "            xmin = 0.5\n            xmax = 1.5\n            text = \"\"\n";
    const std::string short_form =
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1.5\n<exists>\n1\n"
        "\"IntervalTier\"\n\"words\"\n0\n1.5\n2\n0\n0.5\n\"say \"\"hi\"\"\"\n0.5\n1.5\n\"\"\n";
    const TextGridRead a = parse_text_grid(make_source("long", long_form));
    const TextGridRead b = parse_text_grid(make_source("short", short_form));
    ASSERT_TRUE(a.ok()) << format_diagnostics(a.diagnostics);
    ASSERT_TRUE(b.ok()) << format_diagnostics(b.diagnostics);
    ASSERT_EQ(a.grid.tiers[0].intervals.size(), b.grid.tiers[0].intervals.size());
    EXPECT_EQ(a.grid.tiers[0].intervals[0].text, "say \"hi\"");
    EXPECT_EQ(b.grid.tiers[0].intervals[0].text, "say \"hi\"");
    EXPECT_EQ(a.grid.tiers[0].intervals[1].end, b.grid.tiers[0].intervals[1].end);
}

TEST(TextGrid, PointTier) {
    const std::string text =
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n2\n<exists>\n1\n"
        "\"TextTier\"\n\"events\"\n0\n2\n2\n0.25\n\"click\"\n1.5\n\"beep\"\n";
    const TextGridRead read = parse_text_grid(make_source("p", text));
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics);
    ASSERT_TRUE(read.grid.tiers[0].is_point_tier);
    EXPECT_EQ(read.grid.tiers[0].intervals[1].text, "beep");
    EXPECT_DOUBLE_EQ(read.grid.tiers[0].intervals[1].start.count(), 1.5);
}

TEST(TextGrid, TruncatedFileIsALocatedError) {
    const std::string text =
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n2\n<exists>\n1\n"
        "\"IntervalTier\"\n\"words\"\n0\n2\n2\n0\n1\n\"a\"\n";
    const TextGridRead read = parse_text_grid(make_source("cut.TextGrid", text));
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(format_diagnostic(read.diagnostics[0], {false, false}),
              "cut.TextGrid:15:1: error: expected a number for an interval start\n"
              "  hint: the TextGrid ends early; was it cut off?\n");
}

// A grid of one interval tier with the given start and end time, interval count and end of its
// one interval.
std::string grid_text(const std::string& xmin, const std::string& xmax, const std::string& count,
                      const std::string& interval_end) {
    return "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\nxmin = " + xmin +
           "\nxmax = " + xmax +
           "\ntiers? <exists>\nsize = 1\nitem [1]:\n  class = \"IntervalTier\"\n"
           "  name = \"words\"\n  xmin = 0\n  xmax = 2\n  intervals: size = " +
           count + "\n  intervals [1]:\n    xmin = 0\n    xmax = " + interval_end +
           "\n    text = \"hi\"\n";
}

std::string first_diagnostic(const std::string& text) {
    const TextGridRead read = parse_text_grid(make_source("t.TextGrid", text));
    if (read.ok())
        return "(no error)";
    return format_diagnostic(read.diagnostics[0], {false, false});
}

// The grid the tests below damage one value at a time reads without error as it is.
TEST(TextGrid, TheUndamagedGridReadsWithoutError) {
    EXPECT_EQ(first_diagnostic(grid_text("0", "2", "1", "2")), "(no error)");
}

// A time beyond 24 hours would size the performance's time index (an array per quarter
// second): 2147483648 s is an error where it is written.
TEST(TextGrid, AnEndBeyondADayIsALocatedError) {
    EXPECT_EQ(first_diagnostic(grid_text("0", "2147483648", "1", "2")),
              "t.TextGrid:4:8: error: the time 2147483648 of the end time is beyond 24 hours\n"
              "  hint: mien makes performances of at most 24 hours; is this a TextGrid in "
              "seconds?\n");
    EXPECT_NE(first_diagnostic(grid_text("0", "2", "1", "2147483648")).find("beyond 24 hours"),
              std::string::npos);
}

TEST(TextGrid, InfiniteOrNanTimesAreLocatedErrors) {
    EXPECT_EQ(first_diagnostic(grid_text("-inf", "2", "1", "2")),
              "t.TextGrid:3:8: error: '-inf' is not a finite number\n"
              "  hint: TextGrid times are seconds, such as 1.25\n");
    EXPECT_NE(first_diagnostic(grid_text("0", "2", "1", "-nan")).find("'-nan' is not a finite"),
              std::string::npos);
}

// A count is never trusted for an allocation: 2147483648 intervals in a file of a few lines is
// damage, reported before anything is reserved.
TEST(TextGrid, ACountTheFileCannotHoldIsALocatedError) {
    EXPECT_EQ(first_diagnostic(grid_text("0", "2", "2147483648", "2")),
              "t.TextGrid:12:21: error: the file says 2147483648 for the number of intervals, "
              "but only 3 values follow\n"
              "  hint: the TextGrid is damaged or cut off\n");
    const std::string many_tiers =
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n2\n<exists>\n"
        "99999999999999999999\n";
    EXPECT_NE(
        first_diagnostic(many_tiers).find("for the number of tiers, but only 0 values follow"),
        std::string::npos)
        << first_diagnostic(many_tiers);
}

TEST(TextGrid, CrOnlyLineEndsAreLines) {
    std::string text = grid_text("0", "2", "1", "x");
    for (char& c : text) {
        if (c == '\n')
            c = '\r';
    }
    // The interval end is not a number, so the label on line 16 is where a number was wanted,
    // as with LF line ends.
    EXPECT_EQ(first_diagnostic(text).substr(0, 17), "t.TextGrid:16:12:");
}

TEST(TextGrid, WrongObjectClassIsAnError) {
    const TextGridRead read = parse_text_grid(
        make_source("x", "File type = \"ooTextFile\"\nObject class = \"Sound\"\n0\n1\n"));
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.diagnostics[0].message, "not a Praat TextGrid text file");
}

TEST(TextGrid, Utf16WithByteOrderMark) {
    const std::string utf8 =
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n"
        "\"IntervalTier\"\n\"words\"\n0\n1\n1\n0\n1\n\"\xC3\xA9t\xC3\xA9\"\n";
    std::string utf16 = "\xFF\xFE";
    for (std::size_t i = 0; i < utf8.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(utf8[i]);
        unsigned cp = c;
        if (c == 0xC3)
            cp = 0xC0 | (static_cast<unsigned char>(utf8[++i]) & 0x3F);
        utf16 += static_cast<char>(cp & 0xFF);
        utf16 += static_cast<char>(cp >> 8);
    }
    const std::string path = testing::TempDir() + "/utf16.TextGrid";
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        std::fwrite(utf16.data(), 1, utf16.size(), f);
        std::fclose(f);
    }
    const TextGridRead read = read_text_grid(path);
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics);
    EXPECT_EQ(read.grid.tiers[0].intervals[0].text, "\xC3\xA9t\xC3\xA9");
}

}  // namespace
}  // namespace mien
