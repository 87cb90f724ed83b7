#include "schedule/file_tokens.h"

#include <charconv>
#include <cmath>

namespace mien {

std::vector<FileToken> split_file_tokens(std::string_view text) {
    std::vector<FileToken> tokens;
    int line = 1;
    std::size_t i = 0;
    const std::size_t n = text.size();
    auto is_space = [](char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
    };
    while (i < n) {
        const char c = text[i];
        // A line ends at "\n", "\r\n" or a lone "\r", as SourceFile counts lines.
        if (c == '\n' || (c == '\r' && (i + 1 == n || text[i + 1] != '\n'))) {
            ++line;
            ++i;
            continue;
        }
        if (is_space(c)) {
            ++i;
            continue;
        }
        if (c == '#') {
            while (i < n && text[i] != '\n' && text[i] != '\r')
                ++i;
            continue;
        }
        if (c == '{' || c == '}') {
            tokens.push_back({text.substr(i, 1), {i, i + 1}, line});
            ++i;
            continue;
        }
        const std::size_t begin = i;
        while (i < n && !is_space(text[i]) && text[i] != '{' && text[i] != '}')
            ++i;
        tokens.push_back({text.substr(begin, i - begin), {begin, i}, line});
    }
    return tokens;
}

bool parse_file_number(std::string_view token, double& value) {
    if (token.empty())
        return false;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (*first == '+')
        ++first;
    // from_chars also reads "inf" and "nan", and says out_of_range for hundreds of digits: a
    // number of a file is finite and fits a double, or it is not a number. One too small for a
    // double (0.000...1) is 0, which is what it means.
    double parsed = 0;
    const auto [end, error] = std::from_chars(first, last, parsed, std::chars_format::fixed);
    if (end != last)
        return false;
    if (error == std::errc::result_out_of_range) {
        std::string_view digits(first, static_cast<std::size_t>(last - first));
        if (digits.front() == '-')
            digits.remove_prefix(1);
        if (digits.substr(0, digits.find('.')).find_first_not_of('0') != std::string_view::npos)
            return false;  // too large
        value = 0;
        return true;
    }
    if (error != std::errc{} || !std::isfinite(parsed))
        return false;
    value = parsed;
    return true;
}

}  // namespace mien
