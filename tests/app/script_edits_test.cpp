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

}  // namespace
}  // namespace mien
