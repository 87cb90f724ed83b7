#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

// The words of one line of mien's plain data files (rig parameters, landmark sidecars, the
// viseme table): separated by spaces or tabs, a '#' starts a comment. Each word keeps its byte
// offset in the file, so diagnostics can point at it.
namespace mien {

struct LineWord {
    std::string_view text;
    std::size_t offset = 0;  // byte offset in the file
};

std::vector<LineWord> split_line_words(std::string_view line, std::size_t line_offset);

}  // namespace mien
