#include "render/texture.h"

#include <utility>

#include "render/gl.h"

namespace mien {

Texture::Texture(const Image& image) {
    upload(image);
}

Texture::Texture(Texture&& other) noexcept
    : id_(std::exchange(other.id_, 0u)),
      width_(std::exchange(other.width_, 0)),
      height_(std::exchange(other.height_, 0)) {}

Texture& Texture::operator=(Texture&& other) noexcept {
    if (this != &other) {
        release();
        id_ = std::exchange(other.id_, 0u);
        width_ = std::exchange(other.width_, 0);
        height_ = std::exchange(other.height_, 0);
    }
    return *this;
}

void Texture::upload(const Image& image) {
    if (image.empty()) {
        release();
        return;
    }
    if (id_ == 0)
        glGenTextures(1, &id_);
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    glBindTexture(GL_TEXTURE_2D, id_);
    // Rows of any width: RGBA rows are 4-byte aligned anyway, but the unpack state is global and
    // another user may have changed it.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    // Plain RGBA8, not sRGB: ImGui draws into a framebuffer without sRGB conversion, so the
    // picture's encoded bytes must reach it unchanged.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image.rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    width_ = image.width;
    height_ = image.height;
}

void Texture::release() {
    if (id_ != 0)
        glDeleteTextures(1, &id_);
    id_ = 0;
    width_ = 0;
    height_ = 0;
}

}  // namespace mien
