#pragma once

#include <string>
#include <string_view>

namespace mien {

// `text` with A-Z made a-z and every other byte as it was: how mien compares the names, keys and
// file extensions it reads without regard to case (UTF-8 beyond ASCII is left alone, and the
// result never depends on the locale).
std::string lower_ascii(std::string_view text);
// The same with a-z made A-Z.
std::string upper_ascii(std::string_view text);

}  // namespace mien
