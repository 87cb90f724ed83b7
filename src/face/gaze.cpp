#include "face/gaze.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace mien {
namespace {

// How far one unit of `motion` turns the eyes along the wanted turn (radians per intensity), on
// the axis the turn is about: yaw or pitch.
float along(const EyeMotion& motion, bool yaw) {
    return yaw ? motion.yaw : motion.pitch;
}

}  // namespace

bool look_toward(const FaceRig& rig, glm::vec3 direction, AuFrame& frame) {
    if (rig.data.eyes.empty() || glm::length(direction) <= 0.0f)
        return false;
    for (const EyeMotion& e : rig.data.eyes)
        if (frame.get(e.au, Side::both) > 0.0f)
            return false;
    const glm::vec3 d = glm::normalize(rig.frame.direction_to_frame(direction));
    // The face frame's yaw is positive toward the subject's left (+X), pitch positive up.
    float wanted[2] = {std::atan2(d.x, d.z), std::asin(std::clamp(d.y, -1.0f, 1.0f))};
    // The eyes turn in the head, which the frame may turn too.
    for (const HeadMotion& h : rig.data.head) {
        const float t = frame.get(h.au, Side::both);
        wanted[0] -= t * h.yaw;
        wanted[1] -= t * h.pitch;
    }
    bool added = false;
    for (int axis = 0; axis < 2; ++axis) {
        const bool yaw = axis == 0;
        if (std::fabs(wanted[axis]) < 1e-4f)
            continue;
        // The motion that turns the most the wanted way, about this axis alone.
        const EyeMotion* best = nullptr;
        for (const EyeMotion& e : rig.data.eyes) {
            const float other = yaw ? e.pitch : e.yaw;
            const float turn = along(e, yaw) * (wanted[axis] > 0.0f ? 1.0f : -1.0f);
            if (other == 0.0f && turn > 0.0f && (!best || turn > std::fabs(along(*best, yaw))))
                best = &e;
        }
        if (!best)
            continue;
        frame.set(best->au, Side::both, std::min(1.0f, wanted[axis] / along(*best, yaw)));
        added = true;
    }
    return added;
}

}  // namespace mien
