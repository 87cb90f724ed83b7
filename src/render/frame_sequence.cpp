#include "render/frame_sequence.h"

namespace mien {

SequenceOutcome render_frame_sequence(HeadlessRenderer& renderer, int frame_count,
                                      const StillOptions& still, const Camera& camera,
                                      const Lights& lights, const FrameSequenceCalls& calls) {
    SequenceOutcome outcome;
    PixelRect last_face_part;  // of the picture delivered before
    // Frames are pipelined: each render_next draws one frame and hands back the one before, so
    // the picture that comes back is always frame `outcome.delivered`.
    auto deliver = [&](std::optional<Image> picture) {
        if (calls.lap)
            calls.lap("draw + read back");
        if (!picture)
            return true;
        if (picture->empty()) {
            outcome.end = SequenceEnd::no_picture;
            return false;
        }
        // After the first picture only where the face is or was changes: the background stays.
        const PixelRect face_part = renderer.face_part_of_last_picture();
        const std::optional<PixelRect> changed =
            outcome.delivered == 0 ? std::nullopt
                                   : std::optional(united(face_part, last_face_part));
        last_face_part = face_part;
        if (!calls.deliver(std::move(*picture), outcome.delivered, changed)) {
            outcome.end = SequenceEnd::not_delivered;
            return false;
        }
        ++outcome.delivered;
        return true;
    };
    for (int frame = 0; frame < frame_count; ++frame) {
        if (calls.keep_going && !calls.keep_going()) {
            outcome.end = SequenceEnd::stopped;
            break;
        }
        calls.pose(frame);
        if (!deliver(renderer.render_next(still, camera, lights))) {
            renderer.finish_sequence();  // the frame in flight is dropped
            return outcome;
        }
    }
    deliver(renderer.finish_sequence());
    return outcome;
}

}  // namespace mien
