// Recorded voices: `@audio` and `@timing` through performance loading. The fixture in recorded/
// is mien's own: espeak-ng spoke take.mien's text and its word and phoneme events were written
// as the TextGrid a forced aligner would make; a test checks that it still is
// (MIEN_UPDATE_GOLDEN=1 makes them again).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "perform/perform.h"
#include "speech/espeak_synthesizer.h"
#include "speech/text_grid.h"
#include "speech/wav_file.h"
#include "support/espeak.h"
#include "support/golden_file.h"
#include "support/scratch_folder.h"
#include "support/shared_data.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

const fs::path kFixture = fs::path(MIEN_TEST_DIR) / "recorded";
const std::string kShared = MIEN_SHARED_DIR "/data/textgrid/";

constexpr const char* kTakeText = "Hello, {smile} my name is Bob. Maybe we meet again?\n";

// A TextGrid in Praat's long text format, as Montreal Forced Aligner writes it: interval tiers
// that cover [0, end] without gaps, silences labelled "".
struct GridInterval {
    double start, end;
    std::string text;
};

void add_tier(std::ostringstream& out, int index, const std::string& name,
              std::vector<GridInterval> intervals, double end) {
    std::vector<GridInterval> full;
    double at = 0;
    for (GridInterval& i : intervals) {
        if (i.start > at + 1e-9)
            full.push_back({at, i.start, ""});
        i.start = std::max(i.start, at);
        if (i.end <= i.start)
            continue;
        full.push_back(i);
        at = i.end;
    }
    if (at < end - 1e-9)
        full.push_back({at, end, ""});
    out << "    item [" << index << "]:\n        class = \"IntervalTier\"\n        name = \""
        << name << "\"\n        xmin = 0\n        xmax = " << end
        << "\n        intervals: size = " << full.size() << "\n";
    for (std::size_t k = 0; k < full.size(); ++k) {
        out << "        intervals [" << k + 1 << "]:\n            xmin = " << full[k].start
            << "\n            xmax = " << full[k].end << "\n            text = \"" << full[k].text
            << "\"\n";
    }
}

std::string lower(std::string text) {
    for (char& c : text)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

// What recorded/ holds: espeak-ng's speech of the take's text at half its rate (a smaller file,
// and a rate of its own, as a recording has), the TextGrid an aligner would write for it, and
// the script that plays them.
struct Take {
    PcmAudio audio;
    std::string text_grid;
    std::string script;
};

// The take as espeak-ng speaks it now, into `take`.
void speak_take(Take& take) {
    const ScratchFolder folder("take");
    const PerformResult spoken =
        perform_file(folder.write("take_source.mien", std::string("@idle off\n") + kTakeText));
    ASSERT_TRUE(spoken.ok() && spoken.speech) << format_diagnostics(spoken.diagnostics);
    const SpeechTiming& speech = *spoken.speech;
    take.audio = {speech.speech.sample_rate / 2, {}};
    for (std::size_t i = 0; i + 1 < speech.speech.samples.size(); i += 2)
        take.audio.samples.push_back(static_cast<std::int16_t>(
            (int(speech.speech.samples[i]) + int(speech.speech.samples[i + 1])) / 2));
    const double end = speech.speech.length().count();
    std::vector<GridInterval> words, phones;
    for (const TimedWord& w : speech.timeline.words)
        words.push_back({w.start.count(), w.end.count(), lower(w.text)});
    for (const PhonemeSegment& p : speech.phonemes) {
        // Aligners write no stress marks.
        std::string label;
        for (std::size_t i = 0; i < p.label.size(); ++i) {
            if (p.label.compare(i, 2, "\xCB\x88") == 0 || p.label.compare(i, 2, "\xCB\x8C") == 0)
                ++i;
            else
                label += p.label[i];
        }
        phones.push_back({p.start.count(), p.end.count(), label});
    }
    std::ostringstream grid;
    grid.precision(6);
    grid << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = " << end
         << "\ntiers? <exists>\nsize = 2\nitem []:\n";
    add_tier(grid, 1, "words", words, end);
    add_tier(grid, 2, "phones", phones, end);
    take.text_grid = grid.str();
    take.script = std::string(
                      "# A recorded take: mien's own test recording (espeak-ng's voice), with the "
                      "TextGrid a\n"
                      "# forced aligner would write for it (words and phones). Made by\n"
                      "# MIEN_UPDATE_GOLDEN=1 tests/perform/recorded_speech_test.\n"
                      "@audio take.wav\n@timing take.TextGrid\n@idle off\n") +
                  kTakeText;
}

// The committed fixture is what espeak-ng makes of the take's text: the same samples, the same
// TextGrid and script (MIEN_UPDATE_GOLDEN=1 writes them again). The tests below trust it as a
// recording with its alignment; this one keeps it honest.
TEST(RecordedSpeech, TheFixtureIsWhatEspeakMakes) {
    REQUIRE_ESPEAK();
    Take take;
    speak_take(take);
    if (HasFatalFailure())
        return;
    EXPECT_EQ(test::compare_golden(kFixture / "take.TextGrid", take.text_grid), "");
    EXPECT_EQ(test::compare_golden(kFixture / "take.mien", take.script), "");
    std::string error;
    if (test::updating_golden_files()) {
        ASSERT_TRUE(write_wav((kFixture / "take.wav").string(), take.audio, error)) << error;
        return;
    }
    PcmAudio committed;
    ASSERT_TRUE(read_wav((kFixture / "take.wav").string(), committed, error)) << error;
    EXPECT_EQ(committed.sample_rate, take.audio.sample_rate);
    ASSERT_EQ(committed.samples.size(), take.audio.samples.size())
        << "recorded/take.wav is not what espeak-ng speaks (MIEN_UPDATE_GOLDEN=1 makes it again)";
    std::size_t differing = 0;
    for (std::size_t i = 0; i < committed.samples.size(); ++i)
        differing += committed.samples[i] != take.audio.samples[i] ? 1 : 0;
    EXPECT_EQ(differing, 0u) << "samples of recorded/take.wav differ from espeak-ng's";
}

PerformResult load_take() {
    return perform_file((kFixture / "take.mien").string());
}

TEST(RecordedSpeech, TheRecordingTimesTheWordsAndIsTheSpeechAudio) {
    const PerformResult file = load_take();
    ASSERT_TRUE(file.ok()) << format_diagnostics(file.diagnostics);
    ASSERT_NE(file.speech, nullptr);
    EXPECT_EQ(file.speech->origin, SpeechOrigin::recorded);

    PcmAudio wav;
    std::string error;
    ASSERT_TRUE(read_wav((kFixture / "take.wav").string(), wav, error)) << error;
    EXPECT_EQ(file.speech->speech.sample_rate, wav.sample_rate);
    EXPECT_EQ(file.speech->speech.samples, wav.samples);

    const TextGridRead grid = read_text_grid((kFixture / "take.TextGrid").string());
    ASSERT_TRUE(grid.ok());
    std::vector<const AlignedInterval*> aligned;
    for (const AlignedInterval& i : grid.grid.word_tier()->intervals) {
        if (!i.text.empty())
            aligned.push_back(&i);
    }
    const Timeline& timeline = file.performance.timeline();
    ASSERT_EQ(timeline.words.size(), aligned.size());
    const Seconds audio_end = file.speech->speech.length();
    for (std::size_t w = 0; w < timeline.words.size(); ++w) {
        EXPECT_EQ(timeline.words[w].start, aligned[w]->start) << w;
        EXPECT_EQ(timeline.words[w].end, aligned[w]->end) << w;
        // Monotonic and inside the audio.
        EXPECT_LE(timeline.words[w].start, timeline.words[w].end);
        EXPECT_LE(timeline.words[w].end, audio_end);
        if (w > 0) {
            EXPECT_GE(timeline.words[w].start, timeline.words[w - 1].end);
        }
    }
    EXPECT_EQ(check_timeline(timeline), "");
    // The smile is placed by the recording: it leads "my" as a point emblem does.
    ASSERT_FALSE(file.performance.instances().empty());
    const ExpressionInstance& smile = file.performance.instances()[0];
    EXPECT_EQ(smile.first_word, 1u);
    EXPECT_LT(smile.envelope.start, timeline.words[1].start);
    EXPECT_GT(smile.envelope.start, timeline.words[1].start - Seconds(0.5));
}

TEST(RecordedSpeech, ThePhoneTierDrivesTheVisemesAndBilabialsCloseTheLips) {
    const PerformResult file = load_take();
    ASSERT_TRUE(file.ok()) << format_diagnostics(file.diagnostics);
    ASSERT_NE(file.lip_sync, nullptr);
    EXPECT_FALSE(file.lip_sync->empty());
    EXPECT_EQ(count_severity(file.diagnostics, Severity::warning), 0)
        << format_diagnostics(file.diagnostics);
    const PerformanceSampler sampler = file.sampler();
    int bilabials = 0;
    float widest = 0.0f;
    for (const PhonemeSegment& p : file.speech->phonemes) {
        const AuFrame frame = sampler.sample((p.start + p.end) / 2.0);
        if (p.label == "p" || p.label == "b" || p.label == "m") {
            ++bilabials;
            EXPECT_GT(frame.get(24, Side::both), 0.9f) << p.label << " at " << p.start.count();
            for (int au : {25, 26, 27})
                EXPECT_LT(frame.get(au, Side::both), 0.05f) << au << " at " << p.start.count();
        } else if (!p.label.empty()) {
            widest = std::max(widest, frame.get(26, Side::both));
        }
    }
    EXPECT_GE(bilabials, 6);  // my name Bob Maybe meet
    EXPECT_GT(widest, 0.3f);  // and the vowels open the jaw
}

// Scripts next to the fixture, in memory, so that their paths resolve against recorded/.
PerformResult load_beside(const fs::path& folder, const std::string& text) {
    return perform_source(make_source((folder / "script.mien").string(), text));
}

std::string formatted(const PerformResult& file) {
    return format_diagnostics(file.diagnostics, {false, true});
}

TEST(RecordedSpeech, AScriptThatSaysOtherWordsIsALocatedError) {
    const PerformResult file =
        load_beside(kFixture, "@audio take.wav\n@timing take.TextGrid\nHello, my name is Rob.\n");
    ASSERT_FALSE(file.ok());
    ASSERT_EQ(file.diagnostics.size(), 1u) << formatted(file);
    const std::string text = formatted(file);
    EXPECT_NE(text.find("script.mien:3:19: error: script says 'Rob', the alignment has 'bob' at "),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("hint: the script's words must be those of take.TextGrid"),
              std::string::npos)
        << text;
    // The note points at the aligned word in the TextGrid.
    ASSERT_EQ(file.diagnostics[0].related.size(), 1u);
    EXPECT_EQ(file.diagnostics[0].related[0].file->path(), (kFixture / "take.TextGrid").string());
}

TEST(RecordedSpeech, MissingAndUnreadableFilesAreErrorsAtTheirDirectives) {
    const fs::path dir = fs::path(testing::TempDir()) / "recorded_bad";
    fs::create_directories(dir);
    fs::copy_file(kFixture / "take.TextGrid", dir / "take.TextGrid",
                  fs::copy_options::overwrite_existing);
    std::ofstream(dir / "noise.wav") << "not a wave file";
    std::ofstream(dir / "broken.TextGrid") << "File type = \"ooTextFile\"\nObject class = ";

    const PerformResult missing =
        load_beside(dir, "@audio gone.wav\n@timing take.TextGrid\nHello.\n");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(
        formatted(missing).find("script.mien:1:8: error: audio file 'gone.wav' does not exist"),
        std::string::npos)
        << formatted(missing);

    const PerformResult unreadable =
        load_beside(dir, "@audio noise.wav\n@timing take.TextGrid\nHello.\n");
    ASSERT_FALSE(unreadable.ok());
    EXPECT_NE(formatted(unreadable).find("script.mien:1:8: error: cannot read the audio file"),
              std::string::npos)
        << formatted(unreadable);

    const PerformResult broken =
        load_beside(dir, "@audio noise.wav\n@timing broken.TextGrid\nHello.\n");
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(formatted(broken).find("broken.TextGrid:2:"), std::string::npos) << formatted(broken);

    const PerformResult alone = load_beside(dir, "@audio noise.wav\nHello.\n");
    ASSERT_FALSE(alone.ok());
    EXPECT_NE(formatted(alone).find("script.mien:1:8: error: @audio needs @timing"),
              std::string::npos)
        << formatted(alone);
}

TEST(RecordedSpeech, AnAlignmentLongerThanTheAudioIsAnError) {
    const fs::path dir = fs::path(testing::TempDir()) / "recorded_short";
    fs::create_directories(dir);
    fs::copy_file(kFixture / "take.TextGrid", dir / "take.TextGrid",
                  fs::copy_options::overwrite_existing);
    std::string error;
    ASSERT_TRUE(
        write_wav((dir / "short.wav").string(), {22050, std::vector<std::int16_t>(2205)}, error));
    const PerformResult file = load_beside(
        dir,
        "@audio short.wav\n@timing take.TextGrid\nHello, my name is Bob. Maybe we meet again?\n");
    ASSERT_FALSE(file.ok());
    EXPECT_NE(formatted(file).find("script.mien:2:9: error: the alignment's words run to "),
              std::string::npos)
        << formatted(file);
}

// Subtitles time phrases: each cue's words share it, and espeak-ng's phonemes fill them.
TEST(RecordedSpeech, SubtitleCuesTimeTheirWords) {
    const fs::path dir = fs::path(testing::TempDir()) / "recorded_vtt";
    fs::create_directories(dir);
    fs::copy_file(kFixture / "take.wav", dir / "take.wav", fs::copy_options::overwrite_existing);
    std::ofstream(dir / "take.vtt")
        << "WEBVTT\n\n00:00.000 --> 00:01.600\nHello, my name is Bob.\n\n"
           "00:01.900 --> 00:03.200\nMaybe we meet again?\n";
    const PerformResult file = load_beside(
        dir, "@audio take.wav\n@timing take.vtt\nHello, my name is Bob. Maybe we meet again?\n");
    ASSERT_TRUE(file.ok()) << formatted(file);
    const Timeline& t = file.performance.timeline();
    ASSERT_EQ(t.words.size(), 9u);
    EXPECT_DOUBLE_EQ(t.words[0].start.count(), 0.0);
    EXPECT_DOUBLE_EQ(t.words[4].end.count(), 1.6);
    EXPECT_DOUBLE_EQ(t.words[5].start.count(), 1.9);
    EXPECT_DOUBLE_EQ(t.words[8].end.count(), 3.2);
    EXPECT_EQ(check_timeline(t), "");
    EXPECT_FALSE(file.speech->speech.samples.empty());
    if (EspeakSynthesizer::available()) {
        ASSERT_NE(file.lip_sync, nullptr);
    }
}

// A phone the viseme table does not know is a warning at its label in the TextGrid.
TEST(RecordedSpeech, AnUnknownPhoneIsReportedInTheTextGrid) {
    const fs::path dir = fs::path(testing::TempDir()) / "recorded_phone";
    fs::create_directories(dir);
    std::ofstream(dir / "hi.TextGrid")
        << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1\n<exists>\n2\n"
           "\"IntervalTier\"\n\"words\"\n0\n1\n1\n0\n1\n\"hi\"\n"
           "\"IntervalTier\"\n\"phones\"\n0\n1\n2\n0\n0.5\n\"h\"\n0.5\n1\n\"\xE2\x98\x83\"\n";
    const PerformResult file = load_beside(dir, "@timing hi.TextGrid\nHi.\n");
    ASSERT_TRUE(file.ok()) << formatted(file);
    ASSERT_EQ(count_severity(file.diagnostics, Severity::warning), 1) << formatted(file);
    EXPECT_NE(formatted(file).find("hi.TextGrid:26:1: warning: no viseme for phoneme"),
              std::string::npos)
        << formatted(file);
}

// Every shared TextGrid times a script of its own words, and the mouth speaks. `@timing`
// without `@audio` gives the timing and no samples.
TEST(RecordedSpeech, SharedTextGridsLoadAsTimings) {
    REQUIRE_SHARED(kShared);
    const std::vector<fs::path> grids = test::files_in(kShared, ".TextGrid");
    EXPECT_EQ(grids.size(), 6u);
    for (const fs::path& path : grids) {
        const TextGridRead grid = read_text_grid(path.string());
        ASSERT_TRUE(grid.ok()) << path;
        std::string text;
        for (const AlignedInterval& i : grid.grid.word_tier()->intervals)
            text += i.text + " ";
        const PerformResult file = load_beside(
            kShared, "@idle off\n@timing " + path.filename().string() + "\n" + text + "\n");
        ASSERT_TRUE(file.ok()) << path << "\n" << formatted(file);
        ASSERT_NE(file.speech, nullptr);
        EXPECT_TRUE(file.speech->speech.samples.empty());
        EXPECT_EQ(check_timeline(file.performance.timeline()), "") << path;
        EXPECT_LE(file.performance.timeline().words.back().end, grid.grid.end) << path;
        // Without a phone tier, espeak-ng's phonemes are fitted into the words.
        if (grid.grid.phone_tier() || EspeakSynthesizer::available()) {
            ASSERT_NE(file.lip_sync, nullptr) << path;
            EXPECT_FALSE(file.lip_sync->empty()) << path;
            const Timeline& t = file.performance.timeline();
            for (const PhonemeSegment& p : file.speech->phonemes) {
                EXPECT_GE(p.start, Seconds(0));
                EXPECT_LE(p.end, t.end + Seconds(1e-9)) << path;
            }
        }
        EXPECT_EQ(count_severity(file.diagnostics, Severity::warning), 0) << formatted(file);
    }
}

// A TextGrid with one interval for the utterance and no phones: espeak-ng's phonemes for the
// words, fitted into the recording's time, still move the mouth inside the utterance.
TEST(RecordedSpeech, WithoutAPhoneTierSynthesisedPhonemesFitTheRecording) {
    REQUIRE_SHARED(kShared);
    REQUIRE_ESPEAK();
    const PerformResult file = load_beside(
        kShared,
        "@idle off\n@timing mfa_tests_61-70968-0000.TextGrid\nHe began a confused complaint "
        "against the wizard, who had vanished behind the curtain on the left.\n");
    ASSERT_TRUE(file.ok()) << formatted(file);
    ASSERT_NE(file.lip_sync, nullptr);
    const auto& phonemes = file.speech->phonemes;
    ASSERT_GT(phonemes.size(), 40u);
    EXPECT_LE(phonemes.back().end.count(), 4.905 + 1e-9);
    // "behind": its /b/ lies within the word's recorded interval.
    const Timeline& t = file.performance.timeline();
    const TimedWord& behind = t.words[11];
    ASSERT_EQ(behind.text, "behind");
    bool found = false;
    for (const PhonemeSegment& p : phonemes) {
        if (p.label == "b" && p.start >= behind.start - Seconds(1e-9) &&
            p.end <= behind.end + Seconds(1e-9))
            found = true;
    }
    EXPECT_TRUE(found);
}

TEST(RecordedSpeech, ASharedTextGridAgainstAWrongScript) {
    REQUIRE_SHARED(kShared);
    const PerformResult file = load_beside(
        kShared, "@timing mfa_tests_mfa_michael.TextGrid\nMontreal enforced aligner.\n");
    ASSERT_FALSE(file.ok());
    EXPECT_EQ(file.diagnostics[0].message,
              "script says 'enforced', the alignment has 'forced' at 0.55 s");
}

}  // namespace
}  // namespace mien
