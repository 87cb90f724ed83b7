#include <gtest/gtest.h>

#include <cstdlib>

#include "render/yuv420.h"

namespace mien {
namespace {

Image filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image image(width, height);
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
        image.rgba[i] = r;
        image.rgba[i + 1] = g;
        image.rgba[i + 2] = b;
        image.rgba[i + 3] = 255;
    }
    return image;
}

struct Yuv {
    int y, u, v;
};

// The first pixel's luma and its block's chroma.
Yuv first_sample(const Image& picture) {
    std::vector<std::uint8_t> planes;
    rgba_to_yuv420(picture, planes);
    const std::size_t pixels = static_cast<std::size_t>(picture.width) * picture.height;
    EXPECT_EQ(planes.size(), pixels * 3 / 2);
    return {planes[0], planes[pixels], planes[pixels + pixels / 4]};
}

// Values from the BT.709 equations, limited range: Y = 16 + 219 Y', Cb = 128 + 224 (B - Y') /
// 1.8556, Cr = 128 + 224 (R - Y') / 1.5748.
TEST(Yuv420, KnownColoursGetBt709LimitedRangeValues) {
    struct Case {
        std::uint8_t r, g, b;
        int y, u, v;
    };
    const Case cases[] = {
        {0, 0, 0, 16, 128, 128},   {255, 255, 255, 235, 128, 128}, {128, 128, 128, 126, 128, 128},
        {255, 0, 0, 63, 102, 240}, {0, 255, 0, 173, 42, 26},       {0, 0, 255, 32, 240, 118},
    };
    for (const Case& c : cases) {
        const Yuv got = first_sample(filled(4, 2, c.r, c.g, c.b));
        EXPECT_NEAR(got.y, c.y, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
        EXPECT_NEAR(got.u, c.u, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
        EXPECT_NEAR(got.v, c.v, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    }
}

TEST(Yuv420, PlanesAreLaidOutRowByRowWithChromaOfEachBlock) {
    // Left half black, right half white; the bottom row of the right half red.
    Image picture = filled(4, 4, 0, 0, 0);
    for (int y = 0; y < 4; ++y) {
        for (int x = 2; x < 4; ++x) {
            std::uint8_t* p = &picture.rgba[(static_cast<std::size_t>(y) * 4 + x) * 4];
            p[0] = 255;
            p[1] = p[2] = (y == 3) ? 0 : 255;
        }
    }
    std::vector<std::uint8_t> planes;
    rgba_to_yuv420(picture, planes);
    ASSERT_EQ(planes.size(), 24u);
    EXPECT_EQ(planes[0], 16);       // row 0, black
    EXPECT_EQ(planes[3], 235);      // row 0, white
    EXPECT_EQ(planes[12 + 3], 63);  // row 3, red
    // Chroma, 2x2: the top-right block is white (no colour), the bottom-right half red.
    const std::uint8_t* u = planes.data() + 16;
    const std::uint8_t* v = u + 4;
    EXPECT_EQ(u[1], 128);
    EXPECT_EQ(v[1], 128);
    EXPECT_GT(v[3], 150);  // (white + red) / 2 leans red
    EXPECT_EQ(v[2], 128);  // black below on the left
}

// A frame that differs from the one before only inside a part: converting that part (at odd
// bounds, widened to the 2x2 blocks it touches) over the last frame's planes gives the planes of
// converting the whole frame.
TEST(Yuv420, ConvertingTheChangedPartEqualsConvertingAll) {
    Image before = filled(16, 10, 40, 60, 80);
    for (int y = 0; y < before.height; ++y) {
        for (int x = 0; x < before.width; ++x)
            before.pixel(x, y)[1] = static_cast<std::uint8_t>(10 * x + 7 * y);
    }
    Image after = before;
    const PixelRect part{5, 3, 6, 4};  // odd x, y and ends
    for (int y = part.y; y < part.y + part.height; ++y) {
        for (int x = part.x; x < part.x + part.width; ++x) {
            std::uint8_t* p = after.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(200 - 3 * x);
            p[2] = static_cast<std::uint8_t>(30 + 11 * y);
        }
    }
    std::vector<std::uint8_t> whole, partial;
    rgba_to_yuv420(after, whole);
    rgba_to_yuv420(before, partial);
    ASSERT_NE(whole, partial);
    rgba_to_yuv420(after, part, partial);
    EXPECT_EQ(whole, partial);

    // Planes of another size are no last frame: all of it is converted.
    std::vector<std::uint8_t> stale(7, 0);
    rgba_to_yuv420(after, part, stale);
    EXPECT_EQ(stale, whole);
}

TEST(PixelRects, UnitedHoldsBothAndAnEmptyOneAddsNothing) {
    EXPECT_EQ(united({2, 3, 4, 5}, {10, 1, 2, 2}), (PixelRect{2, 1, 10, 7}));
    EXPECT_EQ(united({}, {10, 1, 2, 2}), (PixelRect{10, 1, 2, 2}));
    EXPECT_EQ(united({2, 3, 4, 5}, {}), (PixelRect{2, 3, 4, 5}));
}

}  // namespace
}  // namespace mien
