#pragma once

#include <array>
#include <iosfwd>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "blend/arkit_shapes.h"
#include "source/diagnostic.h"
#include "source/source_file.h"

namespace mien {

// The CSV Epic's Live Link Face app records on an iPhone (docs/arkit.md): a header
//   Timecode,BlendShapeCount,EyeBlinkLeft,...,TongueOut[,HeadYaw,...,RightEyeRoll]
// then one row per frame: the timecode HH:MM:SS:FF.fff (hours, minutes, seconds, the frame in
// that second and its fraction: "00:00:01:30.000" is 1.5 s at 60 frames per second), the number
// of values after it (61 with the rotations, 52 without), the 52 weights 0..1 and the nine
// rotations in radians.

// Writes `frames` (the first at 00:00:00:00.000, then one every 1/fps s) with the rotations,
// BlendShapeCount 61; weights at most six decimals.
void write_live_link_csv(std::ostream& out, std::span<const ArkitFrame> frames, double fps);

// The same frames as JSON (docs/arkit.md):
//   {"format": "mien-arkit 1", "fps": 60, "shapes": [52 names], "rotations": [9 names],
//    "frames": [{"time": 0, "timecode": "00:00:00:00.000", "shapes": [52 weights],
//                "rotations": [9 radians]}, ...]}
void write_arkit_json(std::ostream& out, std::span<const ArkitFrame> frames, double fps);

// The timecode of a time (seconds from the take's start) at `fps`: "HH:MM:SS:FF.fff".
std::string live_link_timecode(double seconds, double fps);

// A Live Link Face take read back: its frames, at times from its first row's.
struct LiveLinkTable {
    std::vector<double> times;  // seconds, strictly increasing, the first 0
    std::vector<ArkitFrame> frames;
    std::array<bool, kArkitShapeCount> has_shape{};  // columns absent read as 0
    bool has_head = false;                           // HeadYaw, HeadPitch, HeadRoll
    bool has_eyes = false;                           // both eyes' Yaw and Pitch
    double fps = 60;                                 // the rate the timecodes were read at
    Span header{};
};

struct LiveLinkRead {
    std::optional<LiveLinkTable> table;  // none when there are errors
    // Errors (file:line:col) for unknown columns (with "did you mean"), rows of the wrong width,
    // cells that are not numbers, NaN or infinite, malformed timecodes and times that do not
    // increase, rotations beyond ±π; warnings for weights outside 0..1 (held at the nearer end)
    // and a BlendShapeCount that is not the row's count; notes for missing columns and the rate.
    std::vector<Diagnostic> diagnostics;
};

// `fps`: the rate of the timecodes' frames when known (--capture-fps); otherwise the smallest
// usual rate (24, 25, 30, 48, 50, 60, 100, 120, 240) above the largest frame number of a take
// that crosses a second, and Live Link Face's 60 for a take shorter than that.
LiveLinkRead read_live_link_csv(const SourceFilePtr& file, std::optional<double> fps = {});

// True when the first line that is not blank starts with the cells Timecode,BlendShapeCount
// (any case): a Live Link Face take, whatever the file's name.
bool is_live_link_table(std::string_view text);

}  // namespace mien
