// The frame loop `mien render` and `mien batch` share: pictures in order, the same as single
// renders, stopped where asked, and the same whatever the renderer drew before.
#include "render/frame_sequence.h"

#include <gtest/gtest.h>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/rig_data.h"
#include "render/reference_images.h"
#include "render/renderer.h"
#include "render/test_scene.h"

namespace mien {
namespace {

bool identical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

struct Bust {
    HeadlessRenderer& renderer = testing::shared_renderer();
    FaceModel model = testing::make_test_bust();
    std::vector<Pose> poses;
    StillOptions options = testing::small_still(ViewPreset::three_quarter_left);
    Camera camera;
    Lights lights;

    Bust() {
        options.samples = 1;
        options.supersample = 1;
        renderer.set_model(model);
        renderer.renderer().set_quality(RenderQuality::motion());
        camera = frame_view(renderer.renderer().framing_bounds(), options.view, 1.0f);
        lights = studio_lights(camera);
        const Pose rest = rest_pose(model), posed = testing::make_test_bust_pose(model);
        poses = {rest, posed, posed, rest, posed};
    }
    ~Bust() { renderer.renderer().set_quality(RenderQuality::still()); }

    FrameSequenceCalls calls(std::vector<Image>& pictures,
                             std::vector<std::optional<PixelRect>>& changes) {
        FrameSequenceCalls c;
        c.pose = [this](int index) { renderer.set_pose(poses[std::size_t(index)]); };
        c.deliver = [&](Image picture, int index, std::optional<PixelRect> changed) {
            EXPECT_EQ(index, int(pictures.size())) << "pictures come in order";
            pictures.push_back(std::move(picture));
            changes.push_back(changed);
            return true;
        };
        return c;
    }
};

TEST(FrameSequence, DeliversEveryFrameAsASingleRenderDrawsIt) {
    Bust bust;
    std::vector<Image> singles;
    for (const Pose& pose : bust.poses) {
        ASSERT_TRUE(bust.renderer.set_pose(pose));
        singles.push_back(bust.renderer.render(bust.options, bust.camera, bust.lights));
    }
    std::vector<Image> pictures;
    std::vector<std::optional<PixelRect>> changes;
    const SequenceOutcome outcome =
        render_frame_sequence(bust.renderer, int(bust.poses.size()), bust.options, bust.camera,
                              bust.lights, bust.calls(pictures, changes));
    EXPECT_EQ(outcome.end, SequenceEnd::complete);
    EXPECT_EQ(outcome.delivered, 5);
    ASSERT_EQ(pictures.size(), 5u);
    for (std::size_t i = 0; i < pictures.size(); ++i)
        EXPECT_TRUE(identical(pictures[i], singles[i])) << "frame " << i;
    EXPECT_FALSE(changes[0]) << "the first picture is new everywhere";
    for (std::size_t i = 1; i < changes.size(); ++i) {
        ASSERT_TRUE(changes[i]);
        EXPECT_GT(changes[i]->width * changes[i]->height, 0);
        EXPECT_LT(changes[i]->width * changes[i]->height, bust.options.width * bust.options.height)
            << "the background around the face is not counted as changed";
    }
}

TEST(FrameSequence, StopsWhereItIsAskedAndKeepsWhatWasDrawn) {
    Bust bust;
    std::vector<Image> pictures;
    std::vector<std::optional<PixelRect>> changes;
    FrameSequenceCalls calls = bust.calls(pictures, changes);
    int asked = 0;
    calls.keep_going = [&] { return asked++ < 3; };
    const SequenceOutcome stopped =
        render_frame_sequence(bust.renderer, 5, bust.options, bust.camera, bust.lights, calls);
    EXPECT_EQ(stopped.end, SequenceEnd::stopped);
    EXPECT_EQ(stopped.delivered, 3) << "the three frames posed are all delivered";

    pictures.clear();
    changes.clear();
    calls = bust.calls(pictures, changes);
    calls.deliver = [&](Image, int index, std::optional<PixelRect>) { return index < 1; };
    const SequenceOutcome refused =
        render_frame_sequence(bust.renderer, 5, bust.options, bust.camera, bust.lights, calls);
    EXPECT_EQ(refused.end, SequenceEnd::not_delivered);
    EXPECT_EQ(refused.delivered, 1);
    EXPECT_FALSE(bust.renderer.finish_sequence()) << "no frame is left in flight";
}

// What `mien batch` does between rows: stills of another pose, then a video, on one renderer.
// The video's frames must be those of a video drawn first.
TEST(FrameSequence, IsTheSameAfterStillsAndOtherSequences) {
    HeadlessRenderer& renderer = testing::shared_renderer();
    const DefaultHead& head = default_head(HeadDetail::light);
    const FaceRig rig = FaceRig::build(head.model, head.landmarks, default_rig_data().data);
    std::vector<Pose> poses(4, rest_pose(head.model));
    for (std::size_t i = 0; i < poses.size(); ++i) {
        AuFrame frame;
        frame.set(12, Side::both, 0.3f * float(i));
        frame.set(26, Side::both, 0.2f * float(i));
        deform(rig, frame, poses[i]);
    }
    StillOptions options = testing::small_still(ViewPreset::front);
    options.samples = 1;
    options.supersample = 1;
    auto video = [&] {
        renderer.renderer().set_quality(RenderQuality::motion());
        const Camera camera = frame_view(renderer.renderer().framing_bounds(), options.view, 1.0f);
        std::vector<Image> pictures;
        FrameSequenceCalls calls;
        calls.pose = [&](int index) { renderer.set_pose(poses[std::size_t(index)]); };
        calls.deliver = [&](Image picture, int, std::optional<PixelRect>) {
            pictures.push_back(std::move(picture));
            return true;
        };
        render_frame_sequence(renderer, int(poses.size()), options, camera, studio_lights(camera),
                              calls);
        return pictures;
    };
    renderer.set_model(head.model);
    const std::vector<Image> first = video();

    renderer.renderer().set_quality(RenderQuality::still());
    ASSERT_TRUE(renderer.set_pose(poses[3]));
    StillOptions still = testing::small_still(ViewPreset::three_quarter_left);
    renderer.render(still);
    video();
    ASSERT_TRUE(renderer.set_pose(poses[0]));  // as a row starts: the face at rest
    const std::vector<Image> again = video();
    renderer.renderer().set_quality(RenderQuality::still());
    ASSERT_EQ(again.size(), first.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
        const ImageDifference d = compare_images(first[i], again[i], 0);
        EXPECT_TRUE(identical(first[i], again[i]))
            << "frame " << i << ": " << d.fraction_over * 100.0 << " % of pixels differ, max "
            << d.max;
    }
}

}  // namespace
}  // namespace mien
