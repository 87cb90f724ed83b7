#pragma once

#include <string_view>

// What aligners (Montreal Forced Aligner, Kaldi, Praat users) write in their tiers besides words
// and phones. One list for every reader: the word matcher, the lip sync and the alphabet guess.
namespace mien {

// Silence: "", blanks, "sp", "sil", "<sil>", "<sp>", "<eps>", "#", "_", "pau" (any case).
bool is_silence_label(std::string_view label);

// Sound that is no word of the text and moves no lips: MFA's "spn" (spoken noise), "nsn",
// "noise", "laughter", "lau", and bracketed tokens ("[laughter]", "<noise>", "{LG}"), except
// the unknown word below.
bool is_noise_label(std::string_view label);

// A word the aligner did not know ("<unk>", "<oov>"): it stands for the script's word there.
bool is_unknown_word(std::string_view label);

// Silence or noise: a label that is not a phone (for the lip sync and the alphabet guess).
inline bool is_not_a_phone(std::string_view label) {
    return is_silence_label(label) || is_noise_label(label);
}

}  // namespace mien
