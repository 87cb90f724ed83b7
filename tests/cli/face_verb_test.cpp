// `mien face info`, and what the verbs that take --face say about a face's own shapes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "face/gltf_face.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

const std::string kShared = MIEN_SHARED_DIR;

class FaceVerb : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("mien_face_verb_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string file(const std::string& name) { return (dir_ / name).string(); }

    // A quad with targets spelt as ARKit's API spells them.
    std::string quad_glb(bool with_targets) {
        testing::GltfMeshSpec quad;
        quad.name = "M_Face";
        quad.positions = {{0, 0, 0}, {0.1f, 0, 0}, {0.1f, 0.1f, 0}, {0, 0.1f, 0}};
        quad.indices = {0, 1, 2, 0, 2, 3};
        if (with_targets) {
            quad.targets.push_back({"mouthSmileLeft", {{2, {0.003f, 0.004f, 0}}}, true});
            quad.targets.push_back({"jawOpen", {{0, {0, -0.01f, 0}}}, false});
        }
        const std::string path = file(with_targets ? "quad.glb" : "plain.glb");
        EXPECT_TRUE(testing::write_bytes(path, testing::glb_bytes(testing::gltf_face({quad}))));
        return path;
    }

    fs::path dir_;
};

TEST_F(FaceVerb, InfoListsPartsShapesAndPresets) {
    const VerbRun r = run({"face", "info", quad_glb(true)});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("parts (1):\n  M_Face"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("4 vertices"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("own shapes (2): jawOpen mouthSmileLeft"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("arkit: 2 of its 50 names"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("none matches half its names: give --mapping FILE"), std::string::npos)
        << r.out;
}

TEST_F(FaceVerb, InfoOfAFaceWithoutTargetsSaysSo) {
    const VerbRun r = run({"face", "info", quad_glb(false)});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("own shapes: none (it has no morph targets of its own)"),
              std::string::npos)
        << r.out;
}

TEST_F(FaceVerb, ADamagedGlbIsAnInputError) {
    const std::string cut = file("cut.glb");
    std::ifstream in(quad_glb(true), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    ASSERT_TRUE(testing::write_bytes(cut, bytes.substr(0, bytes.size() - 40)));
    const VerbRun r = run({"face", "info", cut});
    EXPECT_EQ(r.code, kExitInputErrors) << r.out;
    EXPECT_NE(r.err.find("cut.glb"), std::string::npos) << r.err;
}

TEST_F(FaceVerb, AMappingNeedsAFaceWithShapes) {
    const std::string mapping = file("m.txt");
    std::ofstream(mapping) << "mien-shape-mapping 1\n12: mouthSmile_L\n";
    VerbRun r =
        run({"pose", "12", "--face", quad_glb(false), "--mapping", mapping, "-o", file("x.png")});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("has none (it has no morph targets of its own)"), std::string::npos)
        << r.err;
    r = run({"pose", "12", "--mapping", mapping, "-o", file("x.png")});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("give the face with --face FILE"), std::string::npos) << r.err;
    r = run({"face", "inf"});
    EXPECT_EQ(r.code, kExitUsage);
}

TEST_F(FaceVerb, InfoOfIctSaysWhoDrivesEachAu) {
    if (!fs::exists(kShared + "/faces/ict-facekit/generic_neutral_mesh.obj"))
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent (a clone without ../shared)";
    const std::string glb = file("ict.glb");
    ASSERT_TRUE(testing::write_bytes(
        glb, testing::glb_bytes(testing::gltf_face(*testing::ict_gltf_meshes(kShared)))));
    const VerbRun r = run({"face", "info", glb});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("own shapes (57): PupilDilate_L"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("arkit: 49 of its 50 names (used)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("makehuman: 0 of its 25 names"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("AUs by its shapes: 1 2 4 5 6 7 9 10 12 14 15 16 17 18 20 22 24 25 26 "
                         "27 28 29 30 33 43 45 46 61 62 63 64; by the rig: 8 11 13 19"),
              std::string::npos)
        << r.out;
}

}  // namespace
}  // namespace mien::cli
