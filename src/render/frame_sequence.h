#pragma once

#include <functional>
#include <optional>

#include "render/camera.h"
#include "render/headless_renderer.h"
#include "render/image.h"
#include "render/lights.h"

// The frame loop of a video or an image sequence, the one `mien render` and `mien batch` share:
// pose a frame, draw it pipelined (HeadlessRenderer::render_next), hand the picture before it
// on, and the last one after the loop.
namespace mien {

struct FrameSequenceCalls {
    // Sets frame `index`'s pose on the renderer (and its shadow caster's, when it has one).
    std::function<void(int index)> pose;
    // Takes frame `index`'s picture; `changed` is where it can differ from the picture before
    // (nullopt for the first). False stops the sequence (the picture was not written).
    std::function<bool(Image picture, int index, std::optional<PixelRect> changed)> deliver;
    // Asked before each frame is posed; false stops the sequence there (an interrupt). Optional.
    std::function<bool()> keep_going;
    // Told when a frame's "draw + read back" stage ends, for per-stage timings. Optional.
    std::function<void(const char* stage)> lap;
};

enum class SequenceEnd {
    complete,       // every frame delivered
    stopped,        // keep_going said no
    no_picture,     // the driver could not make a picture of that size
    not_delivered,  // deliver said no
};

struct SequenceOutcome {
    SequenceEnd end = SequenceEnd::complete;
    int delivered = 0;  // frames handed to deliver and taken
};

// Draws frames 0 .. frame_count-1 with one camera and one set of lights, each picture handed to
// `calls.deliver` in order.
SequenceOutcome render_frame_sequence(HeadlessRenderer& renderer, int frame_count,
                                      const StillOptions& still, const Camera& camera,
                                      const Lights& lights, const FrameSequenceCalls& calls);

}  // namespace mien
