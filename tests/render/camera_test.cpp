#include "render/camera.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "render/lights.h"

namespace mien {
namespace {

Bounds head_box() {
    Bounds b;
    b.add({-0.08f, -0.12f, -0.1f});
    b.add({0.08f, 0.12f, 0.1f});
    return b;
}

TEST(ViewPreset, ParsesNamesAndAliases) {
    EXPECT_EQ(parse_view_preset("front"), ViewPreset::front);
    EXPECT_EQ(parse_view_preset("3q"), ViewPreset::three_quarter_left);
    EXPECT_EQ(parse_view_preset("3q-left"), ViewPreset::three_quarter_left);
    EXPECT_EQ(parse_view_preset("3q-right"), ViewPreset::three_quarter_right);
    EXPECT_EQ(parse_view_preset("profile"), ViewPreset::profile_left);
    EXPECT_EQ(parse_view_preset("profile-right"), ViewPreset::profile_right);
    EXPECT_EQ(parse_view_preset("side"), std::nullopt);
    EXPECT_EQ(parse_view_preset("Front"), std::nullopt);
    for (const std::string& name : view_preset_names()) {
        EXPECT_TRUE(parse_view_preset(name)) << name;
    }
    EXPECT_EQ(view_preset_name(ViewPreset::three_quarter_right), "3q-right");
}

TEST(FrameView, CamerasStandWhereTheirNamesSay) {
    const Bounds b = head_box();
    const Camera front = frame_view(b, ViewPreset::front, 1.0f);
    EXPECT_NEAR(front.eye.x, 0.0f, 1e-5f);
    EXPECT_GT(front.eye.z, 0.3f);  // in front of the face (+Z)
    EXPECT_GT(front.eye.y, 0.0f);  // a little above eye level
    // Named after the side of the face the camera sees: the subject's left is +X.
    EXPECT_GT(frame_view(b, ViewPreset::three_quarter_left, 1.0f).eye.x, 0.1f);
    EXPECT_LT(frame_view(b, ViewPreset::three_quarter_right, 1.0f).eye.x, -0.1f);
    const Camera profile = frame_view(b, ViewPreset::profile_left, 1.0f);
    EXPECT_NEAR(profile.eye.z, 0.0f, 1e-4f);
    EXPECT_GT(profile.eye.x, 0.3f);
}

TEST(FrameView, TheWholeBoxIsInThePictureWithItsMargin) {
    const Bounds b = head_box();
    for (const ViewPreset view :
         {ViewPreset::front, ViewPreset::three_quarter_left, ViewPreset::profile_right}) {
        for (const float aspect : {1.0f, 0.6f, 1.8f}) {
            const Camera camera = frame_view(b, view, aspect, 0.08f);
            const glm::mat4 clip = camera.projection(aspect) * camera.view();
            float reach = 0.0f;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec4 p = clip * glm::vec4(b.corner(corner), 1.0f);
                ASSERT_GT(p.w, 0.0f);
                const glm::vec3 ndc = glm::vec3(p) / p.w;
                EXPECT_LE(std::abs(ndc.x), 0.84f + 1e-4f);  // 1 - 2 * margin
                EXPECT_LE(std::abs(ndc.y), 0.84f + 1e-4f);
                EXPECT_GT(ndc.z, -1.0f);  // between the near and far planes
                EXPECT_LT(ndc.z, 1.0f);
                reach = std::max({reach, std::abs(ndc.x), std::abs(ndc.y)});
            }
            EXPECT_GT(reach, 0.8f) << "the box fills the picture";
        }
    }
}

TEST(HeadBounds, CutsABodyToTheHeadAroundTheEyes) {
    // A tall "body" with two eyes 6 cm apart at 1.6 m.
    FaceModel model;
    MeshPart body;
    body.kind = PartKind::skin;
    body.positions = {{-0.3f, 0.0f, -0.15f}, {0.3f, 1.75f, 0.15f}};
    MeshPart left, right;
    left.kind = PartKind::eye_left;
    left.positions = {{0.02f, 1.59f, 0.09f}, {0.04f, 1.61f, 0.11f}};
    right.kind = PartKind::eye_right;
    right.positions = {{-0.04f, 1.59f, 0.09f}, {-0.02f, 1.61f, 0.11f}};
    model.parts = {body, left, right};
    const Bounds b = head_bounds(model, rest_pose(model));
    EXPECT_NEAR(b.centre().y, 1.6f, 0.05f);
    EXPECT_LT(b.size().y, 0.3f);
    EXPECT_LT(b.size().x, 0.25f);
    // Without eyes: everything.
    model.parts = {body};
    EXPECT_NEAR(head_bounds(model, rest_pose(model)).size().y, 1.75f, 1e-5f);
}

TEST(StudioLights, FollowTheCamera) {
    const Bounds b = head_box();
    for (const ViewPreset view : {ViewPreset::front, ViewPreset::profile_left}) {
        const Camera camera = frame_view(b, view, 1.0f);
        const Lights lights = studio_lights(camera);
        const glm::vec3 towards_camera = -camera.forward();
        // Key and fill light the side the camera sees; the rim comes from behind; key is high.
        EXPECT_GT(glm::dot(lights.key.towards_light, towards_camera), 0.3f);
        EXPECT_GT(glm::dot(lights.fill.towards_light, towards_camera), 0.3f);
        EXPECT_LT(glm::dot(lights.rim.towards_light, towards_camera), -0.3f);
        EXPECT_GT(lights.key.towards_light.y, 0.4f);
        EXPECT_GT(lights.key.intensity, lights.fill.intensity);
    }
}

}  // namespace
}  // namespace mien
