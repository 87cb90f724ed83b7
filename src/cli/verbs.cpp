#include <iostream>
#include <vector>

#include "cli/verb.h"
#include "cli/verb_list.h"
#include "files/run_inputs.h"
#include "source/closest_names.h"

namespace mien::cli {

std::ostream& report_to(std::ostream& err, std::string_view verb) {
    return err << "mien " << verb << ": ";
}

Verb make_verb(const VerbCommandLine& command_line, std::string_view summary,
               int (*run)(VerbContext& context)) {
    return Verb{command_line.options.verb, summary, command_line.help, run, &command_line.options};
}

std::span<const Verb> verbs() {
    // The order is the order of `mien help`.
    static const std::vector<Verb> all = {
        make_verb(play_command_line(), "perform a script live in a window", run_play),
        make_verb(render_command_line(),
                  "render a performance to a video or images, without a display", run_render),
        make_verb(check_command_line(), "check scripts for errors, with located diagnostics",
                  run_check),
        make_verb(suggest_command_line(), "propose emblems for a script from its words",
                  run_suggest),
        make_verb(tracks_command_line(),
                  "show, plot or export the AU tracks of a script or an animation", run_tracks),
        make_verb(speak_command_line(), "speak a script with espeak-ng into a WAVE file",
                  run_speak),
        make_verb(convert_command_line(), "write a script's performance as a seed .anim file",
                  run_convert),
        make_verb(export_command_line(),
                  "write the performance as a glTF binary (head, AU morph targets, animation) and "
                  "its speech as WAV",
                  run_export),
        make_verb(batch_command_line(),
                  "render a stimulus set from a manifest (stills, videos, AUs)", run_batch),
        make_verb(aus_command_line(), "list the FACS action units, or decode a FACS code", run_aus),
        lexicon_verb(),
        make_verb(pose_command_line(), "render a still of the face showing an expression",
                  run_pose),
        face_verb(),
        rig_verb(),
        version_verb(),
        help_verb(),
    };
    return all;
}

const Verb* find_verb(std::string_view name) {
    for (const Verb& verb : verbs()) {
        if (verb.name == name)
            return &verb;
    }
    return nullptr;
}

int run_mien(std::span<const std::string> args, std::ostream& out, std::ostream& err, bool colour,
             bool terminal) {
    forget_inputs();  // a run's outputs may not replace its own inputs: a new run, new inputs
    if (args.empty()) {
        VerbContext context{{}, out, err, colour, terminal, "help"};
        help_verb().run(context);
        return kExitUsage;
    }
    std::string name = args[0];
    if (name == "--help" || name == "-h")
        name = "help";
    if (name == "--version")
        name = "version";
    const Verb* verb = find_verb(name);
    if (!verb) {
        std::vector<std::string> names;
        for (const Verb& v : verbs())
            names.emplace_back(v.name);
        err << "mien: unknown command '" << name << "'";
        const std::string suggestion = did_you_mean(closest_names(name, names));
        if (!suggestion.empty())
            err << "; " << suggestion;
        err << "\nRun 'mien help' for the list of commands.\n";
        return kExitUsage;
    }
    VerbContext context{{args.begin() + 1, args.end()}, out, err, colour, terminal,
                        std::string(verb->name)};
    for (const std::string& arg : context.args) {
        if (arg == "--help" || arg == "-h") {
            out << verb->usage;
            return kExitOk;
        }
    }
    return verb->run(context);
}

}  // namespace mien::cli
