#include "face/point_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace mien {

PointGrid::PointGrid(std::vector<glm::vec3> points, float points_per_cell)
    : points_(std::move(points)) {
    if (points_.empty())
        return;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& p : points_) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 size = glm::max(hi - lo, glm::vec3(1e-6f));
    // A surface of n points over a box's area: cells of side a hold about a² n / area points.
    const float area = 2.0f * (size.x * size.y + size.y * size.z + size.z * size.x);
    cell_ = std::sqrt(area * points_per_cell / static_cast<float>(points_.size()));
    // Bound the cell count so a degenerate spread (two far clusters) cannot exhaust memory.
    const float max_cells = 4.0f * static_cast<float>(points_.size()) + 64.0f;
    while ((size.x / cell_ + 1) * (size.y / cell_ + 1) * (size.z / cell_ + 1) > max_cells)
        cell_ *= 1.25f;
    origin_ = lo;
    nx_ = static_cast<int>(size.x / cell_) + 1;
    ny_ = static_cast<int>(size.y / cell_) + 1;
    nz_ = static_cast<int>(size.z / cell_) + 1;
    const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
    std::vector<std::uint32_t> cell_of(points_.size());
    first_.assign(cells + 1, 0);
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const glm::ivec3 c = glm::clamp(glm::ivec3((points_[i] - origin_) / cell_), glm::ivec3(0),
                                        glm::ivec3(nx_ - 1, ny_ - 1, nz_ - 1));
        cell_of[i] = static_cast<std::uint32_t>((c.z * ny_ + c.y) * nx_ + c.x);
        ++first_[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c)
        first_[c + 1] += first_[c];
    order_.resize(points_.size());
    std::vector<std::uint32_t> fill(first_.begin(), first_.end() - 1);
    for (std::size_t i = 0; i < points_.size(); ++i)
        order_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

std::int64_t PointGrid::nearest(glm::vec3 query, float max_distance) const {
    if (points_.empty())
        return -1;
    // Clamped so that a query from far away cannot overflow the cell arithmetic.
    const glm::vec3 g = glm::clamp((query - origin_) / cell_, glm::vec3(-1e6f), glm::vec3(1e6f));
    const glm::ivec3 c(static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y)),
                       static_cast<int>(std::floor(g.z)));
    std::int64_t best = -1;
    float best_d2 = max_distance * max_distance;
    // Past the grid's own extent every cell has been seen; the cap also keeps an unbounded
    // max_distance from overflowing.
    const int extent = std::max({std::abs(c.x), std::abs(c.x - nx_), std::abs(c.y),
                                 std::abs(c.y - ny_), std::abs(c.z), std::abs(c.z - nz_)}) +
                       1;
    const float rings = std::ceil(max_distance / cell_) + 1.0f;
    const int max_ring = rings < static_cast<float>(extent) ? static_cast<int>(rings) : extent;
    for (int ring = 0; ring <= max_ring; ++ring) {
        // Every point in ring r is at least (r - 1) cells away from the query.
        const float reach = static_cast<float>(ring - 1) * cell_;
        if (ring > 0 && reach > 0.0f && reach * reach > best_d2)
            break;
        for (int z = c.z - ring; z <= c.z + ring; ++z) {
            if (z < 0 || z >= nz_)
                continue;
            for (int y = c.y - ring; y <= c.y + ring; ++y) {
                if (y < 0 || y >= ny_)
                    continue;
                const bool shell_yz = std::abs(z - c.z) == ring || std::abs(y - c.y) == ring;
                for (int x = c.x - ring; x <= c.x + ring; x += (shell_yz ? 1 : 2 * ring)) {
                    if (x >= 0 && x < nx_) {
                        const std::size_t cell = static_cast<std::size_t>((z * ny_ + y) * nx_ + x);
                        for (std::uint32_t k = first_[cell]; k < first_[cell + 1]; ++k) {
                            const glm::vec3 d = points_[order_[k]] - query;
                            const float d2 = glm::dot(d, d);
                            if (d2 < best_d2) {
                                best_d2 = d2;
                                best = order_[k];
                            }
                        }
                    }
                    if (ring == 0)
                        break;
                }
            }
        }
    }
    return best;
}

}  // namespace mien
