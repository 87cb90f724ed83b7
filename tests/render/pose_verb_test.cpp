// `mien pose`, run in-process.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli/verb.h"
#include "render/image.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

struct VerbRun {
    int code;
    std::string out, err;
};

VerbRun run(std::vector<std::string> args) {
    std::ostringstream out, err;
    const int code = run_mien(args, out, err, false);
    return {code, out.str(), err.str()};
}

fs::path temp(const std::string& name) {
    return fs::temp_directory_path() / ("mien-pose-" + name);
}

TEST(PoseVerb, RendersTheDefaultHeadToAPng) {
    const fs::path out = temp("smile.png");
    fs::remove(out);
    const VerbRun r = run({"pose", "6+12", "-o", out.string(), "--size", "96x64", "--view", "3q"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("wrote " + out.string() + " (96x64, 3q-left, 6+12"), std::string::npos)
        << r.out;
    std::string error;
    const auto image = read_png(out.string(), error);
    ASSERT_TRUE(image) << error;
    EXPECT_EQ(image->width, 96);
    EXPECT_EQ(image->height, 64);
    fs::remove(out);
}

TEST(PoseVerb, ExpressionsChangeThePicture) {
    const fs::path neutral = temp("neutral.png"), open = temp("open.png");
    ASSERT_EQ(run({"pose", "neutral", "-o", neutral.string(), "--size", "96x96"}).code, kExitOk);
    ASSERT_EQ(run({"pose", "26+27", "-o", open.string(), "--size", "96x96"}).code, kExitOk);
    std::string error;
    const auto a = read_png(neutral.string(), error);
    const auto b = read_png(open.string(), error);
    ASSERT_TRUE(a && b);
    EXPECT_GT(compare_images(*a, *b, 20).fraction_over, 0.002);
    fs::remove(neutral);
    fs::remove(open);
}

TEST(PoseVerb, UsageErrors) {
    VerbRun r = run({"pose"});
    EXPECT_EQ(r.code, kExitUsage);
    r = run({"pose", "12", "--view", "profil"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("unknown view 'profil'; did you mean 'profile'"), std::string::npos)
        << r.err;
    r = run({"pose", "12", "--size", "800"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("WIDTHxHEIGHT"), std::string::npos);
    r = run({"pose", "12", "--size", "8x8"});
    EXPECT_EQ(r.code, kExitUsage);
    r = run({"pose", "12", "--supersample", "9"});
    EXPECT_EQ(r.code, kExitUsage);
    r = run({"pose", "12", "--smaples", "4"});
    EXPECT_EQ(r.code, kExitUsage);
}

TEST(PoseVerb, BadCodesAndNamesAreInputErrors) {
    VerbRun r = run({"pose", "12+99", "-o", temp("bad.png").string()});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find("99"), std::string::npos) << r.err;
    r = run({"pose", "no such expression", "-o", temp("bad.png").string()});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find("neither a FACS code nor a dictionary entry"), std::string::npos);
    EXPECT_FALSE(fs::exists(temp("bad.png")));
}

TEST(PoseVerb, FaceFileProblems) {
    VerbRun r =
        run({"pose", "12", "--face", "/nonexistent/head.obj", "-o", temp("x.png").string()});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("/nonexistent/head.obj:1:1: error: cannot read the face model"),
              std::string::npos)
        << r.err;
    if (fs::exists("/usr/share/assimp/models/invalid/empty.ase")) {
        r = run({"pose", "12", "--face", "/usr/share/assimp/models/invalid/empty.ase"});
        EXPECT_EQ(r.code, kExitInputErrors);
        EXPECT_NE(r.err.find("empty.ase:1:1: error: cannot import the face model: File is empty"),
                  std::string::npos)
            << r.err;
    }
}

TEST(PoseVerb, ImportedFaceRendersAtRestAndSaysSo) {
    const fs::path model = "/usr/share/assimp/models/ASE/ThreeCubesGreen.ASE";
    if (!fs::exists(model))
        GTEST_SKIP() << "assimp-testmodels is not installed";
    const fs::path out = temp("cubes.png");
    const VerbRun r = run({"pose", "12", "--face", model.string(), "-o", out.string(), "--size",
                           "64x64", "--supersample", "1"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("3 parts, 36 triangles"), std::string::npos) << r.out;
    // Three cubes are no face: the fit refuses, and the picture says it shows them at rest.
    EXPECT_NE(r.err.find("it is shown at rest"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out));
    fs::remove(out);
}

TEST(PoseVerb, UnwritableOutputIsAnIoError) {
    const VerbRun r = run({"pose", "neutral", "-o", "/nonexistent/dir/x.png", "--size", "32x32"});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("cannot write '/nonexistent/dir/x.png'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mien::cli
