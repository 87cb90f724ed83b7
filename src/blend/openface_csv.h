#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "facs/au_frame.h"
#include "source/diagnostic.h"
#include "source/source_file.h"

namespace mien {

// AU tracks as a CSV that tools reading OpenFace 2.x output can read (docs/csv-columns.md):
//   frame       1-based frame number, as OpenFace
//   timestamp   seconds, (frame - 1) / fps
//   confidence, success
//               1 and 1: a performed face is always found
//   gaze_angle_x, gaze_angle_y
//               radians, in OpenFace's camera frame (openface_angles)
//   pose_Tx, pose_Ty, pose_Tz
//               millimetres: the head's shift from its rest (Tz > 0 away from the camera, from
//               AUs 57/58); Tx and Ty 0, as the performed head turns but does not shift
//   pose_Rx, pose_Ry, pose_Rz
//               radians, in OpenFace's camera frame (openface_angles)
//   AUnn_r      for the 17 AUs OpenFace estimates (01 02 04 05 06 07 09 10 12 14 15 17 20 23 25
//               26 45), always, then for every other AU the frames drive, in AU order: the
//               intensity on OpenFace's 0-5 scale (5 * the larger side)
//   AUnn_r_left, AUnn_r_right
//               for unilateral AUs whose sides differ in some frame: each side, 0-5
// The header separates names with ", " and rows with "," as OpenFace 2.0 does; values have at
// most four decimals.
void write_openface_csv(std::ostream& out, std::span<const AuFrame> frames, double fps);

// A frame's head and eye AUs (51-56, 61-64) as OpenFace's angles (radians, its camera frame:
// x right, y down, z away from the camera), at the angles of blend/au_capture.h, which reads
// them back the other way:
//   pose_Rx  > 0 head down (AU54 - AU53)     pose_Ry > 0 toward the subject's right (AU52 - AU51)
//   pose_Rz  > 0 tilted toward the left shoulder (AU55 - AU56)
//   gaze_angle_x > 0 toward the subject's left: the eyes' turn (AU61 - AU62) less pose_Ry
//   gaze_angle_y > 0 down: the eyes' (AU64 - AU63) plus pose_Rx
//   pose_Tz  millimetres, > 0 away from the camera: (AU58 - AU57) * kHeadForwardMillimetres;
//            pose_Tx and pose_Ty are 0 (no AU shifts the head sideways or up)
struct OpenFaceAngles {
    double gaze_x = 0, gaze_y = 0, pose_rx = 0, pose_ry = 0, pose_rz = 0;
    double pose_tx = 0, pose_ty = 0, pose_tz = 0;
};
OpenFaceAngles openface_angles(const AuFrame& frame);

// The AU numbers OpenFace 2.x gives intensities for.
std::span<const int> openface_intensity_aus();

// A CSV table read by column name: the reader for mien's own CSV and for OpenFace's.
struct CsvTable {
    std::vector<std::string> columns;       // header names, spaces trimmed
    std::vector<std::vector<double>> rows;  // one value per column

    // Index of a column by exact name, or nullopt.
    std::optional<std::size_t> column(std::string_view name) const;
    // The values of one column (empty if absent).
    std::vector<double> values(std::string_view name) const;
};

struct CsvRead {
    CsvTable table;
    std::vector<Diagnostic> diagnostics;  // located: rows of the wrong width, cells not numbers
};

CsvRead read_csv_table(const SourceFilePtr& file);

// A cell's number as the CSV readers take it: all of `text` (from_chars: no spaces, no '+',
// "nan" and "inf" are not numbers here), finite.
bool parse_csv_number(std::string_view text, double& value);

}  // namespace mien
