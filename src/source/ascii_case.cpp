#include "source/ascii_case.h"

namespace mien {
namespace {

// `text` with the 26 letters from `from` moved to those from `to`.
std::string with_letters_moved(std::string_view text, char from, char to) {
    std::string out(text);
    for (char& c : out) {
        if (c >= from && c < from + 26)
            c = static_cast<char>(c - from + to);
    }
    return out;
}

}  // namespace

std::string lower_ascii(std::string_view text) {
    return with_letters_moved(text, 'A', 'a');
}

std::string upper_ascii(std::string_view text) {
    return with_letters_moved(text, 'a', 'A');
}

}  // namespace mien
