#include "face/data_file.h"

#include <charconv>
#include <cmath>

namespace mien {

bool finite_float(std::string_view word, float& value) {
    const char* first = word.data();
    const char* last = first + word.size();
    if (first != last && *first == '+')
        ++first;
    const auto [end, error] = std::from_chars(first, last, value);
    return error == std::errc() && end == last && std::isfinite(value);
}

SourceFilePtr read_data_file(const std::string& path, InputLimit limit, std::string_view what,
                             std::vector<Diagnostic>& diagnostics) {
    std::string error;
    SourceFilePtr source = read_source_file(path, limit, error);
    if (!source) {
        Diagnostic d;
        d.message = "cannot read " + std::string(what) + " '" + path + "': " + error;
        diagnostics.push_back(std::move(d));
    }
    return source;
}

}  // namespace mien
