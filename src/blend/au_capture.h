#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "schedule/performance.h"
#include "source/diagnostic.h"
#include "source/source_file.h"

namespace mien {

// A captured face read back as AU curves: the CSV tables face trackers write (OpenFace 2.0 and
// 2.2 FeatureExtraction, py-feat's detector output) and mien's own `tracks --csv`
// (docs/csv-columns.md, docs/manual.md "OpenFace in and out"). Columns are found by name; any
// of them may be missing. What is read:
//   AUnn_r            intensity 0-5 -> 0..1 (AUnn_r_left, AUnn_r_right: each side, mien's own)
//   AUnn_c            presence: 0 holds that frame's AUnn_r at 0; an AU with only a presence
//                     column (OpenFace's AU28) plays at kPresenceIntensity while present
//   AUnn              py-feat's intensity or probability, 0..1
//   timestamp         seconds; without it `frame` (or the row's number) at CaptureOptions::fps
//   face_id           OpenFace 2.2's face of the row: one face is played (CaptureOptions)
//   success, confidence (py-feat: FaceScore)
//                     rows with success 0 or confidence below the threshold are left out: the
//                     face moves straight across them
//   pose_Rx, pose_Ry, pose_Rz (radians; py-feat: Pitch, Yaw, Roll in degrees)
//                     the head's rotation in OpenFace's camera frame (x right, y down, z away
//                     from the camera): Rx > 0 down, Ry > 0 toward the subject's right, Rz > 0
//                     tilted toward the subject's left shoulder. Played relative to the
//                     capture's median pose (the camera seldom faces the person square on) as
//                     AUs 51-56 at the angles below; unused when the table has AU51_r..AU58_r
//   gaze_angle_x, gaze_angle_y (radians; else the mean of gaze_0_* and gaze_1_*, as OpenFace
//                     computes them): the gaze in the camera frame, x > 0 toward the subject's
//                     left, y > 0 down. Less the head's rotation, relative to its median, as AUs
//                     61-64; unused when the table has AU61_r..AU64_r
//   pose_Tz (millimetres from the camera): the head's distance, relative to its median, as
//                     AUs 57 (nearer: forward) and 58 at kHeadForwardMillimetres; unused when the
//                     table has AU57_r or AU58_r. pose_Tx and pose_Ty (its shift sideways and up
//                     or down) are read for a note saying how far it moved: FACS has no such AU
// Everything else (landmarks, emotions, file names) is left unread.
struct CaptureOptions {
    std::optional<int> face_id;   // the face_id to play; default the first in the file
    double min_confidence = 0.5;  // 0..1: rows below it are left out
    Seconds smoothing{0};         // a centred moving average this wide over every curve; 0 off
    double fps = 30;              // frames per second of a table without timestamps
    // Whether `fps` was asked for (--capture-fps): then it is also the rate of a Live Link Face
    // take's timecodes, which is otherwise found from them (blend/live_link_csv.h).
    bool fps_given = false;
};

// The rotations of AUs 51-56 and 61-64 at intensity 1: the default rig's
// (assets/rig/default_rig.txt), so a capture replays its angles on the default head.
inline constexpr double kHeadYawDegrees = 30;       // AU51 left, AU52 right
inline constexpr double kHeadPitchDegrees = 20;     // AU53 up, AU54 down
inline constexpr double kHeadRollDegrees = 20;      // AU55 left, AU56 right
inline constexpr double kEyeYawDegrees = 30;        // AU61 left, AU62 right
inline constexpr double kEyePitchDegrees = 25;      // AU63 up, AU64 down
inline constexpr double kPresenceIntensity = 0.55;  // FACS C
// AU57 (head forward) and AU58 (back) at 100 %: the rig's 0.35 face units, 63 mm between the eyes.
inline constexpr double kHeadForwardMillimetres = 22;

// A centred moving average `width` wide (seconds) over values at strictly increasing times
// (--smooth, for AU tables and ARKit takes alike).
std::vector<double> smoothed(const std::vector<double>& times, const std::vector<double>& values,
                             double width);

struct CaptureRead {
    // The curves (expression channel, linear between frames, released after the last one);
    // none when there are errors.
    std::optional<PerformanceDraft> draft;
    // Notes at the header for what is missing or how it was read (columns, faces, rows left
    // out, the median pose); warnings for values out of range; errors (file:line:col) for cells
    // that are not numbers, rows of the wrong width, times that go back.
    std::vector<Diagnostic> diagnostics;
};

CaptureRead read_au_capture(const SourceFilePtr& file, const CaptureOptions& options = {});

// True for names ending in .csv (any case).
bool has_capture_extension(std::string_view path);

// True when the file is to be read as a captured AU table: by its name, or by its text (a Live
// Link Face take, blend/live_link_csv.h; or the first line a header of column names, the next
// line as many cells, and either one of the names an AU column (AU12_r, AU12_c, AU12) or every
// cell of that line a number), so that a table renamed .txt is never spoken as a script.
bool is_capture_table(std::string_view path, std::string_view text);

}  // namespace mien
