// The ARKit mapping both ways: mien's preset parses and names only ARKit shapes, AU frames become
// the weights shape_weights gives (under ARKit's names), and those weights solve back into the
// AUs, but for the ones no weights can tell apart.
#include "perform/arkit_mapping.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace mien {
namespace {

ShapeMapping preset() {
    ShapeMappingResult mapping = default_arkit_mapping();
    EXPECT_TRUE(mapping.diagnostics.empty()) << format_diagnostics(mapping.diagnostics);
    return std::move(mapping.mapping);
}

std::size_t shape(std::string_view name) {
    return *arkit_shape_index(name);
}

TEST(ArkitMapping, TheBuiltInPresetIsTheAssetAndNamesOnlyArkitShapes) {
    std::ifstream in(std::string(MIEN_SOURCE_DIR) + "/assets/mappings/arkit.txt");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(default_arkit_mapping_text(), text.str());
    for (const ShapeLink& link : preset().links)
        EXPECT_TRUE(arkit_shape_index(link.shape).has_value()) << link.shape;
}

TEST(ArkitMapping, FramesBecomeTheMappingsWeightsUnderArkitsNames) {
    const ShapeMapping mapping = preset();
    AuFrame frame;
    frame.set(12, Side::left, 0.7f);
    frame.set(1, Side::both, 0.4f);
    frame.set(26, Side::both, 0.6f);
    frame.set(28, Side::both, 0.3f);
    frame.set(61, Side::both, 0.5f);
    const ArkitFrame arkit = arkit_frame(mapping, frame);
    EXPECT_FLOAT_EQ(arkit.shapes[shape("MouthSmileLeft")], 0.7f);
    EXPECT_FLOAT_EQ(arkit.shapes[shape("MouthSmileRight")], 0.0f);
    EXPECT_FLOAT_EQ(arkit.shapes[shape("BrowInnerUp")], 0.4f);  // browInnerUp_L and _R: one
    EXPECT_FLOAT_EQ(arkit.shapes[shape("JawOpen")], 0.3f);      // AU26 at 0.5
    EXPECT_FLOAT_EQ(arkit.shapes[shape("MouthRollLower")], 0.3f);
    EXPECT_FLOAT_EQ(arkit.shapes[shape("MouthRollUpper")], 0.3f);
    EXPECT_FLOAT_EQ(arkit.shapes[shape("EyeLookOutLeft")], 0.5f);
    EXPECT_FLOAT_EQ(arkit.shapes[shape("EyeLookInRight")], 0.5f);
    // Every other weight is shape_weights' under its ARKit name.
    for (const auto& [name, weight] : shape_weights(mapping, frame)) {
        if (name.starts_with("browInnerUp"))
            continue;
        EXPECT_FLOAT_EQ(arkit.shapes[shape(name)], std::min(weight, 1.0f)) << name;
    }
    // Weights that add past 1 are held at 1.
    AuFrame wide;
    wide.set(26, Side::both, 1.0f);
    wide.set(27, Side::both, 1.0f);
    EXPECT_FLOAT_EQ(arkit_frame(mapping, wide).shapes[shape("JawOpen")], 1.0f);
}

// Whether an AU's sides have ARKit shapes of their own: AU12's MouthSmileLeft and Right do, AU1's
// browInnerUp_L and _R are both ARKit's BrowInnerUp, AU28's rolls are midline. An AU without comes
// back on both sides, the larger.
bool sided_in_arkit(const ShapeMapping& mapping, int au) {
    for (const ShapeLink* link : mapping.links_of(au)) {
        const std::string_view name = arkit_shape_names()[shape(link->shape)];
        if (link->side != MappingSide::both && (name.ends_with("Left") || name.ends_with("Right")))
            return true;
    }
    return false;
}

// Every AU the mapping covers, alone, at several intensities, and mixed at random.
TEST(ArkitMapping, WeightsSolveBackIntoTheirAus) {
    const ShapeMapping mapping = preset();
    const ArkitSolver solver(mapping);
    const std::vector<int> aus = solver.aus();
    EXPECT_EQ(aus.size(), 32u);
    for (int au : aus) {
        for (float intensity : {0.1f, 0.45f, 1.0f}) {
            for (Side side : {Side::left, Side::right, Side::both}) {
                AuFrame frame;
                frame.set(au, side, intensity);
                const AuFrame back = solver.solve(arkit_frame(mapping, frame));
                if (au == 25 || au == 26 || au == 27 || au == 43 ||
                    (au == 46 && side == Side::both))
                    continue;  // below (a wink on both sides is a blink)
                const bool midline = !sided_in_arkit(mapping, au);
                for (int other : aus) {
                    for (Side s : {Side::left, Side::right}) {
                        EXPECT_NEAR(back.get(other, s), frame.get(other, midline ? Side::both : s),
                                    2e-4)
                            << "AU" << au << " at " << intensity << ": AU" << other;
                    }
                }
            }
        }
    }
    // Random mixtures of the AUs that can be told apart, within the weights' range.
    std::mt19937 random(3);
    std::uniform_real_distribution<float> intensity(0.0f, 1.0f);
    for (int trial = 0; trial < 300; ++trial) {
        AuFrame frame;
        for (int au : aus) {
            if (au == 25 || au == 26 || au == 27 || au == 43 || au == 46 || random() % 3 != 0)
                continue;
            frame.set(au, Side::left, intensity(random));
            frame.set(au, Side::right, intensity(random));
        }
        const AuFrame back = solver.solve(arkit_frame(mapping, frame));
        for (int au : aus) {
            const bool midline = !sided_in_arkit(mapping, au);
            for (Side s : {Side::left, Side::right}) {
                ASSERT_NEAR(back.get(au, s), frame.get(au, midline ? Side::both : s), 2e-4)
                    << "trial " << trial << " AU" << au;
            }
        }
    }
}

TEST(ArkitMapping, AusTheWeightsCannotTellApartReadAsTheGentlerOne) {
    const ShapeMapping mapping = preset();
    const ArkitSolver solver(mapping);
    // jawOpen is AU25 (0.2) and AU26 (0.5) together up to 0.7, then AU27 (1) for the rest.
    AuFrame open;
    open.set(27, Side::both, 0.35f);
    AuFrame back = solver.solve(arkit_frame(mapping, open));
    EXPECT_NEAR(back.get(25, Side::both), 0.5f, 1e-4);
    EXPECT_NEAR(back.get(26, Side::both), 0.5f, 1e-4);
    EXPECT_NEAR(back.get(27, Side::both), 0.0f, 1e-4);
    open.set(27, Side::both, 0.8f);
    back = solver.solve(arkit_frame(mapping, open));
    EXPECT_NEAR(back.get(25, Side::both), 1.0f, 1e-4);
    EXPECT_NEAR(back.get(26, Side::both), 1.0f, 1e-4);
    EXPECT_NEAR(back.get(27, Side::both), 0.1f, 1e-4);
    // Lips parted and jaw dropped alike (as speech moves them) come back as they were.
    AuFrame speaking;
    speaking.set(25, Side::both, 0.6f);
    speaking.set(26, Side::both, 0.6f);
    back = solver.solve(arkit_frame(mapping, speaking));
    EXPECT_NEAR(back.get(25, Side::both), 0.6f, 1e-4);
    EXPECT_NEAR(back.get(26, Side::both), 0.6f, 1e-4);
    // AU25 alone opens jawOpen by a fifth of its intensity; read back, the jaw opens the same.
    AuFrame parted;
    parted.set(25, Side::both, 0.7f);
    EXPECT_NEAR(arkit_frame(mapping, parted).shapes[shape("JawOpen")], 0.14f, 1e-6);
    back = solver.solve(arkit_frame(mapping, parted));
    EXPECT_NEAR(0.2f * back.get(25, Side::both) + 0.5f * back.get(26, Side::both), 0.14f, 1e-4);
    // A wink (AU46) is eyeBlink on its side alone, and comes back as a wink, not as AU43.
    AuFrame wink;
    wink.set(46, Side::right, 0.8f);
    EXPECT_NEAR(arkit_frame(mapping, wink).shapes[shape("EyeBlinkRight")], 0.8f, 1e-6);
    EXPECT_EQ(arkit_frame(mapping, wink).shapes[shape("EyeBlinkLeft")], 0.0f);
    back = solver.solve(arkit_frame(mapping, wink));
    EXPECT_NEAR(back.get(46, Side::right), 0.8f, 1e-4);
    EXPECT_NEAR(back.get(46, Side::left), 0.0f, 1e-4);
    EXPECT_NEAR(back.get(43, Side::right), 0.0f, 1e-4);
    EXPECT_NEAR(back.get(45, Side::both), 0.0f, 1e-4);
    // Tongue show (AU19) is TongueOut, both ways.
    AuFrame tongue;
    tongue.set(19, Side::both, 0.4f);
    EXPECT_NEAR(arkit_frame(mapping, tongue).shapes[shape("TongueOut")], 0.4f, 1e-6);
    EXPECT_NEAR(solver.solve(arkit_frame(mapping, tongue)).get(19, Side::both), 0.4f, 1e-4);
    // Eyes closed (AU43) read as a blink (AU45): both close the lids the same.
    AuFrame closed;
    closed.set(43, Side::both, 0.9f);
    back = solver.solve(arkit_frame(mapping, closed));
    EXPECT_NEAR(back.get(45, Side::both), 0.9f, 1e-4);
    EXPECT_NEAR(back.get(43, Side::both), 0.0f, 1e-4);
    // One eye closed is a wink (AU46) on that side: AU45 moves both, AU43 is the same shape.
    AuFrame one;
    one.set(43, Side::left, 0.9f);
    back = solver.solve(arkit_frame(mapping, one));
    EXPECT_NEAR(back.get(46, Side::left), 0.9f, 1e-3);
    EXPECT_NEAR(back.get(46, Side::right), 0.0f, 1e-3);
    EXPECT_NEAR(back.get(43, Side::left), 0.0f, 1e-3);
    EXPECT_NEAR(back.get(45, Side::both), 0.0f, 1e-3);
}

TEST(ArkitMapping, TheEyesLookShapesCanBeLeftUnread) {
    const ShapeMapping mapping = preset();
    const ArkitSolver solver(mapping);
    AuFrame frame;
    frame.set(62, Side::both, 0.5f);
    frame.set(12, Side::both, 0.5f);
    const AuFrame back = solver.solve(arkit_frame(mapping, frame), false);
    EXPECT_EQ(back.get(62, Side::both), 0.0f);
    EXPECT_NEAR(back.get(12, Side::both), 0.5f, 1e-4);
    EXPECT_TRUE(solver.read_shapes()[shape("TongueOut")]);
    EXPECT_FALSE(solver.read_shapes()[shape("MouthClose")]);
    EXPECT_TRUE(solver.read_shapes()[shape("JawOpen")]);
}

}  // namespace
}  // namespace mien
