#pragma once

#include <span>
#include <string>
#include <string_view>

#include "suggest/suggest_emblems.h"

namespace mien {

// The script's text with each suggestion's emblem inserted before its word, followed by a blank:
// `Are you there?` -> `Are you {question_brows} there?`. Nothing else changes, byte for byte.
// Several suggestions at one word go in their order.
std::string apply_suggestions(std::string_view text, std::span<const Suggestion> suggestions);

}  // namespace mien
