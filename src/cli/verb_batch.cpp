#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <ostream>
#include <string>

#include "batch/shard.h"
#include "batch/stimulus_frames.h"
#include "batch/stimulus_manifest.h"
#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/performance_options.h"
#include "cli/progress_bar.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "face/default_head.h"
#include "face/rig_data.h"
#include "files/output_file.h"
#include "files/temporary_file.h"
#include "lexicon/lexicon.h"
#include "perform/perform.h"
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

const VerbCommandLine& batch_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "batch",
        "MANIFEST",
        option_names({"--shard", "--out", "--list", "--samples", "--supersample", "--no-wrinkles"},
                     {OptionGroup::performance, OptionGroup::output}),
        "Renders a stimulus set: every row of MANIFEST (CSV or JSON Lines) is a still or a video\n"
        "of an expression (a FACS code, a dictionary entry or 'neutral') or of a script, on a\n"
        "face, from a view, at a size and intensity. Beside each output OUT it writes OUT.json,\n"
        "the AU values of every frame. An output whose sidecar is already there and the same is\n"
        "complete and skipped, so a stopped batch goes on where it stopped. The face, the\n"
        "dictionary and the OpenGL context are loaded once for all rows.\n",
        "Columns: expression | script, face, view, size, intensity, duration, fps, output.\n"
        "Paths in the manifest are relative to its folder (outputs: to --out when given).\n"
        "Every shard reads and checks the whole manifest; a bad row stops every shard before\n"
        "anything is rendered. docs/manual.md (Batch) has the columns, the sidecar and the\n"
        "use with GNU parallel and Slurm job arrays.\n",
    }};
    return verb;
}

namespace {

namespace fs = std::filesystem;

// A row of this shard with its files resolved.
struct Job {
    const StimulusRow* row = nullptr;
    std::string output;   // resolved
    std::string sidecar;  // resolved
    std::string script;   // resolved, for a script's row
    std::string face;     // resolved, empty: the default head
};

struct Tally {
    int stills = 0, videos = 0, skipped = 0, failed = 0;
    bool input_errors = false;  // a script or face of a row had errors
};

std::string resolve(const fs::path& base, const std::string& path) {
    const fs::path p(path);
    return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

// Complete: the output is there and its sidecar says exactly what this row would write. The
// sidecar is only compared, never parsed, and not read through read_input_file, which would make
// it an input of this run that the row then may not write over.
bool is_complete(const Job& job, const std::string& sidecar) {
    std::error_code error;
    if (!fs::is_regular_file(job.output, error) || fs::file_size(job.output, error) == 0)
        return false;
    if (!fs::is_regular_file(job.sidecar, error) ||
        fs::file_size(job.sidecar, error) != sidecar.size())
        return false;
    std::ifstream in(job.sidecar, std::ios::binary);
    std::string existing(sidecar.size(), '\0');
    in.read(existing.data(), static_cast<std::streamsize>(existing.size()));
    return in.gcount() == static_cast<std::streamsize>(sidecar.size()) && existing == sidecar;
}

// "manifest.csv:3:5: error: ..." for a problem of one row found while rendering it.
void report_row(VerbContext& context, const StimulusManifest& manifest, Span span,
                const std::string& message) {
    context.err << format_diagnostics({make_error(manifest.file, span, message)},
                                      {context.colour, false});
}

std::string clock_text(double seconds) {
    const int whole = static_cast<int>(std::lround(std::max(0.0, seconds)));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%d:%02d", whole / 60, whole % 60);
    return buffer;
}

#if MIEN_HAVE_GRAPHICS

// Makes the output's folder; false with the reason reported at the row.
bool make_folder_of(VerbContext& context, const StimulusManifest& manifest, const Job& job) {
    const fs::path folder = fs::path(job.output).parent_path();
    std::error_code error;
    if (folder.empty() || fs::is_directory(folder, error))
        return true;
    fs::create_directories(folder, error);
    if (error) {
        report_row(context, manifest, job.row->output_span,
                   "cannot make the folder '" + folder.string() + "': " + error.message());
        return false;
    }
    return true;
}

// What is kept from row to row: the faces by file, one offscreen context and renderer, the
// pipeline's dictionary and rules, and the PNG being written while the next still is drawn.
class BatchRenderer {
  public:
    BatchRenderer(VerbContext& context, const StimulusManifest& manifest, const Arguments& args,
                  Tally& tally)
        : context_(context), manifest_(manifest), args_(args), tally_(tally) {
        // At 512 px and MSAA 4, supersampling changes little that shows and costs four times
        // the shading (docs/performance.md, "Batch"); --supersample 2 draws as `mien pose` does.
        still_.samples = 4;
        still_.supersample = 1;
        if (const auto s = args.value("--samples"))
            parse_count(*s, 1, 64, still_.samples);
        if (const auto s = args.value("--supersample"))
            parse_count(*s, 1, 4, still_.supersample);
        output_options_ = read_output_options(args);
    }
    ~BatchRenderer() { wait_for_writes(); }

    // False when nothing more can be rendered (no OpenGL context).
    bool still(const Job& job, const std::vector<AuFrame>& frames, std::string sidecar);
    bool video(const Job& job, const std::vector<AuFrame>& frames, std::string sidecar,
               const PerformResult* performance);
    void wait_for_writes() {
        if (pending_.valid())
            finish_write(pending_.get());
    }
    bool unavailable() const { return unavailable_; }

  private:
    struct Written {
        const Job* job = nullptr;
        std::string error;
    };
    void finish_write(const Written& written) {
        if (written.error.empty()) {
            ++tally_.stills;
        } else {
            report_row(context_, manifest_, written.job->row->output_span, written.error);
            ++tally_.failed;
        }
    }
    // The face of the job's row, made once per face; null when it cannot be had, with the row
    // reported and counted as failed by an input error.
    ChosenFace* face_for(const Job& job);
    ChosenFace* refuse_row(const Job& job, const std::string& why) {
        report_row(context_, manifest_, job.row->face_span, why);
        ++tally_.failed;
        tally_.input_errors = true;
        return nullptr;
    }
    bool ensure_renderer();
    // Makes `face` the one drawn, as a still or a video draws it; `mien_head`: the default one,
    // whose light version casts a video's shadow.
    void show(ChosenFace& face, bool video, bool mien_head);

    VerbContext& context_;
    const StimulusManifest& manifest_;
    const Arguments& args_;
    Tally& tally_;
    StillOptions still_;
    OutputOptions output_options_;
    std::map<std::string, std::unique_ptr<ChosenFace>> faces_;  // by resolved path
    std::map<std::string, std::string> refused_faces_;          // why a face could not be had
    std::unique_ptr<HeadlessRenderer> renderer_;
    bool unavailable_ = false;
    const ChosenFace* shown_ = nullptr;
    bool shown_as_video_ = false;
    Pose pose_, caster_pose_;
    std::future<Written> pending_;
};

ChosenFace* BatchRenderer::face_for(const Job& job) {
    if (auto it = faces_.find(job.face); it != faces_.end())
        return it->second.get();
    if (auto it = refused_faces_.find(job.face); it != refused_faces_.end())
        return refuse_row(job, it->second);
    Arguments face_args;
    if (!job.face.empty())
        face_args.values["--face"] = job.face;
    int exit_code = kExitOk;
    std::optional<ChosenFace> face = choose_face(face_args, context_, true, exit_code);
    if (!face || !face->rig) {
        const std::string why =
            !face ? "the face '" + job.face + "' cannot be had (see above)"
                  : "the face '" + job.face +
                        "' has no landmarks beside it, so it cannot show expressions";
        refused_faces_[job.face] = why;
        return refuse_row(job, why);
    }
    auto kept = std::make_unique<ChosenFace>(std::move(*face));
    ChosenFace* pointer = kept.get();
    faces_[job.face] = std::move(kept);
    return pointer;
}

bool BatchRenderer::ensure_renderer() {
    if (renderer_)
        return true;
    if (unavailable_)
        return false;
    std::vector<Diagnostic> diagnostics;
    renderer_ = HeadlessRenderer::create(diagnostics);
    if (!renderer_) {
        context_.err << format_diagnostics(diagnostics, {context_.colour, false});
        context_.report() << "no offscreen OpenGL context, so nothing is rendered\n";
        unavailable_ = true;
        return false;
    }
    renderer_->renderer().set_wrinkles(!args_.has("--no-wrinkles"));
    return true;
}

void BatchRenderer::show(ChosenFace& face, bool video, bool mien_head) {
    if (shown_ != &face) {
        renderer_->set_model(face.model);
        shown_ = &face;
        shown_as_video_ = !video;  // the caster below is set again
    }
    if (shown_as_video_ == video)
        return;
    shown_as_video_ = video;
    // As `mien pose` draws a still and `mien render` a video: the stills' soft shadows; a
    // video's the player's, cast by the light head when the face is the default one.
    if (video && mien_head && !face.caster_rig) {
        const DefaultHead& light = default_head(HeadDetail::light);
        face.caster = light.model;
        face.caster_rig = FaceRig::build(light.model, light.landmarks, default_rig_data().data);
    }
    renderer_->renderer().set_shadow_caster(video && face.caster ? &*face.caster : nullptr);
    renderer_->renderer().set_quality(video ? RenderQuality::motion() : RenderQuality::still());
}

bool BatchRenderer::still(const Job& job, const std::vector<AuFrame>& frames, std::string sidecar) {
    if (!ensure_renderer())
        return false;
    ChosenFace* face = face_for(job);
    if (!face)
        return true;
    show(*face, false, job.face.empty());
    face->pose_for(frames.front(), pose_);
    renderer_->set_pose(pose_);
    StillOptions options = still_;
    options.width = job.row->width;
    options.height = job.row->height;
    options.view = parse_view_preset(job.row->view).value_or(ViewPreset::front);
    // Framed as `mien pose` frames it: the same row gives the same picture as that command.
    const float aspect = float(options.width) / float(options.height);
    const Camera camera = frame_view(renderer_->renderer().framing_bounds(), options.view, aspect);
    Image image = renderer_->render(options, camera, studio_lights(camera));
    if (image.empty()) {
        report_row(context_, manifest_, job.row->output_span,
                   "the OpenGL driver cannot make a " + std::to_string(options.width) + "x" +
                       std::to_string(options.height) + " picture");
        ++tally_.failed;
        return true;
    }
    // The picture and its sidecar are written while the next still is drawn; the sidecar last,
    // so that an output without its sidecar is never taken for complete.
    wait_for_writes();
    if (!make_folder_of(context_, manifest_, job)) {
        ++tally_.failed;
        return true;
    }
    pending_ = std::async(
        std::launch::async, [this, &job, image = std::move(image), sidecar = std::move(sidecar)] {
            Written written{&job, {}};
            if (!write_png(image, job.output, written.error, output_options_))
                return written;
            if (auto failure = write_file_atomically(job.sidecar, sidecar, output_options_))
                written.error = *failure;
            return written;
        });
    return true;
}

bool BatchRenderer::video(const Job& job, const std::vector<AuFrame>& frames, std::string sidecar,
                          const PerformResult* performance) {
    if (!ensure_renderer())
        return false;
    ChosenFace* face = face_for(job);
    if (!face)
        return true;
    wait_for_writes();
    show(*face, true, job.face.empty());
    // The camera below is framed on the head at rest, as `mien render` frames it: the renderer
    // frames the pose it holds, which is still the last one of the row before (that made a
    // video's pictures depend on the rows rendered before it).
    face->pose_for(AuFrame{}, pose_);
    renderer_->set_pose(pose_);
    const StimulusRow& row = *job.row;
    if (!make_folder_of(context_, manifest_, job)) {
        ++tally_.failed;
        return true;
    }
    const double seconds = frames.size() / row.fps;

    std::string error;
    std::unique_ptr<ScratchFile> audio;
    if (performance && performance->speech && !performance->speech->speech.samples.empty()) {
        const SynthesizedSpeech& speech = performance->speech->speech;
        audio = ScratchFile::create("speech", ".wav", error);
        if (!audio || !audio->write(wav_file_bytes({speech.sample_rate, speech.samples}), error) ||
            !audio->close(error)) {
            report_row(context_, manifest_, row.output_span,
                       "cannot keep the sound track: " + error);
            ++tally_.failed;
            return true;
        }
    }
    VideoOptions video;
    video.path = job.output;
    video.width = row.width;
    video.height = row.height;
    video.fps = row.fps;
    video.output = output_options_;
    if (audio) {
        video.audio_path = audio->path();
        video.audio_duration = seconds;
    }
    auto encoder = VideoEncoder::open(video, error);
    if (!encoder) {
        report_row(context_, manifest_, row.output_span, error);
        ++tally_.failed;
        if (!find_program(video.ffmpeg))
            unavailable_ = true;
        return !unavailable_;
    }
    StillOptions options;
    options.width = row.width;
    options.height = row.height;
    options.samples = 1;
    options.supersample = 1;
    const ViewPreset view = parse_view_preset(row.view).value_or(ViewPreset::front);
    const Camera camera = frame_view(renderer_->renderer().framing_bounds(), view,
                                     float(row.width) / float(row.height));
    const Lights lights = studio_lights(camera);
    FrameSequenceCalls calls;
    calls.pose = [&](int index) {
        face->pose_for(frames[static_cast<std::size_t>(index)], pose_);
        renderer_->set_pose(pose_);
        if (face->caster) {
            face->caster_pose_for(frames[static_cast<std::size_t>(index)], caster_pose_);
            renderer_->renderer().update_shadow_caster(caster_pose_);
        }
    };
    calls.deliver = [&](Image picture, int, std::optional<PixelRect> changed) {
        return encoder->write(std::move(picture), changed);
    };
    const SequenceOutcome outcome = render_frame_sequence(
        *renderer_, static_cast<int>(frames.size()), options, camera, lights, calls);
    const bool ok = outcome.end == SequenceEnd::complete;
    if (!encoder->finish(error) || !ok) {
        report_row(context_, manifest_, row.output_span,
                   error.empty() ? "the video could not be made" : error);
        ++tally_.failed;
        return true;
    }
    if (auto failure = write_file_atomically(job.sidecar, sidecar, output_options_)) {
        report_row(context_, manifest_, row.output_span, *failure);
        ++tally_.failed;
        return true;
    }
    ++tally_.videos;
    return true;
}

#endif

// The frames of a script's row: its performance sampled at the row's fps over its duration.
std::optional<PerformResult> perform_row(const Job& job, const StimulusManifest& manifest,
                                         const PerformRequest& request, PerformCache& cache,
                                         VerbContext& context, std::vector<AuFrame>& frames) {
    PerformResult result = perform_file(job.script, request, cache);
    context.err << format_diagnostics(result.diagnostics, {context.colour, true});
    if (!result.ok())
        return std::nullopt;
    const StimulusRow& row = *job.row;
    const double seconds = row.duration.value_or(result.performance.duration().count());
    // The script decides the length when the row does not: its frames are held in memory (and
    // in the sidecar), so a script of hours is refused here, as a row's duration would be.
    if (seconds > kMaxStimulusSeconds) {
        report_row(context, manifest, row.script_span,
                   "the script lasts " + std::to_string(static_cast<long long>(seconds)) +
                       " s, longer than a batch video may (" +
                       std::to_string(static_cast<int>(kMaxStimulusSeconds)) +
                       " s): give the row a duration");
        return std::nullopt;
    }
    const int count = video_frame_count(seconds, row.fps);
    const PerformanceSampler sampler = result.sampler();
    frames.resize(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
        frames[i] = sampler.sample(Seconds(i / row.fps));
    scale_frames(frames, row.intensity);
    return result;
}

}  // namespace

int run_batch(VerbContext& context) {
    const auto args =
        read_arguments_with_one_operand(context, batch_command_line(), "give one manifest");
    if (!args)
        return kExitUsage;
    Shard shard;
    if (const auto text = args->value("--shard")) {
        std::string error;
        const auto parsed = parse_shard(*text, error);
        if (!parsed) {
            context.report() << error << '\n';
            return kExitUsage;
        }
        shard = *parsed;
    }
    // Checked here, read by the renderer when it is made.
    int ignored = 0;
    if (!read_count_option(*args, context, "--samples", 1, 64, ignored) ||
        !read_count_option(*args, context, "--supersample", 1, 4, ignored))
        return kExitUsage;
    PerformRequest request;
    if (!read_performance_options(*args, context, request))
        return kExitUsage;

    const std::string& manifest_path = args->positional[0];
    const LexiconLoad lexicon =
        load_lexicon_directory(request.lexicon_directory.value_or(default_lexicon_directory()));
    StimulusVocabulary vocabulary;
    vocabulary.lexicon = &lexicon.lexicon;
#if MIEN_HAVE_GRAPHICS
    vocabulary.views = view_preset_names();
#endif
    const StimulusManifest manifest = read_stimulus_manifest(manifest_path, vocabulary);
    context.err << format_diagnostics(manifest.diagnostics, {context.colour, true});
    if (!manifest.file)
        return kExitIo;
    if (has_errors(manifest.diagnostics)) {
        const int errors = count_severity(manifest.diagnostics, Severity::error);
        context.report() << manifest_path << ": " << errors << (errors == 1 ? " error" : " errors")
                         << "; nothing was rendered\n";
        return kExitInputErrors;
    }

    const fs::path manifest_folder = fs::path(manifest_path).parent_path();
    const fs::path output_folder = args->value("--out").value_or(manifest_folder.string());
    std::vector<Job> jobs;
    for (const StimulusRow& row : manifest.rows) {
        if (!shard.holds(row.number))
            continue;
        Job job;
        job.row = &row;
        job.output = resolve(output_folder, row.output);
        job.sidecar = sidecar_path(job.output);
        if (!row.script.empty())
            job.script = resolve(manifest_folder, row.script);
        if (!row.face.empty())
            job.face = resolve(manifest_folder, row.face);
        jobs.push_back(std::move(job));
    }
    // Stills first, then videos, each by face: the renderer changes its model and its shadows
    // as seldom as it can. What a row gives depends on the row alone, not on this order.
    std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) {
        return std::pair(a.row->kind, a.face) < std::pair(b.row->kind, b.face);
    });

    const bool list = args->has("--list");
    Tally tally;
    PerformCache cache;
    ProgressBar progress(context.err, context.terminal && !list, static_cast<int>(jobs.size()),
                         "batch");
    const auto started = std::chrono::steady_clock::now();
#if MIEN_HAVE_GRAPHICS
    BatchRenderer renderer(context, manifest, *args, tally);
#endif
    int done = 0;
    for (const Job& job : jobs) {
        const StimulusRow& row = *job.row;
        std::vector<AuFrame> frames;
        std::optional<PerformResult> performance;
        if (row.script.empty()) {
            frames = expression_frames(row);
        } else {
            performance = perform_row(job, manifest, request, cache, context, frames);
            if (!performance) {
                report_row(context, manifest, row.script_span,
                           "the script '" + row.script + "' has errors (above); row skipped");
                ++tally.failed;
                tally.input_errors = true;
                progress.update(++done);
                continue;
            }
        }
        std::string sidecar = stimulus_sidecar_json(row, frames, row.fps);
        const bool complete = is_complete(job, sidecar);
        if (list) {
            context.out << row.number << '\t' << (complete ? "complete" : "to render") << '\t'
                        << job.output << '\n';
            continue;
        }
        if (complete) {
            ++tally.skipped;
            progress.update(++done);
            continue;
        }
#if MIEN_HAVE_GRAPHICS
        const bool going = row.kind == StimulusKind::still
                               ? renderer.still(job, frames, std::move(sidecar))
                               : renderer.video(job, frames, std::move(sidecar),
                                                performance ? &*performance : nullptr);
        progress.update(++done);
        if (!going)
            break;
#else
        context.report() << "this mien was built without graphics (MIEN_BUILD_RENDERER=OFF), so "
                            "it cannot render; configure with -DMIEN_BUILD_RENDERER=ON\n";
        return kExitUnavailable;
#endif
    }
    if (list)
        return kExitOk;
#if MIEN_HAVE_GRAPHICS
    renderer.wait_for_writes();
#endif
    progress.clear();
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    context.out << "batch " << manifest_path;
    if (shard.count > 1)
        context.out << " (shard " << shard.index << "/" << shard.count << ")";
    context.out << ": " << jobs.size() << " of " << manifest.rows.size()
                << " rows: " << tally.stills << (tally.stills == 1 ? " still" : " stills")
                << " and " << tally.videos << (tally.videos == 1 ? " video" : " videos")
                << " rendered, " << tally.skipped << " complete before";
    if (tally.failed > 0)
        context.out << ", " << tally.failed << " failed";
    context.out << " in " << clock_text(elapsed) << '\n';
#if MIEN_HAVE_GRAPHICS
    if (renderer.unavailable())
        return kExitUnavailable;
#endif
    if (tally.failed > 0)
        return tally.input_errors ? kExitInputErrors : kExitIo;
    return kExitOk;
}

}  // namespace mien::cli
