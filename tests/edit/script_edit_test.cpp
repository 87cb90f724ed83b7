#include "edit/script_edit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "lexicon/lexicon.h"
#include "schedule/script_performance.h"

namespace mien {
namespace {

// Edits on scripts timed by the rate model (no voice needed): each test gives the exact text an
// edit must make, so that every byte it must keep is checked.
class ScriptEdit : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        lexicon = new LexiconLoad(load_lexicon_directory(MIEN_SOURCE_DIR "/lexicon"));
    }
    static void TearDownTestSuite() { delete lexicon; }

    std::unique_ptr<ScriptEditor> editor(const std::string& text) {
        const SourceFilePtr file = make_source("edited.mien", text);
        const ScriptParse parse = parse_script(file);
        const CheckedScript checked = check_script(parse.script, lexicon->lexicon);
        Timeline timeline = script_timeline(checked, {});
        auto made = std::make_unique<ScriptEditor>(file, lexicon->lexicon, CheckOptions{},
                                                   std::move(timeline));
        EXPECT_TRUE(made->ok()) << made->problem();
        return made;
    }
    // Where the emblem written as `written` (its first occurrence) is in the editor's list.
    static std::size_t emblem(const ScriptEditor& e, const std::string& written) {
        const auto at = e.emblem_at(std::string(e.text()).find(written));
        EXPECT_TRUE(at) << written;
        return at.value_or(0);
    }
    static Seconds word_start(const ScriptEditor& e, std::size_t word) {
        return e.words()[word].start - ScheduleOptions{}.anticipation;
    }
    static LexiconLoad* lexicon;
};
LexiconLoad* ScriptEdit::lexicon = nullptr;

TEST_F(ScriptEdit, IntensityChangesOnlyTheEmblemsModifier) {
    auto e = editor("# a comment {smile}\n{smile}  Hello,   there.  # keep {me}\n");
    const EditOutcome out = e->set_intensity(emblem(*e, "{smile}  "), 60.0);
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.text, "# a comment {smile}\n{smile 60%}  Hello,   there.  # keep {me}\n");
}

TEST_F(ScriptEdit, IntensityReplacesALetterAndKeepsTheBlanksInsideTheBraces) {
    auto e = editor("{ smile C  ~800ms } Hello there.\n");
    EXPECT_EQ(e->set_intensity(0, 45.4).text, "{ smile 45%  ~800ms } Hello there.\n");
    EXPECT_EQ(e->set_intensity(0, 100.0).text, "{ smile  ~800ms } Hello there.\n");
}

TEST_F(ScriptEdit, MovingAPointToAWordCutsItWithOneBlank) {
    auto e = editor("{nod} Hello there, my friend.\n");
    const EditOutcome out = e->move(0, word_start(*e, 3) + Seconds(0.01), Snap::to_words);
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.text, "Hello there, my {nod} friend.\n");
    EXPECT_NEAR(out.start.count(), word_start(*e, 3).count(), 1e-9);
}

TEST_F(ScriptEdit, MovingFreelyWritesTheOffsetFromTheNearestWord) {
    auto e = editor("{nod -100ms} Hello there, my friend.\n");
    const EditOutcome out = e->move(0, word_start(*e, 2) + Seconds(0.05), Snap::free);
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.text, "Hello there, {nod +50ms} my friend.\n");
    EXPECT_NEAR(out.start.count(), (word_start(*e, 2) + Seconds(0.05)).count(), 1e-6);
    // Snapped back to its own word: the offset goes.
    auto again = editor(out.text);
    EXPECT_EQ(again->move(0, word_start(*again, 2), Snap::to_words).text,
              "Hello there, {nod} my friend.\n");
}

TEST_F(ScriptEdit, ASpansCloseTagMovesWithItsLastWord) {
    auto e = editor("{smile 40%} One two {/smile +300ms} three four five.\n");
    const EditOutcome out = e->move(0, word_start(*e, 2), Snap::to_words);
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.text, "One two {smile 40%} three four {/smile +300ms} five.\n");
}

TEST_F(ScriptEdit, ASpanStaysInItsParagraph) {
    auto e = editor("{smile} One two {/smile}\n\nThree four.\n");
    // Moved to the second paragraph's last word, it keeps to that paragraph's end.
    const EditOutcome out = e->move(0, word_start(*e, 3), Snap::to_words);
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.text, "One two\n\nThree {smile} four. {/smile}\n");
    // Its end cannot be dragged past its paragraph either: the nearest end there is taken.
    auto e2 = editor("{smile} One two {/smile}\n\nThree four.\n");
    EXPECT_EQ(e2->set_end(0, e2->words()[3].end, Snap::to_words).text,
              "{smile} One two {/smile}\n\nThree four.\n");
}

TEST_F(ScriptEdit, EdgesOfAPointSetItsDurationAndOffset) {
    auto e = editor("Hello {surprise} there, my friend.\n");
    const EditableEmblem before = e->emblems()[0];
    const EditOutcome end = e->set_end(0, before.end + Seconds(0.25), Snap::free);
    ASSERT_TRUE(end.ok()) << end.error;
    const long long length = std::llround((before.end - before.start).count() * 1000) + 250;
    EXPECT_EQ(end.text, "Hello {surprise ~" + std::to_string(length) + "ms} there, my friend.\n");
    EXPECT_NEAR(end.end.count(), (before.end + Seconds(0.25)).count(), 1e-3);
    // The start earlier by 200 ms, its end where it was.
    const EditOutcome start = e->set_start(0, before.start - Seconds(0.2), Snap::free);
    ASSERT_TRUE(start.ok()) << start.error;
    EXPECT_NEAR(start.start.count(), (before.start - Seconds(0.2)).count(), 1e-3);
    EXPECT_NEAR(start.end.count(), before.end.count(), 2e-3);
}

TEST_F(ScriptEdit, TheEndOfASpanIsItsCloseTag) {
    auto e = editor("{smile} One two {/smile} three four.\n");
    const EditOutcome snapped = e->set_end(0, e->words()[3].end - Seconds(0.01), Snap::to_words);
    EXPECT_EQ(snapped.text, "{smile} One two three four. {/smile}\n");
    const EditOutcome free = e->set_end(0, e->words()[1].end + Seconds(0.05), Snap::free);
    EXPECT_EQ(free.text, "{smile} One two {/smile +50ms} three four.\n");
}

TEST_F(ScriptEdit, SplitsASpanBeforeAWord) {
    auto e = editor("{smile 60% -200ms} a b c d {/smile +300ms} e.\n");
    const EditOutcome out = e->split(0, word_start(*e, 2));
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.text, "{smile 60% -200ms} a b {/smile} {smile 60%} c d {/smile +300ms} e.\n");
    EXPECT_FALSE(editor("{nod} a b.\n")->split(0, Seconds(0.5)).ok());
}

TEST_F(ScriptEdit, RemovesAnEmblemAndAnyLineItLeavesEmpty) {
    EXPECT_EQ(editor("{smile}\nHello # c\nthere.\n")->remove(0).text, "Hello # c\nthere.\n");
    EXPECT_EQ(editor("Hello\r\n  {nod}  \r\nthere.\r\n")->remove(0).text, "Hello\r\nthere.\r\n");
    EXPECT_EQ(editor("Goodbye {nod} now.\n")->remove(0).text, "Goodbye now.\n");
    EXPECT_EQ(editor("Goodbye. {nod}\n")->remove(0).text, "Goodbye.\n");
    EXPECT_EQ(editor("Hi{nod} there.\n")->remove(0).text, "Hi there.\n");
    EXPECT_EQ(editor("{smile} a b {/smile} c.\n")->remove(0).text, "a b c.\n");
    // A span that encloses nothing: the blank between its tags goes once.
    EXPECT_EQ(editor("Hi {smile} {/smile} there.\n")->remove(0).text, "Hi there.\n");
}

TEST_F(ScriptEdit, InsertsADictionaryEntryOrAFacsCode) {
    auto e = editor("Hello there, my friend.\n");
    EXPECT_EQ(e->insert("nod", word_start(*e, 1), Snap::to_words).text,
              "Hello {nod} there, my friend.\n");
    EXPECT_EQ(e->insert("1+2+5B", word_start(*e, 3) - Seconds(0.03), Snap::free).text,
              "Hello there, my {1+2+5B -30ms} friend.\n");
    const EditOutcome unknown = e->insert("smiel", Seconds(0), Snap::to_words);
    EXPECT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error.find("unknown expression 'smiel'"), std::string::npos) << unknown.error;
    EXPECT_EQ(unknown.text, "Hello there, my friend.\n");
    EXPECT_FALSE(e->insert("smile} {frown", Seconds(0), Snap::to_words).ok());
}

TEST_F(ScriptEdit, DuplicatesAtAnotherWord) {
    auto e = editor("{smile 70%} a b {/smile} c d e.\n");
    EXPECT_EQ(e->duplicate(0, word_start(*e, 3), Snap::to_words).text,
              "{smile 70%} a b {/smile} c {smile 70%} d e. {/smile}\n");
}

TEST_F(ScriptEdit, ABareSymbolGainsBracesOnlyWhenItGainsAModifier) {
    auto e = editor("Come in. :-) The kettle is on.\n");
    ASSERT_EQ(e->emblems().size(), 1u);
    EXPECT_EQ(e->move(0, word_start(*e, 5), Snap::to_words).text,
              "Come in. The kettle is :-) on.\n");
    EXPECT_EQ(e->set_intensity(0, 50).text, "Come in. {:-) 50%} The kettle is on.\n");
}

TEST_F(ScriptEdit, AScriptWithErrorsIsNotEdited) {
    const SourceFilePtr file = make_source("bad.mien", "{smiel} Hello.\n");
    ScriptEditor e(file, lexicon->lexicon, {}, Timeline{});
    EXPECT_FALSE(e.ok());
    EXPECT_FALSE(e.insert("nod", Seconds(0), Snap::to_words).ok());
}

}  // namespace
}  // namespace mien
