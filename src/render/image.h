#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "files/output_file.h"

// Pictures as plain values: what the renderer captures, what tests compare, what `mien pose`
// writes. No OpenGL here.
namespace mien {

// 8-bit RGBA, rows from the top, sRGB-encoded colour, straight (not premultiplied) alpha.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

    bool empty() const { return width <= 0 || height <= 0; }
    std::uint8_t* pixel(int x, int y) {
        return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    }
    const std::uint8_t* pixel(int x, int y) const {
        return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    }
};

// A rectangle of a picture, in pixels from its top-left corner.
struct PixelRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    friend bool operator==(const PixelRect&, const PixelRect&) = default;
};
// The smallest rectangle that holds both (an empty one adds nothing).
PixelRect united(const PixelRect& a, const PixelRect& b);

// Writes a PNG file as an output (files/output_file.h: a temporary file renamed when complete,
// never over an input or a device); false with `error` set (a readable reason) when it cannot.
bool write_png(const Image& image, const std::string& path, std::string& error,
               const OutputOptions& options = {});
// Reads a PNG file into RGBA; nullopt with `error` set when it cannot.
std::optional<Image> read_png(const std::string& path, std::string& error);

// Averages each factor x factor block of pixels into one (a box filter): the last step of
// supersampled anti-aliasing. Width and height must be multiples of `factor`.
Image downsample(Image image, int factor);  // by value: factor 1 hands the picture back

// Lays `premultiplied` (colour already multiplied by its alpha, as a face drawn over
// transparent black and resolved comes back) over the opaque `picture`, its top-left corner at
// (x, y) there, in place; the parts outside `picture` are left out. What the GPU gives when it
// draws the face over the background itself, to within a level (the resolve rounds first).
void composite_over(const Image& premultiplied, Image& picture, int x, int y);

// How two images of the same size differ. Channel differences are in 0..255 levels.
struct ImageDifference {
    double mean = 0.0;           // mean absolute difference over every RGB channel
    int max = 0;                 // largest channel difference
    double fraction_over = 0.0;  // share of pixels whose largest channel difference > tolerance
    Image visual;                // the candidate in grey with differing pixels in red
    bool same_size = true;
};

ImageDifference compare_images(const Image& expected, const Image& actual, int tolerance);

}  // namespace mien
