#include "suggest/strip_emblems.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "script/parse_script.h"
#include "support/file_text.h"

namespace mien {
namespace {

std::string strip(std::string_view text) {
    const ScriptParse parse = parse_script(make_source("t.mien", std::string(text)));
    return strip_emblems(parse.script);
}

TEST(StripEmblems, TakesOutExpressionsAndTidiesTheBlanks) {
    EXPECT_EQ(strip("{smile} Hello {nod} there. {/smile}\n"), "Hello there.\n");
    EXPECT_EQ(strip("Hi{nod}there"), "Hi there");
    EXPECT_EQ(strip("Hi {4C 60%} you {/4C} {pause 1s} now."), "Hi you {pause 1s} now.");
    EXPECT_EQ(strip("# note {smile}\n@voice en\nok :-) fine"),
              "# note {smile}\n@voice en\nok :-) fine");
    EXPECT_EQ(strip("Escaped \\{smile\\} stays."), "Escaped \\{smile\\} stays.");
}

TEST(StripEmblems, ALineOfEmblemsOnlyGoesWithoutSplittingAParagraph) {
    EXPECT_EQ(strip("One\n{smile} {nod}\nTwo\r\n  {/smile}\r\nThree"), "One\nTwo\r\nThree");
    const ScriptParse parse = parse_script(make_source("t.mien", strip("One\n{smile}\nTwo")));
    EXPECT_TRUE(parse.script.paragraph_breaks.empty());
}

// The evaluation compares word indices of a script and its stripped text: they must be the
// same words, one for one, for every script mien ships.
TEST(StripEmblems, KeepsTheWordsOfEveryShippedScript) {
    int scripts = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(MIEN_SOURCE_DIR) + "/scripts")) {
        if (entry.path().extension() != ".mien")
            continue;
        ++scripts;
        const ScriptParse original =
            parse_script(make_source(entry.path().string(), test::file_text(entry.path())));
        const ScriptParse stripped =
            parse_script(make_source(entry.path().string(), strip_emblems(original.script)));
        ASSERT_TRUE(stripped.diagnostics.empty()) << entry.path();
        ASSERT_EQ(stripped.script.words.size(), original.script.words.size()) << entry.path();
        for (std::size_t w = 0; w < original.script.words.size(); ++w)
            EXPECT_EQ(stripped.script.text(stripped.script.words[w]),
                      original.script.text(original.script.words[w]));
        EXPECT_EQ(stripped.script.paragraph_breaks.size(), original.script.paragraph_breaks.size());
        for (const Emblem& e : stripped.script.emblems)
            EXPECT_EQ(e.kind, EmblemKind::pause) << entry.path();
    }
    EXPECT_GE(scripts, 5);
}

}  // namespace
}  // namespace mien
