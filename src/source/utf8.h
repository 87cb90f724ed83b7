#pragma once

#include <cstdint>
#include <string>
#include <string_view>

// Code points in and out of UTF-8 text, for the readers that look at characters rather than
// bytes (IPA symbols, aligners' words, UTF-16 files).
namespace mien {

// Decodes the code point that starts at byte `i` and moves `i` past it. Malformed sequences are
// not checked: mien's inputs are read as UTF-8 and validated where they are parsed.
std::uint32_t next_code_point(std::string_view text, std::size_t& i);

// Appends a code point to UTF-8 text.
void append_utf8(std::string& out, std::uint32_t code_point);

}  // namespace mien
