// A captured AU table as a source of the pipeline: recognised by its name or its text, played
// without idle life or blend rules, and mien's own export read back into the same frames.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "blend/au_capture.h"
#include "blend/openface_csv.h"
#include "perform/perform.h"

namespace mien {
namespace {

std::string formatted(const PerformResult& result) {
    return format_diagnostics(result.diagnostics, {false, false});
}

// A script spoken and idle, exported at 25 fps, read back: every frame's every AU and side
// within the CSV's four decimals on the 0-5 scale.
TEST(CaptureSource, MiensOwnExportReadsBackIntoTheSameFrames) {
    PerformRequest request;
    request.speech = false;  // the same frames on every machine, espeak-ng or not
    const PerformResult performed = perform_file(
        std::string(MIEN_SOURCE_DIR) + "/tests/schedule/scripts/greeting.mien", request);
    ASSERT_TRUE(performed.ok()) << formatted(performed);
    const double fps = 25;
    const std::vector<AuFrame> frames =
        sample_frames(performed.sampler(), performed.performance.duration(), fps);
    std::ostringstream out;
    write_openface_csv(out, frames, fps);

    const PerformResult replayed = perform_source(make_source("/tmp/greeting.csv", out.str()));
    ASSERT_TRUE(replayed.ok()) << formatted(replayed);
    const PerformanceSampler sampler = replayed.sampler();
    double worst = 0;
    bool moved_head = false, moved_eyes = false, asymmetric = false;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const AuFrame again = sampler.sample(Seconds{static_cast<double>(i) / fps});
        for (std::size_t slot = 0; slot < kAuCount; ++slot) {
            worst = std::max(
                worst, static_cast<double>(std::fabs(again.left[slot] - frames[i].left[slot])));
            worst = std::max(
                worst, static_cast<double>(std::fabs(again.right[slot] - frames[i].right[slot])));
            asymmetric = asymmetric || frames[i].left[slot] != frames[i].right[slot];
        }
        moved_head =
            moved_head || frames[i].get(51, Side::both) > 0 || frames[i].get(52, Side::both) > 0;
        moved_eyes =
            moved_eyes || frames[i].get(61, Side::both) > 0 || frames[i].get(62, Side::both) > 0;
    }
    EXPECT_LE(worst, 0.00005 / 5 + 1e-6);
    // The round trip covers what the export writes: drift of the head and the eyes.
    EXPECT_TRUE(moved_head);
    EXPECT_TRUE(moved_eyes);
    // A capture is what the face did: no blinks are added to it.
    EXPECT_FALSE(replayed.performance.drift().is_active());
    EXPECT_TRUE(replayed.performance.instances().empty());
}

// A capture named .txt is read as a capture, never as words to speak.
TEST(CaptureSource, ATableRenamedTxtIsNoScript) {
    const std::string path = std::string(MIEN_SHARED_DIR) + "/data/openface/OpenFace_Test.csv";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "no " << path << " (../shared is absent)";
    std::string error;
    const SourceFilePtr file = read_source_file(path, input_limits::kOpenFaceCsv, error);
    ASSERT_TRUE(file) << error;
    const PerformResult as_csv = perform_file(path);
    const PerformResult as_txt =
        perform_source(make_source("/tmp/capture.txt", std::string(file->text())));
    for (const PerformResult* result : {&as_csv, &as_txt}) {
        ASSERT_TRUE(result->ok()) << formatted(*result);
        EXPECT_TRUE(result->performance.timeline().words.empty());
        EXPECT_EQ(result->speech, nullptr);
        EXPECT_EQ(result->performance.curves().size(), as_csv.performance.curves().size());
        // 0.099 s of capture, then the release and the neutral tail.
        EXPECT_LT(result->performance.duration().count(), 1.0);
    }
    // The face moves: a brow raise and a blink from the capture.
    const PerformanceSampler sampler = as_txt.sampler();
    EXPECT_NEAR(sampler.sample(Seconds{0.041}).get(45, Side::both), 1.405 / 5, 1e-4);
    EXPECT_NEAR(sampler.sample(Seconds{0.002}).get(1, Side::both), 0.6017 / 5, 1e-4);
}

// OpenFace's real output through an export and back: the head's distance (pose_Tz) plays as
// AUs 57/58, the export writes it again as pose_Tz (mm from the rest) beside those AUs, and the
// export reads back into the same frames.
TEST(CaptureSource, AnOpenFaceTakesHeadDistanceSurvivesTheExport) {
    const std::string path = std::string(MIEN_SHARED_DIR) + "/data/openface/OpenFace_Test.csv";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "no " << path << " (../shared is absent)";
    const PerformResult taken = perform_file(path);
    ASSERT_TRUE(taken.ok()) << formatted(taken);
    EXPECT_NE(formatted(taken).find("pose_Tx across 6.7 mm, pose_Ty across 3.6 mm"),
              std::string::npos)
        << formatted(taken);
    const double fps = 1000;  // the take's own rate: a row every millisecond
    const std::vector<AuFrame> frames = sample_frames(taken.sampler(), Seconds{0.099}, fps);
    bool forward = false, back = false;
    for (const AuFrame& f : frames) {
        forward = forward || f.get(57, Side::both) > 0.01f;
        back = back || f.get(58, Side::both) > 0.01f;
    }
    EXPECT_TRUE(forward);
    EXPECT_TRUE(back);
    std::ostringstream out;
    write_openface_csv(out, frames, fps);
    const CsvRead table = read_csv_table(make_source("/tmp/take.csv", out.str()));
    ASSERT_TRUE(table.diagnostics.empty());
    const std::vector<double> tz = table.table.values("pose_Tz");
    ASSERT_EQ(tz.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const double shift = (frames[i].get(58, Side::both) - frames[i].get(57, Side::both)) *
                             kHeadForwardMillimetres;
        EXPECT_NEAR(tz[i], shift, 1e-4) << i;
    }
    const PerformResult again = perform_source(make_source("/tmp/take.csv", out.str()));
    ASSERT_TRUE(again.ok()) << formatted(again);
    const PerformanceSampler sampler = again.sampler();
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const AuFrame replayed = sampler.sample(Seconds{static_cast<double>(i) / fps});
        for (int au : {57, 58, 51, 54, 12})
            EXPECT_NEAR(replayed.get(au, Side::both), frames[i].get(au, Side::both), 1e-5) << au;
    }
}

TEST(CaptureSource, CaptureOptionsComeFromTheRequest) {
    PerformRequest request;
    EXPECT_EQ(set_perform_option("face-id", "2", request), "");
    EXPECT_EQ(request.capture.face_id, 2);
    EXPECT_EQ(set_perform_option("min-confidence", "0.8", request), "");
    EXPECT_EQ(request.capture.min_confidence, 0.8);
    EXPECT_EQ(set_perform_option("smooth", "120", request), "");
    EXPECT_DOUBLE_EQ(request.capture.smoothing.count(), 0.12);
    EXPECT_EQ(set_perform_option("capture-fps", "25", request), "");
    EXPECT_EQ(request.capture.fps, 25);
    EXPECT_NE(set_perform_option("face-id", "-1", request), "");
    EXPECT_NE(set_perform_option("min-confidence", "1.5", request), "");
    EXPECT_NE(set_perform_option("smooth", "nan", request), "");
    EXPECT_NE(set_perform_option("capture-fps", "0", request), "");
}

}  // namespace
}  // namespace mien
