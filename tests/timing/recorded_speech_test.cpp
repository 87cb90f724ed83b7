#include "timing/recorded_speech.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace mien {
namespace {

const std::string kShared = MIEN_SHARED_DIR "/data/textgrid/";

AlignmentTier tier(std::vector<std::tuple<double, double, std::string>> intervals) {
    AlignmentTier t;
    t.name = "words";
    for (auto& [start, end, text] : intervals)
        t.intervals.push_back({Seconds(start), Seconds(end), text, {}});
    return t;
}

struct Matched {
    SourceFilePtr script;
    std::vector<SpeechToken> tokens;
    AlignmentMatch match;
};

Matched match(const std::string& text, const AlignmentTier& words, double end = 5.0) {
    Matched m;
    m.script = make_source("take.mien", text);
    m.tokens = split_speech_text(text);
    AlignmentSource source;
    source.script = m.script;
    source.end = Seconds(end);
    m.match = time_by_alignment(m.tokens, aligned_words(words), source);
    return m;
}

std::string errors(const AlignmentMatch& match) {
    return format_diagnostics(match.diagnostics, {false, false});
}

TEST(RecordedSpeech, MatchKeysIgnoreCaseAndPunctuation) {
    EXPECT_EQ(word_match_key("Don't!"), "dont");
    EXPECT_EQ(word_match_key("don\xE2\x80\x99t"), "dont");  // a typographic apostrophe
    EXPECT_EQ(word_match_key("\xC3\x89T\xC3\x89"), "\xC3\xA9t\xC3\xA9");  // ÉTÉ -> été
    EXPECT_EQ(word_match_key("\xD0\x9C\xD0\x98\xD0\xA0"), "\xD0\xBC\xD0\xB8\xD1\x80");  // МИР
    EXPECT_EQ(word_match_key("3rd"), "3rd");
    EXPECT_EQ(word_match_key("--"), "");
}

TEST(RecordedSpeech, SilencesAreLeftOutAndUtterancesShared) {
    const std::vector<AlignedWord> words = aligned_words(tier({{0, 0.2, ""},
                                                               {0.2, 0.5, "hello"},
                                                               {0.5, 0.6, "sp"},
                                                               {0.6, 0.7, "<sil>"},
                                                               {0.7, 1.6, "wonderful day"},
                                                               {1.6, 2.0, "sil"}}));
    ASSERT_EQ(words.size(), 3u);
    EXPECT_EQ(words[0].text, "hello");
    EXPECT_DOUBLE_EQ(words[0].start.count(), 0.2);
    // "wonderful" has three syllables, "day" one: three quarters and a quarter of the interval.
    EXPECT_EQ(words[1].text, "wonderful");
    EXPECT_NEAR(words[1].end.count(), 0.7 + 0.9 * 0.75, 1e-12);
    EXPECT_NEAR(words[2].start.count(), words[1].end.count(), 1e-12);
    EXPECT_DOUBLE_EQ(words[2].end.count(), 1.6);
}

TEST(RecordedSpeech, WordsTakeTheirAlignedTimesAndPausesTheGaps) {
    const Matched m = match("Hello, world. Goodbye!",
                            tier({{0, 0.1, ""},
                                  {0.1, 0.5, "HELLO"},
                                  {0.5, 0.7, ""},
                                  {0.7, 1.1, "world"},
                                  {1.1, 1.6, "sil"},
                                  {1.6, 2.2, "goodbye"},
                                  {2.2, 2.5, ""}}),
                            2.5);
    ASSERT_TRUE(m.match.ok()) << errors(m.match);
    const Timeline& t = m.match.timeline;
    ASSERT_EQ(t.words.size(), 3u);
    EXPECT_EQ(t.words[0].text, "Hello");
    EXPECT_DOUBLE_EQ(t.words[0].start.count(), 0.1);
    EXPECT_DOUBLE_EQ(t.words[1].end.count(), 1.1);
    EXPECT_EQ(t.words[2].source.begin, 14u);  // "Goodbye" in the script
    ASSERT_EQ(t.pauses.size(), 3u);
    EXPECT_EQ(t.pauses[0].kind, PauseKind::comma);
    EXPECT_DOUBLE_EQ(t.pauses[0].start.count(), 0.5);
    EXPECT_DOUBLE_EQ(t.pauses[0].end.count(), 0.7);
    EXPECT_EQ(t.pauses[1].kind, PauseKind::sentence);
    EXPECT_DOUBLE_EQ(t.pauses[1].end.count(), 1.6);
    EXPECT_DOUBLE_EQ(t.pauses[2].end.count(), 2.5);  // to the end of the recording
    EXPECT_DOUBLE_EQ(t.end.count(), 2.5);
    EXPECT_EQ(check_timeline(t), "");
}

TEST(RecordedSpeech, SplitAndJoinedWordsUnknownWordsAndFillersMatch) {
    const Matched m = match("Well-known words, uh... from New York today: qwzx.",
                            tier({{0.0, 0.3, "well"},
                                  {0.3, 0.6, "known"},
                                  {0.6, 0.9, "words"},
                                  {0.9, 1.0, "um"},  // not in the script: skipped
                                  {1.0, 1.2, "uh"},  // in the script: matched
                                  {1.2, 1.4, "from"},
                                  {1.4, 2.0, "newyork"},
                                  {2.0, 2.4, "today"},
                                  {2.4, 2.8, "<unk>"}}));
    ASSERT_TRUE(m.match.ok()) << errors(m.match);
    const Timeline& t = m.match.timeline;
    ASSERT_EQ(t.words.size(), 8u);
    EXPECT_EQ(t.words[0].text, "Well-known");
    EXPECT_DOUBLE_EQ(t.words[0].end.count(), 0.6);
    EXPECT_DOUBLE_EQ(t.words[2].start.count(), 1.0);  // "uh"
    EXPECT_DOUBLE_EQ(t.words[4].start.count(), 1.4);  // "New" and "York" share "newyork"
    EXPECT_DOUBLE_EQ(t.words[4].end.count(), 1.7);
    EXPECT_DOUBLE_EQ(t.words[5].end.count(), 2.0);
    EXPECT_DOUBLE_EQ(t.words[7].start.count(), 2.4);  // qwzx: whatever <unk> was
    EXPECT_EQ(check_timeline(t), "");
}

TEST(RecordedSpeech, MismatchIsLocatedAtTheScriptsWord) {
    const Matched m = match("The quick brown fox\njumps over the dog.", tier({{0.0, 0.2, "the"},
                                                                              {0.2, 0.5, "quick"},
                                                                              {0.5, 0.8, "brown"},
                                                                              {0.8, 1.1, "fox"},
                                                                              {1.1, 1.5, "jumped"},
                                                                              {1.5, 1.8, "over"},
                                                                              {1.8, 1.9, "the"},
                                                                              {1.9, 2.3, "lazy"},
                                                                              {2.3, 2.6, "dog"}}));
    ASSERT_FALSE(m.match.ok());
    // Two mismatches, each reported once: the matcher picks up again after each.
    EXPECT_EQ(errors(m.match),
              "take.mien:2:1: error: script says 'jumps', the alignment has 'jumped' at 1.10 s\n"
              "  hint: the script's words must be those of the alignment, in order; correct the "
              "script, or align the recording again with the script's text\n"
              "take.mien:2:16: error: script says 'dog', the alignment has 'lazy' at 1.90 s\n"
              "  hint: the script's words must be those of the alignment, in order; correct the "
              "script, or align the recording again with the script's text\n");
}

TEST(RecordedSpeech, WordsLeftOverOnEitherSideAreErrors) {
    const Matched shorter = match("one two three", tier({{0, 0.3, "one"}, {0.3, 0.6, "two"}}));
    EXPECT_EQ(errors(shorter.match),
              "take.mien:1:9: error: script says 'three', the alignment has no more words (its "
              "last, 'two', ends at 0.60 s)\n"
              "  hint: the script's words must be those of the alignment, in order; correct the "
              "script, or align the recording again with the script's text\n");
    const Matched longer = match("one", tier({{0, 0.3, "one"}, {0.3, 0.6, "two"}}));
    ASSERT_FALSE(longer.match.ok());
    EXPECT_EQ(longer.match.diagnostics[0].message,
              "the alignment has 1 more word after the script's last ('two' from 0.30 s)");
}

TEST(RecordedSpeech, SynthesisedPhonemesAreFittedIntoTheRecordedWords) {
    SpeechTiming spoken;
    spoken.timeline.words = {{"hi", Seconds(0.1), Seconds(0.3), {}},
                             {"bob", Seconds(0.5), Seconds(0.9), {}}};
    spoken.timeline.end = Seconds(1.0);
    spoken.phonemes = {
        {Seconds(0.1), Seconds(0.2), "h", {}}, {Seconds(0.2), Seconds(0.3), "a", {}},
        {Seconds(0.3), Seconds(0.5), "", {}},  {Seconds(0.5), Seconds(0.6), "b", {}},
        {Seconds(0.6), Seconds(0.8), "o", {}}, {Seconds(0.8), Seconds(0.9), "b", {}}};
    Timeline recorded;
    recorded.words = {{"hi", Seconds(1.0), Seconds(1.4), {}},
                      {"bob", Seconds(2.0), Seconds(2.2), {}}};
    recorded.end = Seconds(3.0);
    const std::vector<PhonemeSegment> fitted = fit_phonemes(spoken, recorded);
    ASSERT_EQ(fitted.size(), 6u);
    EXPECT_NEAR(fitted[0].start.count(), 1.0, 1e-12);  // "hi" doubled in length
    EXPECT_NEAR(fitted[0].end.count(), 1.2, 1e-12);
    EXPECT_NEAR(fitted[2].start.count(), 1.4, 1e-12);  // the pause fills the gap
    EXPECT_NEAR(fitted[2].end.count(), 2.0, 1e-12);
    EXPECT_NEAR(fitted[3].end.count(), 2.05, 1e-12);  // "bob" halved
    EXPECT_NEAR(fitted[5].end.count(), 2.2, 1e-12);
    EXPECT_EQ(fitted[5].label, "b");
}

// The shared TextGrids (Montreal Forced Aligner's test files) time the words they hold.
TEST(RecordedSpeech, SharedTextGridsTimeTheirWords) {
    if (!std::filesystem::exists(kShared))
        GTEST_SKIP() << "../shared/data/textgrid absent";
    const TextGridRead michael = read_text_grid(kShared + "mfa_tests_mfa_michael.TextGrid");
    ASSERT_TRUE(michael.ok());
    const Matched a = match("Montreal Forced Aligner.", *michael.grid.word_tier());
    ASSERT_TRUE(a.match.ok()) << errors(a.match);
    EXPECT_DOUBLE_EQ(a.match.timeline.words[1].start.count(), 0.55);
    EXPECT_DOUBLE_EQ(a.match.timeline.words[2].end.count(), 1.358685);

    // The short format, one interval for the whole utterance: its words share it.
    const TextGridRead utterance = read_text_grid(kShared + "mfa_tests_61-70968-0000.TextGrid");
    ASSERT_TRUE(utterance.ok());
    const Matched b = match(
        "He began a confused complaint against the wizard, who had vanished behind the curtain "
        "on the left.",
        *utterance.grid.word_tier());
    ASSERT_TRUE(b.match.ok()) << errors(b.match);
    ASSERT_EQ(b.match.timeline.words.size(), 17u);
    EXPECT_DOUBLE_EQ(b.match.timeline.words.back().end.count(), 4.905);
    EXPECT_EQ(check_timeline(b.match.timeline), "");
}

// Montreal Forced Aligner writes "<unk>" for a word its dictionary lacks, and "spn" (spoken
// noise) or a bracketed label for a sound that is no word of the text: they are neither words the
// script must contain, nor unmatched (issue 14).
TEST(RecordedSpeech, AnAlignersNoiseLabelsAreNotWords) {
    const std::vector<AlignedWord> words = aligned_words(tier({{0.0, 0.4, "hello"},
                                                               {0.4, 0.6, "spn"},
                                                               {0.6, 0.9, "[laughter]"},
                                                               {0.9, 1.0, "<noise>"},
                                                               {1.0, 1.1, "{LG}"},
                                                               {1.1, 1.5, "<unk>"},
                                                               {1.5, 1.9, "there"}}));
    ASSERT_EQ(words.size(), 3u);
    EXPECT_EQ(words[1].text, "<unk>");
    const Matched m = match("Hello, Zorblat there.", tier({{0.0, 0.4, "hello"},
                                                           {0.4, 0.6, "spn"},
                                                           {0.6, 0.9, "[bracketed]"},
                                                           {1.1, 1.5, "<unk>"},
                                                           {1.5, 1.9, "there"}}));
    ASSERT_TRUE(m.match.ok()) << errors(m.match);
    EXPECT_DOUBLE_EQ(m.match.timeline.words[1].start.count(), 1.1);  // Zorblat is the <unk>
    EXPECT_DOUBLE_EQ(m.match.timeline.words[2].end.count(), 1.9);
}

// A number in digits on one side matches the words that say it on the other.
TEST(RecordedSpeech, NumbersMatchTheirSpokenWords) {
    // The script says the words, the aligner wrote the digits: the words share its time.
    const Matched words =
        match("In nineteen seventy one we left.",
              tier({{0.0, 0.2, "in"}, {0.2, 1.4, "1971"}, {1.4, 1.6, "we"}, {1.6, 2.0, "left"}}));
    ASSERT_TRUE(words.match.ok()) << errors(words.match);
    const Timeline& w = words.match.timeline;
    ASSERT_EQ(w.words.size(), 6u);
    EXPECT_DOUBLE_EQ(w.words[1].start.count(), 0.2);  // "nineteen"
    EXPECT_DOUBLE_EQ(w.words[3].end.count(), 1.4);    // "one"
    EXPECT_LT(w.words[1].end.count(), w.words[2].start.count() + 1e-12);
    EXPECT_DOUBLE_EQ(w.words[4].start.count(), 1.4);
    EXPECT_EQ(check_timeline(w), "");

    // The script writes digits, the aligner the words (a cardinal, six of them).
    const Matched digits = match("Chapter 1971 ends.", tier({{0.0, 0.4, "chapter"},
                                                             {0.4, 0.6, "one"},
                                                             {0.6, 0.8, "thousand"},
                                                             {0.8, 1.0, "nine"},
                                                             {1.0, 1.2, "hundred"},
                                                             {1.2, 1.5, "seventy"},
                                                             {1.5, 1.6, "one"},
                                                             {1.6, 2.0, "ends"}}));
    ASSERT_TRUE(digits.match.ok()) << errors(digits.match);
    ASSERT_EQ(digits.match.timeline.words.size(), 3u);
    EXPECT_DOUBLE_EQ(digits.match.timeline.words[1].start.count(), 0.4);
    EXPECT_DOUBLE_EQ(digits.match.timeline.words[1].end.count(), 1.6);

    // One word for one: "2" and "two".
    const Matched one =
        match("Take 2 steps.", tier({{0.0, 0.3, "take"}, {0.3, 0.5, "two"}, {0.5, 0.9, "steps"}}));
    ASSERT_TRUE(one.match.ok()) << errors(one.match);

    // A different number is still a mismatch, located at the script's word.
    const Matched wrong = match("In 1972 we left.", tier({{0.0, 0.2, "in"},
                                                          {0.2, 0.6, "nineteen"},
                                                          {0.6, 1.0, "seventy"},
                                                          {1.0, 1.4, "one"},
                                                          {1.4, 1.6, "we"},
                                                          {1.6, 2.0, "left"}}));
    EXPECT_FALSE(wrong.match.ok());
    EXPECT_NE(errors(wrong.match).find("take.mien:1:4"), std::string::npos) << errors(wrong.match);
}

}  // namespace
}  // namespace mien
