// Where the eyes look when an expression does not say (face/gaze.h): toward the camera, turned by
// the rig's own gaze AUs, never over an expression's gaze.
#include <gtest/gtest.h>

#include <cmath>

#include "face/gaze.h"
#include "support/default_rig.h"

namespace mien {
namespace {

const FaceRig& rig() {
    return test::default_head_rig();
}

// A direction in the model given in the head's face frame (the rig turns the eyes in it; mien's
// head's frame is tilted a little against its model's axes).
glm::vec3 from_yaw_pitch(float yaw_degrees, float pitch_degrees) {
    const float yaw = yaw_degrees * 3.14159265f / 180.0f;
    const float pitch = pitch_degrees * 3.14159265f / 180.0f;
    return rig().frame.direction_to_model(
        {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)});
}

TEST(Gaze, TurnsTheEyesTowardACameraOnTheSubjectsLeftAndAbove) {
    AuFrame frame;
    // mien's rig: AU61 turns the eyes 30 degrees to the subject's left, AU63 raises them 25.
    ASSERT_TRUE(look_toward(rig(), from_yaw_pitch(15.0f, 5.0f), frame));
    EXPECT_NEAR(frame.get(61, Side::both), 0.5f, 1e-3f);
    EXPECT_NEAR(frame.get(63, Side::both), 0.2f, 1e-3f);
    EXPECT_EQ(frame.get(62, Side::both), 0.0f);
    EXPECT_EQ(frame.get(64, Side::both), 0.0f);
}

TEST(Gaze, ToTheRightAndBelowWithTheOtherAusAndNoFurtherThanTheRigsFullTurn) {
    AuFrame frame;
    ASSERT_TRUE(look_toward(rig(), from_yaw_pitch(-40.0f, -10.0f), frame));
    EXPECT_EQ(frame.get(62, Side::both), 1.0f);  // 40 degrees wanted, 30 at most
    EXPECT_NEAR(frame.get(64, Side::both), 0.4f, 1e-3f);
    EXPECT_EQ(frame.get(61, Side::both), 0.0f);
}

TEST(Gaze, StraightAheadAddsNothing) {
    AuFrame frame;
    EXPECT_FALSE(look_toward(rig(), from_yaw_pitch(0.0f, 0.0f), frame));
    EXPECT_TRUE(frame.is_neutral());
}

TEST(Gaze, AnExpressionsOwnGazeWins) {
    AuFrame frame;
    frame.set(64, Side::both, 0.3f);
    const AuFrame before = frame;
    EXPECT_FALSE(look_toward(rig(), from_yaw_pitch(40.0f, 0.0f), frame));
    EXPECT_EQ(frame, before);
}

TEST(Gaze, TheEyesTurnInATurnedHead) {
    // AU51 turns the head 30 degrees to the subject's left: a camera 40 degrees round is 10
    // degrees further for the eyes.
    AuFrame frame;
    frame.set(51, Side::both, 1.0f);
    ASSERT_TRUE(look_toward(rig(), from_yaw_pitch(40.0f, 0.0f), frame));
    EXPECT_NEAR(frame.get(61, Side::both), 1.0f / 3.0f, 1e-3f);
}

}  // namespace
}  // namespace mien
