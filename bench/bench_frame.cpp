#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "render/image.h"
#include "render/yuv420.h"

// The CPU's passes over a 1280x720 video frame once llvmpipe has drawn it: laying the face (a
// premultiplied part, as read back) over the background drawn once, and converting the frame to
// yuv420p for the encoder (on its writer thread): all of it, or after the first frame only the
// part where the face is or was. docs/performance.md ("Videos") records them.

namespace {

constexpr int kWidth = 1280, kHeight = 720;

mien::Image background() {
    mien::Image image(kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(40 + y / 8);
            p[1] = static_cast<std::uint8_t>(45 + y / 8);
            p[2] = static_cast<std::uint8_t>(50 + y / 7);
            p[3] = 255;
        }
    }
    return image;
}

// The part a head covers in a demo frame (about 360x640 pixels): an ellipse of face, edges
// half covered, the corners uncovered.
mien::Image face_part(int width, int height) {
    mien::Image part(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const float u = (x - width * 0.5f) / (width * 0.5f);
            const float v = (y - height * 0.5f) / (height * 0.5f);
            const float r = u * u + v * v;
            std::uint8_t* p = part.pixel(x, y);
            const std::uint8_t alpha = r < 0.98f ? 255 : (r < 1.0f ? 128 : 0);
            p[0] = static_cast<std::uint8_t>(220 * alpha / 255);
            p[1] = static_cast<std::uint8_t>(180 * alpha / 255);
            p[2] = static_cast<std::uint8_t>(160 * alpha / 255);
            p[3] = alpha;
        }
    }
    return part;
}

void BM_CompositeFaceOverBackground(benchmark::State& state) {
    const mien::Image under = background();
    const mien::Image part = face_part(360, 640);
    for (auto _ : state) {
        mien::Image picture = under;  // what HeadlessRenderer does: a copy of the background
        mien::composite_over(part, picture, 460, 80);
        benchmark::DoNotOptimize(picture.rgba.data());
    }
}
BENCHMARK(BM_CompositeFaceOverBackground)->Unit(benchmark::kMicrosecond);

void BM_Yuv420Frame(benchmark::State& state) {
    mien::Image picture = background();
    mien::composite_over(face_part(360, 640), picture, 460, 80);
    std::vector<std::uint8_t> planes;
    for (auto _ : state) {
        mien::rgba_to_yuv420(picture, planes);
        benchmark::DoNotOptimize(planes.data());
    }
}
BENCHMARK(BM_Yuv420Frame)->Unit(benchmark::kMicrosecond);

// What the encoder converts of a frame after the first: the face's part, where it is and was.
void BM_Yuv420FacePart(benchmark::State& state) {
    mien::Image picture = background();
    mien::composite_over(face_part(360, 640), picture, 460, 80);
    std::vector<std::uint8_t> planes;
    mien::rgba_to_yuv420(picture, planes);
    const mien::PixelRect part{456, 76, 368, 644};
    for (auto _ : state) {
        mien::rgba_to_yuv420(picture, part, planes);
        benchmark::DoNotOptimize(planes.data());
    }
}
BENCHMARK(BM_Yuv420FacePart)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
