#pragma once

#include <string>
#include <string_view>

namespace mien {

// How the suggestion rules compare a script's words with the words of their lists: ASCII letters
// in lower case and the typographic apostrophe (U+2019) as `'`, so that "Don’t", "DON'T" and
// "don't" are one word. Other bytes (accents, digits) are kept as they are.
std::string word_key(std::string_view bare_word);

}  // namespace mien
