#include "render/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "files/output_file.h"
#include "source/input_file.h"

namespace mien {
namespace {

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

bool write_png(const Image& image, const std::string& path, std::string& error,
               const OutputOptions& options) {
    if (image.empty() ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
        error = "the image is empty or its size does not match its pixels";
        return false;
    }
    // Encode to memory first so that file errors are ours to report (stb only says "0").
    std::vector<std::uint8_t> png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4)) {
        error = "PNG encoding failed";
        return false;
    }
    const std::string_view bytes(reinterpret_cast<const char*>(png.data()), png.size());
    if (auto failure = write_file_atomically(path, bytes, options)) {
        error = *failure;
        return false;
    }
    return true;
}

std::optional<Image> read_png(const std::string& path, std::string& error) {
    std::string reason;
    const std::optional<std::string> bytes = read_input_file(path, input_limits::kImage, reason);
    if (!bytes) {
        error = "cannot open the file: " + reason;
        return std::nullopt;
    }
    int width = 0, height = 0, channels = 0;
    unsigned char* pixels =
        stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes->data()),
                              static_cast<int>(bytes->size()), &width, &height, &channels, 4);
    if (!pixels) {
        error = std::string("not a readable image: ") + stbi_failure_reason();
        return std::nullopt;
    }
    Image image(width, height);
    std::memcpy(image.rgba.data(), pixels, image.rgba.size());
    stbi_image_free(pixels);
    return image;
}

Image downsample(Image image, int factor) {
    if (factor <= 1)
        return image;
    Image out(image.width / factor, image.height / factor);
    const int area = factor * factor;
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            int sum[4] = {0, 0, 0, 0};
            for (int dy = 0; dy < factor; ++dy) {
                for (int dx = 0; dx < factor; ++dx) {
                    const std::uint8_t* p = image.pixel(x * factor + dx, y * factor + dy);
                    for (int c = 0; c < 4; ++c)
                        sum[c] += p[c];
                }
            }
            std::uint8_t* q = out.pixel(x, y);
            for (int c = 0; c < 4; ++c)
                q[c] = static_cast<std::uint8_t>((sum[c] + area / 2) / area);
        }
    }
    return out;
}

PixelRect united(const PixelRect& a, const PixelRect& b) {
    if (a.empty())
        return b;
    if (b.empty())
        return a;
    const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const int x1 = std::max(a.x + a.width, b.x + b.width);
    const int y1 = std::max(a.y + a.height, b.y + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

void composite_over(const Image& premultiplied, Image& picture, int x, int y) {
    const int left = std::max(0, -x), top = std::max(0, -y);
    const int right = std::min(premultiplied.width, picture.width - x);
    const int bottom = std::min(premultiplied.height, picture.height - y);
    for (int row = top; row < bottom; ++row) {
        const std::uint8_t* over = premultiplied.pixel(left, row);
        std::uint8_t* out = picture.pixel(x + left, y + row);
        // Nearly every pixel is the face's alone or the background's alone; the loop is about
        // telling them apart quickly (a video frame pays it).
        for (int column = left; column < right; ++column, over += 4, out += 4) {
            const unsigned alpha = over[3];
            if (alpha == 0u)
                continue;
            if (alpha == 255u) {
                std::memcpy(out, over, 4);
                continue;
            }
            const unsigned uncovered = 255u - alpha;
            for (int c = 0; c < 3; ++c) {
                // x / 255 rounded, exactly, as (x + (x >> 8)) >> 8 with x = product + 128.
                const unsigned product = out[c] * uncovered + 128u;
                const unsigned sum = over[c] + ((product + (product >> 8)) >> 8);
                out[c] = static_cast<std::uint8_t>(sum > 255u ? 255u : sum);
            }
            out[3] = 255;
        }
    }
}

ImageDifference compare_images(const Image& expected, const Image& actual, int tolerance) {
    ImageDifference d;
    if (expected.width != actual.width || expected.height != actual.height) {
        d.same_size = false;
        d.mean = 255.0;
        d.max = 255;
        d.fraction_over = 1.0;
        return d;
    }
    d.visual = Image(actual.width, actual.height);
    double total = 0.0;
    std::size_t over = 0;
    const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* a = &expected.rgba[i * 4];
        const std::uint8_t* b = &actual.rgba[i * 4];
        int largest = 0;
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(a[c]) - int(b[c]));
            total += diff;
            largest = std::max(largest, diff);
        }
        d.max = std::max(d.max, largest);
        std::uint8_t* v = &d.visual.rgba[i * 4];
        const auto grey = static_cast<std::uint8_t>((b[0] + b[1] + b[2]) / 9 + 40);
        if (largest > tolerance) {
            ++over;
            v[0] = 255;
            v[1] = v[2] = static_cast<std::uint8_t>(std::max(0, 120 - largest));
        } else {
            v[0] = v[1] = v[2] = grey;
        }
        v[3] = 255;
    }
    d.mean = total / (static_cast<double>(pixels) * 3.0);
    d.fraction_over = static_cast<double>(over) / static_cast<double>(pixels);
    return d;
}

}  // namespace mien
