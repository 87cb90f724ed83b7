#include "timing/number_words.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace mien {
namespace {

constexpr std::array<const char*, 20> kUnits = {
    "zero",     "one",     "two",     "three",     "four",     "five",    "six",
    "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",  "thirteen",
    "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen"};
constexpr std::array<const char*, 10> kTens = {"",      "",      "twenty",  "thirty", "forty",
                                               "fifty", "sixty", "seventy", "eighty", "ninety"};

// 1..99.
std::string below_hundred(int n) {
    if (n < 20)
        return kUnits[static_cast<std::size_t>(n)];
    std::string text = kTens[static_cast<std::size_t>(n / 10)];
    if (n % 10 != 0)
        text += kUnits[static_cast<std::size_t>(n % 10)];
    return text;
}

// 1..999; `british` puts "and" between the hundreds and the rest.
std::string below_thousand(int n, bool british) {
    std::string text;
    if (n >= 100) {
        text = std::string(kUnits[static_cast<std::size_t>(n / 100)]) + "hundred";
        if (n % 100 != 0 && british)
            text += "and";
    }
    if (n % 100 != 0)
        text += below_hundred(n % 100);
    return text;
}

std::string cardinal(std::uint64_t n, bool british) {
    if (n == 0)
        return "zero";
    static constexpr std::array<std::pair<std::uint64_t, const char*>, 2> kScales = {
        {{1'000'000, "million"}, {1'000, "thousand"}}};
    std::string text;
    for (const auto& [scale, name] : kScales) {
        if (n >= scale) {
            text += below_thousand(static_cast<int>(n / scale), british) + name;
            n %= scale;
        }
    }
    if (n != 0) {
        // "one thousand and five": the British "and" also comes before a last part below 100.
        if (british && !text.empty() && n < 100)
            text += "and";
        text += below_thousand(static_cast<int>(n), british);
    }
    return text;
}

// 1000..9999 said in two halves: 1971 "nineteen seventy one", 1905 "nineteen oh five",
// 1900 "nineteen hundred", 2024 "twenty twenty four". None for 2000..2009 and 1000..1009,
// which are said as cardinals ("two thousand five").
std::vector<std::string> year_forms(int n) {
    const int high = n / 100, low = n % 100;
    if (high % 10 == 0 && low < 10)
        return {};
    std::vector<std::string> forms;
    const std::string first = below_hundred(high);
    if (low == 0) {
        forms.push_back(first + "hundred");
    } else if (low < 10) {
        forms.push_back(first + "oh" + kUnits[static_cast<std::size_t>(low)]);
        forms.push_back(first + "hundredand" + kUnits[static_cast<std::size_t>(low)]);
    } else {
        forms.push_back(first + below_hundred(low));
    }
    return forms;
}

}  // namespace

std::vector<std::string> spoken_number_forms(std::string_view digits) {
    if (digits.empty() ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return {};
    std::vector<std::string> forms;
    auto add = [&](std::string form) {
        if (!form.empty() && std::find(forms.begin(), forms.end(), form) == forms.end())
            forms.push_back(std::move(form));
    };
    const bool leading_zero = digits.size() > 1 && digits.front() == '0';
    if (digits.size() <= kMaxCardinalDigits && !leading_zero) {
        std::uint64_t n = 0;
        for (char c : digits)
            n = n * 10 + static_cast<std::uint64_t>(c - '0');
        if (digits.size() == 4) {
            for (std::string& form : year_forms(static_cast<int>(n)))
                add(std::move(form));
        }
        add(cardinal(n, false));
        add(cardinal(n, true));
    }
    if (digits.size() >= 2) {
        std::string oh, zero;
        for (char c : digits) {
            const std::string unit = kUnits[static_cast<std::size_t>(c - '0')];
            oh += c == '0' ? "oh" : unit;
            zero += unit;
        }
        add(std::move(oh));
        add(std::move(zero));
    }
    return forms;
}

}  // namespace mien
