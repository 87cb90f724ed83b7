#include <ostream>

#include "blend/performance_file.h"
#include "bml/realise_bml.h"
#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/output_option.h"
#include "cli/verb_list.h"
#include "schedule/animation_file.h"
#include "schedule/animation_performance.h"

namespace mien::cli {

namespace {

constexpr std::string_view kUsage =
    "usage: mien convert FILE -o OUT.anim [options]\n"
    "       mien convert FILE.xml -o OUT.mien [--lexicon DIR]\n\n"
    "Writes the performance of a script (.mien) as the seed's expression-track animation: one\n"
    "TRACKnn per sequence of expressions that do not overlap, gaps as 'EXP Neutral'. Idle life\n"
    "is not written (a player adds its own). An .anim FILE is rewritten in the canonical layout.\n"
    "A BML FILE (.xml) with OUT.mien is written as the mien script it is realised as\n"
    "(docs/bml.md), so that you can go on in mien's language.\n"
    "docs/animation-formats.md says what is kept and what the format cannot hold.\n\n"
    "  -o, --output FILE  the .anim to write ('-' for standard output)\n"
    "  --lexicon DIR      the dictionary (default: the script's @lexicon, else mien's own)\n"
    "  --rules FILE       the blend rules (default: lexicon/rules/blend.rules)\n"
    "  --rate WPM         speaking rate in words per minute; wins over the script's @rate\n"
    "  --no-speech        time the script with the rate model instead of espeak-ng's speech\n"
    "  --allow-path DIR   let the script read under DIR too (repeatable; by default only under\n"
    "                     its own folder, its dictionary and mien's data)\n"
    "  --no-clobber       refuse to replace an existing OUT\n\n"
    "OUT is written beside itself and renamed when complete; it is never one of the files the\n"
    "command reads (FILE, its @lexicon entries, @audio, @timing, --rules).\n";

// BML to the mien script it is realised as: the script is the result, not a performance.
int convert_bml_to_script(VerbContext& context, const Arguments& args, const std::string& input,
                          const std::string& output) {
    std::string reason;
    const SourceFilePtr file = read_source_file(input, input_limits::kBml, reason);
    if (!file) {
        context.err << "mien convert: cannot read '" << input << "': " << reason << '\n';
        return kExitIo;
    }
    if (!is_bml_file(input, file->text())) {
        context.err << "mien convert: '" << input
                    << "' is not BML; only a BML file (.xml) is written as a .mien script\n";
        return kExitUsage;
    }
    const LexiconLoad lexicon =
        load_lexicon_directory(args.value("--lexicon").value_or(default_lexicon_directory()));
    const BmlRealisation realised = realise_bml(file, lexicon.lexicon);
    context.err << format_diagnostics(realised.diagnostics, {context.colour, true});
    if (has_errors(realised.diagnostics))
        return kExitInputErrors;
    if (!write_output(context, "convert", output, read_output_options(args),
                      [&](std::ostream& out) { out << realised.script_file->text(); }))
        return kExitIo;
    return kExitOk;
}

int run_convert(VerbContext& context) {
    static const OptionSpec specs[] = {
        {"--output", true, "-o"}, {"--lexicon", true}, {"--rules", true}, {"--rate", true},
        {"--no-speech"},          kAllowPathOption,    kNoClobberOption};
    std::string error;
    const auto args = parse_arguments(context.args, specs, error);
    if (!args) {
        context.err << "mien convert: " << error << '\n';
        return kExitUsage;
    }
    const auto output = args->value("--output");
    if (args->positional.size() != 1 || !output) {
        context.err << "mien convert: give one input FILE and -o OUT.anim\n"
                    << "Run 'mien help convert' for the options.\n";
        return kExitUsage;
    }
    PerformanceFileOptions options;
    if (!read_allowed_paths(*args, context.err, "convert", options.allowed_paths))
        return kExitUsage;
    for (std::string_view name : {"lexicon", "rules", "rate"}) {
        const auto value = args->value("--" + std::string(name));
        if (!value)
            continue;
        const std::string problem = set_performance_option(name, *value, options);
        if (!problem.empty()) {
            context.err << "mien convert: --" << name << ": " << problem << '\n';
            return kExitUsage;
        }
    }

    AnimationFile animation;
    const std::string& input = args->positional[0];
    if (output->size() > 5 && output->substr(output->size() - 5) == ".mien")
        return convert_bml_to_script(context, *args, input, *output);
    if (is_animation_path(input)) {
        std::string reason;
        const SourceFilePtr file = read_source_file(input, input_limits::kAnimation, reason);
        if (!file) {
            context.err << "mien convert: cannot read '" << input << "': " << reason << '\n';
            return kExitIo;
        }
        AnimationRead read = read_animation(file);
        context.err << format_diagnostics(read.diagnostics, {context.colour, true});
        if (!read.animation)
            return kExitInputErrors;
        animation = std::move(*read.animation);
    } else {
        options.idle = false;
        options.speech = !args->has("--no-speech");
        const PerformanceFile loaded = load_performance_file(input, options);
        context.err << format_diagnostics(loaded.diagnostics, {context.colour, true});
        if (!loaded.readable)
            return kExitIo;
        if (!loaded.ok())
            return kExitInputErrors;
        animation = animation_from_performance(loaded.performance, loaded.lexicon->lexicon);
    }
    if (!write_output(context, "convert", *output, read_output_options(*args),
                      [&](std::ostream& out) { write_animation(animation, out); }))
        return kExitIo;
    return kExitOk;
}

}  // namespace

const Verb& convert_verb() {
    static const Verb verb{"convert", "write a script's performance as a seed .anim file", kUsage,
                           run_convert};
    return verb;
}

}  // namespace mien::cli
