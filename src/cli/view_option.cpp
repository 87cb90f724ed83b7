#include "cli/view_option.h"

#include <ostream>
#include <string>

#include "source/closest_names.h"

namespace mien::cli {

#if MIEN_HAVE_GRAPHICS
bool read_view_option(const Arguments& args, VerbContext& context, ViewPreset& view) {
    view = ViewPreset::front;
    const auto name = args.value("--view");
    if (!name)
        return true;
    const auto parsed = parse_view_preset(*name);
    if (!parsed) {
        context.report() << "unknown view '" << *name << "'";
        const std::string suggestion = did_you_mean(closest_names(*name, view_preset_names()));
        if (!suggestion.empty())
            context.err << "; " << suggestion;
        context.err << "\n";
        return false;
    }
    view = *parsed;
    return true;
}
#endif

}  // namespace mien::cli
