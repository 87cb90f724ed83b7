#include "perform/staged.h"

#include "source/path_policy.h"

namespace mien {

Diagnostic unreadable(const std::string& what, const std::string& path, const std::string& why) {
    Diagnostic d;
    d.message = "cannot read " + what + " '" + path + "': " + why;
    return d;
}

std::string not_readable(const std::string& path, bool folder) {
    const PathStatus status = path_status(path);
    switch (status.kind) {
        case PathKind::missing:
            return folder ? "no such folder" : "no such file";
        case PathKind::unresolved:
            return status.problem;
        case PathKind::file:
            return folder ? "not a folder" : "";
        case PathKind::folder:
            return folder ? "" : "a folder, not a file";
        case PathKind::other:
            return "not a regular file (a FIFO, a device or a socket)";
    }
    return {};
}

bool read_dictionary(Staged& staged, const std::string& directory, PerformCache& inputs) {
    if (const std::string problem = not_readable(directory, true); !problem.empty()) {
        staged.result.readable = false;
        staged.result.diagnostics.push_back(unreadable("the dictionary", directory, problem));
        return false;
    }
    staged.result.lexicon = inputs.dictionary(directory);
    return true;
}

}  // namespace mien
