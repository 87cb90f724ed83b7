#include "face/own_shapes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <unistd.h>

#include <glm/geometric.hpp>

#include "face/gltf_face.h"
#include "face/gltf_shapes.h"
#include "face/landmark_fit.h"
#include "face/mapping_presets.h"
#include "face/model_import.h"
#include "face/rig_data.h"

namespace mien {
namespace {

const std::string kShared = MIEN_SHARED_DIR;
const std::string kIct = kShared + "/faces/ict-facekit";
// ICT's mouth corners (Multi-PIE 48 and 54, ict-facekit/README.md), the OBJ's vertex indices.
constexpr std::uint32_t kMouthCorners[2] = {5708, 6213};
// The GLB's scene is moved by this, so the node transforms are part of what is checked.
const glm::vec3 kOffset(0.0f, 0.05f, 0.01f);

// A face with its shapes bound, as `--face` makes it.
struct ShapedFace {
    FaceModel model;
    FaceRig rig;
    OwnShapes shapes;
    std::vector<glm::vec3> neutral;  // the shapes' neutral (the OBJ's order), metres
};

std::optional<glm::vec3> obj_vertex(std::uint32_t index) {
    std::ifstream in(kIct + "/generic_neutral_mesh.obj");
    std::string line;
    std::uint32_t at = 0;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) != 0)
            continue;
        if (at++ == index) {
            std::istringstream s(line.substr(2));
            glm::vec3 p;
            s >> p.x >> p.y >> p.z;
            return p * 0.01f;
        }
    }
    return std::nullopt;
}

std::optional<ShapedFace> shaped_face(const std::string& model_path,
                                      const SculptedShapesLoad& load) {
    ModelImport import = import_face_model(model_path);
    EXPECT_TRUE(import.ok());
    EXPECT_TRUE(load.ok());
    if (!import.ok() || !load.ok())
        return std::nullopt;
    const FaceLandmarkSource found =
        landmarks_for_face(*import.model, model_path, import.report.metres_per_unit);
    EXPECT_TRUE(found.landmarks);
    if (!found.landmarks)
        return std::nullopt;
    const std::optional<PresetMatch> preset = choose_mapping_preset(load.shapes->names());
    EXPECT_TRUE(preset);
    if (!preset)
        return std::nullopt;
    EXPECT_EQ(preset->name, "arkit");
    EXPECT_EQ(preset->matched + 1, preset->total);  // all the preset's shapes but tongueOut
    OwnShapesBinding bound =
        bind_own_shapes(*import.model, *load.shapes, *mapping_preset(preset->name), "arkit", false);
    EXPECT_TRUE(bound.ok());
    if (!bound.ok())
        return std::nullopt;
    EXPECT_EQ(bound.shapes->bound_vertices, bound.shapes->model_vertices);
    FaceRig rig = FaceRig::build(*import.model, *found.landmarks, default_rig_data().data);
    return ShapedFace{std::move(*import.model), std::move(rig), std::move(*bound.shapes),
                      load.shapes->neutral};
}

// The skin vertex at `p` (metres, within 0.01 mm).
std::pair<int, std::uint32_t> vertex_at(const FaceModel& model, glm::vec3 p) {
    std::pair<int, std::uint32_t> best{-1, 0};
    float best_d = 1e-5f;
    for (std::size_t part = 0; part < model.parts.size(); ++part)
        for (std::size_t v = 0; v < model.parts[part].positions.size(); ++v)
            if (const float d = glm::distance(model.parts[part].positions[v], p); d < best_d) {
                best_d = d;
                best = {static_cast<int>(part), static_cast<std::uint32_t>(v)};
            }
    return best;
}

class IctOwnShapes : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (!std::filesystem::exists(kIct + "/generic_neutral_mesh.obj"))
            return;
        const auto meshes = testing::ict_gltf_meshes(kShared);
        const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                          ("mien_own_shapes_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        glb_path_ = (dir / "ict.glb").string();
        ASSERT_TRUE(testing::write_bytes(glb_path_,
                                         testing::glb_bytes(testing::gltf_face(*meshes, kOffset))));
        glb_ = shaped_face(glb_path_, load_gltf_shapes(glb_path_));
        const std::string obj = kIct + "/generic_neutral_mesh.obj";
        obj_ = shaped_face(obj, load_sculpted_shapes(obj, kIct + "/shapes", 0.01f));
    }
    static void TearDownTestSuite() {
        if (!glb_path_.empty())
            std::filesystem::remove_all(std::filesystem::path(glb_path_).parent_path());
    }
    void SetUp() override {
        if (!std::filesystem::exists(kIct + "/generic_neutral_mesh.obj"))
            GTEST_SKIP() << "../shared/faces/ict-facekit is absent (a clone without ../shared)";
        ASSERT_TRUE(glb_ && obj_);
    }
    static inline std::string glb_path_;
    static inline std::optional<ShapedFace> glb_, obj_;
};

// The displacement of the model vertex at ICT's vertex `index` under `frame`.
glm::vec3 moved(const ShapedFace& face, std::uint32_t index, const AuFrame& frame,
                glm::vec3 offset) {
    const auto [part, v] = vertex_at(face.model, *obj_vertex(index) + offset);
    EXPECT_GE(part, 0);
    Pose pose = make_pose(face.rig);
    deform_with_own_shapes(face.rig, face.shapes, frame, pose);
    return pose.positions[static_cast<std::size_t>(part)][v] -
           face.model.parts[static_cast<std::size_t>(part)].positions[v];
}

TEST_F(IctOwnShapes, Au12MovesTheMouthCornersByTheFacesOwnSmile) {
    for (const ShapedFace* face : {&*glb_, &*obj_}) {
        const glm::vec3 offset = face == &*glb_ ? kOffset : glm::vec3(0.0f);
        for (const std::uint32_t corner : kMouthCorners) {
            // The subject's left corner is at +X.
            const bool left = obj_vertex(corner)->x > 0.0f;
            AuFrame one_side;
            one_side.set(12, left ? Side::left : Side::right, 1.0f);
            const glm::vec3 own =
                testing::ict_shape_delta(kShared, left ? "mouthSmile_L" : "mouthSmile_R", corner);
            ASSERT_GT(glm::length(own), 0.005f);  // ICT's smile moves a corner by centimetres
            const glm::vec3 d = moved(*face, corner, one_side, offset);
            EXPECT_LT(glm::distance(d, own), 1e-6f) << "corner " << corner;
            // At half intensity, half of it; with both sides, the other side's share added.
            one_side.set(12, left ? Side::left : Side::right, 0.5f);
            EXPECT_LT(glm::distance(moved(*face, corner, one_side, offset), 0.5f * own), 1e-6f);
            AuFrame both;
            both.set(12, Side::both, 1.0f);
            const glm::vec3 other =
                testing::ict_shape_delta(kShared, left ? "mouthSmile_R" : "mouthSmile_L", corner);
            EXPECT_LT(glm::distance(moved(*face, corner, both, offset), own + other), 1e-6f);
        }
    }
}

TEST_F(IctOwnShapes, AusTheMappingLacksAreTheCarriedRigs) {
    // AU11 and AU13 are not in the ARKit preset: the face moves as the plain rig moves it.
    for (const int au : {11, 13}) {
        AuFrame frame;
        frame.set(au, Side::both, 1.0f);
        Pose own = make_pose(glb_->rig), rig = make_pose(glb_->rig);
        deform_with_own_shapes(glb_->rig, glb_->shapes, frame, own);
        deform(glb_->rig, frame, rig);
        EXPECT_EQ(own.positions, rig.positions) << "AU" << au;
        float largest = 0.0f;
        for (std::size_t p = 0; p < own.positions.size(); ++p)
            for (std::size_t v = 0; v < own.positions[p].size(); ++v)
                largest = std::max(
                    largest, glm::distance(own.positions[p][v], glb_->model.parts[p].positions[v]));
        EXPECT_GT(largest, 0.001f) << "AU" << au << " moves the face";
    }
}

TEST_F(IctOwnShapes, GazeTurnsTheEyeballsByTheRigAndTheLidsByTheShapes) {
    AuFrame frame;
    frame.set(63, Side::both, 1.0f);  // eyes up: eyeLookUp_L + eyeLookUp_R, which move no eyeball
    Pose own = make_pose(glb_->rig), rig = make_pose(glb_->rig);
    deform_with_own_shapes(glb_->rig, glb_->shapes, frame, own);
    deform(glb_->rig, frame, rig);
    ASSERT_GE(glb_->rig.eyes[0].part, 0);
    const auto eye = static_cast<std::size_t>(glb_->rig.eyes[0].part);
    EXPECT_EQ(own.positions[eye], rig.positions[eye]);
    EXPECT_NE(own.positions[eye], glb_->model.parts[eye].positions);  // they turned
    const auto skin = static_cast<std::size_t>(glb_->rig.skin_part);
    EXPECT_NE(own.positions[skin], rig.positions[skin]);  // the lids follow ICT's own shapes
}

TEST_F(IctOwnShapes, TheJawOpensByTheShapeAloneTeethIncluded) {
    AuFrame frame;
    frame.set(26, Side::both, 1.0f);  // jawOpen at 0.5 in the preset
    // A lower incisor of ICT (its teeth are 17039-21450; this one moves with jawOpen).
    std::uint32_t tooth = 0;
    float largest = 0.0f;
    for (std::uint32_t v = 19247; v < 21451; v += 37) {
        const float d = glm::length(testing::ict_shape_delta(kShared, "jawOpen", v));
        if (d > largest) {
            largest = d;
            tooth = v;
        }
    }
    ASSERT_GT(largest, 0.01f);
    const glm::vec3 d = moved(*glb_, tooth, frame, kOffset);
    EXPECT_LT(glm::distance(d, 0.5f * testing::ict_shape_delta(kShared, "jawOpen", tooth)), 1e-6f)
        << "the rig's jaw stays shut";
}

TEST_F(IctOwnShapes, TheSameFrameGivesTheSamePose) {
    AuFrame frame;
    frame.set(6, Side::both, 0.7f);
    frame.set(12, Side::left, 0.9f);
    frame.set(26, Side::both, 0.4f);
    frame.set(51, Side::both, 0.5f);
    frame.set(11, Side::both, 0.3f);
    Pose a = make_pose(glb_->rig), b = make_pose(glb_->rig);
    deform_with_own_shapes(glb_->rig, glb_->shapes, frame, a);
    deform_with_own_shapes(glb_->rig, glb_->shapes, frame, b);
    deform_with_own_shapes(glb_->rig, glb_->shapes, frame, b);  // reused
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
}

TEST_F(IctOwnShapes, SaysWhoDrivesEachAu) {
    const auto drivers = au_drivers(&glb_->rig, &glb_->shapes);
    EXPECT_EQ(drivers[static_cast<std::size_t>(au_slot(12))], AuDriver::shapes);
    EXPECT_EQ(drivers[static_cast<std::size_t>(au_slot(11))], AuDriver::rig);
    EXPECT_EQ(drivers[static_cast<std::size_t>(au_slot(51))], AuDriver::rig);
    const std::string line = describe_au_drivers(drivers);
    EXPECT_EQ(line.rfind("AUs by its shapes: 1 2 4 5 6 7 9 10 12 ", 0), 0u) << line;
    EXPECT_NE(line.find("; by the rig: 8 11 13 "), std::string::npos) << line;
}

TEST_F(IctOwnShapes, AGivenMappingsMissingShapesAreLocatedWithASuggestion) {
    const ShapeMappingResult mapping = parse_shape_mapping(
        make_source("mine.txt", "mien-shape-mapping 1\n12 L: mouthSmile_L\n12 R: mouthSmyle_R\n"));
    ASSERT_TRUE(mapping.ok());
    const SculptedShapesLoad load = load_gltf_shapes(glb_path_);
    const OwnShapesBinding bound =
        bind_own_shapes(glb_->model, *load.shapes, mapping.mapping, "mine.txt", true);
    ASSERT_FALSE(bound.ok());
    ASSERT_EQ(bound.diagnostics.size(), 1u);
    const Diagnostic& d = bound.diagnostics[0];
    EXPECT_EQ(d.file->path(), "mine.txt");
    EXPECT_EQ(d.start().line, 3);
    EXPECT_EQ(d.start().column, 7);
    EXPECT_NE(d.message.find("no shape 'mouthSmyle_R'"), std::string::npos) << d.message;
    EXPECT_NE(d.hint.find("mouthSmile_R"), std::string::npos) << d.hint;
}

TEST_F(IctOwnShapes, ShapesOfAnotherMeshAreRefused) {
    SculptedShapesLoad load = load_gltf_shapes(glb_path_);
    for (glm::vec3& p : load.shapes->neutral)
        p += glm::vec3(0.003f, 0.0f, 0.0f);  // 3 mm to the side: no vertex where the face has one
    const OwnShapesBinding bound =
        bind_own_shapes(glb_->model, *load.shapes, *mapping_preset("arkit"), "arkit", false);
    ASSERT_FALSE(bound.ok());
    EXPECT_NE(bound.diagnostics[0].message.find("the shapes are not this face's"),
              std::string::npos)
        << bound.diagnostics[0].message;
}

TEST(ShapeNames, AppleAndLiveLinkSpellingsFindIctsNames) {
    EXPECT_EQ(shape_name_key("mouthSmile_L"), shape_name_key("mouthSmileLeft"));
    EXPECT_EQ(shape_name_key("MouthSmileLeft"), shape_name_key("mouthSmile_L"));
    EXPECT_EQ(shape_name_key("eyeBlink_R"), shape_name_key("EyeBlinkRight"));
    EXPECT_NE(shape_name_key("eyeBlink_R"), shape_name_key("eyeBlink_L"));
    EXPECT_EQ(shape_name_key("jawOpen"), "jawopen");
    const std::vector<std::string> apple = {"mouthSmileLeft", "mouthSmileRight", "jawOpen"};
    const ShapeMapping arkit = *mapping_preset("arkit");
    const std::vector<std::string> resolved = resolve_shape_names(arkit, apple);
    for (std::size_t i = 0; i < arkit.links.size(); ++i) {
        if (arkit.links[i].shape == "mouthSmile_L") {
            EXPECT_EQ(resolved[i], "mouthSmileLeft");
        }
        if (arkit.links[i].shape == "browDown_L") {
            EXPECT_EQ(resolved[i], "");
        }
    }
}

TEST(MappingPresets, TheShippedPresetsParseAndAreChosenByTheirNames) {
    for (const MappingPresetText& preset : mapping_preset_texts()) {
        const ShapeMappingResult parsed =
            parse_shape_mapping(make_source(std::string(preset.path), std::string(preset.text)));
        EXPECT_TRUE(parsed.ok()) << preset.name;
        EXPECT_EQ(count_severity(parsed.diagnostics, Severity::warning), 0) << preset.name;
    }
    EXPECT_FALSE(choose_mapping_preset({"head", "jawOpen"}));
    const std::vector<std::string> makehuman = {
        "eyebrows-left-inner-up",   "eyebrows-right-inner-up", "eyebrows-left-extern-up",
        "eyebrows-right-extern-up", "eyebrows-left-down",      "eyebrows-right-down",
        "eye-left-opened-up",       "eye-right-opened-up",     "eye-left-slit",
        "eye-right-slit",           "nose-left-elevation",     "nose-right-elevation",
        "mouth-elevation"};
    const auto chosen = choose_mapping_preset(makehuman);
    ASSERT_TRUE(chosen);
    EXPECT_EQ(chosen->name, "makehuman");
    EXPECT_EQ(chosen->matched, 13u);
}

}  // namespace
}  // namespace mien
