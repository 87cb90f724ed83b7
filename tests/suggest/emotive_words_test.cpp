#include "suggest/emotive_words.h"

#include <gtest/gtest.h>

#include <set>

#include "suggest_fixture.h"

namespace mien {
namespace {

EmotiveWordsLoad parse(std::string_view text) {
    return parse_emotive_words(make_source("test.words", std::string(text)),
                               test::shipped_lexicon());
}

TEST(EmotiveWords, TheShippedListParsesCleanlyAndCoversTheEmotions) {
    const EmotiveWordsLoad load = load_emotive_words(
        std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/emotive.words", test::shipped_lexicon());
    EXPECT_TRUE(load.diagnostics.empty()) << format_diagnostics(load.diagnostics);
    EXPECT_GE(load.words.words.size(), 500u);
    std::set<std::string> entries;
    for (const auto& [word, found] : load.words.words)
        entries.insert(found.entry->name);
    for (const char* entry :
         {"small_joy", "happy", "strong_joy", "small_sadness", "sad", "strong_sadness",
          "small_anger", "anger", "strong_anger", "fear", "panic", "disgust", "surprise",
          "contempt", "embarrassment", "boredom", "confusion", "pain"})
        EXPECT_TRUE(entries.contains(entry)) << entry;
    // Intensity: the same emotion at three strengths.
    EXPECT_EQ(load.words.find("glad")->entry->name, "small_joy");
    EXPECT_EQ(load.words.find("happy")->entry->name, "happy");
    EXPECT_EQ(load.words.find("ecstatic")->entry->name, "strong_joy");
}

TEST(EmotiveWords, LinesAreRead) {
    const EmotiveWordsLoad load =
        parse("# comment\nhappy cheerful jolly\nsad gloomy\nhappy merry\n");
    ASSERT_TRUE(load.ok()) << format_diagnostics(load.diagnostics);
    EXPECT_EQ(load.words.words.size(), 4u);
    EXPECT_EQ(load.words.find("merry")->entry->name, "happy");
    EXPECT_EQ(load.words.find("gloomy")->entry->name, "sad");
    EXPECT_EQ(load.words.find("nope"), nullptr);
}

TEST(EmotiveWords, BadLinesAreLocatedWithAHint) {
    const EmotiveWordsLoad load =
        parse("hapy cheerful\nsad Gloomy blue\nhappy merry\nsad merry\nfear\n");
    ASSERT_EQ(load.diagnostics.size(), 4u) << format_diagnostics(load.diagnostics);
    EXPECT_EQ(format_diagnostic(load.diagnostics[0], {false, false}),
              "test.words:1:1: error: no dictionary entry 'hapy'\n"
              "  hint: did you mean 'happy'?\n");
    EXPECT_EQ(format_diagnostic(load.diagnostics[1], {false, false}),
              "test.words:2:5: error: 'Gloomy' is not a word: upper case\n"
              "  hint: words are written in lower case, with letters, apostrophes and hyphens "
              "only\n");
    EXPECT_EQ(format_diagnostic(load.diagnostics[2], {false, false}),
              "test.words:4:5: error: 'merry' is listed twice\n"
              "  hint: a word suggests one entry; keep the line that fits it best\n"
              "test.words:3:7: note: first listed here, for 'happy'\n");
    EXPECT_EQ(format_diagnostic(load.diagnostics[3], {false, false}),
              "test.words:5:1: error: 'fear' has no words after it\n"
              "  hint: a line is: ENTRY WORD WORD ...\n");
    EXPECT_EQ(load.words.find("merry")->entry->name, "happy");  // the first stays
    EXPECT_NE(load.words.find("blue"), nullptr);                // the good words of a line too
}

}  // namespace
}  // namespace mien
