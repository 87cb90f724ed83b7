#include "app/script_edits.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace mien {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The ghosts of the loaded script, all made (the player makes them a few a frame).
const SuggestedBlocks* all_ghosts(PlayerState& state, std::string& why) {
    const SuggestedBlocks* ghosts = suggestion_ghosts(state, why);
    while (ghosts && ghosts_pending(state))
        ghosts = suggestion_ghosts(state, why);
    return ghosts;
}

// What the player does every frame, without a window: take a finished load, keep the history.
void next_frames(PlayerState& state) {
    state.session.wait_idle();
    state.session.take_result();
    if (!state.editor_dirty)
        state.editor_text = state.session.script_text();
    follow_loads_in_history(state);
}

// One history for timeline edits, typing and saves by other programs, across the reloads each
// of them makes; saving writes the text of the state in force.
TEST(ScriptEdits, OneHistoryCoversEditsTypingAndTheFileAcrossReloads) {
    const fs::path dir = fs::path(testing::TempDir()) / "script_edits_history";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path script = dir / "a.mien";
    const std::string first = "@idle off\nHello there, my friend. {nod} Fine.\n";
    std::ofstream(script) << first;
    PlayerSession session({script.string(), {}});
    PlayerState state(session);
    next_frames(state);
    ASSERT_TRUE(state.history_started);
    EXPECT_FALSE(state.history.can_undo()) << "the first load is where the history starts";

    // A timeline edit: nod to the first word.
    std::string why;
    const ScriptEditor* editor = timeline_editor(state, why);
    ASSERT_NE(editor, nullptr) << why;
    ASSERT_EQ(editor->emblems().size(), 1u);
    apply_edit(state, editor->move(0, Seconds(0), Snap::to_words), "moved nod");
    const std::string moved = "@idle off\n{nod} Hello there, my friend. Fine.\n";
    EXPECT_EQ(state.editor_text, moved);
    next_frames(state);
    EXPECT_EQ(session.script_text(), moved) << "the edit reloads";

    // Typing in the editor (its debounced reload), then another program's save of the file.
    const std::string typed = "@idle off\n{nod} Hello there, my good friend. Fine.\n";
    state.editor_text = typed;
    session.reload(typed);
    next_frames(state);
    const std::string saved_elsewhere = "@idle off\n{smile} Hello. {/smile}\n";
    std::ofstream(script) << saved_elsewhere;
    state.editor_dirty = false;
    session.check_file();
    next_frames(state);
    EXPECT_EQ(state.editor_text, saved_elsewhere);

    // Undo walks back through all of them, each reloading; redo forward again.
    for (const std::string& expected : {typed, moved, first}) {
        undo_edit(state);
        next_frames(state);
        EXPECT_EQ(session.script_text(), expected);
        EXPECT_EQ(state.editor_text, expected);
    }
    EXPECT_FALSE(state.history.can_undo());
    redo_edit(state);
    next_frames(state);
    EXPECT_EQ(session.script_text(), moved);

    // Nothing reaches the file until it is saved; then the state in force does, atomically.
    EXPECT_EQ(read(script), saved_elsewhere);
    save_script(state);
    EXPECT_EQ(read(script), moved);
    EXPECT_FALSE(state.editor_dirty);
    fs::remove_all(dir);
}

// The AU panel's "Key at playhead": the sliders' pose becomes a FACS code in the text that
// reaches its apex at the playhead, and plays those AUs there.
TEST(ScriptEdits, KeysTheSlidersPoseAtThePlayhead) {
    const fs::path dir = fs::path(testing::TempDir()) / "script_edits_key";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "a.mien") << "@idle off\nHello there, my good friend. How are you?\n";
    PlayerSession session({(dir / "a.mien").string(), {}});
    PlayerState state(session);
    next_frames(state);
    AuFrame pose;
    pose.set(12, Side::both, 0.6f);
    pose.set(6, Side::both, 0.3f);
    state.time = Seconds(1.0);
    EXPECT_EQ(key_pose(state, AuFrame{}), "the face is neutral: move some sliders first");
    const std::string said = key_pose(state, pose);
    EXPECT_NE(said.find("keyed"), std::string::npos) << said;
    next_frames(state);
    ASSERT_NE(session.performance(), nullptr);
    EXPECT_NE(session.script_text().find("{6B+12@60 "), std::string::npos) << session.script_text();
    const auto& instances = session.performance()->performance.instances();
    ASSERT_EQ(instances.size(), 1u);
    EXPECT_NEAR(instances[0].envelope.apex_start.count(), 1.0, 1.0 / 30.0);
    EXPECT_NEAR(session.sample(Seconds(1.1)).get(12, Side::both), 0.6f, 0.02f);
    fs::remove_all(dir);
}

// A script with errors is not edited from the timeline: the editor says why.
TEST(ScriptEdits, TheTimelineDoesNotEditAScriptWithErrors) {
    const fs::path dir = fs::path(testing::TempDir()) / "script_edits_errors";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "a.mien") << "@idle off\n{nod} Hello.\n";
    PlayerSession session({(dir / "a.mien").string(), {}});
    PlayerState state(session);
    next_frames(state);
    state.editor_text = "@idle off\n{nodd} Hello.\n";
    session.reload(state.editor_text);
    next_frames(state);
    std::string why;
    EXPECT_EQ(timeline_editor(state, why), nullptr);
    EXPECT_NE(why.find("errors"), std::string::npos) << why;
    fs::remove_all(dir);
}

// The timeline's ghost blocks: made from the loaded script, a click accepts one (one undo takes it
// back), a right-click hides it, "accept all" writes the rest in one edit.
TEST(ScriptEdits, SuggestionsAreGhostsToAcceptOrRejectOneByOneOrAll) {
    const fs::path dir = fs::path(testing::TempDir()) / "script_edits_ghosts";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string plain =
        "@idle off\nAre you really there? I am so glad to see you! No, I never said that.\n";
    std::ofstream(dir / "a.mien") << plain;
    PlayerSession session({(dir / "a.mien").string(), {}});
    PlayerState state(session);
    next_frames(state);
    std::string why;
    const SuggestedBlocks* ghosts = all_ghosts(state, why);
    ASSERT_NE(ghosts, nullptr) << why;
    ASSERT_EQ(ghosts->blocks.size(), 4u);  // question brows, small joy, two shakes
    EXPECT_EQ(ghosts->blocks[0].suggestion.emblem, "{question_brows}");

    // Rejected: hidden, the text untouched.
    reject_ghost(state, ghosts->blocks[3]);
    EXPECT_TRUE(ghost_rejected(state, ghosts->blocks[3]));
    EXPECT_EQ(state.editor_text, plain);

    // Accepted: the ghost's own edit; made again after the reload, without it.
    const std::string first = ghosts->blocks[0].accepted.text;
    accept_ghost(state, ghosts->blocks[0]);
    EXPECT_EQ(state.editor_text, first);
    next_frames(state);
    ghosts = all_ghosts(state, why);
    ASSERT_NE(ghosts, nullptr) << why;
    ASSERT_EQ(ghosts->blocks.size(), 3u);
    for (const SuggestedBlock& g : ghosts->blocks)
        EXPECT_NE(g.suggestion.emblem, "{question_brows}");
    const auto& instances = session.performance()->performance.instances();
    ASSERT_EQ(instances.size(), 1u);
    EXPECT_EQ(instances[0].name, "question_brows");

    // All the rest but the rejected one, in one edit; one undo takes it back.
    accept_all_ghosts(state);
    next_frames(state);
    EXPECT_EQ(session.performance()->performance.instances().size(), 3u);
    EXPECT_NE(session.script_text().find("{small_joy}"), std::string::npos);
    ghosts = all_ghosts(state, why);
    ASSERT_NE(ghosts, nullptr) << why;
    ASSERT_EQ(ghosts->blocks.size(), 1u) << "the rejected shake is still proposed";
    EXPECT_TRUE(ghost_rejected(state, ghosts->blocks[0]));
    undo_edit(state);
    next_frames(state);
    EXPECT_EQ(session.script_text(), first);

    // Switched off: none.
    state.ghosts.shown = false;
    EXPECT_EQ(suggestion_ghosts(state, why), nullptr);
    EXPECT_NE(why.find("off"), std::string::npos) << why;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mien
