#include "cli/performance_options.h"

#include <ostream>
#include <string>

#include "cli/allow_path_option.h"

namespace mien::cli {

bool read_performance_options(const Arguments& args, VerbContext& context,
                              PerformRequest& options) {
    if (!read_allowed_paths(args, context, options.allowed_paths))
        return false;
    for (std::string_view name : {"lexicon", "rules", "idle", "seed", "rate", "lips", "face-id",
                                  "min-confidence", "smooth", "capture-fps"}) {
        const auto value = args.value("--" + std::string(name));
        if (!value)
            continue;
        const std::string problem = set_perform_option(name, *value, options);
        if (!problem.empty()) {
            context.report() << "--" << name << ": " << problem << '\n';
            return false;
        }
    }
    if (args.has("--no-speech"))
        options.speech = false;
    return true;
}

int report_performance(VerbContext& context, const PerformResult& result) {
    context.err << format_diagnostics(result.diagnostics, {context.colour, true});
    if (!result.readable)
        return kExitIo;
    if (!result.ok())
        return kExitInputErrors;
    return kExitOk;
}

}  // namespace mien::cli
