#include "source/ascii_case.h"

#include <gtest/gtest.h>

#include <string_view>

namespace mien {
namespace {

TEST(AsciiCase, ChangesOnlyTheAsciiLetters) {
    struct Case {
        std::string_view text, lower, upper;
    };
    const Case cases[] = {
        {"Take.MP4", "take.mp4", "TAKE.MP4"},
        {"AU12_l, Brow-Inner 3", "au12_l, brow-inner 3", "AU12_L, BROW-INNER 3"},
        // UTF-8 beyond ASCII is left byte for byte: "Été" keeps its É and é.
        {"\xc3\x89t\xc3\xa9", "\xc3\x89t\xc3\xa9", "\xc3\x89T\xc3\xa9"},
        {"", "", ""},
    };
    for (const Case& c : cases) {
        EXPECT_EQ(lower_ascii(c.text), c.lower) << c.text;
        EXPECT_EQ(upper_ascii(c.text), c.upper) << c.text;
    }
}

}  // namespace
}  // namespace mien
