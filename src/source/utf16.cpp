#include "source/utf16.h"

#include <cstdint>

#include "source/utf8.h"

namespace mien {
std::optional<std::string> utf16_to_utf8_if_marked(std::string_view bytes) {
    if (bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF")
        return std::string(bytes.substr(3));
    return utf16_to_utf8(bytes);
}

std::optional<std::string> utf16_to_utf8(std::string_view bytes) {
    if (bytes.size() < 2)
        return std::nullopt;
    const auto b0 = static_cast<unsigned char>(bytes[0]);
    const auto b1 = static_cast<unsigned char>(bytes[1]);
    bool big_endian;
    if (b0 == 0xFE && b1 == 0xFF) {
        big_endian = true;
    } else if (b0 == 0xFF && b1 == 0xFE) {
        big_endian = false;
    } else {
        return std::nullopt;
    }
    std::string out;
    out.reserve(bytes.size() / 2);
    auto unit = [&](std::size_t i) -> std::uint32_t {
        const auto x = static_cast<unsigned char>(bytes[i]);
        const auto y = static_cast<unsigned char>(bytes[i + 1]);
        return big_endian ? (x << 8 | y) : (y << 8 | x);
    };
    for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
        std::uint32_t cp = unit(i);
        if (cp >= 0xD800 && cp < 0xDC00 && i + 3 < bytes.size()) {
            const std::uint32_t low = unit(i + 2);
            if (low >= 0xDC00 && low < 0xE000) {
                cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                i += 2;
            }
        }
        append_utf8(out, cp);
    }
    return out;
}

}  // namespace mien
