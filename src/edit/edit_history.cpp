#include "edit/edit_history.h"

#include <algorithm>
#include <utility>

namespace mien {

EditHistory::EditHistory(std::string initial, std::size_t limit)
    : states_{std::move(initial)}, limit_(std::max<std::size_t>(limit, 2)) {}

void EditHistory::record(std::string text) {
    if (text == states_[at_])
        return;
    states_.erase(states_.begin() + static_cast<std::ptrdiff_t>(at_) + 1, states_.end());
    states_.push_back(std::move(text));
    if (states_.size() > limit_)
        states_.erase(states_.begin(),
                      states_.begin() + static_cast<std::ptrdiff_t>(states_.size() - limit_));
    at_ = states_.size() - 1;
}

std::optional<std::string> EditHistory::undo() {
    if (!can_undo())
        return std::nullopt;
    return states_[--at_];
}

std::optional<std::string> EditHistory::redo() {
    if (!can_redo())
        return std::nullopt;
    return states_[++at_];
}

}  // namespace mien
