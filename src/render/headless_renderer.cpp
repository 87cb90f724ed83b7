#include "render/headless_renderer.h"

#include <algorithm>

#include "render/offscreen_context.h"
#include "render/render_target.h"
#include "render/renderer.h"

namespace mien {

std::unique_ptr<HeadlessRenderer> HeadlessRenderer::create(std::vector<Diagnostic>& diagnostics) {
    std::unique_ptr<HeadlessRenderer> h(new HeadlessRenderer());
    h->context_ = OffscreenContext::create(diagnostics);
    if (!h->context_)
        return nullptr;
    h->renderer_ = Renderer::create(diagnostics);
    if (!h->renderer_)
        return nullptr;
    return h;
}

HeadlessRenderer::~HeadlessRenderer() {
    // GL objects go while their context is still current.
    if (context_)
        context_->make_current();
    target_.reset();
    sequence_targets_[0].reset();
    sequence_targets_[1].reset();
    renderer_.reset();
}

void HeadlessRenderer::set_model(const FaceModel& model) {
    context_->make_current();
    renderer_->upload(model);
}

bool HeadlessRenderer::set_pose(const Pose& pose) {
    context_->make_current();
    return renderer_->update(pose);
}

Image HeadlessRenderer::render(const StillOptions& options) {
    const float aspect = float(std::max(options.width, 1)) / float(std::max(options.height, 1));
    const Camera camera = frame_view(renderer_->framing_bounds(), options.view, aspect);
    return render(options, camera, studio_lights(camera));
}

RenderTarget* HeadlessRenderer::target_for(std::unique_ptr<RenderTarget>& target,
                                           const StillOptions& options, int factor) {
    const int width = std::max(options.width, 1) * factor;
    const int height = std::max(options.height, 1) * factor;
    if (!target || target->width() != width || target->height() != height ||
        target->samples() != std::clamp(options.samples, 1, context_->max_samples())) {
        target.reset();
        target = std::make_unique<RenderTarget>(width, height, options.samples);
    }
    return target->complete() ? target.get() : nullptr;
}

Image HeadlessRenderer::render(const StillOptions& options, const Camera& camera,
                               const Lights& lights) {
    context_->make_current();
    const int factor = std::clamp(options.supersample, 1, 4);
    RenderTarget* target = target_for(target_, options, factor);
    if (!target)
        return {};
    keep_background(*target, options);
    target->bind();
    const Viewport covered =
        renderer_->draw_face(camera, lights, Viewport{0, 0, target->width(), target->height()});
    return read_picture(*target, covered, factor);
}

void HeadlessRenderer::keep_background(RenderTarget& target, const StillOptions& options) {
    if (background_picture_.width == target.width() &&
        background_picture_.height == target.height() && background_drawn_ == options.background)
        return;
    target.bind();
    renderer_->draw_background(Viewport{0, 0, target.width(), target.height()}, options.background);
    background_picture_ = target.read();
    background_drawn_ = options.background;
}

Image HeadlessRenderer::read_picture(RenderTarget& target, const Viewport& covered, int factor) {
    Image picture = background_picture_;
    last_face_part_ = {};
    if (covered.width > 0 && covered.height > 0) {
        const Image face = target.read(covered.x, covered.y, covered.width, covered.height);
        const int top = target.height() - covered.y - covered.height;
        composite_over(face, picture, covered.x, top);
        // In the downsampled picture: every pixel a covered one went into.
        const int x0 = covered.x / factor, y0 = top / factor;
        const int x1 = (covered.x + covered.width + factor - 1) / factor;
        const int y1 = (top + covered.height + factor - 1) / factor;
        last_face_part_ = {x0, y0, x1 - x0, y1 - y0};
    }
    return downsample(std::move(picture), factor);
}

std::optional<Image> HeadlessRenderer::render_next(const StillOptions& options,
                                                   const Camera& camera, const Lights& lights) {
    context_->make_current();
    const int factor = std::clamp(options.supersample, 1, 4);
    RenderTarget* target = target_for(sequence_targets_[sequence_next_], options, factor);
    if (!target)
        return Image{};
    renderer_->set_shadow_maps(2);
    // Drawn into this frame's picture, not the one waiting to be read back.
    keep_background(*target, options);
    target->bind();
    sequence_covered_[sequence_next_] =
        renderer_->draw_face(camera, lights, Viewport{0, 0, target->width(), target->height()});
    // Reading the last frame back now waits only for its own rasterisation, while this frame's
    // triangles queue up behind it.
    std::optional<Image> previous = finish_sequence();
    sequence_factor_ = factor;
    sequence_pending_ = true;
    sequence_next_ = 1 - sequence_next_;
    return previous;
}

std::optional<Image> HeadlessRenderer::finish_sequence() {
    if (!sequence_pending_)
        return std::nullopt;
    context_->make_current();
    sequence_pending_ = false;
    const int last = 1 - sequence_next_;
    return read_picture(*sequence_targets_[last], sequence_covered_[last], sequence_factor_);
}

}  // namespace mien
