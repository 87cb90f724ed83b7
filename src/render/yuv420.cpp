#include "render/yuv420.h"

#include <algorithm>

namespace mien {
namespace {

// BT.709 in 16-bit fixed point, scaled to the limited range (219 levels of luma, 224 of chroma).
// Each chroma row sums to zero, so that greys have no colour.
constexpr int kYr = 11966, kYg = 40254, kYb = 4064;
constexpr int kUr = -6596, kUg = -22188, kUb = 28784;
constexpr int kVr = 28784, kVg = -26145, kVb = -2639;

std::uint8_t luma(const std::uint8_t* p) {
    return static_cast<std::uint8_t>((kYr * p[0] + kYg * p[1] + kYb * p[2] + (16 << 16) + 32768) >>
                                     16);
}

}  // namespace

void rgba_to_yuv420(const Image& picture, std::vector<std::uint8_t>& out) {
    rgba_to_yuv420(picture, PixelRect{0, 0, picture.width, picture.height}, out);
}

void rgba_to_yuv420(const Image& picture, const PixelRect& part, std::vector<std::uint8_t>& out) {
    const int w = picture.width, h = picture.height;
    const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    int x0 = 0, y0 = 0, x1 = w, y1 = h;
    if (out.size() == pixels * 3 / 2) {
        x0 = std::clamp(part.x & ~1, 0, w);
        y0 = std::clamp(part.y & ~1, 0, h);
        x1 = std::clamp((part.x + part.width + 1) & ~1, x0, w);
        y1 = std::clamp((part.y + part.height + 1) & ~1, y0, h);
    } else {
        out.resize(pixels * 3 / 2);
    }
    std::uint8_t* y_plane = out.data();
    std::uint8_t* u_plane = y_plane + pixels;
    std::uint8_t* v_plane = u_plane + pixels / 4;
    const std::size_t stride = static_cast<std::size_t>(w) * 4;
    for (int y = y0; y + 1 < y1; y += 2) {
        const std::uint8_t* top = picture.rgba.data() + static_cast<std::size_t>(y) * stride;
        const std::uint8_t* bottom = top + stride;
        std::uint8_t* y_top = y_plane + static_cast<std::size_t>(y) * w;
        std::uint8_t* y_bottom = y_top + w;
        std::uint8_t* u = u_plane + static_cast<std::size_t>(y / 2) * (w / 2);
        std::uint8_t* v = v_plane + static_cast<std::size_t>(y / 2) * (w / 2);
        for (int x = x0; x + 1 < x1; x += 2) {
            const std::uint8_t* a = top + x * 4;
            const std::uint8_t* b = bottom + x * 4;
            y_top[x] = luma(a);
            y_top[x + 1] = luma(a + 4);
            y_bottom[x] = luma(b);
            y_bottom[x + 1] = luma(b + 4);
            // Sums of four: the means' fixed point gains two more bits.
            const int r = a[0] + a[4] + b[0] + b[4];
            const int g = a[1] + a[5] + b[1] + b[5];
            const int bl = a[2] + a[6] + b[2] + b[6];
            u[x / 2] = static_cast<std::uint8_t>(
                (kUr * r + kUg * g + kUb * bl + (128 << 18) + (1 << 17)) >> 18);
            v[x / 2] = static_cast<std::uint8_t>(
                (kVr * r + kVg * g + kVb * bl + (128 << 18) + (1 << 17)) >> 18);
        }
    }
}

}  // namespace mien
