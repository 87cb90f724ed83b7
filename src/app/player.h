#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "face/face_model.h"
#include "face/face_rig.h"
#include "face/own_shapes.h"
#include "files/output_file.h"
#include "perform/perform.h"

namespace mien {

struct PlayerOptions {
    std::string script_path;
    int width = 1280;
    int height = 720;
    PerformRequest performance;
    // --face: another head and the rig carried to it (null: mien's default head).
    std::shared_ptr<const FaceModel> face;
    std::shared_ptr<const FaceRig> face_rig;
    // Its own shapes, when it has them (face/own_shapes.h; null: the rig alone moves it).
    std::shared_ptr<const OwnShapes> face_shapes;
    // --screenshot FILE --at T: render the window at T seconds, save it as PNG and exit.
    std::optional<std::string> screenshot_path;
    OutputOptions screenshot_output;  // how the screenshot may replace a file (--no-clobber)
    double screenshot_at = 0.0;
    // With a screenshot: after the first load, say so on stdout and wait for the script's text to
    // change on disk (a new stamp alone, such as a `touch`, is no change); the screenshot shows
    // the reloaded script (for tests of hot reload). Implies reload_stats.
    bool screenshot_after_change = false;
    // --stats: for every reload after a change on disk, print how long it took from the file
    // written to the face showing it, and the parts of that time.
    bool reload_stats = false;
    // For measurements: exit after this many frames and print the frame-time statistics.
    std::optional<int> frame_limit;
    // --rig FILE: the rig the face deforms by, open in the rig editor (the Rig tab), saved
    // there and reloaded when it changes on disk. None: mien's rig for the face.
    std::optional<std::string> rig_path;
    // --no-wrinkles: the skin drawn smooth, whatever the AUs (to measure what wrinkles cost).
    bool wrinkles = true;
};

// Opens the window and plays until it is closed. Returns a process exit code (cli/verb.h): 0, or
// 4 when no display or OpenGL 3.3 context can be had, 3 when a screenshot cannot be written.
int run_player(const PlayerOptions& options, std::ostream& out, std::ostream& err);

}  // namespace mien
