#include "cli/head_stills.h"

#include <algorithm>
#include <ostream>

#include "cli/face_choice.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/gaze.h"
#include "source/diagnostic.h"

#if MIEN_HAVE_GRAPHICS
#include "render/lights.h"
#endif

namespace mien::cli {

#if MIEN_HAVE_GRAPHICS

struct HeadStills::State {
    ChosenFace face;  // with a rig
    Pose pose;
    Bounds rest_bounds;
    std::unique_ptr<HeadlessRenderer> renderer;
};

HeadStills::HeadStills(std::unique_ptr<State> state) : state_(std::move(state)) {}
HeadStills::~HeadStills() = default;

std::unique_ptr<HeadStills> HeadStills::create(const Arguments& args, VerbContext& context,
                                               int& exit_code) {
    std::optional<ChosenFace> face = choose_face(args, context, false, exit_code);
    if (!face)
        return nullptr;
    if (!face->rig) {
        context.report() << "'" << face->name
                         << "' has no landmarks, so it cannot show expressions; give them with "
                            "--landmarks FILE\n";
        exit_code = kExitInputErrors;
        return nullptr;
    }
    std::vector<Diagnostic> diagnostics;
    auto renderer = HeadlessRenderer::create(diagnostics);
    if (!renderer) {
        context.err << format_diagnostics(diagnostics, {context.colour, false});
        context.report() << "no offscreen OpenGL context, so nothing is rendered\n";
        exit_code = kExitUnavailable;
        return nullptr;
    }
    auto state = std::make_unique<State>();
    state->face = std::move(*face);
    state->pose = make_pose(*state->face.rig);
    state->rest_bounds = head_bounds(state->face.model, rest_pose(state->face.model));
    state->renderer = std::move(renderer);
    state->renderer->set_model(state->face.model);
    return std::unique_ptr<HeadStills>(new HeadStills(std::move(state)));
}

const FaceModel& HeadStills::model() const {
    return state_->face.model;
}
const FaceLandmarks& HeadStills::landmarks() const {
    return state_->face.rig->landmarks;
}
const std::string& HeadStills::name() const {
    return state_->face.name;
}
const Bounds& HeadStills::rest_bounds() const {
    return state_->rest_bounds;
}

void HeadStills::pose_for(const AuFrame& frame) {
    state_->face.pose_for(frame, state_->pose);
    state_->renderer->set_pose(state_->pose);
}

Image HeadStills::render(const AuFrame& frame, const StillOptions& options) {
    const float aspect = float(std::max(options.width, 1)) / float(std::max(options.height, 1));
    return render(frame, options, frame_view(state_->rest_bounds, options.view, aspect));
}

Image HeadStills::render(const AuFrame& frame, const StillOptions& options, const Camera& camera) {
    // Stills are portraits: the eyes look at the camera unless the frame turns them.
    AuFrame shown = frame;
    look_toward(*state_->face.rig, camera.eye - camera.target, shown);
    pose_for(shown);
    return state_->renderer->render(options, camera, studio_lights(camera));
}

#endif

}  // namespace mien::cli
