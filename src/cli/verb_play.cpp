#include <ostream>
#include <string>

#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/output_option.h"
#include "cli/verb_list.h"

#if MIEN_HAVE_PLAYER
#include "app/player.h"
#endif

namespace mien::cli {
namespace {

constexpr std::string_view kUsage =
    "usage: mien play SCRIPT [--size WxH] [--screenshot OUT.png --at TIME [--after-change]]\n"
    "                 [--frames N] [--stats] [--lexicon DIR] [--idle on|off] [--rate WPM]\n"
    "                 [--no-wrinkles]\n"
    "                 [--face FILE] [--landmarks FILE] [--save-landmarks FILE]\n\n"
    "Opens a window in which the face performs SCRIPT (a .mien script or a .anim animation).\n"
    "Edit the script in the window or on disk: the face follows within a fraction of a second.\n"
    "Press H in the window for the keys.\n\n"
    "  --size WxH          window size (default 1280x720)\n"
    "  --screenshot FILE   render the window at --at, save it as PNG and exit\n"
    "  --at TIME           the time of the screenshot: 2.5, 2.5s or 2500ms (default 0)\n"
    "  --after-change      with --screenshot: wait until SCRIPT's text changes on disk, then\n"
    "                      take it of the changed script\n"
    "  --frames N          play N frames, print frame-time statistics and exit\n"
    "  --stats             print, for each reload after SCRIPT changed on disk, the time from\n"
    "                      the file written to the face showing it\n"
    "  --lexicon DIR       the dictionary to use (default: the script's @lexicon, else mien's)\n"
    "  --idle on|off       idle life (blinks, drift) regardless of the script's @idle\n"
    "  --rate WPM          speaking rate regardless of the script's @rate\n"
    "  --no-wrinkles       draw the skin smooth (to compare the cost of the AUs' wrinkles)\n"
    "  --allow-path DIR    let the script read under DIR too (repeatable; by default only under\n"
    "                      its own folder, its dictionary and mien's data)\n"
    "  --no-clobber        refuse to replace an existing screenshot (or --save-landmarks) file\n"
    "%FACE%\n";

// The usage with the face options every rendering verb shares.
std::string_view usage() {
    static const std::string text = with_face_options(kUsage);
    return text;
}

const std::vector<OptionSpec>& options() {
    static const std::vector<OptionSpec> specs = {
        {"--size", true},    {"--screenshot", true}, {"--at", true},
        {"--frames", true},  {"--after-change"},     {"--stats"},
        {"--lexicon", true}, {"--idle", true},       {"--rate", true},
        {"--face", true},    {"--landmarks", true},  {"--save-landmarks", true},
        kAllowPathOption,    kNoClobberOption,       {"--no-wrinkles"},
    };
    return specs;
}

int run_play(VerbContext& context) {
    std::string error;
    const auto args = parse_arguments(context.args, options(), error);
    if (!args) {
        context.err << "mien play: " << error << '\n';
        return kExitUsage;
    }
    if (args->positional.size() != 1) {
        context.err << "mien play: give one script to play\n" << usage();
        return kExitUsage;
    }
#if MIEN_HAVE_PLAYER
    PlayerOptions player;
    player.script_path = args->positional[0];
    if (auto size = args->value("--size");
        size &&
        (!parse_size(*size, 240, 8192, player.width, player.height) || player.width < 320)) {
        context.err
            << "mien play: --size wants WIDTHxHEIGHT of at least 320x240, such as 1280x720\n";
        return kExitUsage;
    }
    player.screenshot_path = args->value("--screenshot");
    player.screenshot_output = read_output_options(*args);
    player.wrinkles = !args->has("--no-wrinkles");
    player.screenshot_after_change = args->has("--after-change");
    player.reload_stats = args->has("--stats");
    if (player.screenshot_after_change && !player.screenshot_path) {
        context.err << "mien play: --after-change goes with --screenshot\n";
        return kExitUsage;
    }
    if (auto at = args->value("--at")) {
        if (!parse_time(*at, player.screenshot_at)) {
            context.err << "mien play: --at wants a time such as 2.5s or 2500ms, not '" << *at
                        << "'\n";
            return kExitUsage;
        }
        if (!player.screenshot_path) {
            context.err << "mien play: --at goes with --screenshot\n";
            return kExitUsage;
        }
    }
    if (auto frames = args->value("--frames")) {
        int count = 0;
        if (!parse_count(*frames, 1, 1'000'000'000, count)) {
            context.err << "mien play: --frames wants a positive number\n";
            return kExitUsage;
        }
        player.frame_limit = count;
    }
    if (!read_allowed_paths(*args, context.err, "play", player.performance.allowed_paths))
        return kExitUsage;
    for (const char* name : {"lexicon", "idle", "rate"}) {
        if (auto value = args->value(std::string("--") + name)) {
            const std::string problem = set_perform_option(name, *value, player.performance);
            if (!problem.empty()) {
                context.err << "mien play: --" << name << ": " << problem << '\n';
                return kExitUsage;
            }
        }
    }
    if (args->has("--face")) {
        int exit_code = kExitOk;
        std::optional<ChosenFace> face = choose_face(*args, context, "play", true, exit_code);
        if (!face)
            return exit_code;
        player.face = std::make_shared<const FaceModel>(std::move(face->model));
        if (face->rig)
            player.face_rig = std::make_shared<const FaceRig>(std::move(*face->rig));
    }
    return run_player(player, context.out, context.err);
#else
    context.err << "mien play: this mien was built without the player (MIEN_BUILD_PLAYER=OFF)\n";
    return kExitUnavailable;
#endif
}

}  // namespace

const Verb& play_verb() {
    static const Verb verb{"play", "perform a script live in a window", usage(), run_play};
    return verb;
}

}  // namespace mien::cli
