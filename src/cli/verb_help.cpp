#include <iomanip>
#include <ostream>

#include "cli/option_table.h"
#include "cli/verb_list.h"

namespace mien::cli {
namespace {

int run_help(VerbContext& context) {
    if (context.args.size() == 1 && context.args[0] == "--markdown") {
        // The option lists of docs/manual.md, which a test keeps equal to this.
        std::vector<const VerbOptions*> listed;
        for (const Verb& verb : verbs()) {
            if (verb.options)
                listed.push_back(verb.options);
            listed.insert(listed.end(), verb.sub_commands.begin(), verb.sub_commands.end());
        }
        context.out << options_markdown(listed);
        return kExitOk;
    }
    if (!context.args.empty()) {
        const Verb* verb = find_verb(context.args[0]);
        if (!verb) {
            context.report() << "unknown command '" << context.args[0] << "'\n";
            return kExitUsage;
        }
        context.out << verb->usage;
        return kExitOk;
    }
    context.out
        << "mien - text annotated with facial-expression emblems, performed by a 3D face\n\n"
           "usage: mien COMMAND [ARGS...]\n\ncommands:\n";
    for (const Verb& verb : verbs()) {
        context.out << "  " << std::left << std::setw(10) << verb.name << verb.summary << '\n';
    }
    context.out << "\n'mien help COMMAND' or 'mien COMMAND --help' shows a command's options.\n"
                   "Exit codes: 0 ok, 1 errors in the input, 2 bad command line, 3 file not\n"
                   "readable or writable, 4 a needed program or device is missing.\n";
    return kExitOk;
}

}  // namespace

const Verb& help_verb() {
    static const Verb verb{"help", "show the commands, or one command's usage",
                           "usage: mien help [COMMAND]\n"
                           "       mien help --markdown\n\n"
                           "--markdown prints the option lists of docs/manual.md.\n",
                           run_help};
    return verb;
}

}  // namespace mien::cli
