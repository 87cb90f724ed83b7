#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/lip_gap.h"
#include "face/rig_data.h"
#include "face/skin_cover.h"
#include "facs/action_unit.h"

namespace mien {
namespace {

const MeshPart& part_of(const FaceModel& model, PartKind kind) {
    for (const MeshPart& p : model.parts)
        if (p.kind == kind)
            return p;
    ADD_FAILURE() << "no part of the wanted kind";
    return model.parts.front();
}

// Every edge used by exactly two triangles, in opposite directions: a closed, consistently
// oriented surface.
bool is_closed(const MeshPart& part) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (std::size_t t = 0; t < part.indices.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = part.indices[t + k], b = part.indices[t + (k + 1) % 3];
            ++edges[{a, b}];
        }
    }
    for (const auto& [edge, count] : edges) {
        if (count != 1)
            return false;
        const auto reverse = edges.find({edge.second, edge.first});
        if (reverse == edges.end() || reverse->second != 1)
            return false;
    }
    return true;
}

// The tests that hold for the head at either detail.
class DefaultHeadAt : public ::testing::TestWithParam<HeadDetail> {
  protected:
    const DefaultHead& head() const { return default_head(GetParam()); }
};

INSTANTIATE_TEST_SUITE_P(Details, DefaultHeadAt,
                         ::testing::Values(HeadDetail::full, HeadDetail::light),
                         [](const ::testing::TestParamInfo<HeadDetail>& detail) {
                             return detail.param == HeadDetail::full ? "full" : "light";
                         });

TEST_P(DefaultHeadAt, HasEveryPartInOrderAndAPlausibleTriangleCount) {
    const FaceModel& model = head().model;
    const std::vector<PartKind> kinds{
        PartKind::skin,        PartKind::eye_left, PartKind::eye_right,   PartKind::teeth_upper,
        PartKind::teeth_lower, PartKind::tongue,   PartKind::mouth_cavity};
    ASSERT_EQ(model.parts.size(), kinds.size());
    for (std::size_t p = 0; p < kinds.size(); ++p) {
        EXPECT_EQ(model.parts[p].kind, kinds[p]);
        EXPECT_FALSE(model.parts[p].indices.empty());
    }
    if (GetParam() == HeadDetail::full) {
        EXPECT_GE(model.triangle_count(), 20000u);
        EXPECT_LE(model.triangle_count(), 60000u);
    } else {
        // What the software rasteriser can draw while the face moves (docs/face.md).
        EXPECT_GE(model.triangle_count(), 18000u);
        EXPECT_LE(model.triangle_count(), 22000u);
    }
}

TEST_P(DefaultHeadAt, IndicesValidNoNaNsUnitNormals) {
    for (const MeshPart& p : head().model.parts) {
        ASSERT_EQ(p.normals.size(), p.positions.size()) << p.name;
        ASSERT_EQ(p.indices.size() % 3, 0u);
        for (std::uint32_t i : p.indices)
            ASSERT_LT(i, p.positions.size()) << p.name;
        for (std::size_t i = 0; i < p.positions.size(); ++i) {
            ASSERT_TRUE(std::isfinite(p.positions[i].x + p.positions[i].y + p.positions[i].z))
                << p.name;
            ASSERT_NEAR(glm::length(p.normals[i]), 1.0f, 1e-4f) << p.name << " vertex " << i;
        }
    }
}

TEST_P(DefaultHeadAt, EyeballsTeethTongueAndCavityAreClosed) {
    const FaceModel& model = head().model;
    for (PartKind kind : {PartKind::eye_left, PartKind::eye_right, PartKind::teeth_upper,
                          PartKind::teeth_lower, PartKind::tongue, PartKind::mouth_cavity}) {
        EXPECT_TRUE(is_closed(part_of(model, kind))) << part_of(model, kind).name;
    }
}

TEST_P(DefaultHeadAt, SkinNormalsPointOutward) {
    // Outward normals: at the nose tip, forehead and back of the head they point away from the
    // head's middle.
    const MeshPart& skin = part_of(head().model, PartKind::skin);
    const glm::vec3 middle(0.0f, 0.0f, -0.06f);
    int outward = 0, total = 0;
    for (std::size_t i = 0; i < skin.positions.size(); i += 7) {
        const glm::vec3 p = skin.positions[i];
        if (p.y < 0.02f)
            continue;  // the cranium: convex, so every normal must point out
        ++total;
        if (glm::dot(skin.normals[i], p - middle) > 0.0f)
            ++outward;
    }
    EXPECT_GT(outward, total * 98 / 100);
}

TEST_P(DefaultHeadAt, IsDeterministic) {
    const DefaultHead a = build_default_head(GetParam());
    const DefaultHead b = build_default_head(GetParam());
    ASSERT_EQ(a.model.parts.size(), b.model.parts.size());
    for (std::size_t p = 0; p < a.model.parts.size(); ++p) {
        EXPECT_EQ(a.model.parts[p].positions, b.model.parts[p].positions);
        EXPECT_EQ(a.model.parts[p].indices, b.model.parts[p].indices);
    }
}

TEST_P(DefaultHeadAt, FollowsFacialProportions) {
    const FaceLandmarks& l = head().landmarks;
    const MeshPart& skin = part_of(head().model, PartKind::skin);
    float top = -1.0f;
    for (const glm::vec3& p : skin.positions)
        top = std::max(top, p.y);
    const float eyes = l[Landmark::eye_centre_left].y;
    const float chin = l[Landmark::chin].y - 0.012f;  // pogonion to the chin's underside
    // Eyes at half the head's height (within 10 %).
    EXPECT_NEAR((top - eyes) / (eyes - chin), 1.0f, 0.10f);
    // Brow to nose base and nose base to chin are similar thirds.
    const float brow = l[Landmark::brow_mid_left].y;
    const float nose_base = l[Landmark::nose_wing_left].y;
    EXPECT_NEAR((brow - nose_base) / (nose_base - chin), 1.0f, 0.15f);
    // Symmetric landmarks are mirror images.
    EXPECT_NEAR(l[Landmark::mouth_corner_left].x, -l[Landmark::mouth_corner_right].x, 1e-5f);
    EXPECT_NEAR(l[Landmark::eye_outer_left].x, -l[Landmark::eye_outer_right].x, 1e-5f);
    // The nose tip is the most forward landmark.
    for (const glm::vec3& p : l.position)
        EXPECT_LE(p.z, l[Landmark::nose_tip].z + 1e-6f);
}

TEST_P(DefaultHeadAt, SlitsAreRealEdgesAndTheFrameIsUpright) {
    const FaceLandmarks& l = head().landmarks;
    // The eye is open at rest: its lid centres are apart; the lips touch but are two surfaces.
    EXPECT_GT(l[Landmark::lid_upper_left].y - l[Landmark::lid_lower_left].y, 0.007f);
    // The frame of the default head is the model's own (by construction of the frame's lean).
    const FaceFrame frame = face_frame(l);
    EXPECT_NEAR(frame.scale, 0.063f, 1e-5f);
    EXPECT_NEAR(frame.axes[1].y, 1.0f, 1e-3f);
    EXPECT_NEAR(frame.axes[2].z, 1.0f, 1e-3f);
}

// The rig carried to the head by its landmarks, posed by `frame`.
struct Posed {
    FaceRig rig;
    Pose pose;
};

Posed posed(const DefaultHead& head, const AuFrame& frame) {
    EXPECT_TRUE(default_rig_data().ok());
    Posed p{FaceRig::build(head.model, head.landmarks, default_rig_data().data), {}};
    p.pose = make_pose(p.rig);
    deform(p.rig, frame, p.pose);
    return p;
}

AuFrame frame_of(std::initializer_list<int> aus) {
    AuFrame f;
    for (int au : aus)
        f.set(au, Side::both, 1.0f);
    return f;
}

// Whether a ray from p toward +Z meets one of the posed skin's triangles.
bool covered_by_skin(const Posed& p, glm::vec3 q) {
    const auto skin = static_cast<std::size_t>(p.rig.skin_part);
    return testing::covered_by(p.pose.positions[skin], p.rig.indices[skin], q);
}

// Front eyeball vertices no lid covers, seen from straight ahead.
int visible_eyeball_vertices(const Posed& p) {
    int visible = 0;
    for (std::size_t part = 0; part < p.rig.kinds.size(); ++part) {
        const PartKind kind = p.rig.kinds[part];
        if (kind != PartKind::eye_left && kind != PartKind::eye_right)
            continue;
        const glm::vec3 centre = p.rig.eyes[kind == PartKind::eye_left ? 0 : 1].centre;
        for (const glm::vec3& q : p.pose.positions[part])
            if (q.z >= centre.z + 0.002f && !covered_by_skin(p, q))
                ++visible;
    }
    return visible;
}

float lip_gap(const Posed& p) {
    return testing::lip_gap(p.rig, p.pose);
}

TEST_P(DefaultHeadAt, RigOpensTheMouthClosesTheLidsWithoutNaNs) {
    const Posed open = posed(head(), frame_of({26, 27, 43}));
    for (const auto& part : open.pose.positions)
        for (const glm::vec3& q : part)
            ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
    EXPECT_GT(lip_gap(open), 0.006f);
    EXPECT_EQ(visible_eyeball_vertices(open), 0);

    const Posed rest = posed(head(), AuFrame{});
    EXPECT_GT(visible_eyeball_vertices(rest), 50);
    EXPECT_GT(lip_gap(rest), 0.0f);
    EXPECT_LT(lip_gap(rest), 0.0005f);
    const float pressed = lip_gap(posed(head(), frame_of({24})));
    EXPECT_LE(pressed, 0.00002f);
    EXPECT_GT(pressed, -0.0005f);
}

TEST(LightHead, HasTheFullHeadsPartsAndLandmarks) {
    const DefaultHead& full = default_head(HeadDetail::full);
    const DefaultHead& light = default_head(HeadDetail::light);
    ASSERT_EQ(light.model.parts.size(), full.model.parts.size());
    for (std::size_t p = 0; p < full.model.parts.size(); ++p) {
        EXPECT_EQ(light.model.parts[p].name, full.model.parts[p].name);
        EXPECT_EQ(light.model.parts[p].kind, full.model.parts[p].kind);
        EXPECT_LT(light.model.parts[p].indices.size(), full.model.parts[p].indices.size());
    }
    for (std::size_t i = 0; i < kLandmarkCount; ++i)
        EXPECT_LT(glm::length(light.landmarks.position[i] - full.landmarks.position[i]), 0.001f)
            << landmark_name(static_cast<Landmark>(i));
}

}  // namespace
}  // namespace mien
