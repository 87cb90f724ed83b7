// The AUs' wrinkles show where they belong and nowhere else: the same pose drawn with and without
// its wrinkles differs in the glabella for AU4 (its furrows), and not on the cheeks, mouth or chin.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/mat4x4.hpp>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/rig_data.h"
#include "render/renderer.h"
#include "render/test_scene.h"
#include "support/default_rig.h"

namespace mien {
namespace {

const FaceRig& rig() {
    return test::default_head_rig();
}

struct Picture {
    Image image;
    Camera camera;
};

Picture draw(const AuFrame& frame, bool wrinkles, ViewPreset view, RenderQuality quality) {
    Pose pose = make_pose(rig());
    deform(rig(), frame, pose);
    HeadlessRenderer& renderer = testing::shared_renderer();
    renderer.set_model(default_head().model);
    EXPECT_TRUE(renderer.set_pose(pose));
    renderer.renderer().set_wrinkles(wrinkles);
    renderer.renderer().set_quality(quality);
    StillOptions options;
    options.width = options.height = 320;
    options.view = view;
    const Camera camera = frame_view(renderer.renderer().framing_bounds(), view, 1.0f);
    Picture p{renderer.render(options, camera, studio_lights(camera)), camera};
    renderer.renderer().set_wrinkles(true);
    renderer.renderer().set_quality(RenderQuality::still());
    return p;
}

// Where a point of the head is in the picture (pixels from the top left).
glm::vec2 pixel_of(const Camera& camera, const Image& image, glm::vec3 point) {
    const glm::vec4 clip = camera.projection(1.0f) * camera.view() * glm::vec4(point, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * image.width, (0.5f - ndc.y * 0.5f) * image.height};
}

// The mean absolute difference of the two pictures' RGB in a square around `centre`.
double difference_around(const Image& a, const Image& b, glm::vec2 centre, int half) {
    double sum = 0.0;
    int count = 0;
    for (int y = int(centre.y) - half; y <= int(centre.y) + half; ++y) {
        for (int x = int(centre.x) - half; x <= int(centre.x) + half; ++x) {
            if (x < 0 || y < 0 || x >= a.width || y >= a.height)
                continue;
            for (int c = 0; c < 3; ++c)
                sum += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
            count += 3;
        }
    }
    return count ? sum / count : 0.0;
}

glm::vec3 midpoint(Landmark a, Landmark b) {
    return 0.5f * (default_head().landmarks[a] + default_head().landmarks[b]);
}

void expect_glabella_shows(ViewPreset view, RenderQuality quality) {
    AuFrame brows_down;
    brows_down.set(4, Side::both, 1.0f);
    const Picture with = draw(brows_down, true, view, quality);
    const Picture without = draw(brows_down, false, view, quality);
    ASSERT_FALSE(with.image.empty());
    EXPECT_EQ(testing::count_magenta(with.image), 0);
    const FaceLandmarks& l = default_head().landmarks;
    const glm::vec3 glabella = midpoint(Landmark::brow_inner_left, Landmark::brow_inner_right);
    const double there = difference_around(with.image, without.image,
                                           pixel_of(with.camera, with.image, glabella), 8);
    // Soft furrows, shading of the relief (issue 12's blind test found darkened floors painted):
    // about 3.6 levels from three-quarters, 0 without them.
    EXPECT_GT(there, 3.0) << "the furrows between the brows do not show";
    // Nothing else of AU4's wrinkles: cheeks, mouth and chin are the same.
    for (glm::vec3 elsewhere : {l[Landmark::stomion], l[Landmark::chin],
                                l[Landmark::mouth_corner_left], l[Landmark::mouth_corner_right],
                                midpoint(Landmark::nose_wing_left, Landmark::eye_outer_left),
                                midpoint(Landmark::nose_wing_right, Landmark::eye_outer_right)}) {
        EXPECT_LT(difference_around(with.image, without.image,
                                    pixel_of(with.camera, with.image, elsewhere), 8),
                  0.3);
    }
}

TEST(WrinkleRender, GlabellaFurrowsShowInStillsWhereAu4PutsThem) {
    expect_glabella_shows(ViewPreset::front, RenderQuality::still());
}

TEST(WrinkleRender, AndInVideosFrames) {
    expect_glabella_shows(ViewPreset::front, RenderQuality::motion());
}

TEST(WrinkleRender, AndFromThreeQuarters) {
    expect_glabella_shows(ViewPreset::three_quarter_left, RenderQuality::still());
}

TEST(WrinkleRender, AtRestTheSkinIsSmooth) {
    const Picture with = draw(AuFrame{}, true, ViewPreset::front, RenderQuality::still());
    const Picture without = draw(AuFrame{}, false, ViewPreset::front, RenderQuality::still());
    const ImageDifference d = compare_images(with.image, without.image, 0);
    EXPECT_EQ(d.max, 0);
}

// The wrinkles' depth grows with the AU: AU4 at 100 % shades the glabella more than at 40 %.
TEST(WrinkleRender, DeeperWithIntensity) {
    AuFrame some, full;
    some.set(4, Side::both, 0.4f);
    full.set(4, Side::both, 1.0f);
    const glm::vec3 glabella = midpoint(Landmark::brow_inner_left, Landmark::brow_inner_right);
    const Picture a = draw(some, true, ViewPreset::front, RenderQuality::still());
    const Picture a0 = draw(some, false, ViewPreset::front, RenderQuality::still());
    const Picture b = draw(full, true, ViewPreset::front, RenderQuality::still());
    const Picture b0 = draw(full, false, ViewPreset::front, RenderQuality::still());
    const double weak =
        difference_around(a.image, a0.image, pixel_of(a.camera, a.image, glabella), 8);
    const double strong =
        difference_around(b.image, b0.image, pixel_of(b.camera, b.image, glabella), 8);
    EXPECT_GT(strong, weak * 1.3);
}

}  // namespace
}  // namespace mien
