// The key light's shadows on the face look like shadows on skin. The nose's shadow on the upper
// lip was a grey patch that read as a moustache: with only the cool fill and the sky in it, the
// shadow lost the skin's colour (src/render/shaders.cpp, kShadowedSkin).
#include <gtest/gtest.h>

#include <algorithm>

#include <glm/mat4x4.hpp>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "render/renderer.h"
#include "render/test_scene.h"
#include "support/default_rig.h"

namespace mien {
namespace {

struct Picture {
    Image image;
    Camera camera;
};

Picture draw_neutral_front() {
    Pose pose = make_pose(test::default_head_rig());
    HeadlessRenderer& renderer = testing::shared_renderer();
    renderer.set_model(default_head().model);
    EXPECT_TRUE(renderer.set_pose(pose));
    StillOptions options;
    options.width = options.height = 512;
    const Camera camera = frame_view(renderer.renderer().framing_bounds(), ViewPreset::front, 1.0f);
    return {renderer.render(options, camera, studio_lights(camera)), camera};
}

glm::vec2 pixel_of(const Picture& p, glm::vec3 point) {
    const glm::vec4 clip = p.camera.projection(1.0f) * p.camera.view() * glm::vec4(point, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * p.image.width, (0.5f - ndc.y * 0.5f) * p.image.height};
}

// The mean linear-ish RGB (0..255, as stored) in a square around a point of the head.
glm::vec3 colour_around(const Picture& p, glm::vec3 point, int half) {
    const glm::vec2 centre = pixel_of(p, point);
    glm::vec3 sum{0.0f};
    int count = 0;
    for (int y = int(centre.y) - half; y <= int(centre.y) + half; ++y)
        for (int x = int(centre.x) - half; x <= int(centre.x) + half; ++x) {
            const auto* px = p.image.pixel(x, y);
            sum += glm::vec3(px[0], px[1], px[2]);
            ++count;
        }
    return sum / float(count);
}

// How far a colour is from grey: (max − min) / max of its channels.
float saturation(glm::vec3 c) {
    const float high = std::max({c.r, c.g, c.b}), low = std::min({c.r, c.g, c.b});
    return high > 0.0f ? (high - low) / high : 0.0f;
}

// The nose's shadow on the upper lip at rest, on the subject's left (the key light is high on
// the camera's left), and the same point of the lit right side.
struct UpperLip {
    glm::vec3 shadowed;
    glm::vec3 lit;
};

UpperLip upper_lip_beside_the_nose(const Picture& p) {
    const FaceLandmarks& l = default_head().landmarks;
    auto point = [&](Landmark wing) {
        const glm::vec3 w = l[wing];
        return glm::vec3(0.55f * w.x, w.y - 0.010f, w.z);
    };
    return {colour_around(p, point(Landmark::nose_wing_left), 3),
            colour_around(p, point(Landmark::nose_wing_right), 3)};
}

float luminance(glm::vec3 c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

TEST(SkinShadow, TheNosesShadowOnTheUpperLipIsNoGreyerThanTheLitSkin) {
    const Picture p = draw_neutral_front();
    ASSERT_FALSE(p.image.empty());
    const UpperLip lip = upper_lip_beside_the_nose(p);
    // Still a shadow: the fix is its colour, not its removal.
    EXPECT_LT(luminance(lip.shadowed), 0.9f * luminance(lip.lit));
    // Light scattered under the skin keeps shadowed skin as saturated as lit skin, or more.
    // With only the cool fill and sky in it, the shadow was greyer (0.25 against 0.26).
    EXPECT_GE(saturation(lip.shadowed), saturation(lip.lit))
        << "shadow " << lip.shadowed.r << " " << lip.shadowed.g << " " << lip.shadowed.b << ", lit "
        << lip.lit.r << " " << lip.lit.g << " " << lip.lit.b;
}

}  // namespace
}  // namespace mien
