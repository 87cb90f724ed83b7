#include "blend/au_capture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "blend/csv_line.h"

namespace mien {
namespace {

constexpr double kPi = 3.14159265358979323846;

CaptureRead read(const std::string& text, const CaptureOptions& options = {}) {
    return read_au_capture(make_source("capture.csv", text), options);
}

const AuCurve* curve_of(const CaptureRead& read, int au, Side side = Side::both) {
    for (const AuCurve& curve : read.draft->curves) {
        if (curve.au == au && curve.side == side)
            return &curve;
    }
    return nullptr;
}

// The value of an AU at t, 0 when the capture has no curve for it.
double at(const CaptureRead& read, int au, double t, Side side = Side::both) {
    const AuCurve* curve = curve_of(read, au, side);
    return curve ? curve->curve(t) : 0.0;
}

std::string messages(const CaptureRead& read) {
    return format_diagnostics(read.diagnostics, {false, false});
}

bool has_message(const CaptureRead& read, const std::string& part) {
    return messages(read).find(part) != std::string::npos;
}

TEST(CsvLine, SplitsOnCommasWithOrWithoutSpaces) {
    const CsvLine line = split_csv_line("frame, face_id,timestamp ,  AU12_r");
    ASSERT_EQ(line.cells.size(), 4u);
    EXPECT_EQ(line.cells[0].text, "frame");
    EXPECT_EQ(line.cells[1].text, "face_id");
    EXPECT_EQ(line.cells[2].text, "timestamp");
    EXPECT_EQ(line.cells[3].text, "AU12_r");
    EXPECT_EQ(line.cells[3].offset, 28u);
    const CsvLine quoted = split_csv_line("1,\"a, b\",,2");
    ASSERT_EQ(quoted.cells.size(), 4u);
    EXPECT_EQ(quoted.cells[1].text, "a, b");
    EXPECT_EQ(quoted.cells[2].text, "");
    EXPECT_FALSE(quoted.unclosed_quote);
    EXPECT_TRUE(split_csv_line("1,\"open").unclosed_quote);
}

// OpenFace 2.2: ", " between every value, a face_id after frame; the first face is played and
// the others are named in a note.
TEST(AuCapture, OpenFace22PlaysTheFirstFaceAndNamesTheOthers) {
    const std::string text =
        "frame, face_id, timestamp, confidence, success, AU12_r, AU12_c\n"
        "1, 0, 0.000, 0.98, 1, 1.5, 1\n"
        "1, 1, 0.000, 0.98, 1, 4.0, 1\n"
        "2, 0, 0.040, 0.98, 1, 2.5, 1\n"
        "2, 1, 0.040, 0.98, 1, 5.0, 1\n";
    const CaptureRead first = read(text);
    ASSERT_TRUE(first.draft) << messages(first);
    EXPECT_NEAR(at(first, 12, 0.0), 0.3, 1e-9);
    EXPECT_NEAR(at(first, 12, 0.04), 0.5, 1e-9);
    EXPECT_NEAR(at(first, 12, 0.02), 0.4, 1e-9);  // linear between frames
    EXPECT_TRUE(has_message(first,
                            "capture.csv:1:8: note: 2 faces in this table (face_id 0, 1): "
                            "face 0 is played"))
        << messages(first);

    CaptureOptions second;
    second.face_id = 1;
    const CaptureRead other = read(text, second);
    ASSERT_TRUE(other.draft);
    EXPECT_NEAR(at(other, 12, 0.04), 1.0, 1e-9);

    second.face_id = 7;
    const CaptureRead none = read(text, second);
    EXPECT_FALSE(none.draft);
    EXPECT_TRUE(has_message(none, "capture.csv:1:8: error: no face_id 7 in this table"));
    EXPECT_TRUE(has_message(none, "its faces: 0, 1"));
}

// OpenFace 2.0: plain commas between values, ", " in the header, no face_id.
TEST(AuCapture, OpenFace20ReadsByColumnName) {
    const CaptureRead capture = read(
        "frame, timestamp, confidence, success, AU45_r, AU01_r, AU01_c, AU45_c, AU28_c\n"
        "1,0,0.9,1,0,5,1,0,0\n"
        "2,0.033,0.9,1,2.5,5,0,1,1\n");
    ASSERT_TRUE(capture.draft) << messages(capture);
    EXPECT_NEAR(at(capture, 1, 0.0), 1.0, 1e-9);
    EXPECT_NEAR(at(capture, 1, 0.033), 0.0, 1e-9);  // AU01_c 0 gates AU01_r
    EXPECT_NEAR(at(capture, 45, 0.033), 0.5, 1e-9);
    EXPECT_NEAR(at(capture, 28, 0.033), kPresenceIntensity, 1e-9);
    EXPECT_TRUE(has_message(capture, "AU28_c without an intensity column"));
    // The missing columns are notes, and not errors.
    EXPECT_FALSE(has_errors(capture.diagnostics));
    EXPECT_TRUE(has_message(capture, "note: no AU02_r, AU04_r"));
    EXPECT_TRUE(has_message(capture, "note: no pose_Rx, pose_Ry, pose_Rz columns"));
    EXPECT_TRUE(has_message(capture, "note: no gaze_angle_x, gaze_angle_y columns: the eyes"));
}

TEST(AuCapture, RowsBelowTheConfidenceOrNotSuccessfulAreLeftOut) {
    const std::string text =
        "frame,timestamp,confidence,success,AU12_r\n"
        "1,0.0,0.95,1,0\n"
        "2,0.1,0.30,1,5\n"  // below 0.5
        "3,0.2,0.95,0,5\n"  // not a success
        "4,0.3,0.95,1,3\n";
    const CaptureRead capture = read(text);
    ASSERT_TRUE(capture.draft) << messages(capture);
    const AuCurve* smile = curve_of(capture, 12);
    ASSERT_NE(smile, nullptr);
    EXPECT_EQ(smile->curve.times().size(), 2u);
    EXPECT_NEAR(at(capture, 12, 0.15), 0.3, 1e-9);  // straight across the gap
    EXPECT_TRUE(has_message(capture, "note: 2 of 4 rows left out"));

    CaptureOptions lenient;
    lenient.min_confidence = 0.2;
    const CaptureRead more = read(text, lenient);
    EXPECT_EQ(curve_of(more, 12)->curve.times().size(), 3u);
    EXPECT_NEAR(at(more, 12, 0.1), 1.0, 1e-9);
}

TEST(AuCapture, BadNumbersAreLocatedErrors) {
    const CaptureRead capture = read(
        "frame, timestamp, AU12_r, x_0\n"
        "1, 0.0, 1.0, 3\n"
        "2, 0.1, 1.O, 3\n"
        "3, 0.2, 1.0\n"
        "4, 0.3, 1.0, 3\n"
        "5, 0.1, 1.0, 3\n");
    EXPECT_FALSE(capture.draft);
    const std::string text = messages(capture);
    EXPECT_NE(text.find("capture.csv:3:9: error: '1.O' is not a number"), std::string::npos)
        << text;
    EXPECT_NE(text.find("capture.csv:4:1: error: this row has 3 cells, the header 4"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("capture.csv:6:4: error: this row's time (0.100 s) is not after the row "
                        "before's (0.300 s)"),
              std::string::npos)
        << text;
}

// Columns mien does not use are never parsed: landmark and file-name columns may hold anything.
TEST(AuCapture, UnusedColumnsAreNotRead) {
    const CaptureRead capture = read("timestamp,AU12_r,note\n0,1,hello\n0.1,2,\"a, b\"\n");
    ASSERT_TRUE(capture.draft) << messages(capture);
    EXPECT_NEAR(at(capture, 12, 0.1), 0.4, 1e-9);
}

// py-feat: AU columns without a suffix (0..1), FaceScore, Pitch/Yaw/Roll in degrees, a row per
// face with its frame's number, NaN (an empty cell) where no face was found.
TEST(AuCapture, PyFeatTablesPlayTheirFirstFace) {
    const CaptureRead capture = read(
        ",frame,FaceScore,Pitch,Roll,Yaw,AU01,AU12,input\n"
        "0,0,0.99,0,0,0,0.2,0.9,\"clip.mp4\"\n"
        "1,0,0.97,0,0,0,0.7,0.1,\"clip.mp4\"\n"
        "2,1,0.99,0,0,10,0.4,0.8,\"clip.mp4\"\n"
        "3,2,,,,,,,\"clip.mp4\"\n"
        "4,3,0.99,0,0,0,0.2,0.9,\"clip.mp4\"\n");
    ASSERT_TRUE(capture.draft) << messages(capture);
    EXPECT_NEAR(at(capture, 12, 0.0), 0.9, 1e-9);
    EXPECT_NEAR(at(capture, 1, 1.0 / 30), 0.4, 1e-9);
    EXPECT_TRUE(has_message(capture, "no timestamp column: frame numbers are 30.00 per second"));
    EXPECT_TRUE(has_message(capture, "1 rows repeat the time of the row before"));
    EXPECT_TRUE(has_message(capture, "1 of 5 rows left out"));
    // Yaw 10 degrees against a median of 0: toward the subject's right (AU52) by a third.
    EXPECT_NEAR(at(capture, 52, 1.0 / 30), 10.0 / kHeadYawDegrees, 1e-9);
}

// py-feat's Detector output in its own layout, column for column as its test data
// (feat/tests/data/test_detect.csv, py-feat at 311aa6d: frame as "0.0", the face's box and
// FaceScore, 68 landmarks, 12 AU probabilities, Pitch/Roll/Yaw in degrees, 7 emotions, the input
// file's path), with values of our own: no py-feat file is in ../shared/data. A frame where no
// face was found is "nan" in every cell, or empty.
TEST(AuCapture, PyFeatsDetectorLayoutPlays) {
    std::string header = "frame,FaceRectX,FaceRectY,FaceRectWidth,FaceRectHeight,FaceScore";
    for (const char axis : {'x', 'y'}) {
        for (int i = 0; i < 68; ++i)
            header += "," + std::string(1, axis) + "_" + std::to_string(i);
    }
    header +=
        ",AU01,AU02,AU04,AU06,AU07,AU10,AU12,AU14,AU15,AU17,AU23,AU24,Pitch,Roll,Yaw,anger,"
        "disgust,fear,happiness,sadness,surprise,neutral,input";
    const auto row = [](const std::string& frame, double score, double au12, double yaw) {
        std::string text = frame + ",222.8,78.6,145.8,222.8," + std::to_string(score);
        for (int i = 0; i < 136; ++i)
            text += ",250.5";
        // AU01 .. AU24: AU12 as given, the others low.
        for (int i = 0; i < 12; ++i)
            text += i == 6 ? "," + std::to_string(au12) : ",0.05";
        text += ",0.0,0.0," + std::to_string(yaw);
        text += ",0.01,0.01,0.01,0.9,0.01,0.01,0.05,F:\\clips\\single_face.mp4\n";
        return text;
    };
    std::string none = "2.0";
    for (int i = 0; i < 5 + 136 + 12 + 3 + 7; ++i)
        none += ",nan";
    none += ",F:\\clips\\single_face.mp4\n";
    std::string empty = "3.0";
    for (int i = 0; i < 5 + 136 + 12 + 3 + 7; ++i)
        empty += ",";
    empty += ",F:\\clips\\single_face.mp4\n";
    const CaptureRead capture =
        read(header + "\n" + row("0.0", 0.99, 0.2, 0.0) + row("1.0", 0.98, 0.9, 0.0) + none +
             empty + row("4.0", 0.99, 0.4, 6.0) + row("5.0", 0.30, 1.0, 0.0));
    ASSERT_TRUE(capture.draft) << messages(capture);
    EXPECT_FALSE(has_errors(capture.diagnostics)) << messages(capture);
    // AU12's probability is its intensity; frames at 30 a second ("frame" is a float).
    EXPECT_NEAR(at(capture, 12, 0.0), 0.2, 1e-9);
    EXPECT_NEAR(at(capture, 12, 1.0 / 30), 0.9, 1e-9);
    // The frames without a face (2, 3) and the one below the confidence (5, FaceScore 0.3) are
    // left out: the face moves straight from frame 1 to frame 4.
    EXPECT_NEAR(at(capture, 12, 2.5 / 30), 0.9 + (0.4 - 0.9) * 1.5 / 3, 1e-9);
    EXPECT_NEAR(at(capture, 12, 4.0 / 30), 0.4, 1e-9);
    EXPECT_TRUE(has_message(capture, "3 of 6 rows left out")) << messages(capture);
    // Yaw 6 degrees against a median of 0: AU52 (toward the subject's right) at a fifth.
    EXPECT_NEAR(at(capture, 52, 4.0 / 30), 6.0 / kHeadYawDegrees, 1e-9);
    // Landmarks, emotions and the file's path are not read.
    EXPECT_EQ(curve_of(capture, 6)->curve.values().front(), 0.05);
}

// OpenFace's camera frame: Rx > 0 pitches the head down, Ry > 0 turns it to the subject's right,
// Rz > 0 tilts it to the left shoulder; the gaze less the head is the eyes' turn.
TEST(AuCapture, PoseAndGazeBecomeHeadAndEyeUnits) {
    const double pitch = 10 * kPi / 180, yaw = 15 * kPi / 180;
    char text[512];
    std::snprintf(text, sizeof text,
                  "timestamp, AU12_r, pose_Rx, pose_Ry, pose_Rz, gaze_angle_x, gaze_angle_y\n"
                  "0.0, 0, 0, 0, 0, 0, 0\n"
                  "0.1, 0, 0, 0, 0, 0, 0\n"
                  "0.2, 0, %f, %f, %f, %f, %f\n",
                  pitch, -yaw, -pitch, 0.0, pitch);
    const CaptureRead capture = read(text);
    ASSERT_TRUE(capture.draft) << messages(capture);
    EXPECT_NEAR(at(capture, 54, 0.2), 10 / kHeadPitchDegrees, 1e-4);  // down
    EXPECT_NEAR(at(capture, 51, 0.2), 15 / kHeadYawDegrees, 1e-4);    // left
    EXPECT_NEAR(at(capture, 56, 0.2), 10 / kHeadRollDegrees, 1e-4);   // tilted right
    EXPECT_EQ(at(capture, 53, 0.2), 0.0);
    // The gaze stays on the camera while the head turns left: the eyes turn right, by as much.
    EXPECT_NEAR(at(capture, 62, 0.2), 15 / kEyeYawDegrees, 1e-4);
    // The gaze goes down with the head: the eyes do not move up or down in it.
    EXPECT_NEAR(at(capture, 63, 0.2), 0.0, 1e-4);
    EXPECT_NEAR(at(capture, 64, 0.2), 0.0, 1e-4);
    EXPECT_EQ(at(capture, 54, 0.0), 0.0);  // the median pose is the rest
}

// OpenFace's pose_Tz (mm from the camera): nearer than its median is the head forward (AU57),
// farther back (AU58), 22 mm at 100 %; pose_Tx and pose_Ty are read for the note only.
TEST(AuCapture, TheHeadsDistanceIsAu57And58) {
    const CaptureRead capture = read(
        "timestamp, AU12_r, pose_Tx, pose_Ty, pose_Tz\n"
        "0.0, 0, 10, 40, 600\n"
        "0.1, 0, 12, 41, 600\n"
        "0.2, 0, 16, 43, 589\n"
        "0.3, 0, 10, 40, 644\n");
    ASSERT_TRUE(capture.draft) << messages(capture);
    EXPECT_NEAR(at(capture, 57, 0.2), 11.0 / kHeadForwardMillimetres, 1e-9);
    EXPECT_EQ(at(capture, 58, 0.2), 0.0);
    EXPECT_EQ(at(capture, 58, 0.3), 1.0);  // 44 mm back: as far as AU58 goes
    EXPECT_EQ(at(capture, 57, 0.0), 0.0);
    EXPECT_TRUE(has_message(capture,
                            "the head's distance (pose_Tz, median 600 mm from the camera) is "
                            "played as AUs 57/58 relative to it (22 mm at 100 %); its shift "
                            "sideways and up or down (pose_Tx across 6.0 mm, pose_Ty across "
                            "3.0 mm) is not played"))
        << messages(capture);
    // AU columns win over the distance they would be computed from.
    const CaptureRead own = read("timestamp, AU57_r, pose_Tz\n0, 0, 600\n0.1, 2.5, 0\n");
    ASSERT_TRUE(own.draft) << messages(own);
    EXPECT_NEAR(at(own, 57, 0.1), 0.5, 1e-9);
    EXPECT_EQ(at(own, 58, 0.1), 0.0);
}

TEST(AuCapture, SmoothingIsOffUnlessAsked) {
    const std::string text = "timestamp,AU12_r\n0,0\n0.1,5\n0.2,0\n0.3,0\n";
    const CaptureRead raw = read(text);
    EXPECT_NEAR(at(raw, 12, 0.1), 1.0, 1e-9);
    CaptureOptions smooth;
    smooth.smoothing = Seconds{0.25};
    const CaptureRead smoothed = read(text, smooth);
    EXPECT_NEAR(at(smoothed, 12, 0.1), 1.0 / 3, 1e-9);  // the mean of 0, 1, 0
}

TEST(AuCapture, ATableWithoutAuColumnsIsAnError) {
    const CaptureRead capture = read("a,b\n1,2\n");
    EXPECT_FALSE(capture.draft);
    EXPECT_TRUE(has_message(capture, "capture.csv:1:1: error: this table has no AU columns"));
    EXPECT_FALSE(read("").draft);
}

TEST(AuCapture, OutOfRangeValuesAreWarnedOfOnce) {
    const CaptureRead capture = read("timestamp,AU12_r\n0,1\n0.1,6.5\n0.2,7\n");
    ASSERT_TRUE(capture.draft);
    EXPECT_EQ(count_severity(capture.diagnostics, Severity::warning), 1);
    EXPECT_TRUE(has_message(capture,
                            "capture.csv:3:5: warning: AU12_r is 6.500 here, outside "
                            "0..5 (2 such rows)"));
    EXPECT_NEAR(at(capture, 12, 0.2), 1.0, 1e-9);
}

TEST(AuCapture, TablesAreRecognisedByTheirText) {
    EXPECT_TRUE(is_capture_table("take.CSV", "anything"));
    EXPECT_TRUE(is_capture_table("take.txt", "frame, timestamp, AU01_r\n1,0,0.5\n"));
    EXPECT_TRUE(is_capture_table("take.txt", ",frame,AU01,AU02\n0,0,0.1,0.2\n"));
    // A script's first lines with commas are not a table.
    EXPECT_FALSE(is_capture_table("hello.txt", "Hello, world.\nHow are you, AU12?\n"));
    EXPECT_FALSE(is_capture_table("hello.mien", "AU12, AU6\nsmile\n"));
    EXPECT_FALSE(is_capture_table("hello.mien", "Yes, no\nMaybe, so\n"));
    // A table of numbers without AU columns is a table still: an error, never words.
    EXPECT_TRUE(is_capture_table("numbers.txt", "a, b\n1, 2\n"));
}

TEST(AuCapture, TheRealOpenFaceFilePlays) {
    const std::string path = std::string(MIEN_SHARED_DIR) + "/data/openface/OpenFace_Test.csv";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "no " << path << " (../shared is absent)";
    std::string error;
    const SourceFilePtr file = read_source_file(path, input_limits::kOpenFaceCsv, error);
    ASSERT_TRUE(file) << error;
    EXPECT_TRUE(is_capture_table("renamed.txt", file->text()));
    const CaptureRead capture = read_au_capture(file);
    ASSERT_TRUE(capture.draft) << messages(capture);
    EXPECT_FALSE(has_errors(capture.diagnostics)) << messages(capture);
    EXPECT_EQ(count_severity(capture.diagnostics, Severity::warning), 0) << messages(capture);
    // Every row is a success at confidence 0.88: 100 frames, 1 ms apart (py-feat's test data).
    const AuCurve* brow = curve_of(capture, 1);
    ASSERT_NE(brow, nullptr);
    ASSERT_EQ(brow->curve.times().size(), 100u);
    EXPECT_NEAR(brow->curve.times().back(), 0.099, 1e-12);
    // AU01_r on OpenFace's 0-5 scale where AU01_c is 1 (0.6017 at 0.002 s), held at 0 where
    // AU01_c is 0 (0.7662 at 0.011 s).
    EXPECT_NEAR(brow->curve(0.002), 0.6017 / 5, 1e-9);
    EXPECT_EQ(brow->curve(0.011), 0.0);
    // The blink (AU45_r 1.405 at frame 42) is there.
    EXPECT_NEAR(at(capture, 45, 0.041), 1.405 / 5, 1e-9);
    // The head moves a little about its median pose, and so do the eyes.
    for (int au : {51, 53, 54, 61, 64}) {
        const AuCurve* curve = curve_of(capture, au);
        ASSERT_NE(curve, nullptr) << au;
        double largest = 0;
        for (double v : curve->curve.values())
            largest = std::max(largest, v);
        EXPECT_GT(largest, 0.005) << au;
        EXPECT_LT(largest, 0.5) << au;  // a few degrees, not a turn
    }
    EXPECT_TRUE(has_message(capture, "the gaze is taken from the gaze_0 and gaze_1 vectors"));
    EXPECT_TRUE(has_message(capture, "19.9° pitch down"));
}

}  // namespace
}  // namespace mien
