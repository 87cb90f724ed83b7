#include "speech/aligner_labels.h"

#include <string>

#include "source/ascii_case.h"

namespace mien {

bool is_silence_label(std::string_view label) {
    const std::string t = lower_ascii(label);
    if (t.find_first_not_of(" \t") == std::string::npos)
        return true;
    return t == "sp" || t == "sil" || t == "<sil>" || t == "<sp>" || t == "<eps>" || t == "#" ||
           t == "_" || t == "pau";
}

bool is_unknown_word(std::string_view label) {
    const std::string t = lower_ascii(label);
    return t == "<unk>" || t == "<oov>";
}

bool is_noise_label(std::string_view label) {
    const std::string t = lower_ascii(label);
    if (t == "spn" || t == "nsn" || t == "noise" || t == "laughter" || t == "lau")
        return true;
    if (t.size() >= 2 && !is_unknown_word(t) && !is_silence_label(t)) {
        const char open = t.front(), close = t.back();
        return (open == '[' && close == ']') || (open == '<' && close == '>') ||
               (open == '{' && close == '}');
    }
    return false;
}

}  // namespace mien
