#include <iomanip>
#include <ostream>
#include <string>

#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/option_table.h"
#include "cli/output_option.h"
#include "cli/performance_options.h"
#include "cli/verb_arguments.h"
#include "cli/verb_list.h"
#include "perform/perform.h"
#include "speech/espeak_synthesizer.h"
#include "speech/wav_file.h"

namespace mien::cli {

const VerbCommandLine& speak_command_line() {
    static const VerbCommandLine verb{VerbOptions{
        "speak",
        "SCRIPT",
        option_names({"--output", "--voices"}, {OptionGroup::performance, OptionGroup::output}),
        "Speaks the script's text with espeak-ng (the voice, rate and pitch of its @voice and "
        "@rate)\n"
        "and writes the audio as a WAVE file; prints each word with its time in the speech. A "
        "script\n"
        "with @audio and @timing writes its recording, timed by the alignment. --no-speech leaves\n"
        "nothing to speak, so it is refused; --idle and --seed change nothing in the sound.\n",
        {},
        {{"SCRIPT", option_names({"--output"}, {OptionGroup::performance, OptionGroup::output})},
         {"--voices", {}}},
    }};
    return verb;
}

namespace {}  // namespace

int run_speak(VerbContext& context) {
    const auto args = read_arguments(context, speak_command_line());
    if (!args)
        return kExitUsage;
    // A wrong command line is said first, whether or not espeak-ng could speak.
    PerformRequest performance;
    if (!read_performance_options(*args, context, performance))
        return kExitUsage;
    if (!performance.speech) {
        context.report() << "--no-speech leaves nothing to speak\n";
        return kExitUsage;
    }
    if (!EspeakSynthesizer::available()) {
        context.report() << "espeak-ng has no voice data (install espeak-ng-data)\n";
        return kExitUnavailable;
    }
    if (args->has("--voices")) {
        for (const SpeechVoice& voice : EspeakSynthesizer::voices()) {
            std::string languages;
            for (const std::string& l : voice.languages)
                languages += (languages.empty() ? "" : ", ") + l;
            context.out << std::left << std::setw(28) << voice.name << std::setw(24)
                        << voice.identifier << languages << '\n';
        }
        return kExitOk;
    }
    if (args->positional.size() != 1)
        return usage_problem(context, speak_command_line(), "give one script");
    const PerformResult file = perform_file(args->positional[0], performance);
    if (const int failed = report_performance(context, file))
        return failed;
    if (!file.speech) {
        context.report() << "'" << args->positional[0] << "' has nothing to speak\n";
        return kExitInputErrors;
    }
    const std::string output = args->value("--output").value_or("speech.wav");
    const SynthesizedSpeech& speech = file.speech->speech;
    if (speech.samples.empty()) {
        context.report() << "'" << args->positional[0]
                         << "' has no audio: its @timing times it, but no @audio gives the sound\n";
        return kExitInputErrors;
    }
    std::string error;
    if (!write_wav(output, {speech.sample_rate, speech.samples}, error,
                   read_output_options(*args))) {
        context.report() << error << '\n';
        return kExitIo;
    }
    for (const TimedWord& word : file.speech->timeline.words) {
        context.out << std::fixed << std::setprecision(3) << std::setw(8) << word.start.count()
                    << std::setw(8) << word.end.count() << "  " << word.text << '\n';
    }
    context.out << "wrote " << output << ": " << std::setprecision(2) << speech.length().count()
                << " s, " << file.speech->timeline.words.size() << " words, "
                << file.speech->phonemes.size() << " phonemes\n";
    return kExitOk;
}

}  // namespace mien::cli
