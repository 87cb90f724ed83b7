// What the cheaper ways of drawing frames may and may not change: pipelined sequences give the
// very pictures single renders give; the player's reused shadow map follows a moved light at once
// and is never older than one frame.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <tuple>

#include "render/image.h"
#include "render/lights.h"
#include "render/reference_images.h"
#include "render/render_target.h"
#include "render/renderer.h"
#include "render/test_scene.h"

namespace mien {
namespace {

using testing::small_still;

struct Scene {
    HeadlessRenderer& renderer = testing::shared_renderer();
    FaceModel bust = testing::make_test_bust();
    Pose rest = rest_pose(bust);
    Pose posed = testing::make_test_bust_pose(bust);
    StillOptions options = small_still(ViewPreset::three_quarter_left);
    Camera camera;
    Lights lights;

    explicit Scene(const RenderQuality& quality) {
        options.samples = 1;
        options.supersample = 1;
        renderer.set_model(bust);
        renderer.renderer().set_quality(quality);
        camera = frame_view(renderer.renderer().framing_bounds(), options.view, 1.0f);
        lights = studio_lights(camera);
    }
    ~Scene() { renderer.renderer().set_quality(RenderQuality::still()); }

    Image single(const Pose& pose, const Lights& l) {
        EXPECT_TRUE(renderer.set_pose(pose));
        return renderer.render(options, camera, l);
    }
};

bool identical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

TEST(PipelinedFrames, AreTheSinglePicturesInOrder) {
    Scene scene(RenderQuality::motion());
    const Image rest = scene.single(scene.rest, scene.lights);
    const Image posed = scene.single(scene.posed, scene.lights);
    ASSERT_FALSE(identical(rest, posed));

    const Pose* poses[] = {&scene.rest, &scene.posed, &scene.posed, &scene.rest};
    std::vector<Image> frames;
    for (const Pose* pose : poses) {
        ASSERT_TRUE(scene.renderer.set_pose(*pose));
        if (auto previous = scene.renderer.render_next(scene.options, scene.camera, scene.lights))
            frames.push_back(std::move(*previous));
        else
            EXPECT_TRUE(frames.empty()) << "only the first call has no frame to give back";
    }
    auto last = scene.renderer.finish_sequence();
    ASSERT_TRUE(last);
    frames.push_back(std::move(*last));
    EXPECT_FALSE(scene.renderer.finish_sequence()) << "the sequence has ended";
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_TRUE(identical(frames[0], rest));
    EXPECT_TRUE(identical(frames[1], posed));
    EXPECT_TRUE(identical(frames[2], posed));
    EXPECT_TRUE(identical(frames[3], rest));
}

TEST(InteractiveQuality, ReusesTheShadowForOneFrameOnly) {
    Scene motion(RenderQuality::motion());
    const Image posed_fresh = motion.single(motion.posed, motion.lights);
    const Image rest_fresh = motion.single(motion.rest, motion.lights);

    Scene interactive(RenderQuality::interactive());
    const Image first = interactive.single(interactive.rest, interactive.lights);
    EXPECT_TRUE(identical(first, rest_fresh)) << "the first frame draws its own shadow";
    // The next frame may keep the rest pose's shadow map; the one after must not.
    const Image second = interactive.single(interactive.posed, interactive.lights);
    EXPECT_FALSE(identical(second, posed_fresh)) << "the shadow map was not reused";
    const Image third = interactive.single(interactive.posed, interactive.lights);
    EXPECT_TRUE(identical(third, posed_fresh)) << "a shadow older than one frame was shown";
}

TEST(InteractiveQuality, AMovedLightGetsItsShadowAtOnce) {
    Scene motion(RenderQuality::motion());
    Lights moved = motion.lights;
    moved.key.towards_light = glm::normalize(moved.key.towards_light + glm::vec3(0.6f, 0, 0));
    const Image moved_fresh = motion.single(motion.rest, moved);

    Scene interactive(RenderQuality::interactive());
    interactive.single(interactive.rest, interactive.lights);
    const Image lit =
        interactive.single(interactive.rest, moved);  // would reuse, but the light moved
    EXPECT_TRUE(identical(lit, moved_fresh));
}

// Pictures read back draw the background once and lay the face over it, drawing only the part
// of the picture the face can cover: that must be the picture of the face drawn over the
// background by the GPU, to the byte without anti-aliasing and to within the resolve's rounding
// with it.
Image drawn_over_the_background(HeadlessRenderer& headless, const StillOptions& options,
                                const Camera& camera, const Lights& lights) {
    const int factor = options.supersample;
    RenderTarget target(options.width * factor, options.height * factor, options.samples);
    target.bind();
    headless.renderer().draw(camera, lights, Viewport{0, 0, target.width(), target.height()},
                             options.background);
    return downsample(target.read(), factor);
}

TEST(FaceOverTheBackground, IsTheFaceDrawnOverTheBackground) {
    Scene scene(RenderQuality::still());
    for (const auto& [samples, supersample, tolerance] :
         {std::tuple{1, 1, 0}, std::tuple{4, 1, 1}, std::tuple{4, 2, 1}}) {
        scene.options.samples = samples;
        scene.options.supersample = supersample;
        const Image composited = scene.single(scene.posed, scene.lights);
        const Image drawn =
            drawn_over_the_background(scene.renderer, scene.options, scene.camera, scene.lights);
        const ImageDifference d = compare_images(drawn, composited, tolerance);
        EXPECT_EQ(d.fraction_over, 0.0) << samples << " samples, supersampled " << supersample
                                        << ": largest difference " << d.max;
        if (samples == 1) {
            EXPECT_TRUE(identical(drawn, composited));
        }
    }
}

TEST(FaceOverTheBackground, OnlyThePartTheFaceCoversIsDrawn) {
    Scene scene(RenderQuality::still());
    ASSERT_TRUE(scene.renderer.set_pose(scene.posed));
    const Viewport whole{0, 0, scene.options.width, scene.options.height};
    const Viewport covered = scene.renderer.renderer().covered_region(scene.camera, whole);
    EXPECT_GT(covered.width, 0);
    EXPECT_LT(covered.width * covered.height, whole.width * whole.height * 3 / 4)
        << "a framed head leaves the picture's sides to the background";
    // Every pixel that is not the background's lies inside.
    const Image picture = scene.single(scene.posed, scene.lights);
    scene.renderer.set_model(FaceModel{});
    const Image background = scene.renderer.render(scene.options, scene.camera, scene.lights);
    const testing::Coverage face = testing::coverage(picture, background);
    ASSERT_GT(face.fraction, 0.05);
    int outside = 0;
    for (int y = 0; y < picture.height; ++y) {
        for (int x = 0; x < picture.width; ++x) {
            const int gl_y = picture.height - 1 - y;
            const bool inside = x >= covered.x && x < covered.x + covered.width &&
                                gl_y >= covered.y && gl_y < covered.y + covered.height;
            if (face.mask[std::size_t(y) * picture.width + x] && !inside)
                ++outside;
        }
    }
    EXPECT_EQ(outside, 0);
    // A camera turned away sees nothing of the face: nothing is drawn.
    scene.renderer.set_model(scene.bust);
    Camera away = scene.camera;
    away.target = away.eye + (away.eye - scene.camera.target);
    EXPECT_EQ(scene.renderer.renderer().covered_region(away, whole).width, 0);
}

// A shadow caster that is the model itself gives the very same picture; one of another layout is
// refused.
TEST(ShadowCaster, StandsInForTheModelInTheShadowPass) {
    Scene scene(RenderQuality::motion());
    const Image own = scene.single(scene.posed, scene.lights);
    Renderer& renderer = scene.renderer.renderer();
    renderer.set_shadow_caster(&scene.bust);
    EXPECT_TRUE(renderer.update_shadow_caster(scene.posed));
    const Image cast = scene.single(scene.posed, scene.lights);
    // At rest, the caster's shadow no longer matches the posed face's.
    EXPECT_TRUE(renderer.update_shadow_caster(scene.rest));
    const Image stale = scene.single(scene.posed, scene.lights);
    Pose wrong = scene.rest;
    wrong.positions.pop_back();
    EXPECT_FALSE(renderer.update_shadow_caster(wrong));
    renderer.set_shadow_caster(nullptr);
    EXPECT_TRUE(identical(own, cast));
    EXPECT_FALSE(identical(own, stale)) << "the caster's pose did not reach the shadow pass";
}

}  // namespace
}  // namespace mien
