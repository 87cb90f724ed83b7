#include <ostream>
#include <string>

#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/performance_options.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "source/limits.h"
#include "source/source_file.h"

#if MIEN_HAVE_PLAYER
#include "app/player.h"
#endif

namespace mien::cli {

const VerbCommandLine& play_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "play",
        "SCRIPT",
        option_names({"--size", "--screenshot", "--at", "--after-change", "--frames", "--stats",
                      "--rig", "--no-wrinkles"},
                     {OptionGroup::performance, OptionGroup::face, OptionGroup::output}),
        "Opens a window in which the face performs SCRIPT (a .mien script, a .anim animation, BML\n"
        "or a captured AU table such as OpenFace's .csv).\n"
        "Edit the script in the window or on disk: the face follows within a fraction of a "
        "second.\n"
        "Press H in the window for the keys.\n",
    }};
    return verb;
}

namespace {}  // namespace

int run_play(VerbContext& context) {
    const auto args =
        read_arguments_with_one_operand(context, play_command_line(), "give one script to play");
    if (!args)
        return kExitUsage;
#if MIEN_HAVE_PLAYER
    PlayerOptions player;
    player.script_path = args->positional[0];
    if (auto size = args->value("--size");
        size &&
        (!parse_size(*size, 240, 8192, player.width, player.height) || player.width < 320)) {
        context.report() << "--size wants WIDTHxHEIGHT of at least 320x240, such as 1280x720\n";
        return kExitUsage;
    }
    player.screenshot_path = args->value("--screenshot");
    player.screenshot_output = read_output_options(*args);
    player.wrinkles = !args->has("--no-wrinkles");
    player.screenshot_after_change = args->has("--after-change");
    player.reload_stats = args->has("--stats");
    if (player.screenshot_after_change && !player.screenshot_path) {
        context.report() << "--after-change goes with --screenshot\n";
        return kExitUsage;
    }
    if (auto at = args->value("--at")) {
        if (!parse_time(*at, player.screenshot_at)) {
            context.report() << "--at wants a time such as 2.5s or 2500ms, not '" << *at << "'\n";
            return kExitUsage;
        }
        if (!player.screenshot_path) {
            context.report() << "--at goes with --screenshot\n";
            return kExitUsage;
        }
    }
    if (auto frames = args->value("--frames")) {
        int count = 0;
        if (!parse_count(*frames, 1, 1'000'000'000, count)) {
            context.report() << "--frames wants a positive number\n";
            return kExitUsage;
        }
        player.frame_limit = count;
    }
    if (auto rig = args->value("--rig")) {
        // The file must be there; what it says is the editor's to show (a rig with errors
        // opens with its diagnostics in the Rig tab, the face keeping mien's rig).
        std::string unreadable;
        if (!read_source_file(*rig, input_limits::kRig, unreadable)) {
            context.report() << "--rig " << *rig << ": " << unreadable << '\n';
            return kExitUsage;
        }
        player.rig_path = *rig;
    }
    if (!read_performance_options(*args, context, player.performance))
        return kExitUsage;
    if (args->has("--face")) {
        int exit_code = kExitOk;
        std::optional<ChosenFace> face = choose_face(*args, context, true, exit_code);
        if (!face)
            return exit_code;
        player.face = std::make_shared<const FaceModel>(std::move(face->model));
        if (face->rig)
            player.face_rig = std::make_shared<const FaceRig>(std::move(*face->rig));
        if (face->shapes)
            player.face_shapes = std::make_shared<const OwnShapes>(std::move(*face->shapes));
    }
    return run_player(player, context.out, context.err);
#else
    context.report() << "this mien was built without the player (MIEN_BUILD_PLAYER=OFF)\n";
    return kExitUnavailable;
#endif
}

}  // namespace mien::cli
