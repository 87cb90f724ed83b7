#include <charconv>
#include <ostream>

#include "blend/openface_csv.h"
#include "blend/performance_sampler.h"
#include "blend/tracks_svg.h"
#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/output_option.h"
#include "cli/verb_list.h"
#include "perform/perform.h"
#include "schedule/performance_summary.h"

namespace mien::cli {
namespace {

constexpr std::string_view kUsage =
    "usage: mien tracks FILE [--fps N] [--csv OUT.csv] [--plot OUT.svg] [options]\n\n"
    "Schedules a script (.mien) or an animation (.anim) and shows the action-unit tracks the\n"
    "face will perform. Without --csv or --plot, prints every expression instance with its\n"
    "start, apex start, apex end, end and region (seconds).\n\n"
    "  --fps N        frames per second of --csv and --plot (default 60)\n"
    "  --csv FILE     one row per frame, OpenFace-compatible columns (docs/csv-columns.md);\n"
    "                 '-' writes to standard output\n"
    "  --plot FILE    an SVG picture: expression bars, words, one curve per active AU\n"
    "  --words        with the summary, also list every word with its times\n"
    "  --blinks       with the summary, also list every blink\n"
    "  --lexicon DIR  the dictionary (default: the script's @lexicon, else mien's own)\n"
    "  --rules FILE   the blend rules (default: lexicon/rules/blend.rules)\n"
    "  --idle on|off  idle life (blinks, head and gaze drift); wins over the script's @idle\n"
    "  --seed N       seed of idle life (default 1): the same seed gives the same blinks\n"
    "  --rate WPM     speaking rate in words per minute; wins over the script's @rate\n"
    "  --no-speech    time the script with the rate model instead of speaking it with\n"
    "                 espeak-ng (no visemes then); without espeak-ng data it is always so\n"
    "  --allow-path DIR  let the script read under DIR too (repeatable; by default only under\n"
    "                 its own folder, its dictionary and mien's data)\n"
    "  --no-clobber   refuse to replace an existing --csv or --plot file\n";

bool parse_positive(std::string_view text, double& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && value > 0;
}

// The options that say how to load a performance.
bool parse_performance_options(const Arguments& args, std::string_view verb, std::ostream& err,
                               PerformRequest& options) {
    for (std::string_view name : {"lexicon", "rules", "idle", "seed", "rate"}) {
        const auto value = args.value("--" + std::string(name));
        if (!value)
            continue;
        const std::string problem = set_perform_option(name, *value, options);
        if (!problem.empty()) {
            err << "mien " << verb << ": --" << name << ": " << problem << '\n';
            return false;
        }
    }
    return true;
}

int run_tracks(VerbContext& context) {
    static const OptionSpec specs[] = {
        {"--fps", true},  {"--csv", true},     {"--plot", true},  {"--words"},
        {"--blinks"},     {"--lexicon", true}, {"--rules", true}, {"--idle", true},
        {"--seed", true}, {"--rate", true},    {"--no-speech"},   kAllowPathOption,
        kNoClobberOption,
    };
    std::string error;
    const auto args = parse_arguments(context.args, specs, error);
    if (!args) {
        context.err << "mien tracks: " << error << '\n';
        return kExitUsage;
    }
    if (args->positional.size() != 1) {
        context.err << "mien tracks: give one script (.mien) or animation (.anim)\n"
                    << "Run 'mien help tracks' for the options.\n";
        return kExitUsage;
    }
    double fps = 60;
    if (const auto v = args->value("--fps"); v && (!parse_positive(*v, fps) || fps > 1000)) {
        context.err << "mien tracks: --fps takes a number of frames per second (1..1000), not '"
                    << *v << "'\n";
        return kExitUsage;
    }
    PerformRequest options;
    if (!parse_performance_options(*args, "tracks", context.err, options) ||
        !read_allowed_paths(*args, context.err, "tracks", options.allowed_paths))
        return kExitUsage;
    options.speech = !args->has("--no-speech");

    const PerformResult loaded = perform_file(args->positional[0], options);
    context.err << format_diagnostics(loaded.diagnostics, {context.colour, true});
    if (!loaded.readable)
        return kExitIo;
    if (!loaded.ok())
        return kExitInputErrors;

    const auto csv = args->value("--csv");
    const auto plot = args->value("--plot");
    if (!csv && !plot) {
        SummaryOptions summary;
        summary.words = args->has("--words");
        summary.idle_instances = args->has("--blinks");
        context.out << summarise_performance(loaded.performance, summary);
        return kExitOk;
    }
    const PerformanceSampler sampler = loaded.sampler();  // with the speech channel, if spoken
    const std::vector<AuFrame> frames = sample_frames(sampler, loaded.performance.duration(), fps);
    const OutputOptions output = read_output_options(*args);
    if (csv && !write_output(context, "tracks", *csv, output,
                             [&](std::ostream& out) { write_openface_csv(out, frames, fps); })) {
        return kExitIo;
    }
    if (plot && !write_output(context, "tracks", *plot, output, [&](std::ostream& out) {
            write_tracks_svg(out, loaded.performance, frames, fps);
        })) {
        return kExitIo;
    }
    return kExitOk;
}

}  // namespace

const Verb& tracks_verb() {
    static const Verb verb{"tracks",
                           "show, plot or export the AU tracks of a script or an animation", kUsage,
                           run_tracks};
    return verb;
}

}  // namespace mien::cli
