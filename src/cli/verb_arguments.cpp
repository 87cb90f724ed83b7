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

bool read_count_option(const Arguments& args, VerbContext& context, std::string_view name, int low,
                       int high, int& value) {
    const auto text = args.value(name);
    if (!text || parse_count(*text, low, high, value))
        return true;
    context.report() << name << " wants a whole number from " << low << " to " << high << ", not '"
                     << *text << "'\n";
    return false;
}

bool read_picture_size(const Arguments& args, VerbContext& context, int& width, int& height) {
    const auto text = args.value("--size");
    const int default_width = width, default_height = height;
    if (!text || parse_size(*text, 16, 8192, width, height))
        return true;
    context.report() << "--size wants WIDTHxHEIGHT in pixels, 16 to 8192 (such as " << default_width
                     << "x" << default_height << "), not '" << *text << "'\n";
    return false;
}

std::string joined_operands(const Arguments& args) {
    std::string text;
    for (const std::string& part : args.positional)
        text += (text.empty() ? "" : " ") + part;
    return text;
}

int usage_problem(VerbContext& context, const VerbCommandLine& command_line,
                  std::string_view problem) {
    context.report() << problem << '\n' << command_line.help;
    return kExitUsage;
}

}  // namespace mien::cli
