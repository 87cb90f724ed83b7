#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mien {

// Undo and redo over whole texts of a script: every state it has had, whichever way it changed
// (an edit in the timeline, typing in the editor, a save by another program read back), so that
// one history covers them all and outlives reloads. A script is small beside memory (a long one
// is a few hundred kilobytes) and the history keeps at most `limit` states, dropping the oldest.
class EditHistory {
  public:
    explicit EditHistory(std::string initial = {}, std::size_t limit = 200);

    // Makes `text` the current state, after the current one: what could be redone is dropped.
    // Nothing happens when `text` is the current state already (a reload of what is shown).
    void record(std::string text);
    bool can_undo() const { return at_ > 0; }
    bool can_redo() const { return at_ + 1 < states_.size(); }
    // Steps back (or forward) and returns the state then current; nullopt at either end.
    std::optional<std::string> undo();
    std::optional<std::string> redo();
    const std::string& current() const { return states_[at_]; }
    std::size_t size() const { return states_.size(); }

  private:
    std::vector<std::string> states_;
    std::size_t at_ = 0;
    std::size_t limit_;
};

}  // namespace mien
