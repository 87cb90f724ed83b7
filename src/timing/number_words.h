#pragma once

#include <string>
#include <string_view>
#include <vector>

// How a number written in digits is said in English, for matching a script against an
// alignment: an aligner may write "1971" where the script says "nineteen seventy one", or the
// other way round. Each form is a word-match key (lower case, no spaces or hyphens), so that the
// words of a form joined match the keys of the words that say it.
namespace mien {

// The longest number (in digits) whose spoken forms are made; longer runs of digits are read
// digit by digit only.
inline constexpr std::size_t kMaxCardinalDigits = 9;

// The ways of saying `digits` (ASCII digits only, else empty), most usual first:
// - cardinal: "onethousandninehundredseventyone", and with the British "and"
//   ("onethousandninehundredandseventyone");
// - as a year, for 1000..9999: "nineteenseventyone", "nineteenohfive", "nineteenhundred",
//   "twentytwentyfour";
// - digit by digit ("oneninesevenone", with "oh" and with "zero" for 0), for two digits or
//   more, as phone numbers and codes are read.
std::vector<std::string> spoken_number_forms(std::string_view digits);

// The most words any form of a number up to kMaxCardinalDigits digits takes: how far the
// matcher must look to join the words that say one number.
inline constexpr std::size_t kMaxNumberWords = 24;

}  // namespace mien
