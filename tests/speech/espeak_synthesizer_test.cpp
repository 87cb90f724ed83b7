#include "speech/espeak_synthesizer.h"
#include "support/espeak.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace mien {
namespace {

std::vector<SpeechEvent> of_kind(const SynthesizedSpeech& s, SpeechEventKind kind) {
    std::vector<SpeechEvent> out;
    std::copy_if(s.events.begin(), s.events.end(), std::back_inserter(out),
                 [&](const SpeechEvent& e) { return e.kind == kind; });
    return out;
}

TEST(EspeakSynthesizer, WordsAreTimedMonotonicallyInsideTheAudio) {
    REQUIRE_ESPEAK();
    SpeechRequest request;
    request.text = "Hello, it is so good to see you again. Did you really win the prize?";
    const SynthesisResult result = EspeakSynthesizer::synthesize(request);
    ASSERT_TRUE(result.ok) << result.error;
    const auto words = of_kind(result.speech, SpeechEventKind::word);
    ASSERT_EQ(words.size(), 15u);
    EXPECT_EQ(words[0].text_position, 0);
    EXPECT_EQ(words[0].length, 5);
    EXPECT_EQ(words[1].text_position, 7);  // "it"
    for (std::size_t i = 1; i < words.size(); ++i)
        EXPECT_GT(words[i].at, words[i - 1].at);
    const double audio_ms = result.speech.length().count() * 1000.0;
    EXPECT_LT(static_cast<double>(words.back().at.count()), audio_ms);
    EXPECT_GT(audio_ms, 2000.0);
    EXPECT_FALSE(of_kind(result.speech, SpeechEventKind::phoneme).empty());
    EXPECT_EQ(of_kind(result.speech, SpeechEventKind::sentence).size(), 2u);
}

TEST(EspeakSynthesizer, MarksComeBackAtTheirPlaceInTheSpeech) {
    REQUIRE_ESPEAK();
    SpeechRequest request;
    // Inside a clause: espeak-ng 1.51 drops a mark that opens a sentence, which is why the timing
    // stage anchors emblems by word position rather than by marks.
    request.text = "Hello there, <mark name=\"e1\"/>nice to see you.";
    const SynthesisResult result = EspeakSynthesizer::synthesize(request);
    ASSERT_TRUE(result.ok) << result.error;
    const auto marks = of_kind(result.speech, SpeechEventKind::mark);
    ASSERT_EQ(marks.size(), 1u);
    EXPECT_EQ(marks[0].name, "e1");
    const auto words = of_kind(result.speech, SpeechEventKind::word);
    ASSERT_EQ(words.size(), 6u);
    // The mark sits between "there" and "Nice".
    EXPECT_GE(marks[0].at, words[1].at);
    EXPECT_LE(marks[0].at, words[2].at);
}

TEST(EspeakSynthesizer, FasterRateGivesShorterSpeech) {
    REQUIRE_ESPEAK();
    SpeechRequest slow;
    slow.text = "The quick brown fox jumps over the lazy dog, twice.";
    slow.rate_wpm = 120;
    SpeechRequest fast = slow;
    fast.rate_wpm = 240;
    const SynthesisResult a = EspeakSynthesizer::synthesize(slow);
    const SynthesisResult b = EspeakSynthesizer::synthesize(fast);
    ASSERT_TRUE(a.ok && b.ok);
    const double ratio = a.speech.length().count() / b.speech.length().count();
    EXPECT_GT(ratio, 1.5);
    EXPECT_LT(ratio, 2.5);
}

// espeak-ng carries state from one utterance to the next (its first comma pause in a process was
// 43 ms shorter, later ones drifted by a millisecond); every utterance must sound the same.
TEST(EspeakSynthesizer, TheSameRequestGivesTheSameSamplesAndEvents) {
    REQUIRE_ESPEAK();
    SpeechRequest request;
    request.text = "Hello there, my friend. It is so good, really, to see you again.";
    const SynthesisResult first = EspeakSynthesizer::synthesize(request);
    ASSERT_TRUE(first.ok) << first.error;
    for (int i = 0; i < 3; ++i) {
        // Something else spoken in between must not matter either.
        SpeechRequest other = request;
        other.text = "Something else, entirely.";
        other.rate_wpm = 230;
        ASSERT_TRUE(EspeakSynthesizer::synthesize(other).ok);
        const SynthesisResult again = EspeakSynthesizer::synthesize(request);
        ASSERT_TRUE(again.ok) << again.error;
        EXPECT_TRUE(again.speech.samples == first.speech.samples) << "run " << i;
        ASSERT_EQ(again.speech.events.size(), first.speech.events.size());
        for (std::size_t e = 0; e < first.speech.events.size(); ++e) {
            EXPECT_EQ(again.speech.events[e].at, first.speech.events[e].at) << e;
            EXPECT_EQ(again.speech.events[e].kind, first.speech.events[e].kind) << e;
            EXPECT_EQ(again.speech.events[e].name, first.speech.events[e].name) << e;
            EXPECT_EQ(again.speech.events[e].text_position, first.speech.events[e].text_position);
        }
    }
}

TEST(EspeakSynthesizer, UnknownVoice) {
    REQUIRE_ESPEAK();
    SpeechRequest request;
    request.text = "Hello";
    request.voice = "klingon-xx";
    const SynthesisResult result = EspeakSynthesizer::synthesize(request);
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(result.error, "unknown voice 'klingon-xx'");
    EXPECT_FALSE(EspeakSynthesizer::has_voice("klingon-xx"));
}

TEST(EspeakSynthesizer, VoicesIncludeEnglishAndOtherLanguages) {
    REQUIRE_ESPEAK();
    EXPECT_TRUE(EspeakSynthesizer::has_voice("en"));
    EXPECT_TRUE(EspeakSynthesizer::has_voice("en-us"));
    EXPECT_TRUE(EspeakSynthesizer::has_voice("de"));
    EXPECT_TRUE(EspeakSynthesizer::has_voice("nl"));
    EXPECT_GT(EspeakSynthesizer::voices().size(), 50u);
}

TEST(EspeakSynthesizer, OtherLanguagesSpeak) {
    REQUIRE_ESPEAK();
    SpeechRequest request;
    request.text = "Goedemorgen, hoe gaat het met u?";
    request.voice = "nl";
    const SynthesisResult result = EspeakSynthesizer::synthesize(request);
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_EQ(of_kind(result.speech, SpeechEventKind::word).size(), 6u);
}

}  // namespace
}  // namespace mien
