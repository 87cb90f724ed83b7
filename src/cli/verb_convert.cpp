#include <ostream>

#include "bml/realise_bml.h"
#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/performance_options.h"
#include "cli/verb_list.h"
#include "perform/perform.h"
#include "schedule/animation_file.h"
#include "schedule/animation_performance.h"

namespace mien::cli {

namespace {

const VerbCommandLine& command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "convert",
        "FILE",
        option_names({"--output"}, {OptionGroup::performance, OptionGroup::output}),
        "Writes the performance of a script (.mien) as the seed's expression-track animation: one\n"
        "TRACKnn per sequence of expressions that do not overlap, gaps as 'EXP Neutral'. Idle "
        "life\n"
        "is not written (a player adds its own), so --idle and --seed change nothing in it. An\n"
        ".anim FILE is rewritten in the canonical layout. docs/animation-formats.md says what is\n"
        "kept and what the format cannot hold.\n",
        "OUT is written beside itself and renamed when complete; it is never one of the files the\n"
        "command reads (FILE, its @lexicon entries, @audio, @timing, --rules).\n",
    }};
    return verb;
}

// BML to the mien script it is realised as: the script is the result, not a performance.
int convert_bml_to_script(VerbContext& context, const Arguments& args, const std::string& input,
                          const std::string& output, const PerformRequest& request) {
    std::string reason;
    const SourceFilePtr file = read_source_file(input, input_limits::kBml, reason);
    if (!file) {
        context.report() << "cannot read '" << input << "': " << reason << '\n';
        return kExitIo;
    }
    if (!is_bml_file(input, file->text())) {
        context.report() << "'" << input
                         << "' is not BML; only a BML file (.xml) is written as a .mien script\n";
        return kExitUsage;
    }
    // Realised as the other verbs perform it: placed by its words' times where it needs them.
    const BmlRealisation realised = realise_bml_for(file, request);
    context.err << format_diagnostics(realised.diagnostics, {context.colour, true});
    if (request.lips_from_bml)
        context.report() << "--lips bml: a .mien script has no place for <lips> visemes; they "
                            "are left out of '"
                         << output << "' (play or render the BML itself)\n";
    if (has_errors(realised.diagnostics))
        return kExitInputErrors;
    if (!write_output(context, output, read_output_options(args),
                      [&](std::ostream& out) { out << realised.script_file->text(); }))
        return kExitIo;
    return kExitOk;
}

int run_convert(VerbContext& context) {
    std::string error;
    const auto args = parse_arguments(context.args, command_line().specs, error);
    if (!args) {
        context.report() << error << '\n';
        return kExitUsage;
    }
    const auto output = args->value("--output");
    if (args->positional.size() != 1 || !output) {
        context.report() << "give one input FILE and -o OUT.anim\n"
                         << "Run 'mien help convert' for the options.\n";
        return kExitUsage;
    }
    PerformRequest options;
    if (!read_performance_options(*args, context, options))
        return kExitUsage;

    AnimationFile animation;
    const std::string& input = args->positional[0];
    // A BML file written as the script it is realised as; any other input makes an .anim.
    if (has_bml_extension(input) && output->size() > 5 &&
        output->substr(output->size() - 5) == ".mien")
        return convert_bml_to_script(context, *args, input, *output, options);
    if (is_animation_path(input)) {
        std::string reason;
        const SourceFilePtr file = read_source_file(input, input_limits::kAnimation, reason);
        if (!file) {
            context.report() << "cannot read '" << input << "': " << reason << '\n';
            return kExitIo;
        }
        AnimationRead read = read_animation(file);
        context.err << format_diagnostics(read.diagnostics, {context.colour, true});
        if (!read.animation)
            return kExitInputErrors;
        animation = std::move(*read.animation);
    } else {
        options.idle = false;
        const PerformResult loaded = perform_file(input, options);
        context.err << format_diagnostics(loaded.diagnostics, {context.colour, true});
        if (!loaded.readable)
            return kExitIo;
        if (!loaded.ok())
            return kExitInputErrors;
        if (!loaded.performance.curves().empty()) {
            // Key-frame curves come only from a captured AU table here (an .anim is read above):
            // the expression tracks written below would leave them out.
            context.report() << "'" << input
                             << "' is a captured AU table: it has no expressions to write as an "
                                ".anim ('mien tracks FILE --csv OUT.csv' writes its frames)\n";
            return kExitInputErrors;
        }
        animation = animation_from_performance(loaded.performance, loaded.lexicon->lexicon);
    }
    if (!write_output(context, *output, read_output_options(*args),
                      [&](std::ostream& out) { write_animation(animation, out); }))
        return kExitIo;
    return kExitOk;
}

}  // namespace

const Verb& convert_verb() {
    static const Verb verb{"convert", "write a script's performance as a seed .anim file",
                           command_line().help, run_convert, &command_line().options};
    return verb;
}

}  // namespace mien::cli
