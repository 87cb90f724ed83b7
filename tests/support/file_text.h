#pragma once

// A whole file as text and a file written whole: what tests compare a written file with, or
// read a committed file (a golden, a page of docs/) through. A file that cannot be opened reads
// as "" (the comparison that follows fails and says so).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mien::test {

inline std::string file_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void put_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

}  // namespace mien::test

namespace mien {

using test::file_text;
using test::put_file;

}  // namespace mien
