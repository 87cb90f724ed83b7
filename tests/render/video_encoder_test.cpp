#include "render/video_encoder.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.h"

// The encoder converts a frame again only where its caller says it changed (a face moving over
// a background that does not): frames decoded from the file show what was written there, and
// keep the last frame's pixels elsewhere, which is what makes the promise matter.
namespace mien {
namespace {

namespace fs = std::filesystem;

Image grey_with_square(const PixelRect& square, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image image(64, 64);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const bool inside = x >= square.x && x < square.x + square.width && y >= square.y &&
                                y < square.y + square.height;
            std::uint8_t* p = image.pixel(x, y);
            p[0] = inside ? r : 128;
            p[1] = inside ? g : 128;
            p[2] = inside ? b : 128;
            p[3] = 255;
        }
    }
    return image;
}

TEST(VideoEncoder, OnlyTheChangedPartIsConvertedAgain) {
    if (!find_program("ffmpeg"))
        GTEST_SKIP() << "ffmpeg is not installed";
    const fs::path folder = fs::path(::testing::TempDir()) / "mien-encoder-changed";
    fs::remove_all(folder);
    fs::create_directories(folder);
    VideoOptions options;
    options.path = (folder / "v.mkv").string();
    options.width = 64;
    options.height = 64;
    options.fps = 4;
    options.quality = 0;  // lossless, but for the halved chroma
    std::string error;
    auto encoder = VideoEncoder::open(options, error);
    ASSERT_TRUE(encoder) << error;

    const PixelRect red_square{16, 16, 24, 24}, blue_square{8, 8, 16, 16};
    ASSERT_TRUE(encoder->write(grey_with_square({}, 0, 0, 0)));
    ASSERT_TRUE(encoder->write(grey_with_square(red_square, 220, 30, 30), red_square));
    ASSERT_TRUE(encoder->write(grey_with_square({}, 0, 0, 0), red_square));  // the square left
    // A promise broken on purpose: the blue square lies outside the part said to change.
    ASSERT_TRUE(
        encoder->write(grey_with_square(blue_square, 30, 30, 220), PixelRect{48, 48, 8, 8}));
    ASSERT_TRUE(encoder->finish(error)) << error;

    const std::string decode = "ffmpeg -v error -y -i '" + options.path +
                               "' -vf scale=in_color_matrix=bt709:in_range=tv '" +
                               (folder / "d%d.png").string() + "' 2>&1";
    ASSERT_EQ(std::system(decode.c_str()), 0);
    auto centre_of = [&](int frame, int x, int y) {
        std::string problem;
        const auto picture =
            read_png((folder / ("d" + std::to_string(frame) + ".png")).string(), problem);
        EXPECT_TRUE(picture) << problem;
        const std::uint8_t* p = picture ? picture->pixel(x, y) : nullptr;
        return p ? std::array<int, 3>{p[0], p[1], p[2]} : std::array<int, 3>{-1, -1, -1};
    };
    auto near = [](std::array<int, 3> got, std::array<int, 3> want) {
        for (int c = 0; c < 3; ++c) {
            if (std::abs(got[c] - want[c]) > 6)
                return false;
        }
        return true;
    };
    EXPECT_TRUE(near(centre_of(1, 28, 28), {128, 128, 128}));
    EXPECT_TRUE(near(centre_of(2, 28, 28), {220, 30, 30})) << "the changed part was not converted";
    EXPECT_TRUE(near(centre_of(3, 28, 28), {128, 128, 128})) << "the square did not leave";
    EXPECT_TRUE(near(centre_of(4, 12, 12), {128, 128, 128}))
        << "a part not said to change was converted again: the promise is not what saves work";
}

}  // namespace
}  // namespace mien
