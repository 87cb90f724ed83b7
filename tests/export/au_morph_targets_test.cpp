#include "export/au_morph_targets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <glm/geometric.hpp>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "facs/action_unit.h"
#include "support/default_rig.h"

namespace mien {
namespace {

const FaceRig& rig() {
    return test::default_head_rig();
}

const AuMorphTargets& targets() {
    static const AuMorphTargets t = build_au_morph_targets(rig());
    return t;
}

// The head as a glTF player shows it: rest plus every target's deltas at its weight.
std::vector<std::vector<glm::vec3>> morphed(const AuFrame& frame) {
    std::vector<float> weights(targets().targets.size());
    au_target_weights(targets(), frame, weights);
    std::vector<std::vector<glm::vec3>> positions = rig().rest_positions;
    for (std::size_t t = 0; t < weights.size(); ++t) {
        for (const MorphTargetPart& part : targets().targets[t].parts) {
            for (std::size_t k = 0; k < part.vertices.size(); ++k)
                positions[part.part][part.vertices[k]] += weights[t] * part.position_deltas[k];
        }
    }
    return positions;
}

// The largest distance between the morphed head and mien's own deformation, in metres.
float largest_error(const AuFrame& frame) {
    Pose pose = make_pose(rig());
    deform(rig(), frame, pose);
    const auto positions = morphed(frame);
    float worst = 0.0f;
    for (std::size_t p = 0; p < positions.size(); ++p) {
        for (std::size_t i = 0; i < positions[p].size(); ++i)
            worst = std::max(worst, glm::distance(positions[p][i], pose.positions[p][i]));
    }
    return worst;
}

int index_of(const std::string& name) {
    const auto& t = targets().targets;
    const auto it =
        std::find_if(t.begin(), t.end(), [&](const MorphTarget& m) { return m.name == name; });
    return it == t.end() ? -1 : static_cast<int>(it - t.begin());
}

AuFrame frame_of(int au, float left, float right) {
    AuFrame f;
    f.left[static_cast<std::size_t>(au_slot(au))] = left;
    f.right[static_cast<std::size_t>(au_slot(au))] = right;
    return f;
}

TEST(AuMorphTargets, NamesAreUniqueAndSayTheAuAndTheSideThatDrivesThem) {
    const auto& t = targets();
    ASSERT_EQ(t.targets.size(), t.drives.size());
    std::set<std::string> names;
    for (std::size_t k = 0; k < t.targets.size(); ++k) {
        EXPECT_TRUE(names.insert(t.targets[k].name).second) << t.targets[k].name;
        const ActionUnit& au = au_catalogue()[static_cast<std::size_t>(t.drives[k].slot)];
        char expected[16];
        std::snprintf(expected, sizeof expected, "AU%02d%s", au.number,
                      t.drives[k].side == RigSide::left    ? "_L"
                      : t.drives[k].side == RigSide::right ? "_R"
                                                           : "");
        EXPECT_EQ(t.targets[k].name, expected);
        // An AU that cannot be scored on one side has one target, driven by both.
        if (!au.can_be_unilateral) {
            EXPECT_EQ(t.drives[k].side, RigSide::both) << t.targets[k].name;
        }
        EXPECT_FALSE(t.targets[k].parts.empty()) << t.targets[k].name << " moves nothing";
    }
    // The smile and the wink are sided; the blink and the jaw drop are one motion each.
    for (const char* name : {"AU12_L", "AU12_R", "AU46_L", "AU46_R", "AU45", "AU26"})
        EXPECT_GE(index_of(name), 0) << name;
    EXPECT_LT(index_of("AU26_L"), 0) << "the jaw drop is scored on both sides only";
    EXPECT_LT(index_of("AU45_L"), 0) << "a blink on one side is a wink, AU46";
}

TEST(AuMorphTargets, VerticesAreStrictlyIncreasingAndWithinTheirPart) {
    for (const MorphTarget& t : targets().targets) {
        for (const MorphTargetPart& p : t.parts) {
            ASSERT_LT(static_cast<std::size_t>(p.part), rig().rest_positions.size());
            ASSERT_EQ(p.vertices.size(), p.position_deltas.size());
            ASSERT_EQ(p.vertices.size(), p.normal_deltas.size());
            EXPECT_TRUE(std::is_sorted(p.vertices.begin(), p.vertices.end()));
            EXPECT_TRUE(std::adjacent_find(p.vertices.begin(), p.vertices.end()) ==
                        p.vertices.end());
            EXPECT_LT(p.vertices.back(), rig().rest_positions[p.part].size());
        }
    }
}

TEST(AuMorphTargets, WeightsAreTheIntensitiesThatDriveThem) {
    AuFrame frame = frame_of(12, 0.7f, 0.2f);
    frame.left[static_cast<std::size_t>(au_slot(26))] = 0.4f;
    frame.right[static_cast<std::size_t>(au_slot(26))] = 0.4f;
    std::vector<float> w(targets().targets.size(), -1.0f);
    au_target_weights(targets(), frame, w);
    EXPECT_FLOAT_EQ(w[index_of("AU12_L")], 0.7f);
    EXPECT_FLOAT_EQ(w[index_of("AU12_R")], 0.2f);
    if (index_of("AU12") >= 0) {
        EXPECT_FLOAT_EQ(w[index_of("AU12")], 0.7f);  // the larger side
    }
    EXPECT_FLOAT_EQ(w[index_of("AU26")], 0.4f);
    EXPECT_FLOAT_EQ(w[index_of("AU45")], 0.0f);
}

// At full intensity of one AU, on one side or both, the targets give back the rig exactly,
// non-linear motions included: that is how they were made.
TEST(AuMorphTargets, OneAuAtFullIntensityIsTheRigsOwnDeformation) {
    for (int au : {1, 4, 12, 20, 26, 27, 30, 45, 51, 61}) {
        for (auto [l, r] : {std::pair{1.0f, 0.0f}, {0.0f, 1.0f}, {1.0f, 1.0f}}) {
            if (!find_au(au)->can_be_unilateral && l != r)
                continue;
            EXPECT_LT(largest_error(frame_of(au, l, r)), 2e-6f)
                << "AU" << au << " left " << l << " right " << r;
        }
    }
}

// The linear terms are linear: any intensities, any mixture of linear AUs that leave the eyeballs
// alone, are exact.
TEST(AuMorphTargets, LinearAusAreExactAtAnyIntensity) {
    AuFrame frame = frame_of(12, 0.63f, 0.21f);
    frame.set(1, Side::both, 0.4f);
    frame.set(2, Side::both, 0.7f);
    frame.set(20, Side::left, 0.55f);
    EXPECT_LT(largest_error(frame), 2e-6f);
}

// AU4 and AU6 at full intensity push lid skin against the eyeball, where the rig's eyeball guard
// stops it (face/eyeball_guard.h); their targets carry that stop, scaled by the weight below full,
// so partway they differ from the rig by at most the depth of the stop (under a millimetre).
TEST(AuMorphTargets, AusTheEyeballStopsAreNearTheRigPartway) {
    for (int au : {4, 6}) {
        const float error = largest_error(frame_of(au, 0.3f, 0.3f));
        EXPECT_GT(error, 1e-5f) << "AU" << au;  // the stop is there
        EXPECT_LT(error, 1e-3f) << "AU" << au;
    }
}

// Rotations become their chord: exact at 0 and 1, near between. The figures are in
// docs/export.md; these bounds catch a target that is wrong rather than approximate.
TEST(AuMorphTargets, RotationsBetweenRestAndFullStayNearTheRig) {
    const float jaw = largest_error(frame_of(26, 0.5f, 0.5f));
    const float head = largest_error(frame_of(51, 0.5f, 0.5f));
    const float blink = largest_error(frame_of(45, 0.5f, 0.5f));
    std::printf(
        "half-way chord error: jaw (AU26) %.2f mm, head turn (AU51) %.2f mm, blink (AU45) "
        "%.2f mm\n",
        jaw * 1e3f, head * 1e3f, blink * 1e3f);
    EXPECT_GT(jaw, 0.0f);
    EXPECT_LT(jaw, 2e-3f);
    EXPECT_LT(head, 5e-3f);
    EXPECT_LT(blink, 2e-3f);
}

TEST(AuMorphTargets, AWeightTrackHasOneKeyPerFrame) {
    std::vector<AuFrame> frames(4);
    frames[2] = frame_of(12, 1.0f, 0.5f);
    const WeightTrack track = au_weight_track(targets(), frames, 25.0);
    ASSERT_EQ(track.key_count(), 4u);
    EXPECT_EQ(track.target_count, targets().targets.size());
    EXPECT_DOUBLE_EQ(track.times[2].count(), 0.08);
    EXPECT_FLOAT_EQ(track.key(2)[index_of("AU12_R")], 0.5f);
    EXPECT_FLOAT_EQ(track.key(1)[index_of("AU12_R")], 0.0f);
}

}  // namespace
}  // namespace mien
