#include "cli/allow_path_option.h"

#include <ostream>

#include "source/path_policy.h"

namespace mien::cli {

bool read_allowed_paths(const Arguments& args, VerbContext& context,
                        std::vector<std::string>& folders) {
    for (const std::string& folder : args.values_of(kAllowPathOption.name)) {
        const PathStatus status = path_status(folder);
        if (status.kind != PathKind::folder) {
            const std::string why = status.kind == PathKind::missing      ? "no such folder"
                                    : status.kind == PathKind::unresolved ? status.problem
                                                                          : "not a folder";
            context.report() << "--allow-path '" << folder << "': " << why << '\n';
            return false;
        }
        folders.push_back(folder);
    }
    return true;
}

}  // namespace mien::cli
