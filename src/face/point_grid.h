#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace mien {

// Nearest-point queries over a fixed point set: a uniform grid of buckets (a cell holds the
// indices of the points inside it), searched in growing shells of cells. Faces are surfaces
// of roughly even density, for which a grid is as fast as a kd-tree and far simpler. The points
// are copied; the grid is immutable after construction.
class PointGrid {
  public:
    // `points_per_cell` sets the cell size from the points' bounding box (about that many points
    // per occupied cell for a surface).
    explicit PointGrid(std::vector<glm::vec3> points, float points_per_cell = 8.0f);

    // Index of the point nearest to `query` within `max_distance`, or -1 when there is none.
    std::int64_t nearest(glm::vec3 query, float max_distance) const;

    const std::vector<glm::vec3>& points() const { return points_; }
    float cell_size() const { return cell_; }

  private:
    std::vector<glm::vec3> points_;
    glm::vec3 origin_{0.0f};
    float cell_ = 1.0f;
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::uint32_t> first_;  // per cell, into order_ (size cells + 1)
    std::vector<std::uint32_t> order_;  // point indices sorted by cell
};

}  // namespace mien
