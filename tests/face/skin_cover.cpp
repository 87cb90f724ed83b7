#include "face/skin_cover.h"

#include <algorithm>
#include <cmath>

namespace mien::testing {

bool covered_by(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                glm::vec3 q) {
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::vec3 a = positions[indices[t]], b = positions[indices[t + 1]],
                        c = positions[indices[t + 2]];
        if (std::max({a.z, b.z, c.z}) < q.z)
            continue;
        if (std::min({a.x, b.x, c.x}) > q.x || std::max({a.x, b.x, c.x}) < q.x)
            continue;
        if (std::min({a.y, b.y, c.y}) > q.y || std::max({a.y, b.y, c.y}) < q.y)
            continue;
        const float d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
        if (std::fabs(d) < 1e-14f)
            continue;
        const float w0 = ((b.y - c.y) * (q.x - c.x) + (c.x - b.x) * (q.y - c.y)) / d;
        const float w1 = ((c.y - a.y) * (q.x - c.x) + (a.x - c.x) * (q.y - c.y)) / d;
        const float w2 = 1.0f - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0)
            continue;
        if (w0 * a.z + w1 * b.z + w2 * c.z > q.z)
            return true;
    }
    return false;
}

}  // namespace mien::testing
