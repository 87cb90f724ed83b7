#include <map>
#include <memory>
#include <optional>
#include <ostream>

#include "blend/au_capture.h"
#include "bml/realise_bml.h"
#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/option_table.h"
#include "cli/performance_options.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "lexicon/lexicon.h"
#include "perform/source_check.h"
#include "perform/source_kinds.h"
#include "script/ast_dump.h"
#include "script/check_directives.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "source/path_policy.h"

namespace mien::cli {

const VerbCommandLine& check_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "check",
        "FILE...",
        {"--json", "--werror", "--dump-ast", "--lexicon", "--allow-path", "--face-id",
         "--min-confidence", "--capture-fps"},
        "Checks mien scripts: syntax, dictionary names and symbols, FACS codes, spans, modifiers\n"
        "and directives, and a script's recording (@timing: its words against the alignment's,\n"
        "its phones against the viseme table). BML (.xml) is checked as the script it realises;\n"
        "a captured AU table (.csv: OpenFace, py-feat, mien's own) as it would be played.\n"
        "Prints every problem with its location and a hint, then a summary.\n",
        "Exit codes: 0 no errors (warnings allowed), 1 errors (or warnings with --werror),\n"
        "2 bad command line, 3 a script or the dictionary could not be read.\n"
        "docs/language.md describes the language.\n",
    }};
    return verb;
}

namespace {

std::string plural(int n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

class CheckRun {
  public:
    CheckRun(VerbContext& context, const Arguments& args) : context_(context), args_(args) {}

    int run() {
        if (!read_performance_options(args_, context_, request_))
            return kExitUsage;
        allowed_paths_ = request_.allowed_paths;
        const bool json = args_.has("--json");
        for (const std::string& path : args_.positional)
            check_file(path);
        if (json) {
            context_.out << diagnostics_to_json(all_);
        } else {
            // A script that could not be read (or whose dictionary could not) is an error
            // of the run: "0 errors" after "cannot read" would say the script is fine.
            context_.out << "checked " << kinds_checked() << ": "
                         << plural(errors_ + unreadable_files_, "error") << ", "
                         << plural(warnings_, "warning");
            if (unreadable_files_ > 0)
                context_.out << " (" << unreadable_files_ << " could not be read)";
            context_.out << '\n';
        }
        if (unreadable_files_ > 0)
            return kExitIo;
        if (errors_ > 0 || (args_.has("--werror") && warnings_ > 0))
            return kExitInputErrors;
        return kExitOk;
    }

  private:
    // The dictionary in `directory`, loaded once per run; null when it cannot be read.
    const Lexicon* lexicon(const std::string& directory) {
        if (const auto found = lexicons_.find(directory); found != lexicons_.end()) {
            return found->second ? &found->second->lexicon : nullptr;
        }
        if (const PathStatus status = path_status(directory); status.kind != PathKind::folder) {
            context_.report() << "cannot read the dictionary '" << directory << "': "
                              << (status.kind == PathKind::missing ? "no such folder"
                                  : status.kind == PathKind::unresolved
                                      ? status.problem
                                      : std::string("not a folder"))
                              << '\n';
            lexicons_[directory] = nullptr;
            return nullptr;
        }
        auto load = std::make_unique<LexiconLoad>(load_lexicon_directory(directory));
        const int broken = count_severity(load->diagnostics, Severity::error);
        if (broken > 0) {
            context_.report() << "note: the dictionary '" << directory << "' has "
                              << plural(broken, "error")
                              << "; its broken entries are left out ('mien lexicon check' shows "
                                 "them)\n";
        }
        const Lexicon* result = &load->lexicon;
        lexicons_[directory] = std::move(load);
        return result;
    }

    // "1 script", "6 BML files", "2 scripts and 1 capture" (an AU table or an ARKit take): what
    // was given, by kind (a file that could not be read by its extension), so that a table is
    // not called a script.
    std::string kinds_checked() const {
        std::vector<std::string> parts;
        if (scripts_ > 0 || (bml_files_ == 0 && tables_ == 0))
            parts.push_back(plural(scripts_, "script"));
        if (bml_files_ > 0)
            parts.push_back(plural(bml_files_, "BML file"));
        if (tables_ > 0)
            parts.push_back(plural(tables_, "capture"));
        std::string text = parts[0];
        for (std::size_t i = 1; i < parts.size(); ++i)
            text += (i + 1 == parts.size() ? " and " : ", ") + parts[i];
        return text;
    }

    void count_kind(bool bml, bool table) { ++(bml ? bml_files_ : table ? tables_ : scripts_); }

    void check_file(const std::string& path) {
        std::string reason;
        SourceFilePtr file =
            read_source_file(path,
                             has_bml_extension(path)       ? input_limits::kBml
                             : has_capture_extension(path) ? input_limits::kOpenFaceCsv
                                                           : input_limits::kScript,
                             reason);
        if (!file) {
            count_kind(has_bml_extension(path), has_capture_extension(path));
            unreadable("cannot read '" + path + "': " + reason);
            return;
        }
        // A table of numbers is never read as a script's words.
        if (!is_bml_file(path, file->text()) && is_capture_table(path, file->text())) {
            count_kind(false, true);
            report(check_capture(file, request_));
            return;
        }
        const bool bml = is_bml_file(path, file->text());  // BML is never read as a script
        count_kind(bml, false);
        ScriptParse parse = bml ? ScriptParse{} : parse_script(file);
        std::string directory;
        if (const auto option = args_.value("--lexicon")) {
            directory = *option;
        } else if (bml) {
            directory = default_lexicon_directory();
        } else if (const auto directive = usable_lexicon_directive(parse.script, allowed_paths_)) {
            directory = *directive;
        } else {
            directory = default_lexicon_directory();  // a bad @lexicon is reported by the check
        }
        const Lexicon* dictionary = lexicon(directory);
        if (!dictionary) {
            // lexicon() has said why on stderr; the JSON still gets a diagnostic.
            ++unreadable_files_;
            if (args_.has("--json")) {
                all_.push_back(make_error(nullptr, {},
                                          "'" + path + "' was not checked: its dictionary '" +
                                              directory + "' cannot be read"));
            }
            return;
        }
        std::optional<BmlRealisation> realised;
        if (bml) {
            // With the recording beside it, as the performing verbs realise it.
            realised = realise_bml(file, *dictionary, bml_options_for(file, request_));
            parse = realised->parse;
        }
        CheckOptions options;
        options.directives.dictionary_directory = directory;
        options.directives.allowed_paths = allowed_paths_;
        const CheckedScript checked = check_script(parse.script, *dictionary, options);
        std::vector<Diagnostic> diagnostics = script_diagnostics(parse, checked);
        if (realised) {
            diagnostics = realised->located_in_bml(std::move(diagnostics));
            diagnostics.insert(diagnostics.begin(), realised->diagnostics.begin(),
                               realised->diagnostics.end());
            sort_diagnostics(diagnostics);
        } else if (!has_errors(diagnostics)) {
            // The recording, as the pipeline's timing pass reads it for tracks and render.
            const std::vector<Diagnostic> recording = check_recording(checked, file, inputs_);
            diagnostics.insert(diagnostics.end(), recording.begin(), recording.end());
        }
        errors_ += count_severity(diagnostics, Severity::error);
        warnings_ += count_severity(diagnostics, Severity::warning);
        if (args_.has("--dump-ast")) {
            context_.out << dump_ast(parse.script) << dump_checked(checked);
        }
        print(diagnostics);
    }

    void report(const std::vector<Diagnostic>& diagnostics) {
        errors_ += count_severity(diagnostics, Severity::error);
        warnings_ += count_severity(diagnostics, Severity::warning);
        print(diagnostics);
    }

    void print(const std::vector<Diagnostic>& diagnostics) {
        if (args_.has("--json")) {
            all_.insert(all_.end(), diagnostics.begin(), diagnostics.end());
        } else {
            context_.err << format_diagnostics(diagnostics, {context_.colour, true});
        }
    }

    // Reported on stderr, and in the JSON as a diagnostic of no file, so that a script that
    // was not read never passes silently.
    void unreadable(const std::string& message) {
        ++unreadable_files_;
        if (args_.has("--json")) {
            all_.push_back(make_error(nullptr, {}, message));
        } else {
            context_.report() << message << '\n';
        }
    }

    VerbContext& context_;
    const Arguments& args_;
    std::map<std::string, std::unique_ptr<LexiconLoad>> lexicons_;
    std::vector<Diagnostic> all_;
    int errors_ = 0;
    int warnings_ = 0;
    int unreadable_files_ = 0;
    int scripts_ = 0, bml_files_ = 0, tables_ = 0;
    std::vector<std::string> allowed_paths_;  // --allow-path
    PerformRequest request_;                  // --face-id, --min-confidence, --capture-fps
    PerformCache inputs_;                     // the viseme table, for recordings' phones
};

}  // namespace

int run_check(VerbContext& context) {
    const auto args = read_arguments(context, check_command_line());
    if (!args)
        return kExitUsage;
    if (args->positional.empty())
        return usage_problem(context, check_command_line(), "no script given");
    return CheckRun(context, *args).run();
}

}  // namespace mien::cli
