#include <iomanip>
#include <ostream>
#include <string>

#include "cli/allow_path_option.h"
#include "cli/arguments.h"
#include "cli/output_option.h"
#include "cli/verb_list.h"
#include "perform/perform.h"
#include "speech/espeak_synthesizer.h"
#include "speech/wav_file.h"

namespace mien::cli {
namespace {

constexpr std::string_view kUsage =
    "usage: mien speak SCRIPT [-o speech.wav] [--rate WPM] [--lexicon DIR]\n"
    "       mien speak --voices\n\n"
    "Speaks the script's text with espeak-ng (the voice, rate and pitch of its @voice and @rate)\n"
    "and writes the audio as a WAVE file; prints each word with its time in the speech. A script\n"
    "with @audio and @timing writes its recording, timed by the alignment.\n\n"
    "  -o, --output FILE  the WAVE file to write (default speech.wav)\n"
    "  --rate WPM         words per minute, regardless of the script's @rate\n"
    "  --lexicon DIR      the dictionary the script's emblems are checked against\n"
    "  --allow-path DIR   let the script read under DIR too (repeatable; by default only under\n"
    "                     its own folder, its dictionary and mien's data)\n"
    "  --voices           list the installed voices and exit\n"
    "  --no-clobber       refuse to replace an existing output file\n";

const std::vector<OptionSpec>& options() {
    static const std::vector<OptionSpec> specs = {{"--output", true, "-o"}, {"--rate", true},
                                                  {"--lexicon", true},      {"--voices", false},
                                                  kAllowPathOption,         kNoClobberOption};
    return specs;
}

int run_speak(VerbContext& context) {
    std::string error;
    const auto args = parse_arguments(context.args, options(), error);
    if (!args) {
        context.err << "mien speak: " << error << '\n';
        return kExitUsage;
    }
    if (!EspeakSynthesizer::available()) {
        context.err << "mien speak: espeak-ng has no voice data (install espeak-ng-data)\n";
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
    if (args->positional.size() != 1) {
        context.err << "mien speak: give one script\n" << kUsage;
        return kExitUsage;
    }
    PerformRequest performance;
    if (!read_allowed_paths(*args, context.err, "speak", performance.allowed_paths))
        return kExitUsage;
    for (const char* name : {"lexicon", "rate"}) {
        if (auto value = args->value(std::string("--") + name)) {
            const std::string problem = set_perform_option(name, *value, performance);
            if (!problem.empty()) {
                context.err << "mien speak: --" << name << ": " << problem << '\n';
                return kExitUsage;
            }
        }
    }
    const PerformResult file = perform_file(args->positional[0], performance);
    context.err << format_diagnostics(file.diagnostics, {context.colour, true});
    if (!file.readable)
        return kExitIo;
    if (!file.ok())
        return kExitInputErrors;
    if (!file.speech) {
        context.err << "mien speak: '" << args->positional[0] << "' has nothing to speak\n";
        return kExitInputErrors;
    }
    const std::string output = args->value("--output").value_or("speech.wav");
    const SynthesizedSpeech& speech = file.speech->speech;
    if (speech.samples.empty()) {
        context.err << "mien speak: '" << args->positional[0]
                    << "' has no audio: its @timing times it, but no @audio gives the sound\n";
        return kExitInputErrors;
    }
    if (!write_wav(output, {speech.sample_rate, speech.samples}, error,
                   read_output_options(*args))) {
        context.err << "mien speak: " << error << '\n';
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

}  // namespace

const Verb& speak_verb() {
    static const Verb verb{"speak", "speak a script with espeak-ng into a WAVE file", kUsage,
                           run_speak};
    return verb;
}

}  // namespace mien::cli
