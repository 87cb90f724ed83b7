// Reference pictures of mien's own default head in a handful of expressions, deformed by the
// default rig: a change to the head, the rig or the renderer that changes how the face looks
// fails here. After an intended change, regenerate with MIEN_UPDATE_GOLDEN=1 and look at
// tests/render/reference/head_*.png before committing them.
#include <gtest/gtest.h>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/rig_data.h"
#include "facs/facs_code.h"
#include "render/reference_images.h"
#include "render/renderer.h"
#include "render/test_scene.h"
#include "support/default_rig.h"

namespace mien {
namespace {

const FaceRig& default_rig() {
    return test::default_head_rig();
}

struct Shot {
    const char* name;
    const char* code;  // "" for neutral
    ViewPreset view;
};

class DefaultHeadReference : public ::testing::TestWithParam<Shot> {};

TEST_P(DefaultHeadReference, MatchesTheStoredPicture) {
    const Shot& shot = GetParam();
    const FacsCode code = parse_facs_code(shot.code);
    ASSERT_TRUE(code.ok() || std::string(shot.code).empty());
    Pose pose = make_pose(default_rig());
    deform(default_rig(), frame_from_activations(code.activations), pose);
    HeadlessRenderer& renderer = testing::shared_renderer();
    renderer.set_model(default_head().model);
    ASSERT_TRUE(renderer.set_pose(pose));
    const Image picture = renderer.render(testing::small_still(shot.view));
    EXPECT_EQ(testing::count_magenta(picture), 0);
    testing::expect_matches_reference(shot.name, picture);
}

INSTANTIATE_TEST_SUITE_P(
    Expressions, DefaultHeadReference,
    ::testing::Values(Shot{"head_neutral_front", "", ViewPreset::front},
                      Shot{"head_neutral_profile_left", "", ViewPreset::profile_left},
                      Shot{"head_smile_front", "6+12", ViewPreset::front},
                      Shot{"head_surprise_3q_left", "1+2+5B+26", ViewPreset::three_quarter_left},
                      Shot{"head_anger_3q_right", "4+5+7+23", ViewPreset::three_quarter_right}),
    [](const ::testing::TestParamInfo<Shot>& shot_info) {
        return std::string(shot_info.param.name);
    });

}  // namespace
}  // namespace mien
