#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mien {

// Optimal-string-alignment distance (Levenshtein plus adjacent transposition), case-insensitive
// for ASCII letters: "smiel" is one edit from "smile".
int edit_distance(std::string_view a, std::string_view b);
// The same distance when it is at most `bound`, else bound + 1: it counts only cells near the
// diagonal and stops once every path is past the bound, so a far candidate costs little.
int bounded_edit_distance(std::string_view a, std::string_view b, int bound);

// The candidates closest to `word`, best first, at most `limit`, keeping only those near enough
// to be a plausible typo (distance at most a third of the word's length, and at least 1; or the
// candidate starts with the word). Ties keep the candidates' order.
std::vector<std::string> closest_names(std::string_view word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t limit = 3);

// "did you mean 'a', 'b' or 'c'?", or "" when there is nothing close.
std::string did_you_mean(const std::vector<std::string>& suggestions);

}  // namespace mien
