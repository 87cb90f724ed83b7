#include "source/data_file.h"

namespace mien {

SourceFilePtr read_data_file(const std::string& path, InputLimit limit, std::string_view what,
                             std::vector<Diagnostic>& diagnostics) {
    std::string error;
    SourceFilePtr file = read_source_file(path, limit, error);
    if (!file) {
        diagnostics.push_back(make_error(
            nullptr, {}, "cannot read the " + std::string(what) + " '" + path + "': " + error));
    }
    return file;
}

}  // namespace mien
