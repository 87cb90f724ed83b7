#include "files/output_file.h"

#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <streambuf>
#include <vector>

#include "files/file_kind.h"
#include "files/run_inputs.h"

namespace mien {
namespace {

std::string quoted(const std::string& path) {
    return "'" + path + "'";
}

std::string with_errno(const std::string& what) {
    return what + ": " + std::strerror(errno);
}

std::string folder_of(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

// What the output `named` resolves to and whether it may be replaced: the path the rename goes
// to, and the status of what is there now (exists = false for a new file).
struct Target {
    std::string path;
    bool exists = false;
    struct stat status {};
};

std::optional<std::string> resolve(const std::string& named, const OutputOptions& options,
                                   Target& target) {
    target = Target{named};
    struct stat link {};
    if (::lstat(named.c_str(), &link) != 0) {
        if (errno == ENOENT)
            return std::nullopt;
        return with_errno("cannot write " + quoted(named));
    }
    if (options.no_clobber) {
        return quoted(named) +
               " exists, and with --no-clobber mien does not replace an existing file";
    }
    target.status = link;
    if (S_ISLNK(link.st_mode)) {
        // A link the user owns is theirs to point where they like; one planted by somebody else
        // (a shared folder) must not send mien's output over a file of the user's.
        if (link.st_uid != ::geteuid()) {
            return quoted(named) +
                   " is a symbolic link owned by another user; mien follows only your own links";
        }
        char resolved[PATH_MAX];
        if (!::realpath(named.c_str(), resolved)) {
            return quoted(named) +
                   " is a symbolic link to nothing (or to a path that cannot be followed); "
                   "remove it or point it at a file";
        }
        target.path = resolved;
        if (::stat(resolved, &target.status) != 0)
            return with_errno("cannot write " + quoted(named));
    }
    target.exists = true;
    const std::string shown = target.path == named
                                  ? quoted(named)
                                  : quoted(named) + " (a link to " + quoted(target.path) + ")";
    if (!S_ISREG(target.status.st_mode)) {
        return shown + " is " + file_kind_name(target.status.st_mode) +
               "; mien replaces only regular files";
    }
    if (!options.replaces_its_input &&
        is_input_of_this_run(target.status.st_dev, target.status.st_ino)) {
        return shown +
               " is a file this command reads; mien does not write over its own input, "
               "choose another output";
    }
    return std::nullopt;
}

bool write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(fd, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR)
                continue;
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(written));
    }
    return true;
}

void sync_folder(const std::string& folder) {
    // Without this the new directory entry may be lost on a power cut though the data is safe.
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

}  // namespace

// A stream buffer over OutputFile::write: 64 KiB at a time, a failed write fails the stream.
class OutputFile::Buffer : public std::streambuf {
  public:
    explicit Buffer(OutputFile& file) : file_(file), space_(64 * 1024) {
        setp(space_.data(), space_.data() + space_.size());
    }
    bool drain() {
        const std::string_view pending(pbase(), static_cast<std::size_t>(pptr() - pbase()));
        setp(space_.data(), space_.data() + space_.size());
        return pending.empty() || file_.write(pending);
    }

  protected:
    int_type overflow(int_type c) override {
        if (!drain())
            return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return drain() ? 0 : -1; }

  private:
    OutputFile& file_;
    std::vector<char> space_;
};

std::optional<std::string> check_output_path(const std::string& path,
                                             const OutputOptions& options) {
    if (path.empty())
        return "an output needs a file name";
    Target target;
    return resolve(path, options, target);
}

std::unique_ptr<OutputFile> OutputFile::create(const std::string& path,
                                               const OutputOptions& options, std::string& error) {
    if (path.empty()) {
        error = "an output needs a file name";
        return nullptr;
    }
    Target target;
    if (auto refusal = resolve(path, options, target)) {
        error = *refusal;
        return nullptr;
    }
    std::unique_ptr<OutputFile> file(new OutputFile());
    file->named_ = path;
    file->target_ = target.path;
    file->options_ = options;
    const std::string folder = folder_of(target.path);
    sweep_stale_temporaries(folder);
    for (int attempt = 0; attempt < 16 && file->fd_ < 0; ++attempt) {
        file->temporary_ = temporary_path_beside(target.path);
        // Registered before it exists, so that no signal falls between the two.
        file->registration_ = std::make_unique<TemporaryRegistration>(file->temporary_);
        file->fd_ = create_exclusively(file->temporary_);
        if (file->fd_ < 0) {
            const int reason = errno;
            file->registration_.reset();
            file->temporary_.clear();
            errno = reason;
            if (reason != EEXIST)
                break;
        }
    }
    if (file->fd_ < 0) {
        error = with_errno("cannot write " + quoted(path) + ": cannot create a file in " +
                           quoted(folder));
        return nullptr;
    }
    struct stat created {};
    ::fstat(file->fd_, &created);
    file->device_ = created.st_dev;
    file->inode_ = created.st_ino;
    if (target.exists) {
        // The new file keeps the old one's permissions (and, for root, its owner).
        if (::fchmod(file->fd_, target.status.st_mode & 07777) != 0) {
            error = with_errno("cannot write " + quoted(path) + ": cannot set the permissions");
            return nullptr;
        }
        if (::geteuid() == 0)
            (void)::fchown(file->fd_, target.status.st_uid, target.status.st_gid);
    }
    return file;
}

OutputFile::~OutputFile() {
    stream_.reset();
    buffer_.reset();
    if (fd_ >= 0)
        ::close(fd_);
    if (!committed_ && !temporary_.empty())
        ::unlink(temporary_.c_str());
}

bool OutputFile::write(std::string_view bytes) {
    if (failure_)
        return false;
    if (fd_ < 0 || !write_all(fd_, bytes)) {
        failure_ = with_errno("cannot write " + quoted(named_));
        return false;
    }
    return true;
}

std::ostream& OutputFile::stream() {
    if (!stream_) {
        buffer_ = std::make_unique<Buffer>(*this);
        stream_ = std::make_unique<std::ostream>(buffer_.get());
    }
    return *stream_;
}

std::optional<std::string> OutputFile::commit() {
    auto fail = [&](std::string reason) {
        if (fd_ >= 0)
            ::close(fd_);
        fd_ = -1;
        ::unlink(temporary_.c_str());
        temporary_.clear();
        registration_.reset();
        return std::optional<std::string>(std::move(reason));
    };
    if (committed_)
        return fail("cannot write " + quoted(named_) + ": written already");
    if (buffer_ && !buffer_->drain() && !failure_)
        failure_ = "cannot write " + quoted(named_);
    if (failure_)
        return fail(*failure_);
    if (::fsync(fd_) != 0)
        return fail(with_errno("cannot write " + quoted(named_) + ": flushing to disk failed"));
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0)
        return fail(with_errno("cannot write " + quoted(named_) + ": closing failed"));
    // A program that wrote the file by name (ffmpeg) must have written ours, not a replacement.
    struct stat now {};
    if (::lstat(temporary_.c_str(), &now) != 0 || now.st_dev != device_ || now.st_ino != inode_ ||
        !S_ISREG(now.st_mode)) {
        return fail("cannot write " + quoted(named_) + ": its temporary file " +
                    quoted(temporary_) + " was removed or replaced while mien wrote it");
    }
    // The output may have changed during a long write (a render): the same rules again.
    Target target;
    if (auto refusal = resolve(named_, options_, target))
        return fail(*refusal);
    if (target.path != target_) {
        return fail("cannot write " + quoted(named_) +
                    ": it was pointed elsewhere while mien "
                    "wrote it");
    }
    int renamed = -1;
    if (options_.no_clobber) {
        renamed =
            ::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE);
        if (renamed != 0 && errno == EEXIST) {
            return fail(quoted(named_) +
                        " exists, and with --no-clobber mien does not replace "
                        "an existing file");
        }
        if (renamed != 0 && errno != EINVAL && errno != ENOSYS)
            return fail(with_errno("cannot write " + quoted(named_)));
    }
    if (renamed != 0 && ::rename(temporary_.c_str(), target_.c_str()) != 0)
        return fail(with_errno("cannot write " + quoted(named_)));
    committed_ = true;
    registration_.reset();
    sync_folder(folder_of(target_));
    return std::nullopt;
}

std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content,
                                                 const OutputOptions& options) {
    std::string error;
    auto file = OutputFile::create(path, options, error);
    if (!file)
        return error;
    file->write(content);
    return file->commit();
}

}  // namespace mien
