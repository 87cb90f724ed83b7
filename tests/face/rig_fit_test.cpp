#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include <glm/geometric.hpp>

#include "face/default_head.h"
#include "face/displacement_target.h"
#include "face/face_rig.h"
#include "face/ict_head.h"
#include "face/marker_file.h"
#include "face/rig_data.h"
#include "face/rig_fit.h"
#include "face/rig_fit_report.h"
#include "face/rig_writer.h"
#include "face/sculpted_shapes.h"
#include "face/shape_mapping.h"
#include "support/default_rig.h"
#include "support/skin_markers.h"

namespace mien {
namespace {

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;

const FaceRig& rig() {
    return test::default_head_rig();
}

const LinearTerm& first_term(const RigData& data, int au) {
    for (const LinearTerm& t : data.terms)
        if (t.au == au && !t.mirror_copy)
            return t;
    ADD_FAILURE() << "no term for AU" << au;
    return data.terms.front();
}
LinearTerm& first_term(RigData& data, int au) {
    return const_cast<LinearTerm&>(first_term(static_cast<const RigData&>(data), au));
}
void remirror(RigData& data) {
    for (std::size_t i = 0; i + 1 < data.terms.size(); ++i) {
        if (data.terms[i].mirrored && data.terms[i + 1].mirror_copy) {
            LinearTerm copy = mirror_term(data.terms[i]);
            copy.side = data.terms[i + 1].side;
            copy.mirrored = false;
            copy.mirror_copy = true;
            data.terms[i + 1] = copy;
        }
    }
}

// The fit's model of the rig is the rig: the default rig measured against its own field (every
// kind of AU: mirrored terms with masks, the jaw, lids with their lift, the eyes) leaves nothing.
TEST(RigFit, ItsModelIsTheRigsOwnDeformation) {
    for (int au : {1, 9, 12, 24, 26, 27, 30, 7, 43, 5, 61, 63}) {
        const DisplacementTarget target = rig_target(rig(), rig(), au);
        const FitMeasures m = measure_fit(rig(), target);
        EXPECT_LT(m.residual_fraction, 1e-3f) << "AU" << au;
        EXPECT_GT(m.direction_cosine, 0.9999f) << "AU" << au;
        EXPECT_NEAR(m.magnitude_ratio, 1.0f, 1e-3f) << "AU" << au;
    }
}

// Markers written from a known rig (the seed's method: points at rest and with one AU) are read
// back and fitted from the default rig; the known numbers come back.
TEST(RigFit, MarkerRoundTripRecoversAKnownRig) {
    RigData known = default_rig_data().data;
    LinearTerm& smile = first_term(known, 12);
    smile.centre += glm::vec3(0.05f, 0.06f, -0.02f);
    smile.scale *= 1.4f;
    smile.angles += glm::vec2(15.0f, -10.0f) * kDegree;
    remirror(known);
    const FaceRig known_rig = FaceRig::build(default_head().model, default_head().landmarks, known);
    const DisplacementTarget field = rig_target(rig(), known_rig, 12);

    // 400 markers where the known AU moves the skin, on both sides, plus every 40th still point.
    MarkerFile markers;
    markers.au = 12;
    markers.metres_per_unit = 0.001f;
    for (std::size_t i = 0; i < field.rest.size(); ++i) {
        if (field.kinds[i] != PartKind::skin)
            continue;
        const float moved = glm::length(field.displacement[i]);
        if ((moved > 2e-4f && i % 5 == 0) || i % 40 == 0) {
            markers.rest.push_back(field.rest[i]);
            markers.moved.push_back(field.rest[i] + field.displacement[i]);
        }
    }
    std::ostringstream text;
    write_marker_file(text, markers, "AU12 of a known rig");
    const MarkerFileResult read = parse_marker_file(make_source("known.markers", text.str()));
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics, {});
    EXPECT_EQ(read.markers.rest.size(), markers.rest.size());

    const AuFit fit = fit_au(rig(), marker_target(read.markers, "known.markers"));
    ASSERT_TRUE(fit.report.fitted_anything) << fit.report.note;
    // The default rig's AU12 is far from the known one (a third of its motion is residual); the
    // fitted one leaves almost nothing.
    EXPECT_GT(fit.report.start.residual_fraction, 0.3f);
    EXPECT_GT(fit.report.fitted.direction_cosine, 0.995f);
    EXPECT_LT(fit.report.fitted.residual_fraction, 0.05f);
    const LinearTerm& got = first_term(fit.data, 12);
    EXPECT_LT(glm::length(got.centre - smile.centre), 0.02f);
    EXPECT_NEAR(got.scale, smile.scale, 0.05f * smile.scale);
    EXPECT_NEAR(got.angles.x, smile.angles.x, 2.0f * kDegree);
    EXPECT_NEAR(got.angles.y, smile.angles.y, 2.0f * kDegree);
}

TEST(RigFit, MarkersRecoverTheJawsTurn) {
    RigData known = default_rig_data().data;
    for (JawMotion& j : known.jaw)
        if (j.au == 26)
            j.rotation = 15.0f * kDegree;
    const FaceRig known_rig = FaceRig::build(default_head().model, default_head().landmarks, known);
    const DisplacementTarget field = rig_target(rig(), known_rig, 26);
    const MarkerFile markers = test::skin_markers(field, 7);
    const AuFit fit = fit_au(rig(), marker_target(markers, "jaw"));
    ASSERT_TRUE(fit.report.fitted_anything) << fit.report.note;
    for (const JawMotion& j : fit.data.jaw) {
        if (j.au == 26) {
            EXPECT_NEAR(j.rotation / kDegree, 15.0f, 0.3f);
        }
    }
}

TEST(RigFit, TwoFitsGiveIdenticalNumbers) {
    RigData other = default_rig_data().data;
    first_term(other, 4).centre.y += 0.05f;
    first_term(other, 4).angles.y -= 10.0f * kDegree;
    remirror(other);
    const FaceRig other_rig = FaceRig::build(default_head().model, default_head().landmarks, other);
    const DisplacementTarget target = rig_target(rig(), other_rig, 4);
    const AuFit a = fit_au(rig(), target);
    const AuFit b = fit_au(rig(), target);
    ASSERT_TRUE(a.report.fitted_anything);
    ASSERT_EQ(a.data.terms.size(), b.data.terms.size());
    for (std::size_t i = 0; i < a.data.terms.size(); ++i) {
        EXPECT_EQ(a.data.terms[i].centre, b.data.terms[i].centre);
        EXPECT_EQ(a.data.terms[i].precision, b.data.terms[i].precision);
        EXPECT_EQ(a.data.terms[i].scale, b.data.terms[i].scale);
        EXPECT_EQ(a.data.terms[i].angles, b.data.terms[i].angles);
        EXPECT_EQ(a.data.terms[i].gradient, b.data.terms[i].gradient);
    }
    EXPECT_EQ(a.report.iterations, b.report.iterations);
    EXPECT_EQ(a.report.fitted.direction_cosine, b.report.fitted.direction_cosine);
}

// The fitted numbers written back into the rig's text read as the same rig.
TEST(RigWriter, FittedNumbersSurviveTheRigFile) {
    RigData changed = default_rig_data().data;
    LinearTerm& t = first_term(changed, 12);
    t.centre = {0.4123f, -1.1011f, 0.2502f};
    t.scale = 0.2317f;
    t.angles = {-27.25f * kDegree, 51.5f * kDegree};
    t.gradient[0] = glm::vec3(10.0f, 0.0f, -5.0f) * kDegree;
    remirror(changed);
    for (JawMotion& j : changed.jaw)
        if (j.au == 26)
            j.rotation = 13.5f * kDegree;
    const std::vector<int> aus{12, 26};
    const std::string text =
        replace_au_statements(default_rig_text(), default_rig_data().data, changed, aus);
    const RigDataResult again = parse_rig_data(make_source("fitted.txt", text));
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics, {});
    ASSERT_EQ(again.data.terms.size(), changed.terms.size());
    for (std::size_t i = 0; i < changed.terms.size(); ++i) {
        const LinearTerm &a = again.data.terms[i], &b = changed.terms[i];
        EXPECT_LT(glm::length(a.centre - b.centre), 1e-3f) << i;
        EXPECT_NEAR(a.scale, b.scale, 1e-3f) << i;
        EXPECT_NEAR(a.angles.x, b.angles.x, 1e-3f) << i;
        EXPECT_NEAR(a.gradient[0].z, b.gradient[0].z, 1e-3f) << i;
    }
    for (const JawMotion& j : again.data.jaw) {
        if (j.au == 26) {
            EXPECT_NEAR(j.rotation, 13.5f * kDegree, 1e-4f);
        }
    }
    // Everything else is the file as written: its comments too.
    EXPECT_NE(text.find("# "), std::string::npos);
}

// An eye turn fitted to a target that moves only the lids (as ICT's eyeLook shapes do) would be
// left free: the fit says so and keeps the rig's numbers.
TEST(RigFit, AnEyeTargetWithoutEyeballsIsNotFitted) {
    DisplacementTarget lids = rig_target(rig(), rig(), 43);
    lids.au = 61;
    const AuFit fit = fit_au(rig(), lids);
    EXPECT_FALSE(fit.report.fitted_anything);
    EXPECT_NE(fit.report.note.find("no point of the eyeballs"), std::string::npos)
        << fit.report.note;
    EXPECT_EQ(fit.data.eyes[0].yaw, rig().data.eyes[0].yaw);
}

// ---------------------------------------------------------------------------------------------
// The AU↔shape mapping file.

std::string located(const Diagnostic& d) {
    std::ostringstream s;
    const LineColumn at = d.file->line_column(d.span.begin);
    s << at.line << ":" << at.column;
    return s.str();
}

TEST(ShapeMapping, ReadsManyToManyPerSideWeighted) {
    const ShapeMappingResult r = parse_shape_mapping(
        make_source("m.txt",
                    "mien-shape-mapping 1\n# comment\n12 L: mouthSmile_L 1.0\n12R: mouthSmile_R\n"
                    "28: mouthRollLower 1 mouthRollUpper 0.5\n6 L: cheekSquint_L eyeSquint_L 0.3\n"
                    "7 L : eyeSquint_L\n"));
    ASSERT_TRUE(r.ok()) << format_diagnostics(r.diagnostics, {});
    ASSERT_EQ(r.mapping.links.size(), 7u);
    EXPECT_EQ(r.mapping.links[1].side, MappingSide::right);
    EXPECT_EQ(r.mapping.links[1].weight, 1.0f);
    EXPECT_EQ(r.mapping.links[3].shape, "mouthRollUpper");
    EXPECT_EQ(r.mapping.links[3].side, MappingSide::both);
    EXPECT_EQ(r.mapping.links[3].weight, 0.5f);
    EXPECT_EQ(r.mapping.aus(), (std::vector<int>{6, 7, 12, 28}));
    // Read the other way: AU intensities to shape weights (eyeSquint_L serves AU6 and AU7).
    AuFrame frame;
    frame.set(6, Side::left, 0.5f);
    frame.set(7, Side::left, 1.0f);
    frame.set(12, Side::right, 0.8f);
    const auto w = shape_weights(r.mapping, frame);
    EXPECT_FLOAT_EQ(w.at("eyeSquint_L"), 0.5f * 0.3f + 1.0f);
    EXPECT_FLOAT_EQ(w.at("mouthSmile_R"), 0.8f);
    EXPECT_EQ(w.count("mouthSmile_L"), 0u);
}

TEST(ShapeMapping, BadLinesAreLocated) {
    const auto source =
        make_source("bad.txt",
                    "mien-shape-mapping 1\n12 X: mouthSmile_L\n99: a\n12 L mouthSmile_L\n"
                    "12 L: 1.0\n12 L: mouthSmile_L 1.0x\n15 L:\n");
    const ShapeMappingResult r = parse_shape_mapping(source);
    ASSERT_EQ(r.diagnostics.size(), 6u) << format_diagnostics(r.diagnostics, {});
    EXPECT_EQ(located(r.diagnostics[0]), "2:4");  // side X
    EXPECT_NE(r.diagnostics[0].message.find("unknown side 'X'"), std::string::npos);
    EXPECT_EQ(located(r.diagnostics[1]), "3:1");  // AU99
    EXPECT_NE(r.diagnostics[1].message.find("'99' is not an action unit"), std::string::npos);
    EXPECT_EQ(located(r.diagnostics[2]), "4:1");   // no colon
    EXPECT_EQ(located(r.diagnostics[3]), "5:7");   // a number where a shape belongs
    EXPECT_EQ(located(r.diagnostics[4]), "6:20");  // a bad weight
    EXPECT_NE(r.diagnostics[4].message.find("'1.0x' is not a number"), std::string::npos);
    EXPECT_NE(r.diagnostics[5].message.find("names no shape"), std::string::npos);
    EXPECT_FALSE(parse_shape_mapping(make_source("h.txt", "12 L: a\n")).ok());
}

TEST(ShapeMapping, UnknownShapesAreLocatedWithASuggestion) {
    const ShapeMappingResult r =
        parse_shape_mapping(make_source("m.txt", "mien-shape-mapping 1\n12 L: mouthSmle_L 1\n"));
    ASSERT_TRUE(r.ok());
    const auto d = check_shape_names(r.mapping, {"mouthSmile_L", "mouthSmile_R"}, "shapes/");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(located(d[0]), "2:7");
    EXPECT_NE(d[0].hint.find("mouthSmile_L"), std::string::npos);
}

// AU30's side is its direction: a mapping's jawLeft (L) and jawRight (R) together would cancel,
// so its target is the left shape alone.
TEST(ShapeMapping, Au30TargetIsTheLeftShapeAlone) {
    const ShapeMappingResult r = parse_shape_mapping(
        make_source("m.txt", "mien-shape-mapping 1\n30 L: jawLeft\n30 R: jawRight\n"));
    ASSERT_TRUE(r.ok()) << format_diagnostics(r.diagnostics, {});
    SculptedShapes shapes;
    shapes.neutral = {glm::vec3(0.0f)};
    shapes.shapes["jawLeft"] = {{0, glm::vec3(0.01f, 0.0f, 0.0f)}};
    shapes.shapes["jawRight"] = {{0, glm::vec3(-0.01f, 0.0f, 0.0f)}};
    const DisplacementTarget t = shapes_target(r.mapping, shapes, 30);
    EXPECT_TRUE(t.left);
    EXPECT_FALSE(t.right);
    ASSERT_EQ(t.displacement.size(), 1u);
    EXPECT_EQ(t.displacement[0], glm::vec3(0.01f, 0.0f, 0.0f));
    EXPECT_EQ(t.source, "jawLeft");
}

// The presets shipped with mien read without a problem.
TEST(ShapeMapping, PresetsRead) {
    for (const char* name : {"arkit.txt", "makehuman.txt"}) {
        const ShapeMappingResult r =
            load_shape_mapping(std::string(MIEN_SOURCE_DIR) + "/assets/mappings/" + name);
        EXPECT_TRUE(r.ok()) << name << "\n" << format_diagnostics(r.diagnostics, {});
        EXPECT_GT(r.mapping.links.size(), 20u) << name;
    }
}

// ---------------------------------------------------------------------------------------------
// Real targets: ICT FaceKit's own sculpted shapes, on its own head.

struct IctShapes {
    testing::IctHead head;
    SculptedShapes shapes;
    ShapeMapping mapping;
};

const IctShapes* ict_shapes() {
    static const std::optional<IctShapes> loaded = []() -> std::optional<IctShapes> {
        auto head = testing::load_ict_head(MIEN_SHARED_DIR);
        if (!head)
            return std::nullopt;
        const std::string dir = std::string(MIEN_SHARED_DIR) + "/faces/ict-facekit";
        SculptedShapesLoad shapes =
            load_sculpted_shapes(dir + "/generic_neutral_mesh.obj", dir + "/shapes", 0.01f);
        ShapeMappingResult mapping =
            load_shape_mapping(std::string(MIEN_SOURCE_DIR) + "/assets/mappings/arkit.txt");
        if (!shapes.ok() || !mapping.ok())
            return std::nullopt;
        return IctShapes{std::move(*head), std::move(*shapes.shapes), std::move(mapping.mapping)};
    }();
    return loaded ? &*loaded : nullptr;
}

// The ARKit preset names every shape ICT has for an AU; the one ICT lacks (tongueOut, AU19) is a
// warning, not an error: a preset is written for every face. A near spelling is a typo: an error.
TEST(RigFit, IctShapesAreNamedByThePresetButTheTongue) {
    const IctShapes* ict = ict_shapes();
    if (!ict)
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent";
    EXPECT_EQ(ict->shapes.shapes.size(), 57u);
    const auto d = check_shape_names(ict->mapping, ict->shapes.names(), "shapes");
    ASSERT_EQ(d.size(), 1u) << format_diagnostics(d, {});
    EXPECT_EQ(d[0].severity, Severity::warning);
    EXPECT_NE(d[0].message.find("'tongueOut'"), std::string::npos) << d[0].message;
    std::vector<std::string> misspelt = ict->shapes.names();
    for (std::string& name : misspelt)
        if (name == "jawOpen")
            name = "jawOpne";
    const auto typo = check_shape_names(ict->mapping, misspelt, "shapes");
    EXPECT_TRUE(has_errors(typo)) << format_diagnostics(typo, {});
}

// What docs/rigging.md states for ICT's own head: AU12 and AU26 meet the goal (mean direction
// cosine ≥ 0.8 over the moving region, magnitude within ±30 %); AU4 reaches the cosine, its
// magnitude stays short (about 0.6: ICT's brow lowering is broader than two Gaussians).
TEST(RigFit, FollowsIctsOwnShapes) {
    const IctShapes* ict = ict_shapes();
    if (!ict)
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent";
    const FaceRig ict_rig =
        FaceRig::build(ict->head.model, ict->head.landmarks, default_rig_data().data);
    struct Stated {
        int au;
        bool goal;
    };
    for (const Stated stated : {Stated{12, true}, Stated{26, true}, Stated{4, false}}) {
        const int au = stated.au;
        const AuFit fit = fit_au(ict_rig, shapes_target(ict->mapping, ict->shapes, au));
        ASSERT_TRUE(fit.report.fitted_anything) << "AU" << au << ": " << fit.report.note;
        EXPECT_GT(fit.report.moving, 50u) << "AU" << au;
        EXPECT_GE(fit.report.fitted.direction_cosine, 0.8f) << "AU" << au;
        EXPECT_GE(fit.report.fitted.direction_cosine, fit.report.start.direction_cosine)
            << "AU" << au;
        EXPECT_LT(fit.report.fitted.residual_fraction, fit.report.start.residual_fraction)
            << "AU" << au;
        if (stated.goal) {
            EXPECT_TRUE(meets_goal(fit.report.fitted))
                << "AU" << au << ": cos " << fit.report.fitted.direction_cosine << ", magnitude "
                << fit.report.fitted.magnitude_ratio;
        }
    }
}

}  // namespace
}  // namespace mien
