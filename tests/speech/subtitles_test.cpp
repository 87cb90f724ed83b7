#include "speech/subtitles.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

TEST(Subtitles, SubRip) {
    const SubtitleRead read = parse_subtitles(
        make_source("a.srt",
                    "1\n00:00:01,000 --> 00:00:02,500\nHello <i>there</i>,\nfriend.\n\n2\n"
                    "00:01:02,250 --> 00:01:03,000\nBye.\n"));
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics);
    ASSERT_EQ(read.cues.intervals.size(), 2u);
    EXPECT_EQ(read.cues.intervals[0].text, "Hello there, friend.");
    EXPECT_DOUBLE_EQ(read.cues.intervals[0].start.count(), 1.0);
    EXPECT_DOUBLE_EQ(read.cues.intervals[0].end.count(), 2.5);
    EXPECT_DOUBLE_EQ(read.cues.intervals[1].start.count(), 62.25);
}

TEST(Subtitles, WebVttWithHeaderNotesAndSettings) {
    const SubtitleRead read =
        parse_subtitles(make_source("a.vtt",
                                    "WEBVTT - demo\n\nNOTE a comment\nspanning lines\n\nintro\n"
                                    "00:01.500 --> 00:03.000 align:start\n<v Ann>Good morning.\n\n"
                                    "01:00:00.000 --> 01:00:01.000\nLate.\n"));
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics);
    ASSERT_EQ(read.cues.intervals.size(), 2u);
    EXPECT_EQ(read.cues.intervals[0].text, "Good morning.");
    EXPECT_DOUBLE_EQ(read.cues.intervals[0].start.count(), 1.5);
    EXPECT_DOUBLE_EQ(read.cues.intervals[0].end.count(), 3.0);
    EXPECT_DOUBLE_EQ(read.cues.intervals[1].start.count(), 3600.0);
}

// The first diagnostic of reading TEXT as the subtitle file NAME, as mien prints it without
// colour or excerpt; "(no error)" when it reads.
std::string first_diagnostic(const std::string& name, const std::string& text) {
    const SubtitleRead read = parse_subtitles(make_source(name, text));
    if (read.ok())
        return "(no error)";
    return format_diagnostic(read.diagnostics[0], {false, false});
}

TEST(Subtitles, MalformedTimeIsLocated) {
    EXPECT_EQ(first_diagnostic("bad.srt", "1\n00:00:01,000 --> 00:00:xx,500\nHi.\n"),
              "bad.srt:2:1: error: malformed cue time\n"
              "  hint: times are hh:mm:ss,mmm (SRT) or [hh:]mm:ss.mmm (VTT)\n");
}

// Hour 3600001 is a time of 410 years: beyond the 24 hours of the longest performance.
TEST(Subtitles, ACueBeyondADayIsALocatedError) {
    EXPECT_EQ(first_diagnostic("far.srt", "1\n3600001:00:00,000 --> 3600001:00:01,000\nHi.\n"),
              "far.srt:2:1: error: cue time beyond 24 hours\n"
              "  hint: mien makes performances of at most 24 hours; times are hh:mm:ss,mmm\n");
}

// Fields of more digits than an int holds were summed into an overflowing int.
TEST(Subtitles, FieldsTooLongForANumberAreMalformed) {
    const SubtitleRead read = parse_subtitles(
        make_source("long.srt", "1\n00:00:99999999999999999999,000 --> 00:00:02,000\nHi.\n"));
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.diagnostics[0].message, "malformed cue time");
    const SubtitleRead hours = parse_subtitles(
        make_source("h.srt", "1\n4294967297:00:00,000 --> 4294967297:00:01,000\nHi.\n"));
    ASSERT_FALSE(hours.ok());
    EXPECT_EQ(hours.diagnostics[0].message, "malformed cue time");
}

TEST(Subtitles, MissingTimingLine) {
    const SubtitleRead read = parse_subtitles(make_source("bad.srt", "1\nHello\n"));
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.diagnostics[0].message, "expected a cue timing");
    EXPECT_EQ(read.diagnostics[0].start().line, 2);
}

}  // namespace
}  // namespace mien
