#pragma once

#include <memory>
#include <string>

#include "cli/arguments.h"
#include "cli/verb.h"
#include "face/face_model.h"
#include "face/landmarks.h"
#include "facs/au_frame.h"

#if MIEN_HAVE_GRAPHICS
#include "render/camera.h"
#include "render/headless_renderer.h"
#include "render/image.h"
#endif

// Stills of a head for the verbs that render galleries (`mien lexicon render`, `mien aus
// --gallery`): mien's default head, or the one `--face FILE` names (cli/face_choice.h), its rig
// and one offscreen context, built once and reused for every picture, because building the head
// and the context costs far more than a picture.
namespace mien::cli {

#if MIEN_HAVE_GRAPHICS

class HeadStills {
  public:
    // nullptr when the rig data or the offscreen context cannot be had; the reason is printed
    // on context.err and `exit_code` is set to the verb's exit code for it.
    // `args` may hold --face, --landmarks and --save-landmarks; a face without landmarks cannot
    // show expressions and is refused.
    static std::unique_ptr<HeadStills> create(const Arguments& args, VerbContext& context,
                                              int& exit_code);
    ~HeadStills();

    // The head deformed by `frame`, framed for options.view as the head at rest is (so a head
    // turn or nod shows as motion in the picture, not as a different framing). Empty when the
    // driver cannot make a picture of that size.
    Image render(const AuFrame& frame, const StillOptions& options);
    // The same through a camera of the caller's choosing (lit by the studio lights for it).
    Image render(const AuFrame& frame, const StillOptions& options, const Camera& camera);

    // The head at rest and its landmarks (model units), for framing close-ups, and its name.
    const std::string& name() const;
    const FaceModel& model() const;
    const FaceLandmarks& landmarks() const;
    // The box of the whole head at rest (render/camera.h head_bounds), neck included.
    const Bounds& rest_bounds() const;

  private:
    struct State;
    explicit HeadStills(std::unique_ptr<State> state);
    void pose_for(const AuFrame& frame);
    std::unique_ptr<State> state_;
};

#endif

}  // namespace mien::cli
