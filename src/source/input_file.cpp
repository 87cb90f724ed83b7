#include "source/input_file.h"

#include "files/file_kind.h"
#include "files/run_inputs.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace mien {
namespace {

std::string not_regular(mode_t mode) {
    const char* type = file_kind_name(mode);
    if (S_ISDIR(mode))
        return "is a folder, not a file";
    return std::string("is ") + type + ", not a regular file";
}

std::string too_large(std::size_t size, InputLimit limit) {
    return "is " + describe_size(size) + ", more than the " + describe_size(limit.bytes) +
           " mien reads for " + limit.kind;
}

// Closes the descriptor on every return path.
struct Descriptor {
    int fd = -1;
    ~Descriptor() {
        if (fd >= 0)
            ::close(fd);
    }
};

}  // namespace

std::string describe_size(std::size_t bytes) {
    constexpr std::size_t kKiB = 1024;
    char buffer[48];
    if (bytes >= input_limits::kMiB && bytes % input_limits::kMiB == 0) {
        std::snprintf(buffer, sizeof buffer, "%zu MiB", bytes / input_limits::kMiB);
    } else if (bytes >= input_limits::kMiB) {
        std::snprintf(buffer, sizeof buffer, "%.1f MiB",
                      static_cast<double>(bytes) / static_cast<double>(input_limits::kMiB));
    } else if (bytes >= kKiB) {
        std::snprintf(buffer, sizeof buffer, "%zu KiB", (bytes + kKiB - 1) / kKiB);
    } else {
        std::snprintf(buffer, sizeof buffer, "%zu bytes", bytes);
    }
    return buffer;
}

std::optional<std::string> read_input_file(const std::string& path, InputLimit limit,
                                           std::string& error) {
    struct stat before {};
    if (::stat(path.c_str(), &before) != 0) {
        error = std::strerror(errno);
        return std::nullopt;
    }
    if (!S_ISREG(before.st_mode)) {
        error = not_regular(before.st_mode);
        return std::nullopt;
    }
    if (static_cast<std::size_t>(before.st_size) > limit.bytes) {
        error = too_large(static_cast<std::size_t>(before.st_size), limit);
        return std::nullopt;
    }
    Descriptor file;
    file.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (file.fd < 0) {
        error = std::strerror(errno);
        return std::nullopt;
    }
    // The path may have been replaced between stat and open.
    struct stat opened {};
    if (::fstat(file.fd, &opened) != 0) {
        error = std::strerror(errno);
        return std::nullopt;
    }
    if (!S_ISREG(opened.st_mode)) {
        error = not_regular(opened.st_mode);
        return std::nullopt;
    }
    remember_input(file.fd);  // no output of this run may replace it (files/run_inputs.h)
    const auto size = static_cast<std::size_t>(opened.st_size);
    if (size > limit.bytes) {
        error = too_large(size, limit);
        return std::nullopt;
    }
    std::string bytes;
    // One byte more than the limit tells a file that grew past it from one that ends there.
    bytes.resize(std::min(size, limit.bytes) + 1);
    std::size_t filled = 0;
    while (true) {
        if (filled == bytes.size()) {
            if (filled > limit.bytes) {
                error = too_large(filled, limit);
                return std::nullopt;
            }
            bytes.resize(std::min(bytes.size() * 2, limit.bytes + 1));
        }
        const ssize_t got = ::read(file.fd, bytes.data() + filled, bytes.size() - filled);
        if (got < 0) {
            if (errno == EINTR)
                continue;
            error = std::strerror(errno);
            return std::nullopt;
        }
        if (got == 0)
            break;
        filled += static_cast<std::size_t>(got);
    }
    if (filled > limit.bytes) {
        error = too_large(filled, limit);
        return std::nullopt;
    }
    bytes.resize(filled);
    return bytes;
}

}  // namespace mien
