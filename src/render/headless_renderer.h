#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "face/face_model.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/lights.h"
#include "render/renderer.h"
#include "source/diagnostic.h"

// Stills without a display: an offscreen context, the renderer and a picture to draw into, kept
// together so that rendering many poses (a gallery, a video) pays for the context once.
namespace mien {

struct StillOptions {
    int width = 800;  // pixels of the written picture
    int height = 800;
    ViewPreset view = ViewPreset::front;
    // Anti-aliasing: MSAA samples per pixel (clamped to what the driver offers; llvmpipe has 4)
    // times supersampling: the picture is drawn `supersample` times larger in each direction and
    // box-filtered down.
    int samples = 4;
    int supersample = 2;
    Background background;
};

class Renderer;
class OffscreenContext;
class RenderTarget;

class HeadlessRenderer {
  public:
    // nullptr with an error diagnostic when no offscreen OpenGL 3.3 context can be made.
    static std::unique_ptr<HeadlessRenderer> create(std::vector<Diagnostic>& diagnostics);
    ~HeadlessRenderer();

    void set_model(const FaceModel& model);  // shows its rest pose
    bool set_pose(const Pose& pose);         // false when the layout is not the model's
    // Frames the head for options.view and draws it with the studio lights.
    // An empty image when the driver cannot make a picture of that size.
    Image render(const StillOptions& options);
    // The same with a camera and lights of the caller's choosing.
    Image render(const StillOptions& options, const Camera& camera, const Lights& lights);

    // Frames of a sequence (a video), pipelined: draws this frame and returns the one drawn by
    // the call before (nullopt on the first call), so that llvmpipe's threads rasterise a frame
    // while the caller deforms and submits the next. finish_sequence() returns the last frame
    // drawn (nullopt when there is none) and ends the sequence. An empty image when the driver
    // cannot make a picture of that size.
    std::optional<Image> render_next(const StillOptions& options, const Camera& camera,
                                     const Lights& lights);
    std::optional<Image> finish_sequence();
    // The part of the picture last returned (by render, render_next or finish_sequence) where
    // the face can be; the rest of it is the background. Empty when the face was out of view.
    PixelRect face_part_of_last_picture() const { return last_face_part_; }

    Renderer& renderer() { return *renderer_; }
    const OffscreenContext& context() const { return *context_; }

  private:
    HeadlessRenderer() = default;
    std::unique_ptr<OffscreenContext> context_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<RenderTarget> target_;
    // render_next's two pictures: one being drawn, one waiting to be read back.
    std::unique_ptr<RenderTarget> sequence_targets_[2];
    int sequence_next_ = 0;
    bool sequence_pending_ = false;  // sequence_targets_[1 - sequence_next_] awaits reading
    Viewport sequence_covered_[2];   // what the face covers in each
    int sequence_factor_ = 1;

    // The background drawn once, at the size pictures are drawn (before any downsampling), for
    // laying the face over: llvmpipe would otherwise shade every pixel of it again each frame.
    Image background_picture_;
    PixelRect last_face_part_;
    Background background_drawn_;
    // Makes background_picture_ the background for `options` at `target`'s size, drawing it into
    // `target` when it is not the one already kept (which overwrites what `target` held).
    void keep_background(RenderTarget& target, const StillOptions& options);
    // Reads `covered` of `target` back, lays it over the background, then downsamples.
    Image read_picture(RenderTarget& target, const Viewport& covered, int factor);

    // `target`, made anew when the picture's size or samples change; nullptr when the driver
    // cannot make it.
    RenderTarget* target_for(std::unique_ptr<RenderTarget>& target, const StillOptions& options,
                             int factor);
};

}  // namespace mien
