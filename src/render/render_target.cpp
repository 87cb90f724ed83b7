#include "render/render_target.h"

#include <algorithm>
#include <cstring>

#include "render/gl.h"

namespace mien {

RenderTarget::RenderTarget(int width, int height, int samples)
    : width_(std::max(width, 1)), height_(std::max(height, 1)) {
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples_ = std::clamp(samples, 1, std::max(max_samples, 1));

    glGenFramebuffers(1, &draw_framebuffer_);
    glGenRenderbuffers(1, &colour_);
    glGenRenderbuffers(1, &depth_);
    glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_ > 1 ? samples_ : 0, GL_RGBA8, width_,
                                     height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_ > 1 ? samples_ : 0,
                                     GL_DEPTH_COMPONENT24, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const bool draw_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    complete_ = draw_ok;
    if (samples_ == 1)
        return;  // read straight from the picture drawn: nothing to resolve

    glGenFramebuffers(1, &resolve_framebuffer_);
    glGenRenderbuffers(1, &resolve_colour_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolve_colour_);
    complete_ = draw_ok && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_);
}

RenderTarget::~RenderTarget() {
    glDeleteFramebuffers(1, &draw_framebuffer_);
    glDeleteFramebuffers(1, &resolve_framebuffer_);
    glDeleteRenderbuffers(1, &colour_);
    glDeleteRenderbuffers(1, &depth_);
    glDeleteRenderbuffers(1, &resolve_colour_);
}

void RenderTarget::bind() {
    glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_);
    glViewport(0, 0, width_, height_);
}

void RenderTarget::resolve_into(unsigned framebuffer, int x, int y) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

Image RenderTarget::read() {
    return read(0, 0, width_, height_);
}

Image RenderTarget::read(int x, int y, int width, int height) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_framebuffer_);
    // Without samples there is nothing to resolve, and the copy would cost llvmpipe a pass
    // over every pixel.
    if (samples_ > 1) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_framebuffer_);
        glBlitFramebuffer(x, y, x + width, y + height, x, y, x + width, y + height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_framebuffer_);
    }
    bottom_up_.resize(std::size_t(width) * std::size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up_.data());
    glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_);
    // OpenGL's rows start at the bottom; pictures start at the top.
    Image image(width, height);
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int r = 0; r < height; ++r) {
        std::memcpy(&image.rgba[static_cast<std::size_t>(r) * row],
                    &bottom_up_[static_cast<std::size_t>(height - 1 - r) * row], row);
    }
    return image;
}

}  // namespace mien
