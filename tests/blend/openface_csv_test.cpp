#include "blend/openface_csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "blend/performance_sampler.h"
#include "perform/perform.h"

namespace mien {
namespace {

TEST(OpenFaceCsv, ColumnsAreOpenFacesThenTheRest) {
    std::vector<AuFrame> frames(3);
    frames[1].set(12, Side::both, 0.5f);
    frames[2].set(12, Side::left, 0.2f);  // 12 asymmetric somewhere: side columns
    frames[2].set(53, Side::both, 0.1f);  // head up: not an OpenFace AU
    std::ostringstream out;
    write_openface_csv(out, frames, 30);
    const std::string text = out.str();
    const std::string header = text.substr(0, text.find('\n'));
    EXPECT_EQ(
        header,
        "frame, timestamp, confidence, success, gaze_angle_x, gaze_angle_y, pose_Tx, pose_Ty, "
        "pose_Tz, pose_Rx, pose_Ry, pose_Rz, AU01_r, AU02_r, AU04_r, AU05_r, AU06_r, AU07_r, "
        "AU09_r, AU10_r, "
        "AU12_r, AU14_r, AU15_r, AU17_r, AU20_r, AU23_r, AU25_r, AU26_r, AU45_r, AU53_r, "
        "AU12_r_left, AU12_r_right");
    const CsvRead read = read_csv_table(make_source("t.csv", text));
    ASSERT_TRUE(read.diagnostics.empty()) << format_diagnostics(read.diagnostics);
    EXPECT_EQ(read.table.values("frame"), (std::vector<double>{1, 2, 3}));
    EXPECT_NEAR(read.table.values("timestamp")[2], 2.0 / 30.0, 1e-4);
    EXPECT_EQ(read.table.values("AU12_r"), (std::vector<double>{0, 2.5, 1}));  // larger side
    EXPECT_EQ(read.table.values("AU12_r_left"), (std::vector<double>{0, 2.5, 1}));
    EXPECT_EQ(read.table.values("AU12_r_right"), (std::vector<double>{0, 2.5, 0}));
    EXPECT_EQ(read.table.values("AU53_r"), (std::vector<double>{0, 0, 0.5}));
    EXPECT_FALSE(read.table.column("AU61_r").has_value());
}

TEST(OpenFaceCsv, APerformanceReadsBackByColumnName) {
    const PerformResult loaded =
        perform_file(std::string(MIEN_SOURCE_DIR) + "/tests/schedule/scripts/greeting.mien");
    ASSERT_TRUE(loaded.ok()) << format_diagnostics(loaded.diagnostics);
    const PerformanceSampler sampler(loaded.performance, loaded.rules);
    const auto frames = sample_frames(sampler, loaded.performance.duration(), 25);
    std::ostringstream out;
    write_openface_csv(out, frames, 25);
    const CsvRead read = read_csv_table(make_source("greeting.csv", out.str()));
    ASSERT_TRUE(read.diagnostics.empty());
    ASSERT_EQ(read.table.rows.size(), frames.size());
    const std::vector<double> au12 = read.table.values("AU12_r");
    const std::vector<double> au45 = read.table.values("AU45_r");
    double largest = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_NEAR(au12[i], 5.0 * frames[i].get(12, Side::both), 1e-4);
        EXPECT_NEAR(au45[i], 5.0 * frames[i].get(45, Side::both), 1e-4);
        largest = std::max(largest, au12[i]);
    }
    EXPECT_GT(largest, 2.5);  // the smile is there, on OpenFace's 0-5 scale
    EXPECT_EQ(au12.back(), 0.0);
}

TEST(OpenFaceCsv, TheSameReaderReadsOpenFaceOutput) {
    const std::string path = std::string(MIEN_SHARED_DIR) + "/data/openface/OpenFace_Test.csv";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "no " << path << " (../shared is absent)";
    std::string error;
    const SourceFilePtr file = read_source_file(path, input_limits::kOpenFaceCsv, error);
    ASSERT_TRUE(file) << error;
    const CsvRead read = read_csv_table(file);
    EXPECT_TRUE(read.diagnostics.empty());
    ASSERT_GE(read.table.rows.size(), 90u);
    // One row per frame, numbered from 1.
    EXPECT_EQ(read.table.values("frame").back(), static_cast<double>(read.table.rows.size()));
    for (int au : openface_intensity_aus()) {
        char name[16];
        std::snprintf(name, sizeof name, "AU%02d_r", au);
        ASSERT_TRUE(read.table.column(name).has_value()) << name;
        for (double v : read.table.values(name)) {
            EXPECT_GE(v, 0.0);
            EXPECT_LE(v, 5.0);
        }
    }
    EXPECT_EQ(read.table.values("frame").front(), 1.0);
}

TEST(OpenFaceCsv, BadCellsAreLocated) {
    const CsvRead read = read_csv_table(make_source("bad.csv", "frame, AU01_r\n1, 0.5\n2, x\n3\n"));
    ASSERT_EQ(read.diagnostics.size(), 2u);
    EXPECT_EQ(format_diagnostic(read.diagnostics[0], {false, false}),
              "bad.csv:3:4: error: 'x' is not a number\n");
    EXPECT_EQ(read.diagnostics[1].message, "this row has 1 cells, the header 2");
}

}  // namespace
}  // namespace mien
