#include "face/term_direction.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "face/face_rig_build.h"

namespace mien {

glm::vec3 term_centre_direction(const LinearTerm& term) {
    return rig_build::term_direction(term, term.centre);  // the rig's own ψ, at the centre
}

glm::vec2 angles_of_direction(glm::vec3 direction, float keep_alpha) {
    const float length = glm::length(direction);
    if (!(length > 0.0f))
        return {keep_alpha, 0.0f};
    const glm::vec3 d = direction / length;
    const float beta = std::asin(std::clamp(d.y, -1.0f, 1.0f));
    const bool vertical = std::hypot(d.x, d.z) < 1e-6f;
    return {vertical ? keep_alpha : std::atan2(d.z, d.x), beta};
}

}  // namespace mien
