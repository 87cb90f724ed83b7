#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace mien {

// What stat(2) says of a file, enough to tell that it was written or replaced since it was
// last read: an editor's atomic save (a new file renamed over the old one) gives another inode
// even when it keeps the modification time, and an in-place write changes the size or the
// change time (ctime, which no tool can set back, unlike the modification time). The times come
// from the kernel's coarse clock, which moves once a tick (1-10 ms), so two writes of the same
// size within one tick can leave the same stamp: a reader that reads within a tick or so of the
// change looks at the content again (PlayerSession's watch does).
struct FileStamp {
    bool exists = false;
    std::uint64_t device = 0;
    std::uint64_t inode = 0;
    std::int64_t size = 0;                 // bytes
    std::chrono::nanoseconds modified{0};  // st_mtim, since the Unix epoch
    std::chrono::nanoseconds changed{0};   // st_ctim, since the Unix epoch
    friend bool operator==(const FileStamp&, const FileStamp&) = default;

    // The last change to the file (its content, or its name: a rename counts), on the system
    // clock; the epoch when it does not exist.
    std::chrono::system_clock::time_point changed_at() const;
};

// The stamp of the file at `path` now (following symbolic links); exists is false when it cannot
// be stat'ed.
FileStamp file_stamp(const std::string& path);

}  // namespace mien
