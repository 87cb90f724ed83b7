#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>

#include "blend/performance_sampler.h"
#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/performance_options.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "export/au_morph_targets.h"
#include "export/glb_file.h"
#include "export/own_shape_targets.h"
#include "export/weight_track.h"
#include "files/output_file.h"
#include "mien_version.h"
#include "perform/perform.h"
#include "speech/wav_file.h"

namespace mien::cli {

const VerbCommandLine& export_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "export",
        "SCRIPT",
        option_names({"--output", "--fps", "--tolerance", "--no-audio"},
                     {OptionGroup::performance, OptionGroup::face, OptionGroup::output}),
        "Writes the performance of SCRIPT (a .mien script, a .anim animation, BML or a captured\n"
        "AU table such as OpenFace's .csv) as a glTF 2.0 binary for Blender, three.js, Unity or\n"
        "Unreal: the head as meshes with materials, one morph target per action unit and side\n"
        "(AU12_L, AU12_R; AU12 for what the larger side drives), and an animation of their\n"
        "weights. The speech goes beside it as a WAVE file of the same name (OUT.wav): glTF has\n"
        "no sound. docs/export.md says what the file holds.\n",
        "--no-clobber refuses to replace an existing OUT or OUT.wav.\n",
    }};
    return verb;
}

namespace {

bool parse_weight(std::string_view text, double& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && value >= 0 && value <= 0.1;
}

// The dictionary entries the performance plays, in the order they first appear.
std::vector<std::string> entries_used(const PerformResult& file) {
    std::vector<std::string> names;
    if (!file.lexicon)
        return names;
    for (const ExpressionInstance& instance : file.performance.instances()) {
        if (!instance.file)
            continue;  // idle life
        const LexiconEntry* entry = file.lexicon->lexicon.find(instance.name);
        if (entry && std::find(names.begin(), names.end(), entry->name) == names.end())
            names.push_back(entry->name);
    }
    return names;
}

// The most the animation's keys (times and weights) may take: a GLB's lengths are 32-bit, and
// many readers take them as signed.
constexpr double kLargestAnimationBytes = 2048.0 * 1024 * 1024;

std::string megabytes(std::size_t bytes) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(1) << static_cast<double>(bytes) / 1e6 << " MB";
    return text.str();
}

}  // namespace

int run_export(VerbContext& context) {
    const auto args = read_arguments_with_one_operand(
        context, export_command_line(), "give one script (.mien) or animation (.anim)");
    if (!args)
        return kExitUsage;
    const std::string& script = args->positional[0];
    int fps = 30;
    if (!read_count_option(*args, context, "--fps", 1, 240, fps))
        return kExitUsage;
    double tolerance = 0;
    const auto tolerance_text = args->value("--tolerance");
    if (tolerance_text && !parse_weight(*tolerance_text, tolerance)) {
        context.report() << "--tolerance wants a weight from 0 to 0.1 (such as 0.001), "
                            "not '"
                         << *tolerance_text << "'\n";
        return kExitUsage;
    }
    const std::string output =
        args->value("--output")
            .value_or(std::filesystem::path(script).filename().replace_extension(".glb").string());
    if (std::filesystem::path(output).extension() != ".glb") {
        context.report() << "the output is a glTF binary and its name ends in .glb, not '" << output
                         << "'\n";
        return kExitUsage;
    }
    const std::string audio_path = std::filesystem::path(output).replace_extension(".wav").string();

    PerformRequest performance;
    if (!read_performance_options(*args, context, performance))
        return kExitUsage;

    HeadsMadeAhead heads(*args, false);  // the head is made while the script is spoken
    const PerformResult file = perform_file(script, performance);
    if (const int failed = report_performance(context, file))
        return failed;

    int exit_code = kExitOk;
    const std::optional<ChosenFace> face = choose_face(*args, context, true, exit_code);
    if (!face)
        return exit_code;

    // A face with its own shapes is written with them (and the rig's targets for what they
    // leave it); any other with mien's per-AU targets.
    AuMorphTargets targets;
    OwnShapeMorphTargets own;
    if (face->rig && face->shapes) {
        own = build_own_shape_targets(*face->rig, *face->shapes);
        targets.targets = std::move(own.targets);
    } else if (face->rig) {
        targets = build_au_morph_targets(*face->rig);
    }
    // Without targets there is no animation to write, so nothing to sample.
    WeightTrack track;
    if (!targets.targets.empty()) {
        // Every frame is sampled before the keys are thinned: a long performance at a high rate
        // is refused before it is held in memory (24 hours at 240 fps: 9 GB of weights, more of
        // frames).
        const double seconds = file.performance.duration().count();
        const double keys = std::floor(seconds * fps) + 1;
        const double bytes = keys * static_cast<double>(targets.targets.size() + 1) * sizeof(float);
        if (bytes > kLargestAnimationBytes) {
            context.report() << std::fixed << std::setprecision(2) << seconds << " s at " << fps
                             << " fps is " << static_cast<long long>(keys) << " keys of "
                             << targets.targets.size() << " morph targets ("
                             << megabytes(static_cast<std::size_t>(bytes))
                             << "), more than a GLB's animation may hold ("
                             << megabytes(static_cast<std::size_t>(kLargestAnimationBytes))
                             << "): give a lower --fps\n";
            return kExitInputErrors;
        }
        const PerformanceSampler sampler = file.sampler();
        const std::vector<AuFrame> frames =
            sample_frames(sampler, file.performance.duration(), fps);
        track = face->shapes ? own_shape_weight_track(own, frames, fps)
                             : au_weight_track(targets, frames, fps);
        if (tolerance_text)
            track = drop_redundant_keys(track, static_cast<float>(tolerance));
    }

    const bool with_audio =
        !args->has("--no-audio") && file.speech && !file.speech->speech.samples.empty();
    GlbScene scene{face->model, targets.targets, targets.targets.empty() ? nullptr : &track};
    scene.provenance.generator = std::string("mien ") + kMienVersion;
    scene.provenance.script = std::filesystem::path(script).filename().string();
    scene.provenance.entries = entries_used(file);
    if (with_audio)
        scene.provenance.audio = std::filesystem::path(audio_path).filename().string();
    scene.provenance.frame_rate = fps;
    std::ostringstream glb;
    std::string error;
    if (!write_glb(glb, scene, error)) {
        context.report() << error << '\n';
        return kExitInputErrors;
    }
    const std::string bytes = std::move(glb).str();
    // Both files are opened before either is committed, so that a refusal of the second (with
    // --no-clobber, an existing OUT.wav) leaves no new model without its sound.
    const OutputOptions output_options = read_output_options(*args);
    std::unique_ptr<OutputFile> model = OutputFile::create(output, output_options, error);
    std::unique_ptr<OutputFile> sound;
    if (model && with_audio)
        sound = OutputFile::create(audio_path, output_options, error);
    if (!model || (with_audio && !sound)) {
        context.report() << error << '\n';
        return kExitIo;
    }
    model->write(bytes);
    if (sound) {
        const SynthesizedSpeech& speech = file.speech->speech;
        sound->write(wav_file_bytes({speech.sample_rate, speech.samples}));
    }
    for (OutputFile* written : {model.get(), sound.get()}) {
        if (!written)
            continue;
        if (const auto problem = written->commit()) {
            context.report() << *problem << '\n';
            return kExitIo;
        }
    }
    context.out << "wrote " << output << " (" << megabytes(bytes.size()) << ", " << face->name
                << ", " << targets.targets.size() << " morph targets, " << track.key_count()
                << " keys over " << std::fixed << std::setprecision(2)
                << file.performance.duration().count() << " s" << std::defaultfloat
                << (tolerance_text ? "" : " at " + std::to_string(fps) + " fps") << ")\n";
    if (!face->rig) {
        context.report() << "note: without a rig the head is written at rest, with no "
                            "morph targets and no animation\n";
    }
    if (sound) {
        context.out << "wrote " << audio_path << " (the speech, " << std::fixed
                    << std::setprecision(2) << file.speech->speech.length().count()
                    << " s; play it from time 0 with the animation)\n"
                    << std::defaultfloat;
    }
    return kExitOk;
}

}  // namespace mien::cli
