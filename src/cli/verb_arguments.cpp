#include "cli/verb_arguments.h"

#include <ostream>
#include <string>

namespace mien::cli {

std::optional<Arguments> read_arguments(VerbContext& context, const VerbCommandLine& command_line) {
    std::string error;
    auto args = parse_arguments(context.args, command_line.specs, error);
    if (!args)
        context.report() << error << '\n';
    return args;
}

std::optional<Arguments> read_arguments_with_one_operand(VerbContext& context,
                                                         const VerbCommandLine& command_line,
                                                         std::string_view problem) {
    auto args = read_arguments(context, command_line);
    if (args && args->positional.size() != 1) {
        usage_problem(context, command_line, problem);
        return std::nullopt;
    }
    return args;
}

int usage_problem(VerbContext& context, const VerbCommandLine& command_line,
                  std::string_view problem) {
    context.report() << problem << '\n' << command_line.help;
    return kExitUsage;
}

}  // namespace mien::cli
