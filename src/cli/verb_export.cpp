#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>

#include "blend/performance_file.h"
#include "blend/performance_sampler.h"
#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/face_choice.h"
#include "cli/output_option.h"
#include "cli/verb_list.h"
#include "export/au_morph_targets.h"
#include "export/glb_file.h"
#include "export/weight_track.h"
#include "files/output_file.h"
#include "mien_version.h"
#include "speech/wav_file.h"

namespace mien::cli {
namespace {

constexpr std::string_view kUsage =
    "usage: mien export SCRIPT [-o OUT.glb] [--fps N] [--tolerance W] [--no-audio]\n"
    "                   [--lexicon DIR] [--rules FILE] [--idle on|off] [--seed N] [--rate WPM]\n"
    "                   [--no-speech] [--face FILE] [--landmarks FILE] [--save-landmarks FILE]\n"
    "                   [--allow-path DIR]... [--no-clobber]\n\n"
    "Writes the performance of SCRIPT (a .mien script or a .anim animation) as a glTF 2.0\n"
    "binary for Blender, three.js, Unity or Unreal: the head as meshes with materials, one\n"
    "morph target per action unit and side (AU12_L, AU12_R; AU12 for what the larger side\n"
    "drives), and an animation of their weights. The speech goes beside it as a WAVE file of the\n"
    "same name (OUT.wav): glTF has no sound. docs/export.md says what the file holds.\n\n"
    "  -o, --output FILE   the GLB to write (default: the script's name with .glb)\n"
    "  --fps N             keys per second of the animation, 1 to 240 (default 30)\n"
    "  --tolerance W       leave out the keys that linear interpolation between the others\n"
    "                      gives back within W (a weight, 0 to 0.1; such as 0.001): keys where\n"
    "                      the face changes, not at every frame\n"
    "  --no-audio          write no WAVE file\n"
    "  --lexicon DIR       the dictionary to use (default: the script's @lexicon, else mien's)\n"
    "  --rules FILE        the blend rules (default: lexicon/rules/blend.rules)\n"
    "  --idle on|off       idle life (blinks, drift) regardless of the script's @idle\n"
    "  --seed N            seed of idle life (default 1)\n"
    "  --rate WPM          speaking rate regardless of the script's @rate\n"
    "  --no-speech         time by the rate model; no voice, no lip sync\n"
    "  --allow-path DIR    let the script read under DIR too (repeatable; by default only under\n"
    "                      its own folder, its dictionary and mien's data)\n"
    "  --no-clobber        refuse to replace an existing OUT.glb or OUT.wav\n"
    "%FACE%\n";

std::string_view usage() {
    static const std::string text = with_face_options(kUsage);
    return text;
}

const std::vector<OptionSpec>& options() {
    static const std::vector<OptionSpec> specs = {
        {"--output", true, "-o"},   {"--fps", true},   {"--tolerance", true}, {"--no-audio"},
        {"--lexicon", true},        {"--rules", true}, {"--idle", true},      {"--seed", true},
        {"--rate", true},           {"--no-speech"},   {"--face", true},      {"--landmarks", true},
        {"--save-landmarks", true}, kAllowPathOption,  kNoClobberOption,
    };
    return specs;
}

bool parse_weight(std::string_view text, double& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && value >= 0 && value <= 0.1;
}

// The dictionary entries the performance plays, in the order they first appear.
std::vector<std::string> entries_used(const PerformanceFile& file) {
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

std::string megabytes(std::size_t bytes) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(1) << static_cast<double>(bytes) / 1e6 << " MB";
    return text.str();
}

int run_export(VerbContext& context) {
    std::string error;
    const auto args = parse_arguments(context.args, options(), error);
    if (!args) {
        context.err << "mien export: " << error << '\n';
        return kExitUsage;
    }
    if (args->positional.size() != 1) {
        context.err << "mien export: give one script (.mien) or animation (.anim)\n"
                    << "Run 'mien help export' for the options.\n";
        return kExitUsage;
    }
    const std::string& script = args->positional[0];
    int fps = 30;
    if (const auto v = args->value("--fps"); v && !parse_count(*v, 1, 240, fps)) {
        context.err << "mien export: --fps wants a whole number from 1 to 240, not '" << *v
                    << "'\n";
        return kExitUsage;
    }
    double tolerance = 0;
    const auto tolerance_text = args->value("--tolerance");
    if (tolerance_text && !parse_weight(*tolerance_text, tolerance)) {
        context.err << "mien export: --tolerance wants a weight from 0 to 0.1 (such as 0.001), "
                       "not '"
                    << *tolerance_text << "'\n";
        return kExitUsage;
    }
    const std::string output =
        args->value("--output")
            .value_or(std::filesystem::path(script).filename().replace_extension(".glb").string());
    if (std::filesystem::path(output).extension() != ".glb") {
        context.err << "mien export: the output is a glTF binary and its name ends in .glb, not '"
                    << output << "'\n";
        return kExitUsage;
    }
    const std::string audio_path = std::filesystem::path(output).replace_extension(".wav").string();

    PerformanceFileOptions performance;
    if (!read_allowed_paths(*args, context.err, "export", performance.allowed_paths))
        return kExitUsage;
    for (std::string_view name : {"lexicon", "rules", "idle", "seed", "rate"}) {
        const auto value = args->value("--" + std::string(name));
        if (!value)
            continue;
        const std::string problem = set_performance_option(name, *value, performance);
        if (!problem.empty()) {
            context.err << "mien export: --" << name << ": " << problem << '\n';
            return kExitUsage;
        }
    }
    performance.speech = !args->has("--no-speech");

    HeadsMadeAhead heads(*args, false);  // the head is made while the script is spoken
    const PerformanceFile file = load_performance_file(script, performance);
    context.err << format_diagnostics(file.diagnostics, {context.colour, true});
    if (!file.readable)
        return kExitIo;
    if (!file.ok())
        return kExitInputErrors;

    int exit_code = kExitOk;
    const std::optional<ChosenFace> face = choose_face(*args, context, "export", true, exit_code);
    if (!face)
        return exit_code;

    AuMorphTargets targets;
    if (face->rig)
        targets = build_au_morph_targets(*face->rig);
    const PerformanceSampler sampler = file.sampler();
    const std::vector<AuFrame> frames = sample_frames(sampler, file.performance.duration(), fps);
    WeightTrack track = au_weight_track(targets, frames, fps);
    if (tolerance_text)
        track = drop_redundant_keys(track, static_cast<float>(tolerance));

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
    if (!write_glb(glb, scene, error)) {
        context.err << "mien export: " << error << '\n';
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
        context.err << "mien export: " << error << '\n';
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
            context.err << "mien export: " << *problem << '\n';
            return kExitIo;
        }
    }
    context.out << "wrote " << output << " (" << megabytes(bytes.size()) << ", " << face->name
                << ", " << targets.targets.size() << " morph targets, " << track.key_count()
                << " keys over " << std::fixed << std::setprecision(2)
                << file.performance.duration().count() << " s" << std::defaultfloat
                << (tolerance_text ? "" : " at " + std::to_string(fps) + " fps") << ")\n";
    if (!face->rig) {
        context.err << "mien export: note: without a rig the head is written at rest, with no "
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

}  // namespace

const Verb& export_verb() {
    static const Verb verb{"export",
                           "write the performance as a glTF binary (head, AU morph targets, "
                           "animation) and its speech as WAV",
                           usage(), run_export};
    return verb;
}

}  // namespace mien::cli
