#include "schedule/animation_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace mien {
namespace {

SourceFilePtr fixture(const std::string& name) {
    std::string error;
    SourceFilePtr file = read_source_file(std::string(MIEN_TEST_DIR) + "/anim/" + name,
                                          input_limits::kAnimation, error);
    EXPECT_TRUE(file) << error;
    return file;
}

AnimationFile read_ok(const SourceFilePtr& file) {
    AnimationRead read = read_animation(file);
    EXPECT_TRUE(read.diagnostics.empty()) << format_diagnostics(read.diagnostics);
    EXPECT_TRUE(read.animation.has_value());
    return read.animation.value_or(AnimationFile{});
}

std::string first_error(std::string_view text) {
    const AnimationRead read = read_animation(make_source("bad.anim", std::string(text)));
    EXPECT_FALSE(read.animation.has_value());
    if (read.diagnostics.empty())
        return "(no diagnostic)";
    return format_diagnostic(read.diagnostics.front(), {false, false});
}

TEST(AnimationFile, TheSeedsKeyFrameExampleLoadsVerbatim) {
    const AnimationFile a = read_ok(fixture("seed_key_frames.anim"));
    EXPECT_EQ(a.kind, AnimationKind::key_frames);
    EXPECT_EQ(a.name, "Anim01");
    EXPECT_EQ(a.duration, std::chrono::milliseconds{3500});
    EXPECT_EQ(a.interpolation, InterpolationMethod::linear);
    ASSERT_EQ(a.frames.size(), 4u);
    EXPECT_EQ(a.frames[1].percent, 23);
    ASSERT_EQ(a.frames[2].keys.size(), 2u);
    EXPECT_EQ(a.frames[2].keys[0].au, 7);
    EXPECT_EQ(a.frames[2].keys[0].value, 70.0);
    EXPECT_EQ(a.frames[2].keys[1].au, 18);
    EXPECT_EQ(a.frames[2].keys[1].value, 20.0);
    EXPECT_EQ(a.frames[3].percent, 80);
}

TEST(AnimationFile, TheSeedsExpressionTrackExampleLoadsVerbatim) {
    const AnimationFile a = read_ok(fixture("seed_expression_tracks.anim"));
    EXPECT_EQ(a.kind, AnimationKind::expression_tracks);
    EXPECT_FALSE(a.duration.has_value());
    ASSERT_EQ(a.tracks.size(), 2u);
    ASSERT_EQ(a.tracks[0].items.size(), 2u);
    EXPECT_EQ(a.tracks[0].items[0], (TrackItem{"Smile", 56, 100, {}}));
    EXPECT_EQ(a.tracks[0].items[1], (TrackItem{"Happy", 56, 100, {}}));
    EXPECT_EQ(a.tracks[1].number, 2);
    EXPECT_EQ(a.tracks[1].items[0], (TrackItem{"HeadTurnRight", 100, 100, {}}));
}

TEST(AnimationFile, BothSeedExamplesRoundTrip) {
    for (const char* name : {"seed_key_frames.anim", "seed_expression_tracks.anim"}) {
        const AnimationFile original = read_ok(fixture(name));
        const std::string written = animation_text(original);
        const AnimationFile again = read_ok(make_source("written.anim", written));
        EXPECT_EQ(again, original) << name;
        // The canonical text is a fixed point: writing what was read gives the same bytes.
        EXPECT_EQ(animation_text(again), written) << name;
    }
}

TEST(AnimationFile, CanonicalLayoutIsTheReportsFigure) {
    const AnimationFile a = read_ok(fixture("seed_key_frames.anim"));
    const std::string text = animation_text(a);
    EXPECT_EQ(text.substr(0, 85),
              "{\nFEM Animation File\nNAME Anim01\nDURATION 3500\nINTERPOLATION_METHOD Linear\n"
              "FRAME00\n{\n");
    EXPECT_NE(text.find("FRAME23\n{\n     AU7 43\n     AU18 25\n}\n"), std::string::npos);
}

TEST(AnimationFile, SidesAndDecimalsAreMienExtensions) {
    const AnimationFile a = read_ok(make_source(
        "x.anim", "{ FEM Animation File NAME x DURATION 1000 FRAME00 { AU12L 12.5 AU12R 40 } }"));
    ASSERT_EQ(a.frames[0].keys.size(), 2u);
    EXPECT_EQ(a.frames[0].keys[0].side, Side::left);
    EXPECT_EQ(a.frames[0].keys[0].value, 12.5);
    EXPECT_NE(animation_text(a).find("AU12L 12.5"), std::string::npos);
}

TEST(AnimationFile, ErrorsAreLocated) {
    EXPECT_EQ(first_error("{\nFEM Animation File\nNAME a\nDURATON 100\n}"),
              "bad.anim:4:1: error: unknown keyword 'DURATON'\n  hint: did you mean 'DURATION'?\n");
    EXPECT_EQ(first_error("{\nFEM Animation File\nINTERPOLATION_METHOD Lagrang\n}"),
              "bad.anim:3:22: error: unknown interpolation method 'Lagrang'\n"
              "  hint: did you mean 'Lagrange'?\n");
    EXPECT_EQ(first_error("{\nFEM Animation File\nDURATION 100\nFRAME00\n{\n AU3 10\n}\n}"),
              "bad.anim:6:2: error: unknown action unit 3\n"
              "  hint: `mien aus` lists the action units mien knows\n");
    EXPECT_EQ(first_error("{\nFEM Animation File\nDURATION 100\nFRAME00\n{\n AU7 140\n}\n}"),
              "bad.anim:6:6: error: AU intensity 140 is outside 0..100\n");
    EXPECT_EQ(first_error("{\nFEM Animation File\nFRAME00\n{\n AU7 10\n}\n}"),
              "bad.anim:3:1: error: key frames need a DURATION\n"
              "  hint: FRAMEnn numbers are percentages of DURATION; add e.g. DURATION 3500\n");
    EXPECT_EQ(first_error("{\nFEM Animation File\nTRACK01\n{\nINTENSITY 5\n}\n}"),
              "bad.anim:5:1: error: INTENSITY before any EXP\n"
              "  hint: INTENSITY and LENGTH follow the EXP they modify\n");
    EXPECT_EQ(first_error("FEM Animation File"),
              "bad.anim:1:1: error: expected '{', found 'FEM'\n"
              "  hint: an animation file starts with '{' and 'FEM Animation File'\n");
}

// from_chars reads "inf" and "nan", and out_of_range for hundreds of digits: none of them is a
// number of an animation, wherever it is written.
TEST(AnimationFile, NonFiniteAndUnrepresentableNumbersAreNotNumbers) {
    const std::string tracks = "{\nFEM Animation File\nTRACK01\n{\nEXP Smile\n";
    for (const std::string& bad :
         std::vector<std::string>{"inf", "nan", "-inf", "infinity", std::string(400, '9')}) {
        EXPECT_EQ(first_error(tracks + "LENGTH " + bad + "\n}\n}"),
                  "bad.anim:6:8: error: '" + bad +
                      "' is not a number\n  hint: write a decimal number such as 56 or 12.5\n");
        EXPECT_EQ(first_error(tracks + "INTENSITY " + bad + "\n}\n}"),
                  "bad.anim:6:11: error: '" + bad +
                      "' is not a number\n  hint: write a decimal number such as 56 or 12.5\n");
        EXPECT_EQ(
            first_error("{\nFEM Animation File\nDURATION 100\nFRAME00\n{\n AU7 " + bad + "\n}\n}"),
            "bad.anim:6:6: error: '" + bad +
                "' is not a number\n  hint: write a decimal number such as 56 or 12.5\n");
        EXPECT_EQ(first_error("{\nFEM Animation File\nDURATION " + bad + "\n}"),
                  "bad.anim:3:10: error: '" + bad +
                      "' is not a number\n  hint: write a decimal number such as 56 or 12.5\n");
    }
    // 1.2.3 was never one either.
    EXPECT_EQ(first_error(tracks + "LENGTH 1.2.3\n}\n}"),
              "bad.anim:6:8: error: '1.2.3' is not a number\n"
              "  hint: write a decimal number such as 56 or 12.5\n");
}

TEST(AnimationFile, ADurationOverADayIsAnError) {
    EXPECT_EQ(first_error("{\nFEM Animation File\nDURATION 86400001\n}"),
              "bad.anim:3:10: error: DURATION 86400001 is more than 24 hours\n"
              "  hint: DURATION is in milliseconds; mien makes performances of at most 24 "
              "hours\n");
    const AnimationRead day =
        read_animation(make_source("day.anim", "{\nFEM Animation File\nDURATION 86400000\n}"));
    EXPECT_TRUE(day.animation) << format_diagnostics(day.diagnostics);
}

// A tiny number (0.000...1, hundreds of zeros) is 0 to a double and to the reader: LENGTH 0 is
// then reported as what it is.
TEST(AnimationFile, ATinyNumberIsZero) {
    EXPECT_EQ(first_error("{\nFEM Animation File\nTRACK01\n{\nEXP Smile\nLENGTH 0." +
                          std::string(400, '0') + "1\n}\n}")
                  .substr(0, 47),
              "bad.anim:6:8: error: LENGTH 0 would play nothing");
}

TEST(AnimationFile, CrOnlyLineEndsAreLines) {
    EXPECT_EQ(first_error("{\rFEM Animation File\rNAME a\rDURATON 100\r}"),
              "bad.anim:4:1: error: unknown keyword 'DURATON'\n  hint: did you mean 'DURATION'?\n");
}

TEST(AnimationFile, OrderAndDuplicatesAreChecked) {
    const AnimationRead read = read_animation(make_source(
        "bad.anim",
        "{\nFEM Animation File\nDURATION 100\nFRAME50\n{\nAU7 1\nAU7 2\n}\nFRAME40\n{\n}\n}"));
    ASSERT_EQ(read.diagnostics.size(), 2u);
    EXPECT_EQ(read.diagnostics[0].message, "AU7 is given twice in this frame");
    EXPECT_EQ(read.diagnostics[0].related.size(), 1u);
    EXPECT_EQ(read.diagnostics[1].message, "FRAME40 does not come after the frame before it");
}

TEST(AnimationFile, UnclosedBlocksPointAtTheirBrace) {
    const AnimationRead read = read_animation(
        make_source("bad.anim", "{\nFEM Animation File\nTRACK01\n{\nEXP Smile\nTRACK02\n{\n}\n}"));
    ASSERT_FALSE(read.diagnostics.empty());
    EXPECT_EQ(read.diagnostics[0].message, "the block of 'TRACK01' is not closed");
    ASSERT_EQ(read.diagnostics[0].related.size(), 1u);
    EXPECT_EQ(read.diagnostics[0].related[0].span.begin, 29u);
}

TEST(AnimationFile, SeveralErrorsInOneRun) {
    const AnimationRead read = read_animation(make_source(
        "bad.anim",
        "{\nFEM Animation File\nNAMEE x\nDURATION -5\nTRACK01\n{\nEXP a LENGTH 0\n}\n}"));
    EXPECT_GE(read.diagnostics.size(), 3u);
}

TEST(AnimationFile, NumbersAreWrittenShort) {
    EXPECT_EQ(format_file_number(56), "56");
    EXPECT_EQ(format_file_number(12.5), "12.5");
    EXPECT_EQ(format_file_number(0.1256), "0.126");
}

}  // namespace
}  // namespace mien
