#include <charconv>
#include <ostream>

#include "blend/live_link_csv.h"
#include "blend/openface_csv.h"
#include "blend/performance_sampler.h"
#include "blend/tracks_svg.h"
#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/performance_options.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "perform/arkit_mapping.h"
#include "perform/perform.h"
#include "schedule/performance_summary.h"

namespace mien::cli {

const VerbCommandLine& tracks_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "tracks",
        "FILE",
        option_names({"--fps", "--csv", "--arkit", "--arkit-json", "--plot", "--words", "--blinks"},
                     {OptionGroup::performance, OptionGroup::output}),
        "Schedules a script (.mien), an animation (.anim), BML (.xml) or a captured AU table\n"
        "(.csv: OpenFace, py-feat, mien's own, a Live Link Face take) and shows the action-unit\n"
        "tracks the face will perform. Without --csv, --arkit, --arkit-json or --plot, prints\n"
        "every expression instance with its start, apex start, apex end, end and region\n"
        "(seconds), and every key-frame curve.\n",
    }};
    return verb;
}

namespace {

bool parse_positive(std::string_view text, double& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && value > 0;
}

}  // namespace

int run_tracks(VerbContext& context) {
    const auto args = read_arguments_with_one_operand(
        context, tracks_command_line(),
        "give one script (.mien), animation (.anim), BML file or AU table (.csv)");
    if (!args)
        return kExitUsage;
    double fps = 60;
    if (const auto v = args->value("--fps"); v && (!parse_positive(*v, fps) || fps > 1000)) {
        context.report() << "--fps takes a number of frames per second (1..1000), not '" << *v
                         << "'\n";
        return kExitUsage;
    }
    PerformRequest options;
    if (!read_performance_options(*args, context, options))
        return kExitUsage;

    const PerformResult loaded = perform_file(args->positional[0], options);
    if (const int failed = report_performance(context, loaded))
        return failed;

    const auto csv = args->value("--csv");
    const auto plot = args->value("--plot");
    const auto arkit = args->value("--arkit");
    const auto arkit_json = args->value("--arkit-json");
    if (!csv && !plot && !arkit && !arkit_json) {
        SummaryOptions summary;
        summary.words = args->has("--words");
        summary.idle_instances = args->has("--blinks");
        context.out << summarise_performance(loaded.performance, summary);
        return kExitOk;
    }
    const PerformanceSampler sampler = loaded.sampler();  // with the speech channel, if spoken
    const std::vector<AuFrame> frames = sample_frames(sampler, loaded.performance.duration(), fps);
    const OutputOptions output = read_output_options(*args);
    if (csv && !write_output(context, *csv, output,
                             [&](std::ostream& out) { write_openface_csv(out, frames, fps); })) {
        return kExitIo;
    }
    if (arkit || arkit_json) {
        const ShapeMappingResult mapping = default_arkit_mapping();
        std::vector<ArkitFrame> weights;
        weights.reserve(frames.size());
        for (const AuFrame& frame : frames)
            weights.push_back(arkit_frame(mapping.mapping, frame));
        if (arkit && !write_output(context, *arkit, output, [&](std::ostream& out) {
                write_live_link_csv(out, weights, fps);
            })) {
            return kExitIo;
        }
        if (arkit_json && !write_output(context, *arkit_json, output, [&](std::ostream& out) {
                write_arkit_json(out, weights, fps);
            })) {
            return kExitIo;
        }
    }
    if (plot && !write_output(context, *plot, output, [&](std::ostream& out) {
            write_tracks_svg(out, loaded.performance, frames, fps);
        })) {
        return kExitIo;
    }
    return kExitOk;
}

}  // namespace mien::cli
