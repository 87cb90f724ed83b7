#pragma once

#include <cstdint>
#include <vector>

#include "render/image.h"

// An offscreen picture to draw into: a multisampled colour + depth framebuffer object, resolved
// into a plain one for reading back (read straight back without samples). Needs a current OpenGL
// 3.3 context (offscreen or a window's).
namespace mien {

class RenderTarget {
  public:
    // `samples` is clamped to what the context supports (llvmpipe: 4); 1 means no MSAA.
    RenderTarget(int width, int height, int samples);
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }
    bool complete() const { return complete_; }  // false: the driver refused the formats

    // Makes it the framebuffer that drawing goes to.
    void bind();
    // Resolves the samples and reads the picture back (rows from the top).
    Image read();
    // The same for a part of it, its bottom-left corner at (x, y) (OpenGL's way).
    Image read(int x, int y, int width, int height);
    // Resolves the samples into another framebuffer (0: a window's), its bottom-left corner at
    // (x, y) there; that framebuffer is bound afterwards.
    void resolve_into(unsigned framebuffer, int x, int y);

  private:
    int width_, height_, samples_;
    bool complete_ = false;
    unsigned draw_framebuffer_ = 0, colour_ = 0, depth_ = 0;
    unsigned resolve_framebuffer_ = 0, resolve_colour_ = 0;
    std::vector<std::uint8_t> bottom_up_;  // kept: a video reads one picture after another
};

}  // namespace mien
