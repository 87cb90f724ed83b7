#pragma once

#include <cstddef>
#include <vector>

namespace mien {

// The x that minimises |A x - y|² + Σ ridge[i] x[i]² with low[i] <= x[i] <= high[i]: a small
// dense problem (ARKit's 52 weights, a few dozen unknowns) solved exactly by a primal active-set
// method (the free unknowns' normal equations by LDLᵀ; a step that would leave the box stops at
// the first bound it meets, which then holds that unknown; a held unknown whose gradient points
// into the box is freed). With every ridge > 0 the problem is strictly convex: one minimum, found
// in finitely many steps. The ridges also choose among unknowns that explain the same weights:
// the cheaper one is used first.
//
// `columns[j]` is A's column j (all of length y.size()). Eigen stays inside the .cpp.
struct BoundedLeastSquares {
    std::vector<std::vector<double>> columns;
    std::vector<double> low, high;  // one per column; low <= high
    std::vector<double> ridge;      // one per column, > 0

    // Forms AᵀA + ridge once: call after setting the fields, before solving.
    void prepare();
    // `start`, when given (one value per column, e.g. the last frame's answer), is where the
    // search begins: the unknowns inside their bounds there start free. Frames of a take change
    // little, so a start near the answer saves most of the steps.
    std::vector<double> solve(const std::vector<double>& y,
                              const std::vector<double>* start = nullptr) const;

  private:
    std::vector<double> gram_;  // AᵀA + ridge, n × n, column-major
};

}  // namespace mien
