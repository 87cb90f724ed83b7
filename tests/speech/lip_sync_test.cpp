#include "speech/lip_sync.h"

#include <gtest/gtest.h>

#include <cmath>

#include "speech/espeak_synthesizer.h"
#include "speech/synthesized_speech.h"
#include "speech/text_grid.h"
#include "support/espeak.h"

namespace mien {
namespace {

const VisemeTable& table() {
    static const VisemeTableLoad load =
        load_viseme_table(MIEN_SOURCE_DIR "/lexicon/speech/visemes.txt");
    return load.table;
}

SynthesizedSpeech speak(const std::string& text) {
    SpeechRequest request;
    request.text = text;
    request.ssml = false;
    SynthesisResult result = EspeakSynthesizer::synthesize(request);
    EXPECT_TRUE(result.ok) << result.error;
    return result.speech;
}

bool is_bilabial(const std::string& label) {
    return label == "p" || label == "b" || label == "m";
}

TEST(LipSync, EveryBilabialClosesTheLipsAtItsMidpoint) {
    REQUIRE_ESPEAK();
    // Bilabials between wide-open vowels: the hardest case for closure.
    const SynthesizedSpeech speech = speak("Mama, papa, a baby bumped a map. Obama ambles by.");
    const auto segments = phoneme_segments(speech);
    const LipSyncBuild build = build_lip_sync(segments, PhonemeAlphabet::ipa, table());
    EXPECT_TRUE(build.unmapped.empty());
    int bilabials = 0;
    for (const PhonemeSegment& p : segments) {
        if (!is_bilabial(p.label))
            continue;
        ++bilabials;
        const LipSyncFrame frame = build.lip_sync.sample((p.start + p.end) / 2.0);
        EXPECT_FLOAT_EQ(frame.closure, 1.0f) << p.label << " at " << p.start.count();
    }
    EXPECT_GE(bilabials, 14);
}

TEST(LipSync, VowelsOpenRoundedVowelsPuckerLabiodentalsTuck) {
    REQUIRE_ESPEAK();
    const SynthesizedSpeech speech = speak("Father, who knew? Five vivid fish.");
    const auto segments = phoneme_segments(speech);
    const LipSync lip = build_lip_sync(segments, PhonemeAlphabet::ipa, table()).lip_sync;
    bool saw_open = false, saw_round = false, saw_labiodental = false;
    for (const PhonemeSegment& p : segments) {
        const LipSyncFrame f = lip.sample((p.start + p.end) / 2.0);
        const std::string base = normalise_phoneme(p.label, PhonemeAlphabet::ipa);
        if (base == "\xC9\x91") {  // ɑ in "father"
            saw_open = true;
            EXPECT_GT(f.mouth.get(26, Side::both), 0.4f);
            EXPECT_GT(f.mouth.get(25, Side::both), 0.6f);
        }
        if (base == "u") {
            saw_round = true;
            EXPECT_GT(f.mouth.get(18, Side::both), 0.4f);
        }
        if (base == "f" || base == "v") {
            saw_labiodental = true;
            EXPECT_GT(f.mouth.get(28, Side::both), 0.3f) << p.label;
        }
        EXPECT_EQ(f.closure, 0.0f) << p.label;
    }
    EXPECT_TRUE(saw_open && saw_round && saw_labiodental);
}

// Sampled every millisecond, no AU and no closure value jumps: the mouth never pops.
TEST(LipSync, IsSmoothInTime) {
    REQUIRE_ESPEAK();
    const SynthesizedSpeech speech =
        speak("Peter Piper picked a peck of pickled peppers, quickly!");
    const LipSync lip =
        build_lip_sync(phoneme_segments(speech), PhonemeAlphabet::ipa, table()).lip_sync;
    LipSyncFrame previous = lip.sample(Seconds(-0.2));
    float worst = 0.0f;
    for (double t = -0.2; t < lip.end().count() + 0.3; t += 0.001) {
        const LipSyncFrame f = lip.sample(Seconds(t));
        for (std::size_t i = 0; i < f.mouth.left.size(); ++i) {
            worst = std::max(worst, std::abs(f.mouth.left[i] - previous.mouth.left[i]));
        }
        worst = std::max(worst, std::abs(f.closure - previous.closure));
        previous = f;
    }
    // 0.1 per ms would still be a visible snap at 60 fps only if sustained; a pop is a jump of
    // 0.5 or more in one step.
    EXPECT_LT(worst, 0.1f);
    EXPECT_TRUE(lip.sample(Seconds(lip.end().count() + 1.0)).mouth.is_neutral());
    EXPECT_TRUE(lip.sample(Seconds(-1.0)).mouth.is_neutral());
}

TEST(LipSync, NeighboursShapeEachOther) {
    // The same /t/ between rounded vowels is more rounded than between spread ones.
    auto segments = [](const char* vowel) {
        return std::vector<PhonemeSegment>{{Seconds(0.0), Seconds(0.15), vowel, {}},
                                           {Seconds(0.15), Seconds(0.22), "t", {}},
                                           {Seconds(0.22), Seconds(0.37), vowel, {}}};
    };
    const LipSync round = build_lip_sync(segments("u"), PhonemeAlphabet::ipa, table()).lip_sync;
    const LipSync spread = build_lip_sync(segments("i"), PhonemeAlphabet::ipa, table()).lip_sync;
    const Seconds mid(0.185);
    EXPECT_GT(round.sample(mid).mouth.get(18, Side::both),
              spread.sample(mid).mouth.get(18, Side::both) + 0.2f);
    EXPECT_GT(spread.sample(mid).mouth.get(20, Side::both),
              round.sample(mid).mouth.get(20, Side::both));
}

TEST(LipSync, UnknownPhonemesAreReportedOnceNotDropped) {
    const std::vector<PhonemeSegment> segments{{Seconds(0.0), Seconds(0.1), "\xE2\x98\x83", {}},
                                               {Seconds(0.1), Seconds(0.2), "a", {}},
                                               {Seconds(0.2), Seconds(0.3), "\xE2\x98\x83", {}}};
    const LipSyncBuild build = build_lip_sync(segments, PhonemeAlphabet::ipa, table());
    ASSERT_EQ(build.unmapped.size(), 1u);
    ASSERT_EQ(build.diagnostics.size(), 1u);
    EXPECT_EQ(build.diagnostics[0].severity, Severity::warning);
    EXPECT_EQ(build.lip_sync.cores().size(), 3u);
}

TEST(LipSync, DrivenByATextGridPhoneTier) {
    const TextGridRead read =
        read_text_grid(MIEN_SHARED_DIR "/data/textgrid/mfa_tests_acoustic_corpus.TextGrid");
    if (!read.ok())
        GTEST_SKIP() << "../shared/data/textgrid absent";
    std::vector<PhonemeSegment> segments;
    for (const AlignedInterval& i : read.grid.phone_tier()->intervals) {
        segments.push_back({i.start, i.end, i.text, i.span});
    }
    const LipSyncBuild build = build_lip_sync(segments, PhonemeAlphabet::arpabet, table());
    EXPECT_TRUE(build.diagnostics.empty()) << format_diagnostics(build.diagnostics);
    int closed = 0;
    for (const PhonemeSegment& p : segments) {
        const std::string base = normalise_phoneme(p.label, PhonemeAlphabet::arpabet);
        if (base == "P" || base == "B" || base == "M") {
            EXPECT_FLOAT_EQ(build.lip_sync.sample((p.start + p.end) / 2.0).closure, 1.0f);
            ++closed;
        }
    }
    EXPECT_GT(closed, 5);
}

TEST(LipSync, SameInputSameOutput) {
    const std::vector<PhonemeSegment> segments{{Seconds(0.0), Seconds(0.1), "h", {}},
                                               {Seconds(0.1), Seconds(0.3), "a\xC9\xAA", {}}};
    const LipSync a = build_lip_sync(segments, PhonemeAlphabet::ipa, table()).lip_sync;
    const LipSync b = build_lip_sync(segments, PhonemeAlphabet::ipa, table()).lip_sync;
    for (double t = 0; t < 0.4; t += 0.01) {
        EXPECT_EQ(a.sample(Seconds(t)).mouth, b.sample(Seconds(t)).mouth);
    }
}

}  // namespace
}  // namespace mien
