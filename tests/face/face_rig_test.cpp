#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/ict_head.h"
#include "face/lip_gap.h"
#include "face/skin_cover.h"
#include "facs/action_unit.h"
#include "support/default_rig.h"

namespace mien {
namespace {

using L = Landmark;

const FaceRig& rig() {
    return test::default_head_rig();
}

int part_index(PartKind kind) {
    for (std::size_t p = 0; p < rig().kinds.size(); ++p)
        if (rig().kinds[p] == kind)
            return static_cast<int>(p);
    return -1;
}

Pose posed(const AuFrame& frame) {
    Pose pose = make_pose(rig());
    deform(rig(), frame, pose);
    return pose;
}

AuFrame single(int au, float intensity = 1.0f) {
    AuFrame f;
    // AU30's side is its direction: both sides at once would cancel.
    f.set(au, au == 30 ? Side::left : Side::both, intensity);
    return f;
}

// The skin vertex nearest a rest-pose point, and where it went.
std::uint32_t skin_vertex_near(glm::vec3 p) {
    const auto& rest = rig().rest_positions[static_cast<std::size_t>(rig().skin_part)];
    std::uint32_t best = 0;
    for (std::uint32_t i = 0; i < rest.size(); ++i)
        if (glm::length(rest[i] - p) < glm::length(rest[best] - p))
            best = i;
    return best;
}
glm::vec3 moved(const Pose& pose, glm::vec3 rest_point) {
    const std::uint32_t i = skin_vertex_near(rest_point);
    return pose.positions[static_cast<std::size_t>(rig().skin_part)][i] -
           rig().rest_positions[static_cast<std::size_t>(rig().skin_part)][i];
}

float max_displacement(const Pose& pose) {
    float m = 0.0f;
    for (std::size_t p = 0; p < pose.positions.size(); ++p)
        for (std::size_t i = 0; i < pose.positions[p].size(); ++i)
            m = std::max(m, glm::length(pose.positions[p][i] - rig().rest_positions[p][i]));
    return m;
}

AuFrame random_frame(std::mt19937& rng, bool all) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    AuFrame f;
    for (const ActionUnit& au : au_catalogue()) {
        if (!all && u(rng) > 0.2f)
            continue;
        if (au.can_be_unilateral) {
            f.set(au.number, Side::left, u(rng));
            f.set(au.number, Side::right, u(rng));
        } else {
            f.set(au.number, Side::both, u(rng));
        }
    }
    return f;
}

TEST(FaceRig, NeutralFrameGivesTheRestPose) {
    const Pose pose = posed(AuFrame{});
    EXPECT_TRUE(pose.positions == rig().rest_positions);
}

TEST(FaceRig, FastMatchesNaiveWithinTolerance) {
    std::mt19937 rng(4);
    for (int trial = 0; trial < 6; ++trial) {
        const AuFrame frame = random_frame(rng, trial % 2 == 0);
        Pose fast = make_pose(rig()), naive = make_pose(rig());
        deform_positions(rig(), frame, fast);
        deform_positions_naive(rig(), frame, naive);
        float worst = 0.0f;
        for (std::size_t p = 0; p < fast.positions.size(); ++p)
            for (std::size_t i = 0; i < fast.positions[p].size(); ++i)
                worst = std::max(worst, glm::length(fast.positions[p][i] - naive.positions[p][i]));
        EXPECT_LT(worst, 1e-5f) << "trial " << trial;
    }
}

TEST(FaceRig, DeterministicNoNaNsUnitNormals) {
    std::mt19937 rng(7);
    const AuFrame frame = random_frame(rng, true);
    Pose a = make_pose(rig()), b = make_pose(rig());
    deform(rig(), frame, a);
    deform(rig(), AuFrame{}, b);  // reuse the buffers through another frame first
    deform(rig(), frame, b);
    EXPECT_TRUE(a.positions == b.positions);
    EXPECT_TRUE(a.normals == b.normals);
    for (std::size_t p = 0; p < a.positions.size(); ++p) {
        for (std::size_t i = 0; i < a.positions[p].size(); ++i) {
            const glm::vec3 q = a.positions[p][i];
            ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
            ASSERT_NEAR(glm::length(a.normals[p][i]), 1.0f, 1e-4f);
        }
    }
}

TEST(FaceRig, EveryAuMovesTheFace) {
    for (const ActionUnit& au : au_catalogue()) {
        // At least half a millimetre somewhere: visible at a portrait's scale.
        EXPECT_GT(max_displacement(posed(single(au.number))), 0.0005f) << "AU" << au.number;
    }
}

TEST(FaceRig, UnilateralAusStayOnTheirSide) {
    AuFrame f;
    f.set(12, Side::left, 1.0f);
    const Pose pose = posed(f);
    const glm::vec3 left = moved(pose, rig().landmarks[L::mouth_corner_left]);
    const glm::vec3 right = moved(pose, rig().landmarks[L::mouth_corner_right]);
    EXPECT_GT(glm::length(left), 0.004f);
    EXPECT_LT(glm::length(right), 0.0005f);
}

TEST(FaceRig, AusMoveTheFaceTheWayFacsDescribes) {
    const FaceLandmarks& l = rig().landmarks;
    // AU1: inner brows up; AU2: outer brows up; AU4: brows down and together.
    EXPECT_GT(moved(posed(single(1)), l[L::brow_inner_left]).y, 0.003f);
    EXPECT_GT(moved(posed(single(2)), l[L::brow_outer_left]).y, 0.003f);
    const glm::vec3 au4 = moved(posed(single(4)), l[L::brow_inner_left]);
    EXPECT_LT(au4.y, -0.002f);
    EXPECT_LT(au4.x, -0.001f);
    // AU9: the skin beside the nose goes up, and the upper lip a little.
    EXPECT_GT(moved(posed(single(9)), l[L::nose_wing_left]).y, 0.002f);
    EXPECT_GT(moved(posed(single(9)), l[L::lip_upper]).y, 0.0005f);
    // AU10: the upper lip up, not the lower lip.
    EXPECT_GT(moved(posed(single(10)), l[L::lip_upper]).y, 0.003f);
    EXPECT_LT(std::fabs(moved(posed(single(10)), l[L::lip_lower]).y), 0.001f);
    // AU12: mouth corners up, outward and back.
    const glm::vec3 au12 = moved(posed(single(12)), l[L::mouth_corner_left]);
    EXPECT_GT(au12.y, 0.004f);
    EXPECT_GT(au12.x, 0.003f);
    EXPECT_LT(au12.z, 0.0f);
    // AU15: corners down. AU20: corners sideways.
    EXPECT_LT(moved(posed(single(15)), l[L::mouth_corner_left]).y, -0.004f);
    EXPECT_GT(moved(posed(single(20)), l[L::mouth_corner_left]).x, 0.004f);
    // AU16: lower lip down. AU17: chin up.
    EXPECT_LT(moved(posed(single(16)), l[L::lip_lower]).y, -0.003f);
    EXPECT_GT(moved(posed(single(17)), l[L::chin]).y, 0.003f);
    // AU18: lips forward, corners toward the midline.
    EXPECT_GT(moved(posed(single(18)), l[L::lip_upper]).z, 0.004f);
    EXPECT_LT(moved(posed(single(18)), l[L::mouth_corner_left]).x, -0.002f);
    // AU25: the lips part.
    const Pose au25 = posed(single(25));
    EXPECT_GT(moved(au25, l[L::lip_upper]).y - moved(au25, l[L::lip_lower]).y, 0.004f);
    // AU26: the chin drops (down and a little back).
    const glm::vec3 au26 = moved(posed(single(26)), l[L::chin]);
    EXPECT_LT(au26.y, -0.008f);
    // AU29: the jaw forward; AU30 left: toward the subject's left.
    EXPECT_GT(moved(posed(single(29)), l[L::chin]).z, 0.004f);
    AuFrame jaw_left;
    jaw_left.set(30, Side::left, 1.0f);
    EXPECT_GT(moved(posed(jaw_left), l[L::chin]).x, 0.004f);
    // AU33: cheeks blown out; AU35: sucked in.
    const glm::vec3 cheek(0.039f, -0.062f, 0.0f);
    const glm::vec3 cheek_rest =
        rig().rest_positions[0][skin_vertex_near(glm::vec3(0.045f, -0.062f, 0.01f))];
    (void)cheek;
    EXPECT_GT(moved(posed(single(33)), cheek_rest).x, 0.004f);
    EXPECT_LT(moved(posed(single(35)), cheek_rest).x, -0.003f);
    // AU38: the nose wings out; AU39: in.
    EXPECT_GT(moved(posed(single(38)), l[L::nose_wing_left]).x, 0.002f);
    EXPECT_LT(moved(posed(single(39)), l[L::nose_wing_left]).x, -0.0015f);
    // AU51: the head turns to the subject's left (nose tip to +X); AU53: up; AU55: tilts left.
    EXPECT_GT(moved(posed(single(51)), l[L::nose_tip]).x, 0.02f);
    EXPECT_LT(moved(posed(single(52)), l[L::nose_tip]).x, -0.02f);
    EXPECT_GT(moved(posed(single(53)), l[L::nose_tip]).y, 0.01f);
    EXPECT_LT(moved(posed(single(54)), l[L::nose_tip]).y, -0.01f);
    EXPECT_GT(moved(posed(single(55)), glm::vec3(0.0f, 0.10f, -0.05f)).x, 0.01f);
    EXPECT_GT(moved(posed(single(57)), l[L::nose_tip]).z, 0.01f);
    // The bottom of the neck stays put when the head turns. (Its last row, at -0.2 m: the rows
    // above it are a centimetre apart, and the next one already turns a little.)
    EXPECT_LT(glm::length(moved(posed(single(51)), glm::vec3(0.0f, -0.200f, 0.0f))), 1e-4f);
}

// The pupil's position: the most forward vertex of the eyeball at rest.
glm::vec3 pupil(const Pose& pose, PartKind eye) {
    const int p = part_index(eye);
    const auto& rest = rig().rest_positions[static_cast<std::size_t>(p)];
    std::size_t front = 0;
    for (std::size_t i = 0; i < rest.size(); ++i)
        if (rest[i].z > rest[front].z)
            front = i;
    return pose.positions[static_cast<std::size_t>(p)][front];
}

TEST(FaceRig, EyeAusRotateTheEyeballs) {
    const Pose rest = posed(AuFrame{});
    EXPECT_GT(pupil(posed(single(61)), PartKind::eye_left).x - pupil(rest, PartKind::eye_left).x,
              0.004f);
    EXPECT_GT(pupil(posed(single(61)), PartKind::eye_right).x - pupil(rest, PartKind::eye_right).x,
              0.004f);
    EXPECT_LT(pupil(posed(single(62)), PartKind::eye_left).x - pupil(rest, PartKind::eye_left).x,
              -0.004f);
    EXPECT_GT(pupil(posed(single(63)), PartKind::eye_left).y, 0.004f);
    EXPECT_LT(pupil(posed(single(64)), PartKind::eye_left).y, -0.004f);
    // Rotation: the eyeball keeps its radius about its centre.
    const Pose turned = posed(single(61));
    const auto& eye = turned.positions[static_cast<std::size_t>(part_index(PartKind::eye_left))];
    for (const glm::vec3& p : eye)
        EXPECT_NEAR(glm::length(p - rig().eyes[0].centre), 0.012f, 0.0006f);
}

// Whether a ray from p toward +Z meets one of the skin's triangles.
bool covered_by_skin(const Pose& pose, glm::vec3 p) {
    const auto skin = static_cast<std::size_t>(rig().skin_part);
    return testing::covered_by(pose.positions[skin], rig().indices[skin], p);
}

int visible_eyeball_vertices(const Pose& pose) {
    int visible = 0;
    for (PartKind kind : {PartKind::eye_left, PartKind::eye_right}) {
        const auto& eye = pose.positions[static_cast<std::size_t>(part_index(kind))];
        const glm::vec3 centre = rig().eyes[kind == PartKind::eye_left ? 0 : 1].centre;
        for (const glm::vec3& p : eye) {
            if (p.z < centre.z + 0.002f)
                continue;  // the front of the eyeball
            if (!covered_by_skin(pose, p))
                ++visible;
        }
    }
    return visible;
}

TEST(FaceRig, OpenEyesShowTheEyeballAndClosedLidsCoverItFully) {
    EXPECT_GT(visible_eyeball_vertices(posed(AuFrame{})), 100);
    for (int au : {43, 45})
        EXPECT_EQ(visible_eyeball_vertices(posed(single(au))), 0) << "AU" << au;
    AuFrame wink;
    wink.set(46, Side::left, 1.0f);
    EXPECT_GT(visible_eyeball_vertices(posed(wink)), 50);  // the right eye stays open
}

TEST(FaceRig, LidsSlideOverTheEyeballNeverThroughIt) {
    for (int au : {5, 7, 41, 43, 44}) {
        const Pose pose = posed(single(au));
        const auto& skin = pose.positions[static_cast<std::size_t>(rig().skin_part)];
        for (const FaceRig::Eye& eye : rig().eyes) {
            for (const FaceRig::LidVertex& v : eye.upper) {
                const float rest = glm::length(rig().rest_positions[0][v.vertex] - eye.centre);
                if (rest < 0.0122f)
                    continue;  // the tucked-in underside of the lid margin
                EXPECT_GE(glm::length(skin[v.vertex] - eye.centre), 0.0121f) << "AU" << au;
            }
        }
    }
}

// The eyeball's outer radius (its cornea), measured on the mesh rather than taken from the rig.
float eyeball_outer_radius(int eye) {
    const auto& ball = rig().rest_positions[static_cast<std::size_t>(
        part_index(eye == 0 ? PartKind::eye_left : PartKind::eye_right))];
    float outer = 0.0f;
    for (const glm::vec3& p : ball)
        outer = std::max(outer, glm::length(p - rig().eyes[static_cast<std::size_t>(eye)].centre));
    return outer;
}

// How far the deepest skin vertex that lies outside an eyeball at rest went into it (0: none),
// in model units, and at which vertex.
float deepest_into_eyeball(const Pose& pose, std::uint32_t& where) {
    const auto skin = static_cast<std::size_t>(rig().skin_part);
    float deepest = 0.0f;
    for (int e = 0; e < 2; ++e) {
        const float outer = eyeball_outer_radius(e);
        const glm::vec3 c = rig().eyes[static_cast<std::size_t>(e)].centre;
        for (std::uint32_t i = 0; i < pose.positions[skin].size(); ++i) {
            if (glm::length(rig().rest_positions[skin][i] - c) < outer)
                continue;  // the lid margin's tucked-in underside
            const float depth = outer - glm::length(pose.positions[skin][i] - c);
            if (depth > deepest) {
                deepest = depth;
                where = i;
            }
        }
    }
    return deepest;
}

// AU6's cheek term lifts the skin below the lower lid by ~12 mm, which over the lower half of
// the eyeball points into it: at full intensity the iris showed through the skin below the lid.
// No combination of AUs may push skin into an eyeball, on the fast or the naive path.
TEST(FaceRig, NoAuCombinationPushesSkinIntoTheEyeball) {
    std::vector<AuFrame> frames;
    for (const std::vector<int>& aus : std::vector<std::vector<int>>{
             {6}, {6, 7, 43}, {5, 7}, {6, 12, 45}, {6, 7}, {6, 9, 10}, {4, 6, 7, 44}}) {
        AuFrame f;
        for (int au : aus)
            f.set(au, Side::both, 1.0f);
        frames.push_back(f);
    }
    // Random frames without the head's motions, which carry the eyeballs with the skin (the
    // depths are measured from the eye centres at rest).
    std::mt19937 rng(12);
    for (int trial = 0; trial < 4; ++trial) {
        AuFrame f = random_frame(rng, true);
        for (int au = 51; au <= 58; ++au)
            f.set(au, Side::both, 0.0f);
        frames.push_back(f);
    }
    for (std::size_t k = 0; k < frames.size(); ++k) {
        Pose fast = make_pose(rig()), naive = make_pose(rig());
        deform_positions(rig(), frames[k], fast);
        deform_positions_naive(rig(), frames[k], naive);
        std::uint32_t where = 0;
        EXPECT_EQ(deepest_into_eyeball(fast, where), 0.0f) << "frame " << k << ", vertex " << where;
        EXPECT_EQ(deepest_into_eyeball(naive, where), 0.0f)
            << "frame " << k << ", vertex " << where;
    }
}

// The guard stops skin at the eyeball, it does not weaken the AU: AU6 still lifts the cheek
// below the eye as far as before it was added (within a millimetre), and AU6 at 60 %, which never
// reached the eyeball, is untouched except where the skin comes within the guard's knee.
TEST(FaceRig, TheEyeballGuardKeepsTheCheeksLift) {
    const FaceLandmarks& l = rig().landmarks;
    const glm::vec3 below_eye = l[L::lid_lower_left] + glm::vec3(0.004f, -0.014f, 0.0f);
    EXPECT_GT(moved(posed(single(6)), below_eye).y, 0.007f);
    EXPECT_GT(moved(posed(single(6, 0.6f)), below_eye).y, 0.0045f);
}

// The top of the left iris at rest: the highest eyeball vertex of the iris's colour (darker than
// the white, brighter than the pupil).
glm::vec3 iris_top() {
    const int part = part_index(PartKind::eye_left);
    const MeshPart& eye = default_head().model.parts[static_cast<std::size_t>(part)];
    glm::vec3 top(0.0f, -1.0f, 0.0f);
    for (std::size_t i = 0; i < eye.positions.size(); ++i) {
        const glm::vec3 c = eye.colours[i];
        if (c.r < 0.5f && c.r > 0.1f && eye.positions[i].y > top.y)
            top = eye.positions[i];
    }
    return top;
}

// A point of the eyeball `above` (model units, along its surface) over the top of the iris.
glm::vec3 above_iris(float above) {
    const glm::vec3 c = rig().eyes[0].centre, top = iris_top();
    const float r = glm::length(top - c);
    const float a = std::atan2(top.y - c.y, top.z - c.z) + above / r;
    return {top.x, c.y + r * std::sin(a), c.z + r * std::cos(a)};
}

// FACS: AU5 raises the upper lid so that the white of the eye shows above the iris; at rest the
// upper lid covers the top of the iris. (The blind viewer could not tell fear from surprise while
// AU5 stopped at the iris's edge.)
TEST(FaceRig, Au5BaresTheWhiteAboveTheIris) {
    ASSERT_GT(iris_top().y, rig().eyes[0].centre.y + 0.004f);
    EXPECT_TRUE(covered_by_skin(posed(AuFrame{}), above_iris(0.0f)));
    EXPECT_FALSE(covered_by_skin(posed(single(5)), above_iris(0.0010f)));
    EXPECT_FALSE(covered_by_skin(posed(single(5)), above_iris(0.0005f)));
}

// The brows as FACS describes them, in comparable amounts: AU2 raises the outer and middle brow
// about as far as AU1 raises the inner brow; AU4 lowers the inner and middle brow markedly and
// draws the inner ends together.
TEST(FaceRig, BrowAusMoveTheBrowsInComparableAmounts) {
    const FaceLandmarks& l = rig().landmarks;
    const float au1 = moved(posed(single(1)), l[L::brow_inner_left]).y;
    const Pose au2 = posed(single(2));
    EXPECT_GT(moved(au2, l[L::brow_mid_left]).y, 0.8f * au1);
    EXPECT_GT(moved(au2, l[L::brow_outer_left]).y, 0.6f * au1);
    const Pose au4 = posed(single(4));
    EXPECT_LT(moved(au4, l[L::brow_inner_left]).y, -0.008f);
    EXPECT_LT(moved(au4, l[L::brow_mid_left]).y, -0.006f);
    EXPECT_LT(moved(au4, l[L::brow_inner_left]).x, -0.004f);
}

// FACS: AU7 raises the lower lid and straightens it, more than the upper lid comes down.
// Straighter: the lid's middle sags less below the line between the eye's corners.
TEST(FaceRig, Au7RaisesAndStraightensTheLowerLid) {
    const FaceLandmarks& l = rig().landmarks;
    auto sag = [&](const Pose& pose) {
        const glm::vec3 inner = l[L::eye_inner_left] + moved(pose, l[L::eye_inner_left]);
        const glm::vec3 outer = l[L::eye_outer_left] + moved(pose, l[L::eye_outer_left]);
        const glm::vec3 middle = l[L::lid_lower_left] + moved(pose, l[L::lid_lower_left]);
        const float f = (middle.x - inner.x) / (outer.x - inner.x);
        return inner.y + f * (outer.y - inner.y) - middle.y;
    };
    const Pose au7 = posed(single(7));
    const float raised = moved(au7, l[L::lid_lower_left]).y;
    EXPECT_GT(raised, 0.0025f);
    EXPECT_GT(raised, -moved(au7, l[L::lid_upper_left]).y);
    EXPECT_LT(sag(au7), sag(posed(AuFrame{})) - 0.002f);
}

// FACS: AU14 tightens the mouth corner, drawing it in towards the teeth and a little up, with a
// dimple beside it. Straight back by 6 mm it did not show from the front, and contempt (R12+R14)
// read weakly; now the corner also goes up and towards the midline.
TEST(FaceRig, Au14TucksTheMouthCornerInAndUp) {
    const glm::vec3 corner = moved(posed(single(14)), rig().landmarks[L::mouth_corner_left]);
    EXPECT_LT(corner.z, -0.007f);
    EXPECT_GT(corner.y, 0.0015f);
    EXPECT_LT(corner.x, -0.0008f);
}

// AU12 and AU17 are fitted to ICT FaceKit's mouthSmile and mouthShrugLower (docs/rigging.md):
// the smile's corners go further up and back into the cheeks, and the chin raiser pushes the
// chin up and the lower lip forward, as the sculpted shapes do; the hand-made terms moved the
// corners 9 mm up and 4 mm back, the lower lip 3 mm forward and the chin 9 mm up.
TEST(FaceRig, FittedAu12And17FollowIctsShapes) {
    const FaceLandmarks& l = rig().landmarks;
    const glm::vec3 corner = moved(posed(single(12)), l[L::mouth_corner_left]);
    EXPECT_GT(corner.y, 0.010f);
    EXPECT_LT(corner.z, -0.006f);
    const Pose au17 = posed(single(17));
    EXPECT_GT(moved(au17, l[L::lip_lower]).z, 0.005f);
    EXPECT_GT(moved(au17, l[L::chin]).y, 0.011f);
}

float lip_gap(const Pose& pose) {
    return testing::lip_gap(rig(), pose);
}

TEST(FaceRig, LipsAreApartByAHairAtRestAndMeetWhenPressed) {
    const float rest_gap = lip_gap(posed(AuFrame{}));
    EXPECT_GT(rest_gap, 0.0f);
    EXPECT_LT(rest_gap, 0.0005f);
    const float pressed = lip_gap(posed(single(24)));
    EXPECT_LE(pressed, 0.00002f);                   // they touch...
    EXPECT_GT(pressed, -0.0005f);                   // ...without passing through each other
    EXPECT_GT(lip_gap(posed(single(26))), 0.006f);  // the jaw opens the mouth
}

TEST(FaceRig, JawCarriesLowerTeethAndTongueNotUpperTeeth) {
    const Pose pose = posed(single(26));
    const int upper = part_index(PartKind::teeth_upper), lower = part_index(PartKind::teeth_lower);
    EXPECT_TRUE(pose.positions[static_cast<std::size_t>(upper)] ==
                rig().rest_positions[static_cast<std::size_t>(upper)]);
    EXPECT_LT(pose.positions[static_cast<std::size_t>(lower)][0].y,
              rig().rest_positions[static_cast<std::size_t>(lower)][0].y - 0.002f);
}

TEST(FaceRig, TongueShowPutsTheTongueBetweenTheLips) {
    const Pose pose = posed(single(19));
    const auto& tongue = pose.positions[static_cast<std::size_t>(part_index(PartKind::tongue))];
    float front = -1.0f;
    for (const glm::vec3& p : tongue)
        front = std::max(front, p.z);
    EXPECT_GT(front, rig().landmarks[L::lip_lower].z);
}

TEST(FaceRig, CarriesToTheIctHeadThroughLandmarks) {
    const auto ict = testing::load_ict_head(MIEN_SHARED_DIR);
    if (!ict)
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent";
    const FaceRig r = FaceRig::build(ict->model, ict->landmarks, default_rig_data().data);
    EXPECT_NEAR(r.frame.scale, 0.0639f, 0.001f);
    AuFrame f;
    f.set(12, Side::both, 1.0f);
    f.set(4, Side::both, 1.0f);
    f.set(43, Side::both, 1.0f);
    f.set(53, Side::both, 0.5f);
    Pose fast = make_pose(r), naive = make_pose(r);
    deform_positions(r, f, fast);
    deform_positions_naive(r, f, naive);
    for (std::size_t p = 0; p < fast.positions.size(); ++p)
        for (std::size_t i = 0; i < fast.positions[p].size(); ++i)
            ASSERT_LT(glm::length(fast.positions[p][i] - naive.positions[p][i]), 1e-5f);
    // The smile lifts its mouth corners too, and the jaw drops its chin.
    f = AuFrame{};
    f.set(12, Side::both, 1.0f);
    deform_positions(r, f, fast);
    auto moved_near = [&](glm::vec3 at) {
        const auto& rest = r.rest_positions[0];
        std::size_t best = 0;
        for (std::size_t i = 0; i < rest.size(); ++i)
            if (glm::length(rest[i] - at) < glm::length(rest[best] - at))
                best = i;
        return fast.positions[0][best] - rest[best];
    };
    EXPECT_GT(moved_near(ict->landmarks[L::mouth_corner_left]).y, 0.003f);
    f = AuFrame{};
    f.set(26, Side::both, 1.0f);
    deform_positions(r, f, fast);
    EXPECT_LT(moved_near(ict->landmarks[L::chin]).y, -0.006f);
}

}  // namespace
}  // namespace mien
