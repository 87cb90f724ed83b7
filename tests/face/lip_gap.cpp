#include "face/lip_gap.h"

#include <algorithm>
#include <cmath>

namespace mien::testing {

float lip_gap(const FaceRig& rig, const Pose& pose) {
    const auto skin = static_cast<std::size_t>(rig.skin_part);
    const auto& rest = rig.rest_positions[skin];
    const auto& posed = pose.positions[skin];
    const float stomion = rig.landmarks[Landmark::stomion].y;
    float upper = 1.0f, lower = -1.0f;
    for (std::size_t i = 0; i < rest.size(); ++i) {
        if (std::fabs(rest[i].x) > 0.001f || rest[i].z < 0.02f ||
            std::fabs(rest[i].y - stomion) > 0.01f)
            continue;
        if (rest[i].y >= stomion)
            upper = std::min(upper, posed[i].y);
        else
            lower = std::max(lower, posed[i].y);
    }
    return upper - lower;
}

}  // namespace mien::testing
