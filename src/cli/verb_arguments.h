#pragma once

#include <optional>
#include <string_view>

#include "cli/arguments.h"
#include "cli/option_table.h"
#include "cli/verb.h"

// How every verb begins: its command line read by its options in the option table, each problem
// reported as "mien VERB: ..." (VerbContext::report) so that no verb writes the prefix or the
// parse error by hand.
namespace mien::cli {

// The verb's command line: nullopt, with the parser's problem reported ("mien render: unknown
// option '--fsp'; did you mean '--fps'?"), when it is not one.
std::optional<Arguments> read_arguments(VerbContext& context, const VerbCommandLine& command_line);

// The same for a verb that takes one operand (a script, a manifest): nullopt too, with `problem`
// reported ("give one script to render"), when there is none or more than one.
std::optional<Arguments> read_arguments_with_one_operand(VerbContext& context,
                                                         const VerbCommandLine& command_line,
                                                         std::string_view problem);

// Reports a bad command line, "mien VERB: PROBLEM", then the verb's help (its usage lines and
// options) for the way to call it; returns kExitUsage, the verb's exit code then.
int usage_problem(VerbContext& context, const VerbCommandLine& command_line,
                  std::string_view problem);

}  // namespace mien::cli
