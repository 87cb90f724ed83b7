#include "edit/suggested_blocks.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "blend/blend_rules.h"
#include "lexicon/lexicon.h"
#include "schedule/script_performance.h"
#include "suggest/apply_suggestions.h"
#include "suggest/suggestion_files.h"

namespace mien {
namespace {

// Suggestions as ghost blocks, on scripts timed by the rate model (no voice needed).
class SuggestedBlocksTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        lexicon = new LexiconLoad(load_lexicon_directory(MIEN_SOURCE_DIR "/lexicon"));
        files = new SuggestionFiles(
            load_suggestion_files(MIEN_SOURCE_DIR "/lexicon", lexicon->lexicon));
        blend = new BlendRulesLoad(load_blend_rules(MIEN_SOURCE_DIR "/lexicon/rules/blend.rules"));
    }
    static void TearDownTestSuite() {
        delete blend;
        delete files;
        delete lexicon;
    }

    struct Edited {
        std::unique_ptr<ScriptParse> parse;
        CheckedScript checked;
        std::unique_ptr<ScriptEditor> editor;
    };
    static Edited edited(const std::string& text) {
        Edited e;
        const SourceFilePtr file = make_source("suggested.mien", text);
        e.parse = std::make_unique<ScriptParse>(parse_script(file));
        e.checked = check_script(e.parse->script, lexicon->lexicon);
        e.editor = std::make_unique<ScriptEditor>(file, lexicon->lexicon, CheckOptions{},
                                                  script_timeline(e.checked, {}));
        EXPECT_TRUE(e.editor->ok()) << e.editor->problem();
        return e;
    }
    static SuggestionResult suggested(const ScriptEditor& editor) {
        return suggest_emblems(editor.checked(), lexicon->lexicon, files->rules, files->words,
                               blend->rules);
    }

    static LexiconLoad* lexicon;
    static SuggestionFiles* files;
    static BlendRulesLoad* blend;
};
LexiconLoad* SuggestedBlocksTest::lexicon = nullptr;
SuggestionFiles* SuggestedBlocksTest::files = nullptr;
BlendRulesLoad* SuggestedBlocksTest::blend = nullptr;

const std::string kPlain =
    "@idle off\n"
    "Are you really there? I am so glad to see you! No, I never said that.\n";

TEST_F(SuggestedBlocksTest, TheRulesFilesReadClean) {
    EXPECT_TRUE(files->ok());
}

// Each ghost is what accepting it makes: the text `mien suggest --apply` writes for it alone, and
// a block on its entry's track at the times the accepted script performs it.
TEST_F(SuggestedBlocksTest, AGhostStandsWhereItsAcceptedBlockPlays) {
    const Edited e = edited(kPlain);
    const SuggestionResult result = suggested(*e.editor);
    ASSERT_GE(result.suggestions.size(), 3u);  // question, emotive word, negations
    const SuggestedBlocks ghosts = suggested_blocks(*e.editor, result);
    EXPECT_EQ(ghosts.refused, 0);
    ASSERT_EQ(ghosts.blocks.size(), result.suggestions.size());
    for (const SuggestedBlock& ghost : ghosts.blocks) {
        SCOPED_TRACE(ghost.suggestion.emblem);
        ASSERT_TRUE(ghost.accepted.ok()) << ghost.accepted.error;
        const Suggestion one[] = {ghost.suggestion};
        EXPECT_EQ(ghost.accepted.text, apply_suggestions(kPlain, one));
        EXPECT_EQ(ghost.region, ghost.suggestion.entry->effective_region());

        // The accepted text performed from scratch: its new instance, found by where its emblem
        // begins, plays over the ghost's times.
        const Edited after = edited(ghost.accepted.text);
        const PerformanceBuild built = perform_script(after.checked);
        ASSERT_TRUE(built.ok());
        const ExpressionInstance* instance = nullptr;
        for (const ExpressionInstance& i : built.performance->instances())
            if (i.source.begin == ghost.accepted.emblem)
                instance = &i;
        ASSERT_NE(instance, nullptr);
        EXPECT_EQ(instance->name, ghost.suggestion.entry->name);
        EXPECT_NEAR(instance->envelope.start.count(), ghost.accepted.start.count(), 1e-6);
        EXPECT_NEAR(instance->envelope.end.count(), ghost.accepted.end.count(), 1e-6);
        EXPECT_EQ(instance->region, ghost.region);
    }
}

TEST_F(SuggestedBlocksTest, AcceptingAllIsOneEditThatWritesWhatApplyWrites) {
    const Edited e = edited(kPlain);
    const SuggestionResult result = suggested(*e.editor);
    const EditOutcome all = accept_suggestions(*e.editor, result.suggestions);
    ASSERT_TRUE(all.ok()) << all.error;
    EXPECT_EQ(all.text, apply_suggestions(kPlain, result.suggestions));
    // Accepted, they are not suggested again.
    const Edited after = edited(all.text);
    EXPECT_TRUE(suggested(*after.editor).suggestions.empty());
}

// Two suggestions at one word (an entry and a head movement) go in their order, as --apply
// writes them.
TEST_F(SuggestedBlocksTest, PointsAtOneOffsetKeepTheirOrder) {
    const Edited e = edited("@idle off\nHello there, my friend.\n");
    const PointInsertion two[] = {{10, "{smile}"}, {10, "{nod}"}};
    const EditOutcome out = e.editor->insert_points(two);
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.text, "@idle off\n{smile} {nod} Hello there, my friend.\n");
    EXPECT_EQ(out.emblem, 10u);
    const PointInsertion past[] = {{500, "{smile}"}};
    EXPECT_FALSE(e.editor->insert_points(past).ok());
    const PointInsertion unknown[] = {{10, "{no_such_entry}"}};
    EXPECT_FALSE(e.editor->insert_points(unknown).ok());
}

}  // namespace
}  // namespace mien
