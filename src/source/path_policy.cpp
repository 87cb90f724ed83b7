#include "source/path_policy.h"

#include <sys/stat.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <memory>

namespace mien {
namespace {

namespace fs = std::filesystem;

bool is_missing(int error_number) {
    return error_number == ENOENT || error_number == ENOTDIR;
}

// realpath(3) of `path`; empty with `error_number` set when it fails.
std::string real_path(const std::string& path, int& error_number) {
    const std::unique_ptr<char, decltype(&std::free)> real(::realpath(path.c_str(), nullptr),
                                                           &std::free);
    if (!real) {
        error_number = errno;
        return {};
    }
    return real.get();
}

}  // namespace

std::string describe_path_error(int error_number) {
    switch (error_number) {
        case ELOOP:
            return "a symbolic link loop (too many levels of symbolic links)";
        case ENAMETOOLONG:
            return "a name in it is longer than the file system allows";
        case EACCES:
            return "permission denied";
        case ENOENT:
        case ENOTDIR:
            return "no such file or folder";
        default:
            return std::strerror(error_number);
    }
}

PathStatus path_status(const std::string& path) {
    if (path.empty())
        return {PathKind::missing, {}};
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
        const int error_number = errno;
        if (is_missing(error_number))
            return {PathKind::missing, {}};
        return {PathKind::unresolved, describe_path_error(error_number)};
    }
    if (S_ISREG(info.st_mode))
        return {PathKind::file, {}};
    if (S_ISDIR(info.st_mode))
        return {PathKind::folder, {}};
    return {PathKind::other, {}};
}

ResolvedPath resolve_path(const std::string& path) {
    if (path.empty())
        return {{}, "an empty path"};
    fs::path absolute(path);
    if (absolute.is_relative()) {
        std::error_code error;
        const fs::path here = fs::current_path(error);
        if (error)
            return {{}, "the current folder cannot be found: " + error.message()};
        absolute = here / absolute;
    }
    // The longest prefix that exists is resolved by the system; the names after it are only
    // normalised (they cannot be links, since they do not exist).
    fs::path existing = absolute;
    fs::path rest;
    for (;;) {
        int error_number = 0;
        const std::string real = real_path(existing.string(), error_number);
        if (!real.empty()) {
            // path / "" would end in a separator.
            return {rest.empty() ? real : (fs::path(real) / rest).lexically_normal().string(), {}};
        }
        if (!is_missing(error_number))
            return {{}, describe_path_error(error_number)};
        if (!existing.has_relative_path())
            return {{}, "no part of it exists"};
        rest = rest.empty() ? existing.filename() : existing.filename() / rest;
        existing = existing.parent_path();
    }
}

bool is_within(const std::string& path, const std::string& folder) {
    const fs::path p = fs::path(path).lexically_normal();
    const fs::path f = fs::path(folder).lexically_normal();
    auto pi = p.begin();
    for (auto fi = f.begin(); fi != f.end(); ++fi) {
        // A trailing separator is an empty last element: "/data/" holds what "/data" holds.
        if (fi->empty() && std::next(fi) == f.end())
            break;
        if (pi == p.end() || *pi != *fi)
            return false;
        ++pi;
    }
    return true;
}

bool PathPolicy::allow(const std::string& folder) {
    const ResolvedPath resolved = resolve_path(folder);
    if (!resolved.ok())
        return false;
    for (const std::string& root : roots_) {
        if (root == resolved.path)
            return true;
    }
    roots_.push_back(resolved.path);
    return true;
}

const std::string* PathPolicy::root_of(const std::string& resolved_path) const {
    for (const std::string& root : roots_) {
        if (is_within(resolved_path, root))
            return &root;
    }
    return nullptr;
}

}  // namespace mien
