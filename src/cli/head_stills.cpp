#include "cli/head_stills.h"

#include <algorithm>
#include <ostream>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/rig_data.h"
#include "source/diagnostic.h"

#if MIEN_HAVE_GRAPHICS
#include "render/lights.h"
#endif

namespace mien::cli {

#if MIEN_HAVE_GRAPHICS

struct HeadStills::State {
    const DefaultHead* head = nullptr;
    FaceRig rig;
    Pose pose;
    Bounds rest_bounds;
    std::unique_ptr<HeadlessRenderer> renderer;
};

HeadStills::HeadStills(std::unique_ptr<State> state) : state_(std::move(state)) {}
HeadStills::~HeadStills() = default;

std::unique_ptr<HeadStills> HeadStills::create(VerbContext& context, std::string_view verb,
                                               int& exit_code) {
    const RigDataResult& rig_data = default_rig_data();
    if (!rig_data.ok()) {
        context.err << format_diagnostics(rig_data.diagnostics, {context.colour, true});
        exit_code = kExitInputErrors;
        return nullptr;
    }
    std::vector<Diagnostic> diagnostics;
    auto renderer = HeadlessRenderer::create(diagnostics);
    if (!renderer) {
        context.err << format_diagnostics(diagnostics, {context.colour, false});
        context.err << "mien " << verb << ": no offscreen OpenGL context, so nothing is rendered\n";
        exit_code = kExitUnavailable;
        return nullptr;
    }
    auto state = std::make_unique<State>();
    state->head = &default_head();
    state->rig = FaceRig::build(state->head->model, state->head->landmarks, rig_data.data);
    state->pose = make_pose(state->rig);
    state->rest_bounds = head_bounds(state->head->model, rest_pose(state->head->model));
    state->renderer = std::move(renderer);
    state->renderer->set_model(state->head->model);
    return std::unique_ptr<HeadStills>(new HeadStills(std::move(state)));
}

const FaceModel& HeadStills::model() const {
    return state_->head->model;
}
const FaceLandmarks& HeadStills::landmarks() const {
    return state_->head->landmarks;
}
const Bounds& HeadStills::rest_bounds() const {
    return state_->rest_bounds;
}

void HeadStills::pose_for(const AuFrame& frame) {
    deform(state_->rig, frame, state_->pose);
    state_->renderer->set_pose(state_->pose);
}

Image HeadStills::render(const AuFrame& frame, const StillOptions& options) {
    const float aspect = float(std::max(options.width, 1)) / float(std::max(options.height, 1));
    return render(frame, options, frame_view(state_->rest_bounds, options.view, aspect));
}

Image HeadStills::render(const AuFrame& frame, const StillOptions& options, const Camera& camera) {
    pose_for(frame);
    return state_->renderer->render(options, camera, studio_lights(camera));
}

#endif

}  // namespace mien::cli
