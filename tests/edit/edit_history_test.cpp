#include "edit/edit_history.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

TEST(EditHistory, UndoesAndRedoesInOrder) {
    EditHistory history("a");
    EXPECT_FALSE(history.can_undo());
    history.record("b");
    history.record("c");
    EXPECT_EQ(history.undo(), "b");
    EXPECT_EQ(history.undo(), "a");
    EXPECT_EQ(history.undo(), std::nullopt);
    EXPECT_EQ(history.redo(), "b");
    EXPECT_EQ(history.current(), "b");
    EXPECT_EQ(history.redo(), "c");
    EXPECT_EQ(history.redo(), std::nullopt);
}

TEST(EditHistory, ANewStateDropsWhatCouldBeRedone) {
    EditHistory history("a");
    history.record("b");
    history.undo();
    history.record("typed");  // a text edit after an undo
    EXPECT_FALSE(history.can_redo());
    EXPECT_EQ(history.undo(), "a");
}

// A reload of the text already current (the player reading back its own save, or a timeline
// edit's reload) adds nothing to undo.
TEST(EditHistory, TheCurrentTextAgainIsNoNewState) {
    EditHistory history("a");
    history.record("a");
    history.record("b");
    history.record("b");
    EXPECT_EQ(history.size(), 2u);
}

TEST(EditHistory, KeepsAtMostItsLimitDroppingTheOldest) {
    EditHistory history("0", 3);
    for (const char* s : {"1", "2", "3", "4"})
        history.record(s);
    EXPECT_EQ(history.size(), 3u);
    EXPECT_EQ(history.undo(), "3");
    EXPECT_EQ(history.undo(), "2");
    EXPECT_EQ(history.undo(), std::nullopt);
}

}  // namespace
}  // namespace mien
