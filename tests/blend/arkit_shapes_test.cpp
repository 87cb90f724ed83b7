// ARKit's 52 shapes as Live Link Face names them, every spelling of a name read as one shape,
// and the head and eye rotations both ways.
#include "blend/arkit_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace mien {
namespace {

TEST(ArkitShapes, AreLiveLinkFacesFiftyTwoInItsOrder) {
    const auto names = arkit_shape_names();
    const std::set<std::string_view> unique(names.begin(), names.end());
    EXPECT_EQ(unique.size(), kArkitShapeCount);
    EXPECT_EQ(names[0], "EyeBlinkLeft");
    EXPECT_EQ(names[7], "EyeBlinkRight");
    EXPECT_EQ(names[17], "JawOpen");
    EXPECT_EQ(names[43], "BrowInnerUp");
    EXPECT_EQ(names[51], "TongueOut");
    EXPECT_EQ(live_link_rotation_names()[0], "HeadYaw");
    EXPECT_EQ(live_link_rotation_names()[8], "RightEyeRoll");
}

TEST(ArkitShapes, ReadEverySpellingOfAName) {
    EXPECT_EQ(arkit_shape_index("EyeBlinkLeft"), 0u);
    EXPECT_EQ(arkit_shape_index("eyeBlinkLeft"), 0u);  // Apple's Swift name
    EXPECT_EQ(arkit_shape_index("eyeBlink_L"), 0u);    // ICT FaceKit's, Apple's raw value
    EXPECT_EQ(arkit_shape_index("EYEBLINK_l"), 0u);
    EXPECT_EQ(arkit_shape_index("mouthSmile_R"), 24u);
    EXPECT_EQ(arkit_shape_index("jawOpen"), 17u);
    // ICT sculpts some midline shapes per side: each side is ARKit's one shape.
    EXPECT_EQ(arkit_shape_index("browInnerUp_L"), 43u);
    EXPECT_EQ(arkit_shape_index("browInnerUp_R"), 43u);
    EXPECT_EQ(arkit_shape_index("cheekPuff_R"), 46u);
    // But no midline name stands for a sided shape, and nonsense is nothing.
    EXPECT_FALSE(arkit_shape_index("mouthSmile").has_value());
    EXPECT_FALSE(arkit_shape_index("eyeBlink").has_value());
    EXPECT_FALSE(arkit_shape_index("").has_value());
    EXPECT_FALSE(arkit_shape_index("_L").has_value());
    EXPECT_EQ(live_link_rotation_index("headyaw"), 0u);
    EXPECT_FALSE(live_link_rotation_index("HeadTilt").has_value());
}

TEST(ArkitShapes, RotationsAndTheirAusAreEachOthersInverse) {
    AuFrame frame;
    frame.set(51, Side::both, 0.5f);   // head turned left
    frame.set(54, Side::both, 0.25f);  // down
    frame.set(56, Side::both, 0.75f);  // tilted right
    frame.set(62, Side::both, 0.4f);   // eyes right
    frame.set(63, Side::both, 0.2f);   // eyes up
    const auto rotations = live_link_rotations(frame);
    constexpr double kPi = 3.14159265358979323846;
    EXPECT_NEAR(rotations[0], 0.5 * 30 * kPi / 180, 1e-6);
    EXPECT_NEAR(rotations[1], 0.25 * 20 * kPi / 180, 1e-6);
    EXPECT_NEAR(rotations[2], -0.75 * 20 * kPi / 180, 1e-6);
    EXPECT_NEAR(rotations[3], -0.4 * 30 * kPi / 180, 1e-6);
    EXPECT_EQ(rotations[3], rotations[6]);
    EXPECT_NEAR(rotations[4], -0.2 * 25 * kPi / 180, 1e-6);
    EXPECT_EQ(rotations[5], 0.0f);

    AuFrame back;
    set_rotation_aus(rotations, true, true, back);
    for (int au : {51, 52, 53, 54, 55, 56, 61, 62, 63, 64})
        EXPECT_NEAR(back.get(au, Side::both), frame.get(au, Side::both), 1e-6) << "AU" << au;
    // Without the columns, the AUs are left as they were.
    AuFrame untouched;
    set_rotation_aus(rotations, false, false, untouched);
    EXPECT_TRUE(untouched.is_neutral());
    // Beyond intensity 1's angle, held at 1.
    std::array<float, kLiveLinkRotationCount> far{};
    far[0] = 1.5f;
    set_rotation_aus(far, true, false, back);
    EXPECT_EQ(back.get(51, Side::both), 1.0f);
    EXPECT_EQ(back.get(52, Side::both), 0.0f);
}

}  // namespace
}  // namespace mien
