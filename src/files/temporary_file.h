#pragma once

#include <memory>
#include <string>
#include <string_view>

// Temporary files that a signal or a kill cannot leave behind for long.
//
// Every temporary file mien makes carries the PID of the run that made it and 64 random bits:
// ".NAME.mien-tmp-PID-RANDOM" beside an output NAME (output_file.h), "mien-KIND-PID-RANDOM.EXT"
// in the temporary folder for what other programs read or write (the speech ffmpeg muxes,
// ffmpeg's messages). The random part makes the name unpredictable, so nobody can plant a
// link under it beforehand; files are created with O_EXCL | O_NOFOLLOW anyway. The PID lets a
// later run tell a leftover (its run is gone: killed, or the machine went down) from a file of
// a run still working, and sweep_stale_temporaries() removes the leftovers.
namespace mien {

// The temporary name beside `target` (same folder, so the rename that replaces it is atomic):
// ".NAME.mien-tmp-PID-RANDOM", NAME cut so that the whole stays within 255 bytes.
std::string temporary_path_beside(const std::string& target);

// Creates `path` for writing, only if nothing (not even a dangling link) is there: O_CREAT |
// O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode 0666 less the umask. The descriptor, or -1 with errno.
int create_exclusively(const std::string& path);

// While it lives, `path` is removed if SIGINT, SIGTERM or SIGHUP ends the process (once
// remove_temporaries_on_signals() has run). Up to 64 paths at a time; more are left to the
// sweep of a later run.
class TemporaryRegistration {
  public:
    explicit TemporaryRegistration(const std::string& path);
    ~TemporaryRegistration();
    TemporaryRegistration(const TemporaryRegistration&) = delete;
    TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

  private:
    int slot_ = -1;
};

// Installs the handlers of SIGINT, SIGTERM and SIGHUP that remove the registered temporary
// files and then end the process as the signal would have. The handler only calls unlink(),
// signal() and raise(), which are async-signal-safe; a forked child that inherits it removes
// nothing (the files are its parent's). A verb that wants SIGINT for itself (`render` stops and
// keeps what it made) installs its own handler over this one while it runs.
void remove_temporaries_on_signals();

// Removes from `folder` the temporary files of mien runs that are no longer alive (regular files
// of this user only). Each folder is swept once per process; the number removed.
int sweep_stale_temporaries(const std::string& folder);

// The folder for scratch files: $TMPDIR if set, else /tmp.
std::string temporary_folder();

// A scratch file in temporary_folder(), "mien-KIND-PID-RANDOM.EXT", created exclusively and
// removed when this is destroyed or a signal ends the process. Creating one first sweeps the
// folder of stale scratch files.
class ScratchFile {
  public:
    // nullptr with `error` set when the file cannot be made. `suffix` includes its dot.
    static std::unique_ptr<ScratchFile> create(std::string_view kind, std::string_view suffix,
                                               std::string& error);
    ~ScratchFile();
    ScratchFile(const ScratchFile&) = delete;
    ScratchFile& operator=(const ScratchFile&) = delete;

    const std::string& path() const { return path_; }
    // Open for writing until close(); owned by this.
    int descriptor() const { return fd_; }
    // Writes all of `bytes` (the descriptor's position onwards); false with `error` on failure.
    bool write(std::string_view bytes, std::string& error);
    // Closes the descriptor, checking that what was written reached the file system.
    bool close(std::string& error);

  private:
    ScratchFile(std::string path, int fd, std::unique_ptr<TemporaryRegistration> registration);
    std::string path_;
    int fd_ = -1;
    std::unique_ptr<TemporaryRegistration> registration_;
};

}  // namespace mien
