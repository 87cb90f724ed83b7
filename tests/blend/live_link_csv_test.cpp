// Live Link Face's CSV: mien's writing of it read back, a take in the app's own layout (composed
// apart from mien's writer, from the header the public readers of Live Link Face takes use), and
// a located diagnostic for every kind of broken file.
#include "blend/live_link_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/file_text.h"

namespace mien {
namespace {

std::string header() {
    std::string text = "Timecode,BlendShapeCount";
    for (std::string_view name : arkit_shape_names())
        text += "," + std::string(name);
    for (std::string_view name : live_link_rotation_names())
        text += "," + std::string(name);
    return text + "\n";
}

// A row of zeros but for the shape or rotation at `index` (of the 61), set to `value`.
std::string row(const std::string& timecode, std::size_t index = 0, const std::string& value = "0",
                const std::string& count = "61") {
    std::string text = timecode + "," + count;
    for (std::size_t i = 0; i < kArkitShapeCount + kLiveLinkRotationCount; ++i)
        text += "," + (i == index ? value : std::string("0"));
    return text + "\n";
}

LiveLinkRead read(const std::string& text, std::optional<double> fps = {}) {
    return read_live_link_csv(make_source("take.csv", text), fps);
}

std::string messages(const LiveLinkRead& read) {
    return format_diagnostics(read.diagnostics, {false, false});
}

bool has(const LiveLinkRead& read, const std::string& part) {
    return messages(read).find(part) != std::string::npos;
}

TEST(LiveLinkCsv, TimecodesAreHoursMinutesSecondsAndTheFrameWithItsFraction) {
    EXPECT_EQ(live_link_timecode(0, 60), "00:00:00:00.000");
    EXPECT_EQ(live_link_timecode(1.5, 60), "00:00:01:30.000");
    EXPECT_EQ(live_link_timecode(3661.25, 30), "01:01:01:07.500");
    EXPECT_EQ(live_link_timecode(59.0 / 60, 60), "00:00:00:59.000");
}

TEST(LiveLinkCsv, WhatMienWritesReadsBack) {
    std::vector<ArkitFrame> frames(130);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        frames[i].shapes[17] = static_cast<float>(i) / 130.0f;                // JawOpen
        frames[i].shapes[23] = 0.25f;                                         // MouthSmileLeft
        frames[i].rotations[0] = 0.1f * std::sin(static_cast<float>(i) / 9);  // HeadYaw
    }
    std::ostringstream out;
    write_live_link_csv(out, frames, 60);
    EXPECT_EQ(out.str().substr(0, header().size()), header());
    EXPECT_NE(out.str().find("\n00:00:02:09.000,61,"), std::string::npos);

    const LiveLinkRead back = read(out.str());
    ASSERT_TRUE(back.table) << messages(back);
    EXPECT_FALSE(has_errors(back.diagnostics));
    EXPECT_EQ(back.table->fps, 60);  // found from the frames' numbers, up to 59
    EXPECT_TRUE(back.table->has_head);
    EXPECT_TRUE(back.table->has_eyes);
    ASSERT_EQ(back.table->frames.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_NEAR(back.table->times[i], static_cast<double>(i) / 60, 1e-9);
        for (std::size_t k = 0; k < kArkitShapeCount; ++k)
            EXPECT_NEAR(back.table->frames[i].shapes[k], frames[i].shapes[k], 5e-7);
        EXPECT_NEAR(back.table->frames[i].rotations[0], frames[i].rotations[0], 5e-7);
    }
}

TEST(LiveLinkCsv, AtThirtyFramesASecondTheRateIsFoundFromTheFrames) {
    std::vector<ArkitFrame> frames(45);
    std::ostringstream out;
    write_live_link_csv(out, frames, 30);
    const LiveLinkRead back = read(out.str());
    ASSERT_TRUE(back.table) << messages(back);
    EXPECT_EQ(back.table->fps, 30);
    EXPECT_NEAR(back.table->times.back(), 44.0 / 30, 1e-9);
    EXPECT_TRUE(has(back, "timecodes read at 30 frames per second (their largest frame is 29)"));
    // A take within one second cannot tell: Live Link Face's 60, unless the rate is given.
    const std::string short_take = header() + row("00:00:00:00.000") + row("00:00:00:10.000");
    EXPECT_NEAR(read(short_take).table->times[1], 10.0 / 60, 1e-9);
    EXPECT_NEAR(read(short_take, 25.0).table->times[1], 10.0 / 25, 1e-9);
}

TEST(LiveLinkCsv, JsonHoldsTheSameFrames) {
    std::vector<ArkitFrame> frames(2);
    frames[1].shapes[0] = 0.5f;
    frames[1].rotations[1] = -0.25f;
    std::ostringstream out;
    write_arkit_json(out, frames, 50);
    const std::string json = out.str();
    EXPECT_NE(json.find("\"format\": \"mien-arkit 1\""), std::string::npos);
    EXPECT_NE(json.find("\"fps\": 50"), std::string::npos);
    EXPECT_NE(json.find("\"shapes\": [\"EyeBlinkLeft\", \"EyeLookDownLeft\""), std::string::npos);
    EXPECT_NE(json.find("{\"time\": 0.02, \"timecode\": \"00:00:00:01.000\", \"shapes\": [0.5, 0,"),
              std::string::npos);
    EXPECT_NE(json.find("\"rotations\": [0, -0.25, 0,"), std::string::npos);
}

// A take as the app writes it: time of day, subframes, BlendShapeCount 61, across a second.
TEST(LiveLinkCsv, ReadsATakeInTheAppsLayout) {
    const std::string text =
        file_text(std::string(MIEN_TEST_DIR) + "/takes/live_link_face_take.csv");
    ASSERT_FALSE(text.empty());
    const LiveLinkRead take = read(text);
    ASSERT_TRUE(take.table) << messages(take);
    EXPECT_FALSE(has_errors(take.diagnostics)) << messages(take);
    const LiveLinkTable& table = *take.table;
    ASSERT_EQ(table.frames.size(), 6u);
    // 20:39:26:57.498 to 20:39:27:02.497 at 60 per second.
    EXPECT_EQ(table.fps, 60);
    EXPECT_NEAR(table.times[3], (60 + 0.502 - 57.498) / 60, 1e-9);
    EXPECT_NEAR(table.times[5], (62.497 - 57.498) / 60, 1e-9);
    EXPECT_FLOAT_EQ(table.frames[3].shapes[17], 0.5f);        // JawOpen
    EXPECT_FLOAT_EQ(table.frames[3].shapes[24], 0.3f);        // MouthSmileRight
    EXPECT_FLOAT_EQ(table.frames[0].rotations[1], -0.0872f);  // HeadPitch
    EXPECT_TRUE(table.has_head && table.has_eyes);
    EXPECT_TRUE(is_live_link_table(text));
}

TEST(LiveLinkCsv, IsToldByItsFirstTwoColumns) {
    EXPECT_TRUE(is_live_link_table("\xEF\xBB\xBF\n \nTimecode,BlendShapeCount,JawOpen\n"));
    EXPECT_TRUE(is_live_link_table("timecode, blendshapecount\n"));
    EXPECT_FALSE(is_live_link_table("frame,timestamp,AU12_r\n"));
    EXPECT_FALSE(is_live_link_table("Timecode\n"));
    EXPECT_FALSE(is_live_link_table(""));
}

TEST(LiveLinkCsv, AMissingColumnReadsAsZeroAndIsNamed) {
    const LiveLinkRead take = read(
        "Timecode,BlendShapeCount,JawOpen,eyeBlink_L\n00:00:00:00.000,2,0.5,1\n"
        "00:00:00:01.000,2,0.25,0\n");
    ASSERT_TRUE(take.table) << messages(take);
    EXPECT_FLOAT_EQ(take.table->frames[0].shapes[17], 0.5f);
    EXPECT_FLOAT_EQ(take.table->frames[0].shapes[0], 1.0f);
    EXPECT_TRUE(take.table->has_shape[17]);
    EXPECT_FALSE(take.table->has_shape[1]);
    EXPECT_FALSE(take.table->has_head);
    EXPECT_TRUE(has(take, "no column for EyeLookDownLeft, EyeLookInLeft"));
    EXPECT_TRUE(has(take, "and 44 more: read as 0"));
    EXPECT_TRUE(has(take, "no HeadYaw, HeadPitch, HeadRoll columns: the head stays still"));
}

TEST(LiveLinkCsv, BrokenFilesGetLocatedErrors) {
    // In these rows JawOpen's cell starts at column 54, HeadYaw's at 124.
    const std::string h = header();
    struct Case {
        std::string text;
        std::string expected;
    };
    const Case cases[] = {
        {"", "this take is empty"},
        {"frame,AU12_r\n1,2\n",
         "1:1: error: a Live Link Face take starts with Timecode,BlendShapeCount"},
        {h, "this take has a header but no frames"},
        {"Timecode,BlendShapeCount,EyeBlinkLef\n",
         "1:26: error: 'EyeBlinkLef' is no ARKit shape or rotation"},
        {"Timecode,BlendShapeCount,JawOpen,jawOpen\n", "1:34: error: 'jawOpen' is named twice"},
        {h + row("00:00:00:00.000") + "00:00:00:01.000,61,0\n",
         "3:1: error: this row has 3 cells, the header 63"},
        {h + row("00:00:00:00.000", 17, "wide"), "2:54: error: 'wide' is not a number"},
        {h + row("00:00:00:00.000", 17, "nan"), "2:54: error: 'nan' is not a finite number"},
        {h + row("00:00:00:00.000", 17, "-inf"), "'-inf' is not a finite number"},
        {h + row("00:00:00:00.000", 17, ""), "2:54: error: this JawOpen cell is empty"},
        {h + row("00:00:00:00.000", 17, "1.5") + row("00:00:00:01.000", 17, "-0.2"),
         "2:54: warning: JawOpen is 1.5 here, outside 0..1 (2 such values): held at the nearer "
         "end"},
        {h + row("00:00:00:00.000", 52, "4"), "2:124: error: HeadYaw is 4, beyond a half turn"},
        {h + row("00:00:00:00.000", 0, "0", "52"),
         "2:17: warning: BlendShapeCount is 52 here, but the row has 61"},
        {h + row("00:00:01.000"),
         "2:1: error: '00:00:01.000' is not a timecode: it has 3 fields, not four"},
        {h + row("24:00:00:00.000"), "its hours are not 00..23"},
        {h + row("00:61:00:00.000"), "its minutes are not 00..59"},
        {h + row("00:00:00:0x.000"), "its frame is not a whole number"},
        {h + row("00:00:00:01.5e3"), "its frame's fraction is not digits"},
        {h + row("00:00:00:01.000:2"), "it has more than four fields"},
        {h + row("00:00:01:00.000") + row("00:00:00:59.000"),
         "3:1: error: this frame's time (-0.017 s) is not after the frame before's (0.000 s)"},
        {h + row("00:00:00:00.000") + row("00:00:00:00.000"), "is not after the frame before's"},
        {h + row("00:00:00:00.000") + row("00:00:01:250.000"),
         "frame 250 of its second is past any usual rate"},
    };
    for (const Case& c : cases) {
        const LiveLinkRead take = read(c.text);
        EXPECT_TRUE(has(take, c.expected)) << "for:\n"
                                           << c.text.substr(0, 200) << "\ngot:\n"
                                           << messages(take);
        if (c.expected.find("warning") == std::string::npos) {
            EXPECT_FALSE(take.table.has_value()) << c.expected;
        }
    }
    // "did you mean" for a misspelt name.
    EXPECT_TRUE(has(read("Timecode,BlendShapeCount,EyeBlinkLef\n"), "did you mean 'EyeBlinkLeft'"));
    // Frames past the given rate.
    EXPECT_TRUE(has(read(h + row("00:00:00:30.000"), 25.0),
                    "frame 30 of its second is past the take's rate (25 per second)"));
}

TEST(LiveLinkCsv, ATakeAcrossMidnightGoesOn) {
    const LiveLinkRead take =
        read(header() + row("23:59:59:59.000") + row("00:00:00:00.000") + row("00:00:00:01.000"));
    ASSERT_TRUE(take.table) << messages(take);
    EXPECT_NEAR(take.table->times[1], 1.0 / 60, 1e-9);
    EXPECT_NEAR(take.table->times[2], 2.0 / 60, 1e-9);
}

}  // namespace
}  // namespace mien
