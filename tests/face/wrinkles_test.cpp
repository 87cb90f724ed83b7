#include <gtest/gtest.h>

#include <set>

#include <glm/geometric.hpp>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/wrinkles.h"
#include "facs/action_unit.h"

namespace mien {
namespace {

WrinkleDataResult parse(const std::string& text) {
    return parse_wrinkle_data(make_source("test.wrinkles", text));
}

std::string first_error(const WrinkleDataResult& r) {
    return r.diagnostics.empty() ? std::string("(none)") : format_diagnostic(r.diagnostics.front());
}

const char* const kGood =
    "wrinkle glabella mirror at brow_inner_left offset -0.07 0.02 0 facing 8 direction 78 "
    "length 0.15 width 0.045 depth 1.0 au 4 1.0";

TEST(Wrinkles, DefaultFileParsesCleanly) {
    const WrinkleDataResult& r = default_wrinkle_data();
    EXPECT_TRUE(r.diagnostics.empty()) << format_diagnostics(r.diagnostics);
    EXPECT_GE(r.data.wrinkles.size(), 15u);
}

// The wrinkles issue 12 asks for, each driven by its AU: forehead lines (1, 2), glabella (4),
// crow's feet (6), the nasolabial fold (6, 10, 12), nose lines (9), chin boss (17), dimples (14).
TEST(Wrinkles, DefaultFileCoversTheAusThatWrinkle) {
    std::set<int> driving;
    for (const WrinkleSpec& w : default_wrinkle_data().data.wrinkles) {
        for (const WrinkleDrive& d : w.drives)
            driving.insert(d.au);
    }
    for (int au : {1, 2, 4, 6, 9, 10, 12, 14, 17})
        EXPECT_TRUE(driving.count(au)) << "AU" << au;
}

TEST(Wrinkles, ReadsAWrinkleAndExpandsItsMirror) {
    const auto r = parse(std::string("mien-wrinkles 1\n# comment\n") + kGood + "\n");
    ASSERT_TRUE(r.ok()) << first_error(r);
    ASSERT_EQ(r.data.wrinkles.size(), 2u);
    const WrinkleSpec& left = r.data.wrinkles[0];
    const WrinkleSpec& right = r.data.wrinkles[1];
    EXPECT_EQ(left.side, RigSide::left);
    EXPECT_EQ(right.side, RigSide::right);
    EXPECT_EQ(left.at[0], Landmark::brow_inner_left);
    EXPECT_EQ(right.at[0], Landmark::brow_inner_right);
    EXPECT_FLOAT_EQ(right.offset.x, 0.07f);
    EXPECT_NEAR(left.direction + right.direction, 3.14159265f, 1e-5f);
    EXPECT_FLOAT_EQ(right.facing, -left.facing);
    EXPECT_FLOAT_EQ(left.depth_mm, 1.0f);
    ASSERT_EQ(left.drives.size(), 1u);
    EXPECT_EQ(left.drives[0].au, 4);
    EXPECT_EQ(left.line, 3);
}

struct BadCase {
    const char* text;
    const char* expected;  // the start of the formatted first diagnostic
};

class WrinkleDiagnostics : public ::testing::TestWithParam<BadCase> {};

TEST_P(WrinkleDiagnostics, PointsAtTheWord) {
    const auto r = parse(GetParam().text);
    ASSERT_FALSE(r.ok());
    const std::string message = first_error(r);
    EXPECT_EQ(message.rfind(GetParam().expected, 0), 0u) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, WrinkleDiagnostics,
    ::testing::Values(
        BadCase{"mien-rig 1\n",
                "test.wrinkles:1:1: error: a wrinkle file starts with the line 'mien-wrinkles 1'"},
        BadCase{"", "test.wrinkles:1:1: error: empty wrinkle file"},
        BadCase{"mien-wrinkles 1\nwrinkel a both\n",
                "test.wrinkles:2:1: error: unknown statement 'wrinkel'"},
        BadCase{"mien-wrinkles 1\nwrinkle a sideways at chin\n",
                "test.wrinkles:2:11: error: unknown side 'sideways'"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chinn length 1 width 1 depth 1 au 17 1\n",
                "test.wrinkles:2:19: error: unknown landmark 'chinn'"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin lenght 1 width 1 depth 1 au 17 1\n",
                "test.wrinkles:2:24: error: unknown key 'lenght'"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length -1 width 1 depth 1 au 17 1\n",
                "test.wrinkles:2:31: error: 'length' must be positive"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length 1 width 1e-40 depth 1 au 17 1\n",
                "test.wrinkles:2:39: error: 'width' must be from 0.001 to 10 face units"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length 1 width 1 au 17 1\n",
                "test.wrinkles:2:9: error: wrinkle 'a' lacks depth"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length 1 width 1 depth 1\n",
                "test.wrinkles:2:9: error: wrinkle 'a' lacks au"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length 1 width 1 depth 9 au 17 1\n",
                "test.wrinkles:2:47: error: a wrinkle deeper than 5 mm is not a wrinkle"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length 1 width 1 depth 1 au 3 1\n",
                "test.wrinkles:2:52: error: '3' is not an action unit mien knows"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length 1 width 1 depth 1 onset 1 au 17 "
                "1\n",
                "test.wrinkles:2:55: error: 'onset' must be from 0 up to (not including) 1"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length 1 width 1 depth 1 au 17 one\n",
                "test.wrinkles:2:55: error: 'au' takes a number; 'one' is not one"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin pattern dimples length 1 width 1 depth 1 "
                "au 17 1\n",
                "test.wrinkles:2:9: error: wrinkle 'a' has dimples but no spacing"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin pattern grid\n",
                "test.wrinkles:2:32: error: unknown pattern 'grid'"},
        BadCase{"mien-wrinkles 1\nwrinkle a both at chin length 1 width 1 depth 1 au 17 1\n"
                "wrinkle a both at chin length 1 width 1 depth 1 au 17 1\n",
                "test.wrinkles:3:9: error: a wrinkle named 'a' is already on line 2"}));

TEST(Wrinkles, MisspeltKeysGetASuggestion) {
    const auto r = parse("mien-wrinkles 1\nwrinkle a both at chin lenght 1\n");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(first_error(r).find("did you mean 'length'?"), std::string::npos) << first_error(r);
}

AuFrame frame_with(int au, float intensity, Side side = Side::both) {
    AuFrame f;
    f.set(au, side, intensity);
    return f;
}

TEST(Wrinkles, DepthFollowsTheDriveAboveItsOnset) {
    const auto r = parse(
        "mien-wrinkles 1\nwrinkle a both at chin length 0.2 width 0.1 depth 1 onset 0.2 au 17 1 "
        "au 15 0.5\n");
    ASSERT_TRUE(r.ok()) << first_error(r);
    const WrinkleRig rig =
        WrinkleRig::build(default_head().model, default_head().landmarks, r.data);
    ASSERT_EQ(rig.wrinkles.size(), 1u);
    const WrinkleRig::Placed& w = rig.wrinkles[0];
    EXPECT_FLOAT_EQ(wrinkle_drive(w, AuFrame{}), 0.0f);
    EXPECT_FLOAT_EQ(wrinkle_drive(w, frame_with(17, 0.15f)), 0.0f);  // below the onset
    EXPECT_NEAR(wrinkle_drive(w, frame_with(17, 0.6f)), 0.5f, 1e-6f);
    EXPECT_NEAR(wrinkle_drive(w, frame_with(15, 0.6f)), 0.125f, 1e-6f);
    AuFrame both = frame_with(17, 1.0f);
    both.set(15, Side::both, 1.0f);
    EXPECT_FLOAT_EQ(wrinkle_drive(w, both), 1.0f);  // clamped
    std::vector<WrinkleShape> shapes;
    shape_wrinkles(rig, frame_with(17, 0.6f), shapes);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_NEAR(shapes[0].depth_mm, 0.5f, 1e-6f);
    shape_wrinkles(rig, AuFrame{}, shapes);
    EXPECT_TRUE(shapes.empty());
}

TEST(Wrinkles, OneSidedWrinklesFollowTheirSide) {
    const WrinkleRig rig = WrinkleRig::build(default_head().model, default_head().landmarks,
                                             parse(std::string("mien-wrinkles 1\n") + kGood).data);
    ASSERT_EQ(rig.wrinkles.size(), 2u);
    EXPECT_GT(wrinkle_drive(rig.wrinkles[0], frame_with(4, 1.0f, Side::left)), 0.9f);
    EXPECT_EQ(wrinkle_drive(rig.wrinkles[1], frame_with(4, 1.0f, Side::left)), 0.0f);
    EXPECT_GT(wrinkle_drive(rig.wrinkles[1], frame_with(4, 1.0f, Side::right)), 0.9f);
}

// Every default wrinkle lands on mien's skin, near where FACS puts it.
TEST(Wrinkles, DefaultWrinklesLieOnTheSkinWhereFacsPutsThem) {
    const DefaultHead& head = default_head();
    const RigDataResult& rig_data = default_rig_data();
    const FaceRig rig = FaceRig::build(head.model, head.landmarks, rig_data.data);
    const auto& specs = default_wrinkle_data().data.wrinkles;
    ASSERT_EQ(rig.wrinkles.wrinkles.size(), specs.size());
    const auto& skin = head.model.parts[static_cast<std::size_t>(rig.skin_part)].positions;
    const FaceLandmarks& f = rig.frame_landmarks;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        SCOPED_TRACE(specs[i].name);
        const glm::vec3 c = rig.wrinkles.wrinkles[i].shape.centre;
        float nearest = 1e9f;
        for (const glm::vec3& p : skin)
            nearest = std::min(nearest, glm::distance(p, c));
        EXPECT_LT(nearest, 0.003f);  // metres
        const glm::vec3 at = rig.frame.to_frame(c);
        const bool left = specs[i].side != RigSide::right;
        const float side = left ? 1.0f : -1.0f;
        using L = Landmark;
        const std::string& n = specs[i].name;
        if (n.starts_with("forehead")) {
            EXPECT_GT(at.y, f[L::brow_inner_left].y + 0.15f);
        } else if (n == "glabella") {
            EXPECT_GT(at.y, f[L::eye_inner_left].y);
            EXPECT_LT(std::abs(at.x), std::abs(f[L::brow_inner_left].x));
        } else if (n == "crows_feet") {
            EXPECT_GT(at.x * side, f[L::eye_outer_left].x);
        } else if (n == "nasolabial_fold") {
            EXPECT_GT(at.x * side, f[L::nose_wing_left].x);
            EXPECT_LT(at.y, f[L::nose_wing_left].y);
            EXPECT_GT(at.y, f[L::mouth_corner_left].y - 0.1f);
        } else if (n == "nose_bridge") {
            EXPECT_GT(at.y, f[L::nose_tip].y);
            EXPECT_NEAR(at.x, 0.0f, 1e-4f);
        } else if (n == "nasolabial_cheek") {
            // The cheek rounding over the fold lies outside it.
            EXPECT_GT(at.x * side, f[L::nose_wing_left].x + 0.1f);
            EXPECT_LT(at.y, f[L::nose_wing_left].y);
        } else if (n == "mentolabial_furrow") {
            EXPECT_LT(at.y, f[L::lip_lower].y);
            EXPECT_GT(at.y, f[L::chin].y);
        } else if (n == "dimple") {
            EXPECT_GT(at.x * side, f[L::mouth_corner_left].x);
        }
    }
}

TEST(Wrinkles, TheRigPosesCarryTheDrivenWrinkles) {
    const DefaultHead& head = default_head();
    const FaceRig rig = FaceRig::build(head.model, head.landmarks, default_rig_data().data);
    Pose pose = make_pose(rig);
    deform(rig, AuFrame{}, pose);
    EXPECT_TRUE(pose.wrinkles.empty());
    deform(rig, frame_with(4, 1.0f), pose);
    // The two glabella furrows and the line at the root of the nose.
    EXPECT_EQ(pose.wrinkles.size(), 3u);
    for (const WrinkleShape& w : pose.wrinkles)
        EXPECT_GT(w.depth, 0.0f);
}

}  // namespace
}  // namespace mien
