#include "blend/performance_file.h"

#include "speech/viseme_table.h"

#include <charconv>
#include <filesystem>

#include "bml/realise_bml.h"
#include "schedule/animation_file.h"
#include "schedule/animation_performance.h"
#include "script/check_directives.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "source/path_policy.h"
#include "timing/recorded_speech.h"

namespace mien {
namespace {

Diagnostic unreadable(const std::string& what, const std::string& path, const std::string& why) {
    Diagnostic d;
    d.message = "cannot read " + what + " '" + path + "': " + why;
    return d;
}

// Why `path` cannot be read as a file (or, with `folder`, as a folder); empty when it can.
std::string not_readable(const std::string& path, bool folder) {
    const PathStatus status = path_status(path);
    switch (status.kind) {
        case PathKind::missing:
            return folder ? "no such folder" : "no such file";
        case PathKind::unresolved:
            return status.problem;
        case PathKind::file:
            return folder ? "not a folder" : "";
        case PathKind::folder:
            return folder ? "" : "a folder, not a file";
        case PathKind::other:
            return "not a regular file (a FIFO, a device or a socket)";
    }
    return {};
}

}  // namespace

std::string set_performance_option(std::string_view name, std::string_view value,
                                   PerformanceFileOptions& options) {
    const std::string text(value);
    if (name == "lexicon") {
        options.lexicon_directory = text;
    } else if (name == "rules") {
        options.rules_path = text;
    } else if (name == "idle") {
        if (value != "on" && value != "off")
            return "idle is 'on' or 'off', not '" + text + "'";
        options.idle = value == "on";
    } else if (name == "seed") {
        std::uint64_t seed = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), seed);
        if (error != std::errc{} || end != value.data() + value.size()) {
            return "the seed is a whole number, not '" + text + "'";
        }
        options.seed = seed;
    } else if (name == "rate") {
        double rate = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), rate);
        if (error != std::errc{} || end != value.data() + value.size() ||
            !(rate >= 40 && rate <= 600)) {  // so that nan is out of range too
            return "the rate is words per minute between 40 and 600, not '" + text + "'";
        }
        options.words_per_minute = rate;
    } else if (name == "speech") {
        if (value != "on" && value != "off")
            return "speech is 'on' or 'off', not '" + text + "'";
        options.speech = value == "on";
    } else {
        return "unknown option '" + std::string(name) + "'";
    }
    return {};
}

namespace {

// The speech channel: the coarticulated visemes, with a bilabial's closure made absolute. While
// p, b or m closes the lips, lip pressor rises to the closure and the openings (25, 26, 27) fall
// away; the blend rules' `override speech blend expression 25 26 27 when 24` then closes a mouth
// that an expression opened.
class LipSyncSource : public ChannelSource {
  public:
    explicit LipSyncSource(const LipSync& lip_sync) : lip_sync_(lip_sync) {}
    void add_to(Seconds t, AuFrame& frame) const override {
        const LipSyncFrame lip = lip_sync_.sample(t);
        AuFrame mouth = lip.mouth;
        const float open = 1.0f - lip.closure;
        for (int au : {25, 26, 27})
            mouth.set(au, Side::both, mouth.get(au, Side::both) * open);
        mouth.set(24, Side::both, std::max(mouth.get(24, Side::both), lip.closure));
        for (std::size_t i = 0; i < frame.left.size(); ++i) {
            frame.left[i] = std::min(1.0f, frame.left[i] + mouth.left[i]);
            frame.right[i] = std::min(1.0f, frame.right[i] + mouth.right[i]);
        }
    }

  private:
    const LipSync& lip_sync_;
};

std::string viseme_table_path() {
    return default_lexicon_directory() + "/speech/visemes.txt";
}

// The lip sync of `timing`'s phonemes, which become the speech channel; false (with the reason in
// the diagnostics) when the viseme table cannot be read.
bool add_lip_sync(const SpeechTiming& timing, PerformanceFile& result) {
    if (timing.phonemes.empty())
        return true;
    const VisemeTableLoad table = load_viseme_table(viseme_table_path());
    result.diagnostics.insert(result.diagnostics.end(), table.diagnostics.begin(),
                              table.diagnostics.end());
    if (!table.ok())
        return false;
    LipSyncBuild lip =
        build_lip_sync(timing.phonemes, timing.alphabet, table.table, timing.phoneme_file);
    result.diagnostics.insert(result.diagnostics.end(), lip.diagnostics.begin(),
                              lip.diagnostics.end());
    auto lip_sync = std::make_shared<LipSync>(std::move(lip.lip_sync));
    result.speech_source = std::make_shared<LipSyncSource>(*lip_sync);
    result.lip_sync = std::move(lip_sync);
    return true;
}

// Speaks the checked script: the timing, the audio and the lip sync go into `result`. False (with
// the reason in its diagnostics) when the script cannot be spoken.
bool speak_script(const CheckedScript& checked, const SourceFilePtr& file,
                  const PerformanceFileOptions& options, PerformanceFile& result) {
    if (auto problem = check_voice(checked.settings, file)) {
        result.diagnostics.push_back(*problem);
        return false;
    }
    VoiceSettings voice = voice_settings(checked.settings);
    if (options.words_per_minute)
        voice.words_per_minute = static_cast<int>(*options.words_per_minute);
    auto timing =
        std::make_shared<SpeechTiming>(time_by_speech(script_speech_tokens(checked), voice));
    if (!timing->ok) {
        result.diagnostics.push_back(
            make_error(nullptr, {}, "cannot speak '" + file->path() + "': " + timing->error,
                       "use --no-speech to time the script without a voice"));
        return false;
    }
    if (!add_lip_sync(*timing, result))
        return false;
    result.speech = std::move(timing);
    return true;
}

// The script's recording (`@audio`, `@timing`): its alignment times the words, its audio is the
// performance's speech and its phone tier moves the mouth.
bool use_recording(const CheckedScript& checked, const SourceFilePtr& file,
                   PerformanceFile& result) {
    RecordedTiming recorded =
        time_by_recording(script_speech_tokens(checked), checked.settings, file);
    result.diagnostics.insert(result.diagnostics.end(), recorded.diagnostics.begin(),
                              recorded.diagnostics.end());
    if (!recorded.ok())
        return false;
    auto timing = std::make_shared<SpeechTiming>(std::move(recorded.timing));
    if (timing->phonemes.empty() && EspeakSynthesizer::available()) {
        // No phone tier: espeak-ng says the same words, and its phonemes are fitted into the
        // recording's word times.
        const SpeechTiming spoken =
            time_by_speech(script_speech_tokens(checked), voice_settings(checked.settings));
        if (spoken.ok) {
            timing->phonemes = fit_phonemes(spoken, timing->timeline);
            timing->alphabet = PhonemeAlphabet::ipa;
            timing->phoneme_file = nullptr;
        }
    }
    if (!add_lip_sync(*timing, result))
        return false;
    result.speech = std::move(timing);
    return true;
}

}  // namespace

bool is_animation_path(const std::string& path) {
    return std::filesystem::path(path).extension() == ".anim";
}

PerformanceFile load_performance_file(const std::string& path,
                                      const PerformanceFileOptions& options) {
    std::string reason;
    const SourceFilePtr file = read_source_file(path,
                                                is_animation_path(path)   ? input_limits::kAnimation
                                                : has_bml_extension(path) ? input_limits::kBml
                                                                          : input_limits::kScript,
                                                reason);
    if (!file) {
        PerformanceFile result;
        result.readable = false;
        result.diagnostics.push_back(unreadable("the file", path, reason));
        return result;
    }
    return load_performance_source(file, options);
}

PerformanceFile load_performance_source(const SourceFilePtr& file,
                                        const PerformanceFileOptions& options) {
    PerformanceFile result;
    const std::string& path = file->path();

    const std::string rules_path = options.rules_path.value_or(default_blend_rules_path());
    if (const std::string problem = not_readable(rules_path, false); !problem.empty()) {
        result.readable = false;
        result.diagnostics.push_back(unreadable("the blend rules", rules_path, problem));
        return result;
    }
    BlendRulesLoad rules = load_blend_rules(rules_path);
    result.diagnostics.insert(result.diagnostics.end(), rules.diagnostics.begin(),
                              rules.diagnostics.end());
    result.rules = std::move(rules.rules);

    IdleOptions idle;
    idle.seed = options.seed;
    idle.blink_suppressors = result.rules.blink_suppressors();

    const bool animation = is_animation_path(path);
    const bool bml = !animation && is_bml_file(path, file->text());  // never read as a script
    std::optional<ScriptParse> parse;
    if (!animation && !bml)
        parse = parse_script(file);

    std::string directory = default_lexicon_directory();
    if (options.lexicon_directory) {
        directory = *options.lexicon_directory;
    } else if (parse) {
        // A @lexicon the script may not use is reported by the check, at the directive.
        if (const auto directive = usable_lexicon_directive(parse->script, options.allowed_paths))
            directory = *directive;
    }
    if (const std::string problem = not_readable(directory, true); !problem.empty()) {
        result.readable = false;
        result.diagnostics.push_back(unreadable("the dictionary", directory, problem));
        return result;
    }
    // The dictionary's own problems are `mien lexicon check`'s business; broken entries are
    // simply not there, and names that need them are reported where they are used.
    result.lexicon = std::make_shared<LexiconLoad>(load_lexicon_directory(directory));
    const Lexicon& lexicon = result.lexicon->lexicon;
    std::optional<BmlRealisation> realised;
    if (bml) {
        realised = realise_bml(file, lexicon);
        result.diagnostics.insert(result.diagnostics.end(), realised->diagnostics.begin(),
                                  realised->diagnostics.end());
        parse = realised->parse;
    }

    if (animation) {
        AnimationRead read = read_animation(file);
        result.diagnostics.insert(result.diagnostics.end(), read.diagnostics.begin(),
                                  read.diagnostics.end());
        if (!read.animation)
            return result;
        AnimationDraft draft = draft_from_animation(*read.animation, lexicon);
        result.diagnostics.insert(result.diagnostics.end(), draft.diagnostics.begin(),
                                  draft.diagnostics.end());
        if (const auto too_long = performance_length_error(draft.draft))
            result.diagnostics.push_back(*too_long);
        if (has_errors(result.diagnostics))
            return result;
        idle.enabled = options.idle.value_or(true);
        add_idle_life(draft.draft, idle);
        result.performance = Performance::build(std::move(draft.draft));
        return result;
    }

    CheckOptions check;
    check.directives.dictionary_directory = directory;
    check.directives.allowed_paths = options.allowed_paths;
    const CheckedScript checked = check_script(parse->script, lexicon, check);
    std::vector<Diagnostic> script = script_diagnostics(*parse, checked);
    if (realised)
        script = realised->located_in_bml(std::move(script));
    result.diagnostics.insert(result.diagnostics.end(), script.begin(), script.end());
    if (has_errors(result.diagnostics))
        return result;
    ScriptPerformanceOptions perform;
    perform.idle = idle;
    perform.forced_words_per_minute = options.words_per_minute;
    perform.forced_idle = options.idle;
    Timeline timeline;
    if (options.speech && (checked.settings.audio || checked.settings.timing)) {
        if (!use_recording(checked, file, result))
            return result;
        timeline = result.speech->timeline;
    } else if (options.speech && EspeakSynthesizer::available()) {
        if (!speak_script(checked, file, options, result))
            return result;
        timeline = result.speech->timeline;
    } else {
        timeline = script_timeline(checked, perform);
    }
    PerformanceDraft draft = draft_from_script(checked, std::move(timeline), perform);
    if (const auto too_long = performance_length_error(draft)) {
        result.diagnostics.push_back(*too_long);
        return result;
    }
    result.performance = Performance::build(std::move(draft));
    return result;
}

PerformanceSampler PerformanceFile::sampler() const {
    PerformanceSampler sampler(performance, rules);
    if (speech_source)
        sampler.add_source(Channel::speech, *speech_source);
    return sampler;
}

}  // namespace mien
