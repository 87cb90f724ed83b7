#include "files/temporary_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <set>
#include <string_view>

namespace mien {
namespace {

constexpr std::string_view kOutputMark = ".mien-tmp-";
constexpr std::size_t kRandomDigits = 16;
constexpr std::size_t kMaxName = 255;

// 64 bits from the kernel's generator; a clock and a counter only if it is unavailable (the
// name must still be unique: O_EXCL guarantees nothing is overwritten either way).
std::string random_digits() {
    std::uint64_t value = 0;
    if (::getrandom(&value, sizeof value, GRND_NONBLOCK) != sizeof value) {
        static std::atomic<std::uint64_t> counter{0};
        value = static_cast<std::uint64_t>(
                    std::chrono::steady_clock::now().time_since_epoch().count()) *
                    0x9E3779B97F4A7C15ull +
                counter++;
    }
    static const char* hex = "0123456789abcdef";
    std::string digits(kRandomDigits, '0');
    for (std::size_t i = 0; i < kRandomDigits; ++i)
        digits[i] = hex[(value >> (4 * i)) & 0xF];
    return digits;
}

std::string pid_and_random() {
    return std::to_string(::getpid()) + "-" + random_digits();
}

// "PID-RANDOM" at the start of `text`: the PID, and in `length` how much of `text` it took.
std::optional<pid_t> read_pid_and_random(std::string_view text, std::size_t& length) {
    std::size_t i = 0;
    pid_t pid = 0;
    while (i < text.size() && i < 10 && text[i] >= '0' && text[i] <= '9')
        pid = pid * 10 + (text[i++] - '0');
    if (i == 0 || i >= text.size() || text[i] != '-' || pid <= 0)
        return std::nullopt;
    ++i;
    for (std::size_t k = 0; k < kRandomDigits; ++k, ++i) {
        if (i >= text.size() || !std::isxdigit(static_cast<unsigned char>(text[i])))
            return std::nullopt;
    }
    length = i;
    return pid;
}

// The PID in the name of one of mien's temporary files; nullopt for any other name.
std::optional<pid_t> owner_of_temporary(std::string_view name) {
    std::size_t length = 0;
    if (name.size() > 1 && name[0] == '.') {
        const std::size_t mark = name.rfind(kOutputMark);
        if (mark == std::string_view::npos || mark == 0)
            return std::nullopt;
        const std::string_view rest = name.substr(mark + kOutputMark.size());
        const auto pid = read_pid_and_random(rest, length);
        return pid && length == rest.size() ? pid : std::nullopt;
    }
    if (name.substr(0, 5) != "mien-")
        return std::nullopt;
    std::size_t i = 5;
    while (i < name.size() && name[i] >= 'a' && name[i] <= 'z')
        ++i;
    if (i == 5 || i >= name.size() || name[i] != '-')
        return std::nullopt;
    const std::string_view rest = name.substr(i + 1);
    const auto pid = read_pid_and_random(rest, length);
    if (!pid || (length < rest.size() && rest[length] != '.'))
        return std::nullopt;
    return pid;
}

bool is_gone(pid_t pid) {
    return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}

// The registered paths, for the signal handler: fixed storage (no allocation in the handler),
// a slot's state says whether its path may be read.
constexpr int kSlots = 64;
enum SlotState : int { kFree = 0, kFilling = 1, kInUse = 2 };
struct Slot {
    std::atomic<int> state{kFree};
    char path[4096];
};
std::array<Slot, kSlots> slots;
std::atomic<pid_t> handler_owner{0};  // the process that installed the handler

extern "C" void remove_temporaries_and_end(int signal_number) {
    const int saved_errno = errno;
    if (::getpid() == handler_owner.load()) {
        for (Slot& slot : slots) {
            if (slot.state.load() == kInUse)
                ::unlink(slot.path);
        }
    }
    errno = saved_errno;
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
}

}  // namespace

std::string temporary_path_beside(const std::string& target) {
    const std::size_t slash = target.rfind('/');
    const std::string folder = slash == std::string::npos ? "" : target.substr(0, slash + 1);
    std::string name = slash == std::string::npos ? target : target.substr(slash + 1);
    const std::string tail = std::string(kOutputMark) + pid_and_random();
    if (1 + name.size() + tail.size() > kMaxName)
        name.resize(kMaxName - 1 - tail.size());
    return folder + "." + name + tail;
}

int create_exclusively(const std::string& path) {
    return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
}

TemporaryRegistration::TemporaryRegistration(const std::string& path) {
    if (path.size() >= sizeof(Slot::path))
        return;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (slots[i].state.compare_exchange_strong(expected, kFilling)) {
            std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
            slots[i].state.store(kInUse);
            slot_ = i;
            return;
        }
    }
}

TemporaryRegistration::~TemporaryRegistration() {
    if (slot_ >= 0)
        slots[slot_].state.store(kFree);
}

void remove_temporaries_on_signals() {
    handler_owner = ::getpid();
    for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction action {};
        action.sa_handler = remove_temporaries_and_end;
        sigemptyset(&action.sa_mask);
        ::sigaction(signal_number, &action, nullptr);
    }
}

int sweep_stale_temporaries(const std::string& folder) {
    static std::mutex mutex;
    static std::set<std::string> swept;
    {
        std::lock_guard lock(mutex);
        if (!swept.insert(folder).second)
            return 0;
    }
    DIR* directory = ::opendir(folder.empty() ? "." : folder.c_str());
    if (!directory)
        return 0;
    const int directory_fd = ::dirfd(directory);
    int removed = 0;
    while (const dirent* entry = ::readdir(directory)) {
        const auto owner = owner_of_temporary(entry->d_name);
        if (!owner || !is_gone(*owner))
            continue;
        struct stat status {};
        if (::fstatat(directory_fd, entry->d_name, &status, AT_SYMLINK_NOFOLLOW) != 0 ||
            !S_ISREG(status.st_mode) || status.st_uid != ::geteuid())
            continue;
        if (::unlinkat(directory_fd, entry->d_name, 0) == 0)
            ++removed;
    }
    ::closedir(directory);
    return removed;
}

std::string temporary_folder() {
    const char* folder = std::getenv("TMPDIR");
    return folder && *folder ? std::string(folder) : std::string("/tmp");
}

std::unique_ptr<ScratchFile> ScratchFile::create(std::string_view kind, std::string_view suffix,
                                                 std::string& error) {
    const std::string folder = temporary_folder();
    sweep_stale_temporaries(folder);
    for (int attempt = 0; attempt < 16; ++attempt) {
        const std::string path =
            folder + "/mien-" + std::string(kind) + "-" + pid_and_random() + std::string(suffix);
        // Registered before it exists, so that no signal falls between the two.
        auto registration = std::make_unique<TemporaryRegistration>(path);
        const int fd = create_exclusively(path);
        if (fd >= 0)
            return std::unique_ptr<ScratchFile>(new ScratchFile(path, fd, std::move(registration)));
        const int reason = errno;
        registration.reset();
        errno = reason;
        if (errno != EEXIST) {
            error = "cannot make a temporary file in '" + folder + "': " + std::strerror(errno);
            return nullptr;
        }
    }
    error = "cannot make a temporary file in '" + folder + "': every name tried was taken";
    return nullptr;
}

ScratchFile::ScratchFile(std::string path, int fd,
                         std::unique_ptr<TemporaryRegistration> registration)
    : path_(std::move(path)), fd_(fd), registration_(std::move(registration)) {}

ScratchFile::~ScratchFile() {
    if (fd_ >= 0)
        ::close(fd_);
    ::unlink(path_.c_str());
}

bool ScratchFile::write(std::string_view bytes, std::string& error) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(fd_, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR)
                continue;
            error = "cannot write '" + path_ + "': " + std::strerror(errno);
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(written));
    }
    return true;
}

bool ScratchFile::close(std::string& error) {
    const int fd = fd_;
    fd_ = -1;
    if (fd >= 0 && ::close(fd) != 0) {
        error = "cannot write '" + path_ + "': " + std::strerror(errno);
        return false;
    }
    return true;
}

}  // namespace mien
