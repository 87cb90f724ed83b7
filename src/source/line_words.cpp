#include "source/line_words.h"

namespace mien {
namespace {

bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

}  // namespace

std::vector<LineWord> split_line_words(std::string_view line, std::size_t line_offset) {
    std::vector<LineWord> words;
    std::size_t i = 0;
    while (i < line.size()) {
        if (is_blank(line[i])) {
            ++i;
            continue;
        }
        if (line[i] == '#')
            break;
        const std::size_t start = i;
        while (i < line.size() && !is_blank(line[i]) && line[i] != '#')
            ++i;
        words.push_back({line.substr(start, i - start), line_offset + start});
    }
    return words;
}

}  // namespace mien
