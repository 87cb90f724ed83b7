#pragma once

#include <optional>
#include <string>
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

// The operands joined by single spaces: a FACS code or a name may be given as one word or as
// several ("1+2 +5B" and "1+2" "+5B" are one code).
std::string joined_operands(const Arguments& args);

// Reports a bad command line, "mien VERB: PROBLEM", then the verb's help (its usage lines and
// options) for the way to call it; returns kExitUsage, the verb's exit code then.
int usage_problem(VerbContext& context, const VerbCommandLine& command_line,
                  std::string_view problem);

// The value of option `name` as a whole number within [low, high] into `value`, which keeps its
// default when the option is absent. False, with "--NAME wants a whole number from LOW to HIGH,
// not '...'" reported, when the value is not one.
bool read_count_option(const Arguments& args, VerbContext& context, std::string_view name, int low,
                       int high, int& value);

// The value of `--size` as WIDTHxHEIGHT, each within [16, 8192] pixels, into `width` and
// `height` (their defaults when it is absent); false, with the problem reported and the
// defaults given as the example, when it is not one.
bool read_picture_size(const Arguments& args, VerbContext& context, int& width, int& height);

}  // namespace mien::cli
