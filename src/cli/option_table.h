#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli/arguments.h"

// Every option of every verb, written once: its name, alias, value, help text and group. A verb
// names the options it takes (VerbOptions); its parse specs, its `--help` and usage line, and the
// option lists of docs/manual.md (`mien help --markdown`) are all made from this table, so they
// cannot disagree.
namespace mien::cli {

// What an option is about. Options of a group mean the same in every verb that takes them (the
// performance options are those of every verb that makes a performance); `verb` options are one
// verb's own.
enum class OptionGroup { verb, performance, view, face, output };

struct Option {
    // Empty: the option means the same in every verb that takes it. Otherwise the verb whose own
    // option it is ("render"): two verbs' `--fps` differ in range and default, so each has a row.
    std::string_view verb;
    std::string_view name;   // the long name with dashes: "--fps"
    std::string_view alias;  // "-o", or empty
    std::string_view value;  // what the value is called in the help ("N", "DIR"); empty: a flag
    std::string_view help;   // one paragraph, wrapped when printed
    OptionGroup group = OptionGroup::verb;
    bool repeatable = false;  // may be given several times (`--allow-path`)
    bool required = false;    // the verb needs it (`convert -o`): no brackets in the usage line
};

std::span<const Option> option_table();

// The options of a group, in table order (the performance options: --lexicon ... --allow-path).
std::vector<std::string_view> options_of(OptionGroup group);

// `own` followed by every option of each group: what a verb passes as VerbOptions::options.
std::vector<std::string_view> option_names(std::initializer_list<std::string_view> own,
                                           std::initializer_list<OptionGroup> groups);

// One way to call a verb, for its usage line: "mien aus --gallery DIR [--size WxH] ...".
struct UsageForm {
    std::string_view operands;              // "SCRIPT", "[CODE]"; before the options
    std::vector<std::string_view> options;  // the options shown, by long name
};

// A verb's options and the prose of its help around them.
struct VerbOptions {
    std::string_view verb;      // "render"
    std::string_view operands;  // "SCRIPT": what the usage line shows before the options
    // The options the verb takes, by long name; a verb's own row wins over a shared one.
    std::vector<std::string_view> options;
    std::string_view description;  // the paragraphs between the usage line and the options
    std::string_view notes = {};   // the paragraphs after the options (may be empty)
    // When the verb is called in several ways; empty: one form, the operands and every option.
    std::vector<UsageForm> forms = {};
};

// The row of `name` for `verb`: the verb's own, else the shared one; nullptr when there is none.
const Option* find_option(std::string_view verb, std::string_view name);

// The specs parse_arguments reads the verb's command line with.
std::vector<OptionSpec> option_specs(const VerbOptions& verb);

// The verb's `--help`: usage line, description, the options by group, notes.
std::string verb_help(const VerbOptions& verb);

// A verb's options with what is made of them, each made once: what every verb file would
// otherwise cache by hand. A verb keeps one of these in a function-local static.
struct VerbCommandLine {
    VerbOptions options;
    std::string help;               // verb_help(options)
    std::vector<OptionSpec> specs;  // option_specs(options)

    explicit VerbCommandLine(VerbOptions verb)
        : options(std::move(verb)), help(verb_help(options)), specs(option_specs(options)) {}
};

// The option lists of docs/manual.md: each group once, with the verbs that take it, then each
// verb's usage line and own options (Markdown).
std::string options_markdown(std::span<const VerbOptions* const> verbs);

}  // namespace mien::cli
