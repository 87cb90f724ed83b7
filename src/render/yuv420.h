#pragma once

#include <cstdint>
#include <vector>

#include "render/image.h"

// Pictures in the layout video encoders take: yuv420p (a full-size luma plane, then quarter-size
// Cb and Cr planes), BT.709 coefficients, limited range (luma 16..235, chroma 16..240), each
// chroma sample the mean of its 2x2 block. Done here, on the encoder's writer thread, rather than
// by ffmpeg: the pipe then carries 1.5 bytes a pixel instead of 4.
namespace mien {

// `picture`'s width and height must be even. `out` is resized to width * height * 3 / 2.
void rgba_to_yuv420(const Image& picture, std::vector<std::uint8_t>& out);
// Converts only `part` of `picture` (widened to even bounds, cut to the picture) into `out`,
// which holds the planes of a picture of the same size that was the same outside `part`: a video
// frame whose face moved over a background that did not. Converts the whole picture when `out`
// is not of that size.
void rgba_to_yuv420(const Image& picture, const PixelRect& part, std::vector<std::uint8_t>& out);

}  // namespace mien
