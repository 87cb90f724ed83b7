#include "suggest/word_key.h"

namespace mien {

std::string word_key(std::string_view bare_word) {
    static constexpr std::string_view kRightQuote = "\xE2\x80\x99";  // ’
    std::string key;
    key.reserve(bare_word.size());
    for (std::size_t i = 0; i < bare_word.size(); ++i) {
        if (bare_word.substr(i, kRightQuote.size()) == kRightQuote) {
            key += '\'';
            i += kRightQuote.size() - 1;
            continue;
        }
        const char c = bare_word[i];
        key += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    }
    return key;
}

}  // namespace mien
