#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include <glm/geometric.hpp>

#include "face/au_field.h"
#include "facs/action_unit.h"
#include "support/default_rig.h"

namespace mien {
namespace {

const FaceRig& rig() {
    return test::default_head_rig();
}

// The skin vertex nearest a point of the face frame.
std::uint32_t skin_vertex_near(glm::vec3 frame_point) {
    const auto& ps = rig().rest_positions[static_cast<std::size_t>(rig().skin_part)];
    std::uint32_t best = 0;
    float best_d = 1e30f;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const float d = glm::distance(rig().frame.to_frame(ps[i]), frame_point);
        if (d < best_d) {
            best_d = d;
            best = static_cast<std::uint32_t>(i);
        }
    }
    return best;
}

TEST(AuField, AusDensityPeaksWhereItsTermIsAndPointsItsWay) {
    const AuField field = au_field(rig(), 12);
    const auto& ps = rig().rest_positions[static_cast<std::size_t>(rig().skin_part)];
    ASSERT_EQ(field.density.size(), ps.size());
    ASSERT_GT(field.peak, 0.05f);
    // Near the mouth corner it moves; on the forehead it does not.
    const std::uint32_t corner =
        skin_vertex_near(rig().frame_landmarks[Landmark::mouth_corner_left]);
    const std::uint32_t forehead = skin_vertex_near(glm::vec3(0.0f, 1.2f, 0.4f));
    EXPECT_GT(field.density[corner], 0.3f * field.peak);
    EXPECT_EQ(field.density[forehead], 0.0f);
    EXPECT_EQ(field.direction[forehead], glm::vec3(0.0f));
    // The smile lifts the corner (+Y of the frame) and its direction is a unit vector.
    EXPECT_NEAR(glm::length(field.direction[corner]), 1.0f, 1e-4f);
    EXPECT_GT(rig().frame.direction_to_frame(field.direction[corner]).y, 0.3f);
}

TEST(AuField, NonLinearAusHaveAFieldToo) {
    // The jaw drop moves the chin down; an eye turn moves no skin.
    const AuField jaw = au_field(rig(), 26);
    const std::uint32_t chin = skin_vertex_near(rig().frame_landmarks[Landmark::chin]);
    EXPECT_GT(jaw.density[chin], 0.1f);
    EXPECT_LT(rig().frame.direction_to_frame(jaw.direction[chin]).y, -0.5f);
    const AuField eyes = au_field(rig(), 61);
    EXPECT_EQ(eyes.peak, 0.0f);
    int eyeball = -1;
    for (std::size_t p = 0; p < rig().kinds.size(); ++p)
        if (rig().kinds[p] == PartKind::eye_left)
            eyeball = static_cast<int>(p);
    ASSERT_GE(eyeball, 0);
    EXPECT_GT(au_field(rig(), 61, eyeball).peak, 0.01f);
    // An AU mien does not know moves nothing.
    EXPECT_EQ(au_field(rig(), 3).peak, 0.0f);
}

TEST(AuField, TheAusThatMoveAVertexComeStrongestFirst) {
    const std::uint32_t corner =
        skin_vertex_near(rig().frame_landmarks[Landmark::mouth_corner_left]);
    const auto aus = aus_moving_vertex(rig(), rig().skin_part, corner);
    ASSERT_GE(aus.size(), 3u);
    EXPECT_TRUE(std::is_sorted(aus.begin(), aus.end(),
                               [](const auto& a, const auto& b) { return a.density > b.density; }));
    auto has = [&](int au) {
        return std::any_of(aus.begin(), aus.end(), [&](const auto& a) { return a.au == au; });
    };
    EXPECT_TRUE(has(12));
    EXPECT_TRUE(has(15));
    EXPECT_FALSE(has(1));  // the brow
    // Each density is what au_field gives there.
    for (const AuAtVertex& a : aus)
        EXPECT_FLOAT_EQ(a.density, au_field(rig(), a.au).density[corner]) << "AU" << a.au;
    // A forehead point is moved by the brow AUs, not the smile.
    const auto brow =
        aus_moving_vertex(rig(), rig().skin_part, skin_vertex_near(glm::vec3(0.15f, 0.8f, 0.35f)));
    ASSERT_FALSE(brow.empty());
    EXPECT_TRUE(std::any_of(brow.begin(), brow.end(), [](const auto& a) { return a.au == 1; }));
    EXPECT_TRUE(aus_moving_vertex(rig(), rig().skin_part, 1u << 30).empty());
}

}  // namespace
}  // namespace mien
