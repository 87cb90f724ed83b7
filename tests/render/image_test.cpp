#include "render/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace mien {
namespace {

namespace fs = std::filesystem;

Image gradient(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(x * 255 / std::max(w - 1, 1));
            p[1] = static_cast<std::uint8_t>(y * 255 / std::max(h - 1, 1));
            p[2] = static_cast<std::uint8_t>((x * 7 + y * 13) & 255);
            p[3] = 255;
        }
    }
    return image;
}

fs::path temp(const std::string& name) {
    return fs::temp_directory_path() / ("mien-" + name);
}

TEST(Png, RoundTripsEveryByte) {
    const Image image = gradient(37, 21);
    std::string error;
    ASSERT_TRUE(write_png(image, temp("roundtrip.png").string(), error)) << error;
    const auto back = read_png(temp("roundtrip.png").string(), error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->width, 37);
    EXPECT_EQ(back->height, 21);
    EXPECT_EQ(back->rgba, image.rgba);
    // A real PNG: the signature bytes.
    std::ifstream in(temp("roundtrip.png"), std::ios::binary);
    char signature[8];
    in.read(signature, 8);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG");
    fs::remove(temp("roundtrip.png"));
}

TEST(Png, ErrorsAreReasons) {
    std::string error;
    EXPECT_FALSE(read_png("/nonexistent/x.png", error));
    EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
    { std::ofstream(temp("not.png")) << "not a picture"; }
    EXPECT_FALSE(read_png(temp("not.png").string(), error));
    EXPECT_NE(error.find("not a readable image"), std::string::npos) << error;
    fs::remove(temp("not.png"));
    EXPECT_FALSE(write_png(gradient(4, 4), "/nonexistent/folder/x.png", error));
    EXPECT_NE(error.find("cannot create"), std::string::npos) << error;
    EXPECT_FALSE(write_png(Image{}, temp("empty.png").string(), error));
}

TEST(Downsample, AveragesBlocks) {
    Image image(4, 2);
    const std::uint8_t values[4] = {0, 10, 20, 31};
    for (int x = 0; x < 4; ++x) {
        for (int y = 0; y < 2; ++y) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = p[1] = p[2] = values[x];
            p[3] = 255;
        }
    }
    const Image half = downsample(image, 2);
    ASSERT_EQ(half.width, 2);
    ASSERT_EQ(half.height, 1);
    EXPECT_EQ(half.pixel(0, 0)[0], 5);
    EXPECT_EQ(half.pixel(1, 0)[0], 26);  // 25.5 rounds up
    EXPECT_EQ(half.pixel(1, 0)[3], 255);
    EXPECT_EQ(downsample(image, 1).rgba, image.rgba);
}

TEST(CompositeOver, CoveredShowsTheFaceUncoveredTheBackgroundAndEdgesMix) {
    Image picture(4, 2);
    for (int x = 0; x < 4; ++x) {
        for (int y = 0; y < 2; ++y) {
            std::uint8_t* p = picture.pixel(x, y);
            p[0] = 200, p[1] = 100, p[2] = 50, p[3] = 255;
        }
    }
    // A premultiplied part, one row, laid at (1, 1): covered, uncovered, a quarter covered.
    Image face(3, 1);
    const std::uint8_t part[] = {10, 20, 30, 255, 0, 0, 0, 0, 16, 32, 48, 64};
    std::copy(std::begin(part), std::end(part), face.rgba.begin());
    composite_over(face, picture, 1, 1);
    auto at = [&](int x, int y) {
        const std::uint8_t* p = picture.pixel(x, y);
        return std::vector<int>{p[0], p[1], p[2], p[3]};
    };
    EXPECT_EQ(at(1, 1), (std::vector<int>{10, 20, 30, 255}));
    EXPECT_EQ(at(2, 1), (std::vector<int>{200, 100, 50, 255}));
    // 16 + 200 * 191 / 255 = 165.8, 32 + 74.9, 48 + 37.5 (rounded half up: 38)
    EXPECT_EQ(at(3, 1), (std::vector<int>{166, 107, 85, 255}));
    EXPECT_EQ(at(0, 0), (std::vector<int>{200, 100, 50, 255})) << "outside the part";
    EXPECT_EQ(at(1, 0), (std::vector<int>{200, 100, 50, 255}));
}

TEST(CompositeOver, APartReachingOutsideIsCut) {
    Image picture(2, 2);
    Image face(2, 2);
    for (std::uint8_t& byte : face.rgba)
        byte = 255;
    composite_over(face, picture, 1, -1);  // only its bottom-left pixel lands, at (1, 0)
    EXPECT_EQ(picture.pixel(1, 0)[0], 255);
    EXPECT_EQ(picture.pixel(0, 0)[0], 0);
    EXPECT_EQ(picture.pixel(1, 1)[0], 0);
    EXPECT_EQ(picture.pixel(0, 1)[0], 0);
}

TEST(CompareImages, IdenticalIsZero) {
    const Image a = gradient(16, 16);
    const ImageDifference d = compare_images(a, a, 0);
    EXPECT_TRUE(d.same_size);
    EXPECT_EQ(d.mean, 0.0);
    EXPECT_EQ(d.max, 0);
    EXPECT_EQ(d.fraction_over, 0.0);
}

TEST(CompareImages, MeasuresAndMarksDifferences) {
    const Image a = gradient(10, 10);
    Image b = a;
    b.pixel(3, 4)[1] = static_cast<std::uint8_t>(b.pixel(3, 4)[1] ^ 0x80);  // one channel, 128 off
    b.pixel(5, 5)[0] = static_cast<std::uint8_t>(b.pixel(5, 5)[0] + 2);
    const ImageDifference d = compare_images(a, b, 8);
    EXPECT_EQ(d.max, 128);
    EXPECT_NEAR(d.mean, 130.0 / 300.0, 1e-9);
    EXPECT_NEAR(d.fraction_over, 0.01, 1e-12);  // one pixel in a hundred over the tolerance
    EXPECT_EQ(d.visual.pixel(3, 4)[0], 255);    // marked red
    EXPECT_EQ(d.visual.pixel(3, 4)[1], 0);
    EXPECT_EQ(d.visual.pixel(5, 5)[0], d.visual.pixel(5, 5)[1]);  // within tolerance: grey
}

TEST(CompareImages, DifferentSizesNeverMatch) {
    const ImageDifference d = compare_images(gradient(4, 4), gradient(4, 5), 255);
    EXPECT_FALSE(d.same_size);
    EXPECT_EQ(d.fraction_over, 1.0);
}

}  // namespace
}  // namespace mien
