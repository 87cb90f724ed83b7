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

std::span<const Verb> verbs() {
    // The order is the order of `mien help`.
    static const std::vector<Verb> all = {
        play_verb(),    render_verb(), check_verb(),   suggest_verb(), tracks_verb(),  speak_verb(),
        convert_verb(), export_verb(), batch_verb(),   aus_verb(),     lexicon_verb(), pose_verb(),
        face_verb(),    rig_verb(),    version_verb(), help_verb(),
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
