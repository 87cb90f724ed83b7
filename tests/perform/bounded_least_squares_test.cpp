// The bounded least squares under the ARKit mapping's inverse: exact where nothing binds, on the
// bounds where the data push past them, and at a minimum (the optimality conditions hold) on
// random problems.
#include "perform/bounded_least_squares.h"

#include <gtest/gtest.h>

#include <random>

namespace mien {
namespace {

BoundedLeastSquares problem(std::vector<std::vector<double>> columns, double high = 1) {
    BoundedLeastSquares p;
    p.columns = std::move(columns);
    p.low.assign(p.columns.size(), 0.0);
    p.high.assign(p.columns.size(), high);
    p.ridge.assign(p.columns.size(), 1e-12);
    p.prepare();
    return p;
}

TEST(BoundedLeastSquares, SolvesExactlyInsideTheBox) {
    const BoundedLeastSquares p = problem({{1, 0, 1}, {0, 2, 1}});
    const std::vector<double> x = p.solve({0.3, 1.0, 0.8});  // 0.3 a + 0.5 b
    ASSERT_EQ(x.size(), 2u);
    EXPECT_NEAR(x[0], 0.3, 1e-9);
    EXPECT_NEAR(x[1], 0.5, 1e-9);
}

TEST(BoundedLeastSquares, HoldsAtTheBoundsTheDataPushPast) {
    const BoundedLeastSquares p = problem({{1, 0}, {0, 1}});
    const std::vector<double> x = p.solve({-0.4, 1.7});
    EXPECT_EQ(x[0], 0.0);
    EXPECT_EQ(x[1], 1.0);
}

TEST(BoundedLeastSquares, TheCheaperUnknownExplainsWhatBothCould) {
    // Column 0 is columns 1 and 2 together: the ridge decides.
    BoundedLeastSquares p = problem({{1, 1}, {1, 0}, {0, 1}});
    p.ridge = {1e-9, 1e-5, 1e-5};
    p.prepare();
    std::vector<double> x = p.solve({0.8, 0.8});
    EXPECT_NEAR(x[0], 0.8, 1e-4);
    EXPECT_NEAR(x[1], 0.0, 1e-4);
    // The part that is not on both sides goes to the one side's unknown.
    x = p.solve({0.8, 0.3});
    EXPECT_NEAR(x[0], 0.3, 1e-3);
    EXPECT_NEAR(x[1], 0.5, 1e-3);
    EXPECT_NEAR(x[2], 0.0, 1e-3);
}

TEST(BoundedLeastSquares, RandomProblemsEndAtAMinimum) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> weight(-0.2, 1.0), target(-0.5, 1.5);
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t n = 1 + trial % 12, m = 4 + trial % 20;
        std::vector<std::vector<double>> columns(n, std::vector<double>(m));
        for (auto& column : columns) {
            for (double& w : column)
                w = std::max(0.0, weight(random));
        }
        BoundedLeastSquares p = problem(columns);
        p.ridge.assign(n, 1e-6);
        p.prepare();
        std::vector<double> y(m);
        for (double& v : y)
            v = target(random);
        // From the lower bounds, and from a start elsewhere: the same minimum.
        std::vector<double> start(n);
        for (double& v : start)
            v = target(random);
        const std::vector<double> x = p.solve(y);
        const std::vector<double> again = p.solve(y, &start);
        for (std::size_t j = 0; j < n; ++j)
            ASSERT_NEAR(again[j], x[j], 1e-9) << "trial " << trial;
        // Karush-Kuhn-Tucker: the gradient is 0 where x is inside, points out where it is held.
        std::vector<double> residual(m);
        for (std::size_t k = 0; k < m; ++k) {
            residual[k] = -y[k];
            for (std::size_t j = 0; j < n; ++j)
                residual[k] += columns[j][k] * x[j];
        }
        for (std::size_t j = 0; j < n; ++j) {
            double gradient = p.ridge[j] * x[j];
            for (std::size_t k = 0; k < m; ++k)
                gradient += columns[j][k] * residual[k];
            ASSERT_GE(x[j], 0.0);
            ASSERT_LE(x[j], 1.0);
            if (x[j] > 1e-9 && x[j] < 1 - 1e-9)
                EXPECT_NEAR(gradient, 0.0, 1e-7) << "trial " << trial;
            else if (x[j] <= 1e-9)
                EXPECT_GE(gradient, -1e-7) << "trial " << trial;
            else
                EXPECT_LE(gradient, 1e-7) << "trial " << trial;
        }
    }
}

}  // namespace
}  // namespace mien
