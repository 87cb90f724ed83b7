#include <filesystem>
#include <ostream>

#include "blend/blend_rules.h"
#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/verb_list.h"
#include "lexicon/lexicon.h"
#include "script/check_directives.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "source/path_policy.h"
#include "suggest/apply_suggestions.h"
#include "suggest/suggest_emblems.h"
#include "suggest/suggestion_files.h"

namespace mien::cli {
namespace {

const VerbCommandLine& command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "suggest",
        "SCRIPT",
        {"--apply", "--output", "--lexicon", "--rules", "--allow-path", "--no-clobber"},
        "Proposes emblems for a script from its words: raised brows on a question's last stressed\n"
        "word, an eyebrow flash on an exclamation, a head shake on a negation, a nod on an\n"
        "affirmation, the dictionary entry of an emotive word (not after a negation: \"not "
        "happy\"\n"
        "is no smile), the entry of a symbol written against a word. Never over an emblem of the\n"
        "same region, never more on a region than the blend rules allow. Each proposal is printed\n"
        "as a note on its word, with its reason and the rule that made it; --apply -o NEW writes\n"
        "the script with them inserted. The rules are data: lexicon/rules/suggest.rules and\n"
        "emotive.words (docs/suggest.md).\n",
        "NEW is never SCRIPT (nor any file the command reads): the script is yours to keep. A\n"
        "dictionary given with --lexicon uses its own rules/suggest.rules and emotive.words when "
        "it\n"
        "has them, else mien's.\n"
        "Exit codes: 0 done, 1 the script or a rules file has errors, 2 bad command line, 3 a "
        "file\n"
        "could not be read or written.\n",
        {{"SCRIPT", {"--lexicon", "--rules", "--allow-path"}},
         {"SCRIPT --apply -o NEW", {"--lexicon", "--rules", "--allow-path", "--no-clobber"}}},
    }};
    return verb;
}

std::string plural(std::size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

int run_suggest(VerbContext& context) {
    std::string error;
    const auto args = parse_arguments(context.args, command_line().specs, error);
    if (!args) {
        context.report() << error << '\n';
        return kExitUsage;
    }
    if (args->positional.size() != 1) {
        context.report() << "give one SCRIPT\n"
                         << "Run 'mien help suggest' for the options.\n";
        return kExitUsage;
    }
    const bool apply = args->has("--apply");
    const auto output = args->value("--output");
    if (apply && !output) {
        context.report() << "--apply writes a new script: give it with -o NEW (the script "
                            "itself is never written over)\n";
        return kExitUsage;
    }
    if (output && !apply) {
        context.report() << "-o NEW is the script with the suggestions applied: give --apply "
                            "too\n";
        return kExitUsage;
    }
    std::vector<std::string> allowed;
    if (!read_allowed_paths(*args, context, allowed))
        return kExitUsage;

    const std::string& path = args->positional[0];
    if (std::error_code ec;
        output && *output != "-" && std::filesystem::equivalent(path, *output, ec)) {
        context.report() << "'" << *output
                         << "' is SCRIPT itself: --apply writes a new script, "
                            "never over the one it reads; choose another name\n";
        return kExitUsage;
    }
    std::string reason;
    const SourceFilePtr file = read_source_file(path, input_limits::kScript, reason);
    if (!file) {
        context.report() << "cannot read '" << path << "': " << reason << '\n';
        return kExitIo;
    }
    const ScriptParse parse = parse_script(file);
    std::string directory = args->value("--lexicon").value_or("");
    if (directory.empty()) {
        directory =
            usable_lexicon_directive(parse.script, allowed).value_or(default_lexicon_directory());
    }
    if (path_status(directory).kind != PathKind::folder) {
        context.report() << "cannot read the dictionary '" << directory << "': not a folder\n";
        return kExitIo;
    }
    const LexiconLoad lexicon = load_lexicon_directory(directory);
    CheckOptions options;
    options.directives.dictionary_directory = directory;
    options.directives.allowed_paths = allowed;
    const CheckedScript checked = check_script(parse.script, lexicon.lexicon, options);
    const std::vector<Diagnostic> script_problems = script_diagnostics(parse, checked);
    // Notes go with the proposals, on standard output; problems on standard error. With -o -
    // the new script is standard output, so the notes go to standard error.
    const bool notes_on_err = output && *output == "-";
    std::ostream& notes = notes_on_err ? context.err : context.out;
    const DiagnosticFormat note_format{notes_on_err && context.colour, true};
    if (has_errors(script_problems)) {
        context.err << format_diagnostics(script_problems, {context.colour, true});
        context.report() << "'" << path << "' has errors; 'mien check " << path
                         << "' shows them: nothing is suggested for a script that does not "
                            "check\n";
        return kExitInputErrors;
    }

    const SuggestionFiles rules = load_suggestion_files(directory, lexicon.lexicon);
    const BlendRulesLoad blend =
        load_blend_rules(args->value("--rules").value_or(default_blend_rules_path()));
    std::vector<Diagnostic> rule_problems = rules.diagnostics;
    rule_problems.insert(rule_problems.end(), blend.diagnostics.begin(), blend.diagnostics.end());
    if (!rule_problems.empty())
        context.err << format_diagnostics(rule_problems, {context.colour, true});
    if (has_errors(rule_problems)) {
        context.report() << "the rules have errors (above): fix them first\n";
        return kExitInputErrors;
    }

    const SuggestionResult result =
        suggest_emblems(checked, lexicon.lexicon, rules.rules, rules.words, blend.rules);
    std::vector<Diagnostic> proposals;
    for (const Suggestion& s : result.suggestions)
        proposals.push_back(suggestion_note(s, file));
    notes << format_diagnostics(proposals, note_format);

    notes << plural(result.suggestions.size(), "suggestion") << " for " << path;
    const int held = result.over_existing + result.over_stack + result.negated;
    if (held > 0) {
        notes << " (held back: ";
        const char* comma = "";
        if (result.over_existing > 0) {
            notes << result.over_existing << " over an emblem already written";
            comma = ", ";
        }
        if (result.over_stack > 0) {
            notes << comma << result.over_stack << " where the region is taken";
            comma = ", ";
        }
        if (result.negated > 0)
            notes << comma << result.negated << " negated";
        notes << ")";
    }
    notes << '\n';
    if (!apply) {
        if (!result.suggestions.empty())
            notes << "'mien suggest " << path << " --apply -o NEW' writes them into a new script\n";
        return kExitOk;
    }

    const std::string applied = apply_suggestions(file->text(), result.suggestions);
    // The new script must check as the old one did: a suggestion that broke it would be a bug
    // here, and is refused rather than written.
    const ScriptParse new_parse = parse_script(make_source(*output, applied));
    const CheckedScript new_check = check_script(new_parse.script, lexicon.lexicon, options);
    if (has_errors(script_diagnostics(new_parse, new_check))) {
        context.err << format_diagnostics(script_diagnostics(new_parse, new_check),
                                          {context.colour, true});
        context.report() << "the script with the suggestions does not check (a bug of mien "
                            "suggest); nothing written\n";
        return kExitInputErrors;
    }
    if (!write_output(context, *output, read_output_options(*args),
                      [&](std::ostream& out) { out << applied; }))
        return kExitIo;
    if (*output != "-")
        notes << "wrote " << *output << " with " << plural(result.suggestions.size(), "emblem")
              << " inserted\n";
    return kExitOk;
}

}  // namespace

const Verb& suggest_verb() {
    static const Verb verb{"suggest", "propose emblems for a script from its words",
                           command_line().help, run_suggest, &command_line().options};
    return verb;
}

}  // namespace mien::cli
