// The verbs that draw stills and write models keep an existing file with --no-clobber, and say
// so, exactly as the verbs of output_files_test.cpp do: pose, aus --gallery, lexicon render,
// export (its GLB and the WAVE beside it).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/scratch_folder.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

const std::string kShort = std::string(MIEN_TEST_DIR) + "/render/short.mien";
constexpr const char* kRefusal = "exists, and with --no-clobber mien does not replace an existing";

void expect_refused(const VerbRun& r, const std::string& verb) {
    EXPECT_EQ(r.code, 3) << verb << ": " << r.err;
    EXPECT_NE(r.err.find(kRefusal), std::string::npos) << verb << ": " << r.err;
}

TEST(StillFiles, PoseKeepsAnExistingPictureWithNoClobberAndWritesANewOne) {
    ScratchFolder folder("still-files");
    put_file(folder / "old.png", "the old picture");
    expect_refused(
        run({"pose", "anger", "-o", folder / "old.png", "--size", "64x64", "--no-clobber"}),
        "pose");
    EXPECT_EQ(file_text(folder / "old.png"), "the old picture");
    const VerbRun fresh =
        run({"pose", "anger", "-o", folder / "new.png", "--size", "64x64", "--no-clobber"});
    EXPECT_EQ(fresh.code, 0) << fresh.err;
    EXPECT_GT(fs::file_size(folder.path() / "new.png"), 100u);
}

TEST(StillFiles, AuGalleryKeepsAnExistingPictureWithNoClobber) {
    ScratchFolder folder("still-files");
    put_file(folder / "au1.png", "the old close-up");
    expect_refused(
        run({"aus", "--gallery", folder.path().string(), "--size", "48x48", "--no-clobber"}),
        "aus --gallery");
    EXPECT_EQ(file_text(folder / "au1.png"), "the old close-up");
}

TEST(StillFiles, LexiconRenderKeepsAnExistingPictureWithNoClobber) {
    ScratchFolder folder("still-files");
    put_file(folder / "anger.png", "the old entry picture");
    expect_refused(run({"lexicon", "render", "anger", "--out", folder.path().string(), "--size",
                        "48x48", "--view", "front", "--no-clobber"}),
                   "lexicon render");
    EXPECT_EQ(file_text(folder / "anger.png"), "the old entry picture");
}

TEST(StillFiles, ExportKeepsAnExistingModelAndItsSoundWithNoClobber) {
    ScratchFolder folder("still-files");
    fs::copy_file(kShort, folder.path() / "short.mien");
    put_file(folder / "old.glb", "the old model");
    expect_refused(run({"export", folder / "short.mien", "-o", folder / "old.glb", "--no-speech",
                        "--no-clobber"}),
                   "export");
    EXPECT_EQ(file_text(folder / "old.glb"), "the old model");
    // The sound beside the model is as safe as the model: neither is written.
    put_file(folder / "take.wav", "the old sound");
    expect_refused(
        run({"export", folder / "short.mien", "-o", folder / "take.glb", "--no-clobber"}),
        "export (its WAVE)");
    EXPECT_EQ(file_text(folder / "take.wav"), "the old sound");
    EXPECT_FALSE(fs::exists(folder.path() / "take.glb"));
}

}  // namespace
}  // namespace mien::cli
