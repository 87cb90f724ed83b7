// The same script gives the same speech: word times and samples, every time in one process and
// in a fresh process (`mien speak`). espeak-ng alone would drift (docs/speech.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "perform/perform.h"
#include "speech/espeak_synthesizer.h"
#include "speech/wav_file.h"
#include "support/espeak.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

// Commas matter: espeak-ng's first utterance in a process used to pause 43 ms less at them.
constexpr const char* kScript =
    "@idle off\nHello there, my friend. {smile} It is so good, really, to see you again.\n";

std::string word_times(const Timeline& timeline) {
    std::string out;
    char line[96];
    for (const TimedWord& w : timeline.words) {
        std::snprintf(line, sizeof line, "%8.3f%8.3f  %s\n", w.start.count(), w.end.count(),
                      w.text.c_str());
        out += line;
    }
    return out;
}

TEST(SpeechDeterminism, TheSameScriptSpeaksTheSameInThisProcessAndAnother) {
    REQUIRE_ESPEAK();
    const fs::path dir = fs::path(testing::TempDir()) / "determinism";
    fs::create_directories(dir);
    const fs::path script = dir / "same.mien";
    std::ofstream(script) << kScript;

    std::vector<PerformResult> runs;
    for (int i = 0; i < 3; ++i) {
        runs.push_back(perform_file(script.string()));
        ASSERT_TRUE(runs.back().ok() && runs.back().speech)
            << format_diagnostics(runs.back().diagnostics);
    }
    const SpeechTiming& first = *runs[0].speech;
    for (int i = 1; i < 3; ++i) {
        const SpeechTiming& again = *runs[i].speech;
        ASSERT_EQ(again.timeline.words.size(), first.timeline.words.size());
        for (std::size_t w = 0; w < first.timeline.words.size(); ++w) {
            EXPECT_EQ(again.timeline.words[w].start, first.timeline.words[w].start)
                << i << " " << w;
            EXPECT_EQ(again.timeline.words[w].end, first.timeline.words[w].end) << i << " " << w;
        }
        EXPECT_TRUE(again.speech.samples == first.speech.samples) << "run " << i;
        EXPECT_EQ(again.phonemes.size(), first.phonemes.size());
    }

    if (!fs::exists(MIEN_BINARY))
        GTEST_SKIP() << "build the mien target to compare with a fresh process (" MIEN_BINARY ")";
    const fs::path wav = dir / "same.wav";
    const std::string command = std::string("'") + MIEN_BINARY + "' speak '" + script.string() +
                                "' -o '" + wav.string() + "' 2>&1";
    std::FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
        output.append(buffer, n);
    ASSERT_EQ(::pclose(pipe), 0) << output;
    // `mien speak` prints each word with its times, then a summary line.
    EXPECT_EQ(output.substr(0, output.rfind("wrote ")), word_times(first.timeline));
    PcmAudio audio;
    std::string error;
    ASSERT_TRUE(read_wav(wav.string(), audio, error)) << error;
    EXPECT_EQ(audio.sample_rate, first.speech.sample_rate);
    EXPECT_TRUE(audio.samples == first.speech.samples);
}

}  // namespace
}  // namespace mien
