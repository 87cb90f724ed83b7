#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mien::cli {

// Exit codes of every verb (documented in docs/manual.md).
enum ExitCode : int {
    kExitOk = 0,
    kExitInputErrors = 1,  // the input has errors (diagnostics were printed)
    kExitUsage = 2,        // bad command line
    kExitIo = 3,           // a file could not be read or written
    kExitUnavailable = 4,  // a needed program or device is missing (ffmpeg, a display)
};

// What a verb gets: its own arguments (after the verb name) and where to write. Verbs write only
// to these streams, so tests can run them in-process.
// Writes "mien VERB: " on `err` and gives it back: how every problem a verb reports begins, so
// that a message in a pipeline's log says whose it is. VerbContext::report() is the same for the
// running verb; this is for the readers that get a stream and a verb name, and for sub-commands
// ("lexicon render").
std::ostream& report_to(std::ostream& err, std::string_view verb);

struct VerbContext {
    std::vector<std::string> args;
    std::ostream& out;
    std::ostream& err;
    bool colour = false;    // the stream is a terminal and NO_COLOR is unset
    bool terminal = false;  // `err` is a terminal: progress bars may redraw a line
    std::string verb = {};  // the running verb's name, as its messages give it

    // `err` after "mien VERB: ", for a problem to report: context.report() << "give one script\n".
    std::ostream& report() const { return report_to(err, verb); }
};

struct VerbOptions;

struct Verb {
    std::string_view name;
    std::string_view summary;  // one line for `mien help`
    std::string_view usage;    // full usage text for `mien help VERB`
    int (*run)(VerbContext& context);
    // Its options in the option table (cli/option_table.h), for the manual's lists; nullptr for a
    // verb with sub-commands that writes its own usage.
    const VerbOptions* options = nullptr;
    // A verb with sub-commands ("rig fit", "rig check"): each one's options, for the lists.
    std::span<const VerbOptions* const> sub_commands = {};
};

struct VerbCommandLine;

// A verb of one command line in the option table (cli/option_table.h): its name, usage and
// options are the command line's. `command_line` must outlive the verb (a function-local static).
Verb make_verb(const VerbCommandLine& command_line, std::string_view summary,
               int (*run)(VerbContext& context));

std::span<const Verb> verbs();
const Verb* find_verb(std::string_view name);

// Runs `mien ARGS...` (without the program name); returns the exit code.
int run_mien(std::span<const std::string> args, std::ostream& out, std::ostream& err, bool colour,
             bool terminal = false);

}  // namespace mien::cli
