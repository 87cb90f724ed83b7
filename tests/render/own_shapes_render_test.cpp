// ICT FaceKit driven by its own shapes, rendered offscreen by `mien pose` in-process: from a GLB
// composed at test time (tests/face/gltf_face.h) and from its OBJ with its shape folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <unistd.h>

#include "cli/verb.h"
#include "face/gltf_face.h"
#include "render/image.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

const std::string kShared = MIEN_SHARED_DIR;
const std::string kObj = kShared + "/faces/ict-facekit/generic_neutral_mesh.obj";

struct VerbRun {
    int code;
    std::string out, err;
};

VerbRun run(std::vector<std::string> args) {
    std::ostringstream out, err;
    const int code = run_mien(args, out, err, false);
    return {code, out.str(), err.str()};
}

class OwnShapesRender : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!fs::exists(kObj))
            GTEST_SKIP() << "../shared/faces/ict-facekit is absent (a clone without ../shared)";
        dir_ = fs::temp_directory_path() / ("mien_own_shapes_render_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        glb_ = (dir_ / "ict.glb").string();
        const auto meshes = testing::ict_gltf_meshes(kShared);
        ASSERT_TRUE(meshes);
        ASSERT_TRUE(testing::write_bytes(glb_, testing::glb_bytes(testing::gltf_face(*meshes))));
    }
    void TearDown() override { fs::remove_all(dir_); }

    Image pose(const std::string& code, std::vector<std::string> face, const std::string& name,
               std::string* out = nullptr) {
        const std::string png = (dir_ / name).string();
        std::vector<std::string> args = {"pose", code, "-o", png, "--size", "192x192"};
        args.insert(args.end(), face.begin(), face.end());
        const VerbRun r = run(args);
        EXPECT_EQ(r.code, kExitOk) << r.err;
        if (out)
            *out = r.out;
        std::string error;
        const auto image = read_png(png, error);
        EXPECT_TRUE(image) << error;
        return image ? *image : Image{};
    }

    fs::path dir_;
    std::string glb_;
};

TEST_F(OwnShapesRender, IctSmilesByItsOwnShapesFromAGlbAsFromItsObj) {
    std::string said;
    const Image own = pose("happy", {"--face", glb_}, "own.png", &said);
    EXPECT_NE(said.find("shapes: 57 of its own, mapping arkit (49 of its 50 names); AUs by its "
                        "shapes: 1 2 4"),
              std::string::npos)
        << said;
    const Image neutral = pose("neutral", {"--face", glb_}, "neutral.png");
    const Image rig = pose("happy", {"--face", kObj}, "rig.png");
    const Image obj = pose(
        "happy", {"--face", kObj, "--shapes", kShared + "/faces/ict-facekit/shapes"}, "obj.png");
    ASSERT_FALSE(own.empty() || neutral.empty() || rig.empty() || obj.empty());
    // The smile shows, and it is not the carried rig's.
    EXPECT_GT(compare_images(own, neutral, 20).fraction_over, 0.01);
    EXPECT_GT(compare_images(own, rig, 20).fraction_over, 0.005);
    // The same shapes from the GLB and from the OBJ's folder make the same picture.
    EXPECT_LT(compare_images(own, obj, 20).fraction_over, 0.001);
}

}  // namespace
}  // namespace mien::cli
