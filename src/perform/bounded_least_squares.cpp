#include "perform/bounded_least_squares.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace mien {

void BoundedLeastSquares::prepare() {
    const std::size_t n = columns.size();
    gram_.assign(n * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i; j < n; ++j) {
            double dot = 0;
            for (std::size_t k = 0; k < columns[i].size() && k < columns[j].size(); ++k)
                dot += columns[i][k] * columns[j][k];
            gram_[i * n + j] = gram_[j * n + i] = dot;
        }
        gram_[i * n + i] += ridge[i];
    }
}

std::vector<double> BoundedLeastSquares::solve(const std::vector<double>& y,
                                               const std::vector<double>* start) const {
    const auto n = static_cast<Eigen::Index>(columns.size());
    const Eigen::Map<const Eigen::MatrixXd> q(gram_.data(), n, n);
    Eigen::VectorXd b(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const auto& column = columns[static_cast<std::size_t>(j)];
        double dot = 0;
        for (std::size_t k = 0; k < y.size() && k < column.size(); ++k)
            dot += column[k] * y[k];
        b(j) = dot;
    }

    const auto lo = [&](Eigen::Index j) { return low[static_cast<std::size_t>(j)]; };
    const auto hi = [&](Eigen::Index j) { return high[static_cast<std::size_t>(j)]; };
    // Start at a feasible point: every unknown held at its lower bound, or the start given,
    // clamped, its unknowns inside their bounds free.
    Eigen::VectorXd x(n);
    std::vector<bool> free(static_cast<std::size_t>(n), false);
    for (Eigen::Index j = 0; j < n; ++j) {
        x(j) = lo(j);
        if (start && static_cast<Eigen::Index>(start->size()) == n) {
            x(j) = std::clamp((*start)[static_cast<std::size_t>(j)], lo(j), hi(j));
            free[static_cast<std::size_t>(j)] = x(j) > lo(j) && x(j) < hi(j);
        }
    }
    // Each step frees one unknown or holds one: 4n + 8 steps are far more than any mapping's
    // problem takes; the cap only bounds a degenerate case.
    for (Eigen::Index step = 0; step < 4 * n + 8; ++step) {
        std::vector<Eigen::Index> f;
        for (Eigen::Index j = 0; j < n; ++j) {
            if (free[static_cast<std::size_t>(j)])
                f.push_back(j);
        }
        if (!f.empty()) {
            const auto nf = static_cast<Eigen::Index>(f.size());
            Eigen::MatrixXd qff(nf, nf);
            Eigen::VectorXd rhs(nf);
            for (Eigen::Index r = 0; r < nf; ++r) {
                rhs(r) = b(f[r]);
                for (Eigen::Index j = 0; j < n; ++j) {
                    if (!free[static_cast<std::size_t>(j)])
                        rhs(r) -= q(f[r], j) * x(j);
                }
                for (Eigen::Index c = 0; c < nf; ++c)
                    qff(r, c) = q(f[r], f[c]);
            }
            const Eigen::VectorXd z = qff.ldlt().solve(rhs);
            // The longest step toward z that stays in the box, and the unknown that stops it.
            double alpha = 1;
            Eigen::Index blocking = -1;
            bool blocked_low = false;
            for (Eigen::Index r = 0; r < nf; ++r) {
                const Eigen::Index j = f[r];
                const double d = z(r) - x(j);
                if (d < 0 && z(r) < lo(j)) {
                    const double t = (lo(j) - x(j)) / d;
                    if (t < alpha) {
                        alpha = t;
                        blocking = j;
                        blocked_low = true;
                    }
                } else if (d > 0 && z(r) > hi(j)) {
                    const double t = (hi(j) - x(j)) / d;
                    if (t < alpha) {
                        alpha = t;
                        blocking = j;
                        blocked_low = false;
                    }
                }
            }
            for (Eigen::Index r = 0; r < nf; ++r)
                x(f[r]) = std::clamp(x(f[r]) + alpha * (z(r) - x(f[r])), lo(f[r]), hi(f[r]));
            if (blocking >= 0) {
                x(blocking) = blocked_low ? lo(blocking) : hi(blocking);
                free[static_cast<std::size_t>(blocking)] = false;
                continue;
            }
        }
        // At the minimum over the free unknowns: free the held unknown whose gradient most
        // wants it inside the box, if any does.
        const Eigen::VectorXd gradient = q * x - b;
        Eigen::Index release = -1;
        double most = 1e-12;
        for (Eigen::Index j = 0; j < n; ++j) {
            if (free[static_cast<std::size_t>(j)] || !(hi(j) > lo(j)))
                continue;
            const double want = x(j) <= lo(j) ? -gradient(j) : gradient(j);
            if (want > most) {
                most = want;
                release = j;
            }
        }
        if (release < 0)
            break;
        free[static_cast<std::size_t>(release)] = true;
    }
    return {x.data(), x.data() + n};
}

}  // namespace mien
