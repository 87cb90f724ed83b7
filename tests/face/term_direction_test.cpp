#include "face/term_direction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "face/au_field.h"
#include "support/default_rig.h"

namespace mien {
namespace {

TEST(TermDirection, AnglesAndDirectionGoBothWays) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> alpha(-3.1f, 3.1f), beta(-1.5f, 1.5f);
    for (int i = 0; i < 1000; ++i) {
        LinearTerm t;
        t.angles = {alpha(random), beta(random)};
        const glm::vec3 d = term_centre_direction(t);
        EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
        const glm::vec2 back = angles_of_direction(3.0f * d);
        EXPECT_NEAR(back.x, t.angles.x, 1e-4f);
        EXPECT_NEAR(back.y, t.angles.y, 1e-4f);
    }
    // Straight up decides no α: the one given stays; no direction keeps it too.
    EXPECT_NEAR(angles_of_direction({0, 2, 0}, 0.7f).x, 0.7f, 1e-6f);
    EXPECT_NEAR(angles_of_direction({0, 2, 0}, 0.7f).y, std::numbers::pi_v<float> / 2, 1e-6f);
    EXPECT_EQ(angles_of_direction({0, 0, 0}, 0.2f), glm::vec2(0.2f, 0.0f));
}

// The direction is the one the rig moves the skin by: a lone AU12 term without a gradient,
// turned to new angles, moves the skin near its centre along term_centre_direction.
TEST(TermDirection, IsTheWayTheRigMovesTheSkin) {
    RigData data = default_rig_data().data;
    LinearTerm term;
    for (const LinearTerm& t : data.terms)
        if (t.au == 12 && !t.mirror_copy) {
            term = t;
            break;
        }
    ASSERT_EQ(term.au, 12);
    term.mirrored = false;
    term.side = RigSide::both;
    term.gradient = glm::mat2x3(0.0f);
    term.angles = {0.4f, 0.9f};
    data.terms = {term};
    const FaceRig rig = FaceRig::build(default_head().model, default_head().landmarks, data);
    const AuField field = au_field(rig, 12);
    ASSERT_GT(field.peak, 0.0f);
    std::size_t strongest = 0;
    for (std::size_t v = 0; v < field.density.size(); ++v)
        if (field.density[v] > field.density[strongest])
            strongest = v;
    const glm::vec3 moved = rig.frame.direction_to_frame(field.direction[strongest]);
    EXPECT_GT(glm::dot(glm::normalize(moved), term_centre_direction(term)), 0.999f);
}

}  // namespace
}  // namespace mien
