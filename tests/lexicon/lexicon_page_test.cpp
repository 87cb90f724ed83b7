#include "lexicon/lexicon_page.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace mien {
namespace {

Lexicon two_entries() {
    Lexicon lexicon;
    LexiconEntry smile;
    smile.name = "smile";
    smile.aliases = {"grin", "beam"};
    smile.symbols = {":-)", "a|b"};
    smile.meaning = "joy | warmth";
    smile.tags = {"positive"};
    for (const int au : {6, 12}) {
        AuActivation a;
        a.au = au;
        smile.aus.push_back(a);
    }
    LexiconEntry rest;
    rest.name = "neutral";
    EXPECT_TRUE(lexicon.add(smile));
    EXPECT_TRUE(lexicon.add(rest));
    return lexicon;
}

TEST(LexiconPage, OneRowPerEntrySortedByNameWithCellsEscaped) {
    std::ostringstream out;
    write_lexicon_page(two_entries(), "/nonexistent/lexicon", out);
    const std::string page = out.str();
    EXPECT_EQ(page.rfind("# The expression dictionary\n", 0), 0u);
    const std::size_t neutral = page.find("| `neutral` |");
    const std::size_t smile = page.find("| `smile`<br>grin, beam |");
    ASSERT_NE(neutral, std::string::npos) << page;
    ASSERT_NE(smile, std::string::npos) << page;
    EXPECT_LT(neutral, smile);
    // '|' inside a cell would end it: escaped, also inside a code span.
    EXPECT_NE(page.find("`:-)` `a\\|b`"), std::string::npos) << page;
    EXPECT_NE(page.find("joy \\| warmth<br>*positive*"), std::string::npos) << page;
    EXPECT_NE(page.find("- (the face at rest)"), std::string::npos);
    EXPECT_NE(page.find("<br>12 "), std::string::npos) << page;
    // No picture rendered yet: the link to render it, relative to the docs/ folder.
    EXPECT_NE(page.find("`images/lexicon/smile.png` (not rendered yet)"), std::string::npos)
        << page;
    EXPECT_NE(page.find("\n2 entries.\n"), std::string::npos);
}

TEST(LexiconPage, PicturesLiveInTheDocsFolderBesideTheDictionary) {
    LexiconEntry e;
    e.name = "smile";
    EXPECT_EQ(entry_picture_path(e, "/a/lexicon").generic_string(),
              "/a/docs/images/lexicon/smile.png");
    EXPECT_EQ(three_quarter_picture_path("/a/docs/images/lexicon/smile.png").generic_string(),
              "/a/docs/images/lexicon/smile-3q.png");
    EXPECT_EQ(entry_facs_code(e), "-");
    EXPECT_EQ(join_words({"a", "b", "c"}, ", "), "a, b, c");
}

}  // namespace
}  // namespace mien
