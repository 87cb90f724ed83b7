#pragma once

#include "render/image.h"

// A picture on the GPU, for the player's UI (ImGui::Image) to draw. Needs a current OpenGL 3.3
// context for everything but default construction and moves, and must be released while that
// context is still current (the owner destroys it before the window goes).
namespace mien {

class Texture {
  public:
    Texture() = default;
    // Uploads `image`; with mipmaps, so that a 200 px picture shown at 64 px does not shimmer.
    explicit Texture(const Image& image);
    ~Texture() { release(); }
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;

    // Replaces the contents (and size), keeping the same texture name when there is one.
    void upload(const Image& image);
    void release();

    bool valid() const { return id_ != 0; }
    unsigned id() const { return id_; }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    unsigned id_ = 0;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace mien
