#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

// For tests that ask whether lids or lips hide what is behind them.
namespace mien::testing {

// Whether a ray from `q` toward +Z (toward a viewer in front of the face) meets one of the
// triangles.
bool covered_by(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                glm::vec3 q);

}  // namespace mien::testing
