#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <future>
#include <ostream>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/option_table.h"
#include "cli/performance_options.h"
#include "cli/progress_bar.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "cli/view_option.h"
#include "files/temporary_file.h"
#include "perform/perform.h"
#include "source/ascii_case.h"
#include "source/closest_names.h"
#include "speech/wav_file.h"

#if MIEN_HAVE_GRAPHICS
#include "render/camera.h"
#include "render/frame_sequence.h"
#include "render/headless_renderer.h"
#include "render/image.h"
#include "render/lights.h"
#include "render/renderer.h"
#include "render/video_encoder.h"
#endif

namespace mien::cli {

const VerbCommandLine& render_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "render",
        "SCRIPT",
        option_names(
            {"--output", "--fps", "--size", "--from", "--to", "--samples", "--preset", "--quality",
             "--best", "--no-audio", "--stats"},
            {OptionGroup::performance, OptionGroup::view, OptionGroup::face, OptionGroup::output}),
        "Renders the performance of SCRIPT (a .mien script, a .anim animation, BML or a captured\n"
        "AU table such as OpenFace's .csv) without a display and encodes it with ffmpeg, with the\n"
        "speech as its sound track.\n",
        "Ctrl-C stops early and keeps what is rendered so far as a complete video, its sound cut\n"
        "to the same length. The video is written beside OUT and renamed when complete, so a\n"
        "failed or killed render leaves an old OUT as it was.\n",
    }};
    return verb;
}

namespace {

bool is_image_pattern(const std::string& path) {
    return path.find('%') != std::string::npos;
}

// The name of frame `index` under a printf-style pattern (frames/%05d.png); empty when the
// pattern is not one whole-number conversion.
std::string frame_name(const std::string& pattern, int index) {
    const std::size_t percent = pattern.find('%');
    if (percent == std::string::npos || pattern.find('%', percent + 1) != std::string::npos)
        return {};
    std::size_t end = percent + 1;
    while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end])))
        ++end;
    if (end >= pattern.size() || pattern[end] != 'd')
        return {};
    char buffer[4096];
    const int n = std::snprintf(buffer, sizeof buffer, pattern.c_str(), index);
    return n > 0 && n < static_cast<int>(sizeof buffer) ? std::string(buffer, n) : std::string{};
}

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) {
    interrupted = true;
}

// Ctrl-C during the render asks the loop to stop and finish the file instead of leaving half a
// video without its index; the previous handler comes back when the render ends.
class InterruptScope {
  public:
    InterruptScope() {
        interrupted = false;
        previous_ = std::signal(SIGINT, on_interrupt);
    }
    ~InterruptScope() { std::signal(SIGINT, previous_); }

  private:
    void (*previous_)(int);
};

struct RenderRequest {
    std::string script;
    std::string output;
    int width = 1280, height = 720, samples = 1, quality = 20;
    double fps = 30.0;
    std::optional<double> from, to;
    std::string preset = "ultrafast";
    bool audio = true;
    bool stats = false;
    bool best = false;
    OutputOptions output_options;
    bool wrinkles = true;
    PerformRequest performance;
};

// Reads the command line into a request; a message and false when it is not one.
bool read_request(const Arguments& args, RenderRequest& request, VerbContext& context) {
    request.script = args.positional[0];
    request.output = args.value("--output")
                         .value_or(std::filesystem::path(request.script).stem().string() + ".mp4");
    if (const auto size = args.value("--size")) {
        if (!parse_size(*size, 16, 8192, request.width, request.height) || request.width % 2 != 0 ||
            request.height % 2 != 0) {
            context.report() << "--size wants WIDTHxHEIGHT in even pixels, 16 to 8192 (such as "
                                "1280x720), not '"
                             << *size << "'\n";
            return false;
        }
    }
    int fps = static_cast<int>(request.fps);
    if (!read_count_option(args, context, "--fps", 1, 240, fps))
        return false;
    request.fps = fps;
    for (const char* name : {"--from", "--to"}) {
        if (const auto text = args.value(name)) {
            double seconds = 0.0;
            if (!parse_time(*text, seconds)) {
                context.report() << name << " wants a time such as 2.5s, 2500ms or 1:02.5, "
                                 << "not '" << *text << "'\n";
                return false;
            }
            (std::string_view(name) == "--from" ? request.from : request.to) = seconds;
        }
    }
    if (request.from && request.to && *request.to <= *request.from) {
        context.report() << "--to (" << *request.to << " s) must come after --from ("
                         << *request.from << " s)\n";
        return false;
    }
    if (!read_count_option(args, context, "--samples", 1, 64, request.samples) ||
        !read_count_option(args, context, "--quality", 0, 51, request.quality))
        return false;
    if (const auto preset = args.value("--preset")) {
        static const std::vector<std::string> presets = {
            "ultrafast", "superfast", "veryfast", "faster",   "fast",
            "medium",    "slow",      "slower",   "veryslow", "placebo"};
        if (std::find(presets.begin(), presets.end(), *preset) == presets.end()) {
            context.report() << "unknown --preset '" << *preset << "'";
            const std::string suggestion = did_you_mean(closest_names(*preset, presets));
            context.err
                << (suggestion.empty() ? "" : "; ") << suggestion
                << "\nThe presets are libx264's: ultrafast superfast veryfast faster fast medium "
                   "slow slower veryslow\n";
            return false;
        }
        request.preset = *preset;
    }
    request.audio = !args.has("--no-audio");
    request.stats = args.has("--stats");
    request.best = args.has("--best");
    request.output_options.no_clobber = args.has("--no-clobber");
    request.wrinkles = !args.has("--no-wrinkles");
    if (!read_performance_options(args, context, request.performance))
        return false;
    if (!is_image_pattern(request.output)) {
        const std::string extension =
            lower_ascii(std::filesystem::path(request.output).extension().string());
        if (extension != ".mp4" && extension != ".mov" && extension != ".mkv" &&
            extension != ".webm") {
            context.report()
                << "'" << request.output
                << "' is not a video name mien writes: end it in .mp4, .mov, .mkv or .webm, or "
                   "give a frame pattern such as frames/%05d.png\n";
            return false;
        }
    }
    if (is_image_pattern(request.output) && frame_name(request.output, 0).empty()) {
        context.report() << "'" << request.output
                         << "' is not a frame pattern: use one %d, such as frames/%05d.png\n";
        return false;
    }
    return true;
}

// Wall time per frame of each stage of the loop, for --stats.
class StageTimes {
  public:
    StageTimes() : cpu_started_(process_cpu_seconds()) {}
    void start() { last_ = std::chrono::steady_clock::now(); }
    void lap(const std::string& stage) {
        const auto now = std::chrono::steady_clock::now();
        auto it = std::find_if(stages_.begin(), stages_.end(),
                               [&](const auto& s) { return s.first == stage; });
        if (it == stages_.end())
            it = stages_.insert(stages_.end(), {stage, {}});
        it->second.push_back(std::chrono::duration<double, std::milli>(now - last_).count());
        last_ = now;
    }
    // Process CPU time (the renderer's threads included, ffmpeg not) is what a loaded machine
    // distorts least: it says what a frame costs when the cores are free.
    void print(std::ostream& out, int frames) {
        const double cpu = process_cpu_seconds() - cpu_started_;
        char head[128];
        std::snprintf(head, sizeof head, "  %-18s mean   %8.2f ms\n", "mien CPU per frame",
                      1000.0 * cpu / std::max(frames, 1));
        out << head;
        for (auto& [stage, samples] : stages_) {
            std::sort(samples.begin(), samples.end());
            char line[128];
            std::snprintf(line, sizeof line, "  %-18s median %8.2f ms  max %8.2f ms\n",
                          stage.c_str(), samples[samples.size() / 2], samples.back());
            out << line;
        }
    }

  private:
    static double process_cpu_seconds() {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
               1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    }
    double cpu_started_;
    std::chrono::steady_clock::time_point last_;
    std::vector<std::pair<std::string, std::vector<double>>> stages_;
};

#if MIEN_HAVE_GRAPHICS

std::string clock_text(double seconds) {
    const int whole = static_cast<int>(std::lround(std::max(0.0, seconds)));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%d:%02d", whole / 60, whole % 60);
    return buffer;
}

// Writes PNG frames one behind the renderer, so encoding a picture overlaps drawing the next.
class ImageSequence {
  public:
    ImageSequence(std::string pattern, OutputOptions options)
        : pattern_(std::move(pattern)), options_(options) {}
    ~ImageSequence() { wait(); }
    bool write(Image image, int index, std::string& error) {
        if (!wait(error))
            return false;
        const std::string path = frame_name(pattern_, index);
        pending_ = std::async(std::launch::async, [this, path, image = std::move(image)] {
            std::string problem;
            if (!write_png(image, path, problem, options_))
                return problem;
            return std::string{};
        });
        return true;
    }
    bool wait(std::string& error) {
        if (pending_.valid())
            error = pending_.get();
        return error.empty();
    }

  private:
    void wait() {
        std::string ignored;
        wait(ignored);
    }
    std::string pattern_;
    OutputOptions options_;
    std::future<std::string> pending_;
};

// The speech as a temporary WAVE file for ffmpeg to mux (mien-speech-PID-RANDOM.wav in the
// temporary folder): removed when the render ends, on SIGINT/SIGTERM, or by a later run after
// a kill.
class TemporaryAudio {
  public:
    bool write(const SynthesizedSpeech& speech, std::string& error) {
        file_ = ScratchFile::create("speech", ".wav", error);
        if (!file_) {
            error = "cannot keep the sound track: " + error;
            return false;
        }
        return file_->write(wav_file_bytes({speech.sample_rate, speech.samples}), error) &&
               file_->close(error);
    }
    std::string path() const { return file_ ? file_->path() : std::string(); }

  private:
    std::unique_ptr<ScratchFile> file_;
};

int render_performance(const RenderRequest& request, const Arguments& args, ViewPreset view,
                       VerbContext& context) {
    HeadsMadeAhead heads(args, !request.best);
    PerformResult file = perform_file(request.script, request.performance);
    if (const int failed = report_performance(context, file))
        return failed;

    const double duration = file.performance.duration().count();
    const double from = request.from.value_or(0.0);
    const double to = request.to.value_or(duration);
    if (from >= duration && duration > 0.0) {
        context.report() << "--from " << from << " s is past the performance's end (" << duration
                         << " s)\n";
        return kExitUsage;
    }
    const int frame_count = std::max(1, static_cast<int>(std::lround((to - from) * request.fps)));
    const double video_seconds = frame_count / request.fps;

    int exit_code = kExitOk;
    std::optional<ChosenFace> face = choose_face(args, context, true, exit_code);
    if (!face)
        return exit_code;
    Pose pose;
    Pose caster_pose;

    std::vector<Diagnostic> diagnostics;
    auto renderer = HeadlessRenderer::create(diagnostics);
    // The shadow pass from the light head halves its triangles (llvmpipe's cost is per
    // triangle); --best keeps the full head's own shadow.
    heads.give_light_caster(*face);
    if (!renderer) {
        context.err << format_diagnostics(diagnostics, {context.colour, false});
        return kExitUnavailable;
    }
    renderer->set_model(face->model);
    if (face->caster)
        renderer->renderer().set_shadow_caster(&*face->caster);
    renderer->renderer().set_wrinkles(request.wrinkles);
    renderer->renderer().set_quality(request.best ? RenderQuality::still()
                                                  : RenderQuality::motion());
    // One camera for the whole video, framed on the head at rest, so that head movements show
    // as movement instead of being followed.
    const float aspect = float(request.width) / float(request.height);
    const Camera camera = frame_view(renderer->renderer().framing_bounds(), view, aspect);
    const Lights lights = studio_lights(camera);
    StillOptions still;
    still.width = request.width;
    still.height = request.height;
    still.samples = request.samples;
    still.supersample = 1;

    std::string error;
    const bool images = is_image_pattern(request.output);
    const std::filesystem::path folder = std::filesystem::path(request.output).parent_path();
    if (!folder.empty()) {
        std::error_code made;
        std::filesystem::create_directories(folder, made);
        if (made) {
            context.report() << "cannot make the folder '" << folder.string()
                             << "': " << made.message() << '\n';
            return kExitIo;
        }
    }
    const bool with_audio = request.audio && !images && file.speech &&
                            !file.speech->speech.samples.empty() &&
                            file.speech->speech.length().count() > from;
    TemporaryAudio audio;
    if (with_audio && !audio.write(file.speech->speech, error)) {
        context.report() << error << '\n';
        return kExitIo;
    }

    std::unique_ptr<VideoEncoder> encoder;
    std::unique_ptr<ImageSequence> sequence;
    if (images) {
        sequence = std::make_unique<ImageSequence>(request.output, request.output_options);
    } else {
        VideoOptions video;
        video.path = request.output;
        video.width = request.width;
        video.height = request.height;
        video.fps = request.fps;
        video.preset = request.preset;
        video.quality = request.quality;
        video.output = request.output_options;
        if (with_audio) {
            video.audio_path = audio.path();
            video.audio_offset = from;
            video.audio_duration = video_seconds;
        }
        encoder = VideoEncoder::open(video, error);
        if (!encoder) {
            context.report() << error << '\n';
            return find_program(video.ffmpeg) ? kExitIo : kExitUnavailable;
        }
    }

    const PerformanceSampler sampler = file.sampler();
    ProgressBar progress(context.err, context.terminal, frame_count, "rendering",
                         1.0 / request.fps);
    const InterruptScope interrupt_scope;
    const auto started = std::chrono::steady_clock::now();
    StageTimes times;
    FrameSequenceCalls calls;
    calls.keep_going = [] { return !interrupted; };
    calls.pose = [&](int index) {
        times.start();
        const AuFrame frame = sampler.sample(Seconds(from + index / request.fps));
        face->pose_for(frame, pose);
        face->caster_pose_for(frame, caster_pose);
        times.lap("sample + deform");
        renderer->set_pose(pose);
        if (face->caster)
            renderer->renderer().update_shadow_caster(caster_pose);
        times.lap("upload");
    };
    calls.lap = [&](const char* stage) { times.lap(stage); };
    calls.deliver = [&](Image picture, int index, std::optional<PixelRect> changed) {
        const bool written = images ? sequence->write(std::move(picture), index, error)
                                    : encoder->write(std::move(picture), changed);
        times.lap(images ? "queue for PNG" : "queue for ffmpeg");
        if (written)
            progress.update(index + 1);
        return written;  // when not, finish() below says why
    };
    const SequenceOutcome outcome =
        render_frame_sequence(*renderer, frame_count, still, camera, lights, calls);
    if (outcome.end == SequenceEnd::no_picture) {
        context.report() << "the OpenGL driver cannot make a " << request.width << "x"
                         << request.height << " picture; try a smaller --size\n";
        return kExitUnavailable;
    }
    const int rendered = outcome.delivered;
    const bool stopped_early = rendered < frame_count;
    if (images ? !sequence->wait(error) : !encoder->finish(error)) {
        progress.clear();
        context.report() << error << '\n';
        return kExitIo;
    }
    progress.clear();
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double seconds = rendered / request.fps;
    context.out << (stopped_early ? "interrupted: wrote the first " : "wrote ") << rendered
                << " frames to " << request.output << " (" << request.width << "x" << request.height
                << " at " << request.fps << " fps, " << seconds << " s"
                << (with_audio ? ", with speech" : "") << ") in " << clock_text(elapsed) << ", "
                << std::round(10.0 * seconds / std::max(elapsed, 1e-6)) / 10.0 << "x real time\n";
    if (request.stats)
        times.print(context.out, rendered);
    return stopped_early ? kExitInputErrors : kExitOk;
}

#endif

}  // namespace

int run_render(VerbContext& context) {
    const auto args = read_arguments_with_one_operand(context, render_command_line(),
                                                      "give one script to render");
    if (!args)
        return kExitUsage;
    RenderRequest request;
    if (!read_request(*args, request, context))
        return kExitUsage;
#if MIEN_HAVE_GRAPHICS
    ViewPreset view = ViewPreset::front;
    if (!read_view_option(*args, context, view))
        return kExitUsage;
    return render_performance(request, *args, view, context);
#else
    context.report() << "this mien was built without graphics (MIEN_BUILD_RENDERER=OFF), "
                        "so it cannot render; configure with -DMIEN_BUILD_RENDERER=ON\n";
    return kExitUnavailable;
#endif
}

}  // namespace mien::cli
