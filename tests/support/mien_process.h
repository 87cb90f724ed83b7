#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace mien {

// The mien program run as a real process, for what only a process shows: signals, kills,
// a full disk behind standard output, the file-size limit.
struct MienLaunch {
    MienLaunch(std::vector<std::string> arguments, std::string out = "/dev/null",
               std::string errors = "/dev/null")
        : args(std::move(arguments)), stdout_path(std::move(out)), stderr_path(std::move(errors)) {}
    std::vector<std::string> args;
    std::string stdout_path;
    std::string stderr_path;
    std::vector<std::pair<std::string, std::string>> environment;  // set in the child
    long file_size_limit = -1;  // bytes; RLIMIT_FSIZE, with SIGXFSZ ignored (a "full disk")
};

inline pid_t start_mien(const MienLaunch& launch) {
    const pid_t child = ::fork();
    if (child != 0)
        return child;
    const int out = ::open(launch.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(launch.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0)
        ::_exit(126);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    for (const auto& [name, value] : launch.environment)
        ::setenv(name.c_str(), value.c_str(), 1);
    ::setenv("NO_COLOR", "1", 1);
    if (launch.file_size_limit >= 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{static_cast<rlim_t>(launch.file_size_limit),
                           static_cast<rlim_t>(launch.file_size_limit)};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    std::vector<char*> argv;
    static std::string program = MIEN_BINARY;
    argv.push_back(program.data());
    std::vector<std::string> args = launch.args;
    for (std::string& arg : args)
        argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
}

// The wait status of `pid` (blocks).
inline int wait_status(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

// The exit code of a run to its end, -signal when a signal ended it.
inline int run_mien_process(const MienLaunch& launch) {
    const int status = wait_status(start_mien(launch));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Polls `ready` every millisecond for up to `seconds`; whether it became true.
inline bool wait_until(const std::function<bool()>& ready, double seconds = 60.0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (ready())
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return ready();
}

}  // namespace mien
