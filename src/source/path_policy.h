#pragma once

#include <string>
#include <vector>

// Where an untrusted input may lead mien to read (docs/limits.md, "The path policy"). A script,
// a dictionary or a model names other files; before mien opens one, the name is resolved as the
// file system would (every symbolic link followed) and must lie under one of a few folders the
// user chose. Nothing here throws: a symbolic link loop or an over-long name is a problem to
// report, not an exception.
namespace mien {

// What a path names, after following its symbolic links.
enum class PathKind {
    missing,     // nothing there
    file,        // a regular file
    folder,      // a directory
    other,       // a FIFO, a device, a socket: mien reads none of these
    unresolved,  // the file system cannot say (a link loop, a name too long, no permission)
};

struct PathStatus {
    PathKind kind = PathKind::missing;
    std::string problem;  // for `unresolved`: why, in words ("a symbolic link loop")
};

// Follows links; never throws, never blocks (stat only, nothing is opened).
PathStatus path_status(const std::string& path);

// A path as the file system sees it: absolute, every symbolic link of its existing part
// followed, `.` and `..` gone. A part that does not exist yet is kept as written (normalised).
struct ResolvedPath {
    std::string path;     // empty when `problem` is set
    std::string problem;  // why it cannot be resolved ("a symbolic link loop")
    bool ok() const { return problem.empty(); }
};

ResolvedPath resolve_path(const std::string& path);

// True when the resolved `path` is `folder` or lies under it (both resolved, compared by whole
// names: /data/dictionary-old is not under /data/dictionary).
bool is_within(const std::string& path, const std::string& folder);

// Words for an error of the file system, as path_status and resolve_path give them: "a symbolic
// link loop", "a name longer than the file system allows".
std::string describe_path_error(int error_number);

// The folders an input may read under. Each is resolved when it is added, so a link that
// changes later does not move it.
class PathPolicy {
  public:
    // Adds `folder`; false (and unchanged) when it cannot be resolved.
    bool allow(const std::string& folder);

    // The allowed folder that holds resolved `path`, or nullptr.
    const std::string* root_of(const std::string& resolved_path) const;
    bool allows(const std::string& resolved_path) const { return root_of(resolved_path); }

    const std::vector<std::string>& roots() const { return roots_; }

  private:
    std::vector<std::string> roots_;
};

}  // namespace mien
