#include "render/video_encoder.h"

#include <cerrno>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "render/yuv420.h"

extern char** environ;

namespace mien {
namespace {

// Frames waiting for the pipe. Two is enough to keep ffmpeg busy while the next one renders and
// bounds memory at a few frames of 1280x720 RGBA.
constexpr std::size_t kQueueDepth = 3;

std::string lowercase_extension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension;
}

std::string number(double value) {
    std::ostringstream text;
    text.precision(10);
    text << value;
    return text.str();
}

// ffmpeg's muxer for the extensions mien writes: the file ffmpeg writes is a temporary one,
// whose name says nothing.
std::optional<std::string> muxer_for(const std::string& path) {
    const std::string extension = lowercase_extension(path);
    if (extension == ".mp4")
        return "mp4";
    if (extension == ".mov")
        return "mov";
    if (extension == ".mkv")
        return "matroska";
    if (extension == ".webm")
        return "webm";
    return std::nullopt;
}

std::vector<std::string> ffmpeg_arguments(const VideoOptions& options, const std::string& program,
                                          const std::string& write_to) {
    std::vector<std::string> args = {
        program,
        "-hide_banner",
        "-loglevel",
        "error",
        "-y",
        "-f",
        "rawvideo",
        "-pix_fmt",
        "yuv420p",
        "-video_size",
        std::to_string(options.width) + "x" + std::to_string(options.height),
        "-framerate",
        number(options.fps),
        "-i",
        "pipe:0"};
    const bool audio = options.audio_path.has_value();
    if (audio) {
        if (options.audio_offset > 0.0)
            args.insert(args.end(), {"-ss", number(options.audio_offset)});
        if (options.audio_duration)
            args.insert(args.end(), {"-t", number(*options.audio_duration)});
        args.insert(args.end(), {"-i", *options.audio_path});
    }
    args.insert(args.end(), {"-map", "0:v:0"});
    // The frames come converted (render/yuv420.h: BT.709, limited range), and the file says so:
    // players read untagged HD video as BT.709 anyway.
    args.insert(args.end(), {"-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc",
                             "bt709", "-color_range", "tv"});
    if (audio) {
        // The sound stops with the last frame, however many were written: a render stopped
        // early (Ctrl-C) has only the sound of what it shows. Padded with silence, the sound
        // is never the shorter stream, which would end the video before its last frames.
        args.insert(args.end(), {"-map", "1:a:0", "-af", "apad", "-shortest"});
    }
    if (lowercase_extension(options.path) == ".webm") {
        args.insert(args.end(), {"-c:v", "libvpx-vp9", "-deadline", "realtime", "-cpu-used", "8",
                                 "-b:v", "0", "-crf", std::to_string(options.quality + 12),
                                 "-row-mt", "1", "-pix_fmt", "yuv420p"});
        if (audio)
            args.insert(args.end(), {"-c:a", "libopus", "-b:a", "96k", "-ar", "48000"});
    } else {
        args.insert(args.end(), {"-c:v", "libx264", "-preset", options.preset, "-crf",
                                 std::to_string(options.quality), "-pix_fmt", "yuv420p"});
        if (audio)
            args.insert(args.end(), {"-c:a", "aac", "-b:a", "128k"});
        if (lowercase_extension(options.path) != ".mkv")
            args.insert(args.end(), {"-movflags", "+faststart"});
    }
    args.insert(args.end(), {"-f", muxer_for(options.path).value_or("mp4"), "file:" + write_to});
    return args;
}

// The last lines ffmpeg wrote, which name what went wrong.
std::string tail_of(const std::string& path, std::size_t max_lines = 6) {
    std::ifstream in(path);
    std::deque<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        if (line.empty())
            continue;
        lines.push_back(line);
        if (lines.size() > max_lines)
            lines.pop_front();
    }
    std::string text;
    for (const std::string& line : lines)
        text += (text.empty() ? "" : "\n") + line;
    return text;
}

}  // namespace

std::optional<std::string> find_program(const std::string& name) {
    if (name.find('/') != std::string::npos)
        return access(name.c_str(), X_OK) == 0 ? std::optional(name) : std::nullopt;
    const char* path = std::getenv("PATH");
    std::stringstream folders(path ? path : "/usr/bin:/bin");
    for (std::string folder; std::getline(folders, folder, ':');) {
        const std::string candidate = (folder.empty() ? "." : folder) + "/" + name;
        if (access(candidate.c_str(), X_OK) == 0)
            return candidate;
    }
    return std::nullopt;
}

struct VideoEncoder::Shared {
    VideoOptions options;
    std::unique_ptr<OutputFile> output;  // ffmpeg writes its temporary file
    pid_t child = -1;
    int pipe_fd = -1;
    std::unique_ptr<ScratchFile> log;  // ffmpeg's messages
    std::thread writer;
    std::mutex mutex;
    std::condition_variable changed;
    struct Frame {
        Image picture;
        std::optional<PixelRect> changed;
    };
    std::deque<Frame> queue;
    std::vector<std::uint8_t> planes;  // the frame being written, converted (writer thread only)
    bool closing = false;
    bool failed = false;
    bool finished = false;
    int written = 0;

    void write_loop() {
        while (true) {
            Frame frame;
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [&] { return closing || !queue.empty(); });
                if (queue.empty())
                    return;
                frame = std::move(queue.front());
                queue.pop_front();
            }
            changed.notify_all();
            const PixelRect whole{0, 0, frame.picture.width, frame.picture.height};
            rgba_to_yuv420(frame.picture, frame.changed.value_or(whole), planes);
            if (!write_all(planes.data(), planes.size())) {
                std::lock_guard lock(mutex);
                failed = true;
                queue.clear();
                changed.notify_all();
                return;
            }
            std::lock_guard lock(mutex);
            ++written;
        }
    }

    bool write_all(const std::uint8_t* data, std::size_t size) {
        while (size > 0) {
            const ssize_t n = ::write(pipe_fd, data, size);
            if (n < 0) {
                if (errno == EINTR)
                    continue;
                return false;  // EPIPE: ffmpeg has stopped reading
            }
            data += n;
            size -= static_cast<std::size_t>(n);
        }
        return true;
    }

    int wait_child() {
        int status = 0;
        while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
        }
        child = -1;
        return status;
    }
};

std::unique_ptr<VideoEncoder> VideoEncoder::open(const VideoOptions& options, std::string& error) {
    if (options.width <= 0 || options.height <= 0 || options.width % 2 || options.height % 2) {
        error = "a video needs an even width and height, not " + std::to_string(options.width) +
                "x" + std::to_string(options.height);
        return nullptr;
    }
    if (!muxer_for(options.path)) {
        error = "'" + options.path + "' is not a video name mien writes: end it in .mp4, .mov, " +
                ".mkv or .webm (or write images with a pattern such as frames/%05d.png)";
        return nullptr;
    }
    const auto program = find_program(options.ffmpeg);
    if (!program) {
        error = "cannot find the program '" + options.ffmpeg +
                "', which encodes the video; install it (Debian: apt-get install ffmpeg) or "
                "write images instead with -o DIR/%05d.png";
        return nullptr;
    }
    // A write into a pipe whose reader has gone must fail with EPIPE, not end mien.
    std::signal(SIGPIPE, SIG_IGN);

    std::unique_ptr<VideoEncoder> encoder(new VideoEncoder());
    auto shared = std::make_unique<Shared>();
    shared->options = options;
    shared->output = OutputFile::create(options.path, options.output, error);
    if (!shared->output)
        return nullptr;
    shared->log = ScratchFile::create("ffmpeg", ".log", error);
    if (!shared->log) {
        error = "cannot keep ffmpeg's messages: " + error;
        return nullptr;
    }
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) {
        error = std::string("cannot make a pipe to ffmpeg: ") + std::strerror(errno);
        return nullptr;
    }
    // Frames are large: a bigger pipe means fewer wake-ups for both sides.
    fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, shared->log->descriptor(), STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, shared->log->descriptor(), STDERR_FILENO);
    // ffmpeg in a process group of its own: Ctrl-C in the terminal reaches mien, which stops
    // feeding frames and lets ffmpeg finish the file; ffmpeg would otherwise stop by itself
    // with frames still in the pipe. If mien dies, ffmpeg reads the end of its input and ends.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);

    const std::vector<std::string> args =
        ffmpeg_arguments(options, *program, shared->output->temporary_path());
    std::vector<char*> argv;
    for (const std::string& arg : args)
        argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    pid_t child = -1;
    const int spawned =
        posix_spawn(&child, program->c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    close(fds[0]);
    std::string ignored;
    shared->log->close(ignored);
    if (spawned != 0) {
        error = "cannot start '" + *program + "': " + std::strerror(spawned);
        close(fds[1]);
        return nullptr;
    }
    shared->child = child;
    shared->pipe_fd = fds[1];
    Shared* raw = shared.get();
    shared->writer = std::thread([raw] { raw->write_loop(); });
    encoder->shared_ = std::move(shared);
    return encoder;
}

VideoEncoder::~VideoEncoder() {
    if (!shared_)
        return;
    Shared& s = *shared_;
    if (!s.finished) {
        {
            std::lock_guard lock(s.mutex);
            s.closing = true;
            s.queue.clear();
        }
        s.changed.notify_all();
        if (s.child > 0)
            kill(s.child, SIGKILL);  // unblocks a writer stuck on a full pipe
        if (s.writer.joinable())
            s.writer.join();
        if (s.pipe_fd >= 0)
            close(s.pipe_fd);
        if (s.child > 0)
            s.wait_child();
    }
    // The output's temporary file and the log go with `s`.
}

bool VideoEncoder::write(Image frame, std::optional<PixelRect> changed) {
    Shared& s = *shared_;
    std::unique_lock lock(s.mutex);
    s.changed.wait(lock, [&] { return s.failed || s.queue.size() < kQueueDepth; });
    if (s.failed)
        return false;
    s.queue.push_back({std::move(frame), changed});
    lock.unlock();
    s.changed.notify_all();
    return true;
}

bool VideoEncoder::finish(std::string& error) {
    Shared& s = *shared_;
    {
        std::lock_guard lock(s.mutex);
        s.closing = true;
    }
    s.changed.notify_all();
    s.writer.join();
    close(s.pipe_fd);
    s.pipe_fd = -1;
    const int status = s.wait_child();
    s.finished = true;
    if (s.failed || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string messages = tail_of(s.log->path());
        error = "ffmpeg could not make '" + s.options.path + "'";
        if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
            error += " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
        if (!messages.empty())
            error += ":\n" + messages;
        return false;
    }
    if (auto failure = s.output->commit()) {
        error = *failure;
        return false;
    }
    return true;
}

int VideoEncoder::frames_written() const {
    std::lock_guard lock(shared_->mutex);
    return shared_->written;
}

}  // namespace mien
