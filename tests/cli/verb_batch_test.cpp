#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/image.h"
#include "support/file_text.h"
#include "support/scratch_folder.h"
#include "support/shared_data.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

const std::string kScript = std::string(MIEN_TEST_DIR) + "/render/short.mien";

// Three stills and a short video: small, so that the test is quick.
std::string small_set() {
    return "expression,script,view,size,intensity,duration,fps,output\n"
           "smile,,front,128x128,,,,stills/smile.png\n"
           "1+2+5B+26,,3q,128x96,0.5,,,stills/surprise.png\n"
           "neutral,,profile,96x96,,,,stills/rest.png\n"
           "R12,,front,64x64,,0.5,8,videos/smirk.mp4\n";
}

std::vector<std::string> files_under(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        if (entry.is_regular_file())
            names.push_back(fs::relative(entry.path(), folder).generic_string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

TEST(VerbBatch, RendersStillsAndVideosWithTheirAus) {
    ScratchFolder folder;
    const std::string manifest = folder.write("set.csv", small_set());
    const VerbRun run = cli::run({"batch", manifest});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_NE(run.out.find("4 of 4 rows: 3 stills and 1 video rendered, 0 complete before"),
              std::string::npos)
        << run.out;
    EXPECT_EQ(files_under(folder.path()),
              (std::vector<std::string>{"set.csv", "stills/rest.png", "stills/rest.png.json",
                                        "stills/smile.png", "stills/smile.png.json",
                                        "stills/surprise.png", "stills/surprise.png.json",
                                        "videos/smirk.mp4", "videos/smirk.mp4.json"}));
    std::string error;
    const auto surprise = read_png(folder / "stills/surprise.png", error);
    ASSERT_TRUE(surprise) << error;
    EXPECT_EQ(surprise->width, 128);
    EXPECT_EQ(surprise->height, 96);
    // The sidecar: AU 26 at half of full, AU 5 at half of B.
    const std::string sidecar = file_text(folder / "stills/surprise.png.json");
    EXPECT_NE(sidecar.find("\"facs\": \"1+2+5B+26\""), std::string::npos) << sidecar;
    EXPECT_NE(sidecar.find("\"AU01\": 0.5, \"AU02\": 0.5, \"AU05\": 0.15, \"AU26\": 0.5"),
              std::string::npos)
        << sidecar;
    const std::string video = file_text(folder / "videos/smirk.mp4.json");
    EXPECT_NE(video.find("\"fps\": 8,\n  \"duration\": 0.5,"), std::string::npos) << video;
    EXPECT_NE(video.find("{\"frame\": 3, "), std::string::npos) << video;
    EXPECT_EQ(video.find("{\"frame\": 4, "), std::string::npos) << video;
    // A unilateral AU gives each side.
    EXPECT_NE(video.find("\"AU12_left\": 0, \"AU12_right\": "), std::string::npos) << video;
}

// Batch keeps the eyes ahead (its sidecar's AUs are all that is drawn), as `pose --gaze ahead`.
TEST(VerbBatch, AStillIsWhatPoseDraws) {
    ScratchFolder folder;
    const std::string manifest =
        folder.write("set.csv", "expression,view,size,output\nsmile,3q,160x120,smile.png\n");
    ASSERT_EQ(cli::run({"batch", manifest, "--supersample", "2"}).code, 0);
    const VerbRun pose = cli::run({"pose", "smile", "--view", "3q", "--size", "160x120", "--gaze",
                                   "ahead", "-o", folder / "pose.png"});
    ASSERT_EQ(pose.code, 0) << pose.err;
    EXPECT_EQ(file_text(folder / "smile.png"), file_text(folder / "pose.png"));
}

TEST(VerbBatch, SkipsWhatIsCompleteAndRendersWhatChanged) {
    ScratchFolder folder;
    const std::string manifest = folder.write("set.csv", small_set());
    ASSERT_EQ(cli::run({"batch", manifest}).code, 0);
    const auto stamp = fs::last_write_time(folder / "stills/smile.png");

    VerbRun again = cli::run({"batch", manifest});
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_NE(again.out.find("0 stills and 0 videos rendered, 4 complete before"),
              std::string::npos)
        << again.out;
    EXPECT_EQ(fs::last_write_time(folder / "stills/smile.png"), stamp);

    // An output without its sidecar was stopped between the two: not complete.
    fs::remove(folder / "stills/rest.png.json");
    // A row whose values changed writes another sidecar: not complete either.
    std::string changed = small_set();
    changed.replace(changed.find("1+2+5B+26,,3q,128x96,0.5"), 24, "1+2+5B+26,,3q,128x96,0.7");
    folder.write("set.csv", changed);
    const VerbRun list = cli::run({"batch", manifest, "--list"});
    EXPECT_EQ(list.out, "1\tcomplete\t" + (folder / "stills/smile.png") + "\n" + "2\tto render\t" +
                            (folder / "stills/surprise.png") + "\n" + "3\tto render\t" +
                            (folder / "stills/rest.png") + "\n" + "4\tcomplete\t" +
                            (folder / "videos/smirk.mp4") + "\n");
    again = cli::run({"batch", manifest});
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_NE(again.out.find("2 stills and 0 videos rendered, 2 complete before"),
              std::string::npos)
        << again.out;
    EXPECT_NE(file_text(folder / "stills/surprise.png.json").find("\"intensity\": 0.7"),
              std::string::npos);
}

// The same manifest gives the same bytes: run whole, run again elsewhere, and run as three
// shards (each with its own renderer, rows in another order).
TEST(VerbBatch, IsDeterministicWholeOrSharded) {
    ScratchFolder folder;
    const std::string manifest = folder.write("set.csv", small_set());
    ASSERT_EQ(cli::run({"batch", manifest, "--out", folder / "a"}).code, 0);
    ASSERT_EQ(cli::run({"batch", manifest, "--out", folder / "b"}).code, 0);
    for (const char* shard : {"3/3", "1/3", "2/3"}) {
        const VerbRun run = cli::run({"batch", manifest, "--out", folder / "c", "--shard", shard});
        ASSERT_EQ(run.code, 0) << run.err;
        EXPECT_NE(run.out.find(std::string("(shard ") + shard + ")"), std::string::npos);
    }
    const auto names = files_under(folder.path() / "a");
    ASSERT_EQ(names.size(), 8u);
    EXPECT_EQ(files_under(folder.path() / "b"), names);
    EXPECT_EQ(files_under(folder.path() / "c"), names);
    for (const std::string& name : names) {
        const std::string expected = file_text(folder.path() / "a" / name);
        ASSERT_FALSE(expected.empty()) << name;
        EXPECT_EQ(file_text(folder.path() / "b" / name), expected) << name;
        EXPECT_EQ(file_text(folder.path() / "c" / name), expected) << name;
    }
}

TEST(VerbBatch, ShardsSplitTheRows) {
    ScratchFolder folder;
    const std::string manifest = folder.write("set.csv", small_set());
    const VerbRun first = cli::run({"batch", manifest, "--list", "--shard", "1/2"});
    const VerbRun second = cli::run({"batch", manifest, "--list", "--shard", "2/2"});
    EXPECT_EQ(first.out, "1\tto render\t" + (folder / "stills/smile.png") + "\n" +
                             "3\tto render\t" + (folder / "stills/rest.png") + "\n");
    EXPECT_EQ(second.out, "2\tto render\t" + (folder / "stills/surprise.png") + "\n" +
                              "4\tto render\t" + (folder / "videos/smirk.mp4") + "\n");
    const VerbRun bad = cli::run({"batch", manifest, "--shard", "3/2"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("mien batch: --shard 3/2: K is from 1 to N (2)"), std::string::npos)
        << bad.err;
}

TEST(VerbBatch, ABadRowStopsEverythingWithItsPlace) {
    ScratchFolder folder;
    const std::string manifest = folder.write("set.csv",
                                              "expression,view,output\n"
                                              "smile,front,a.png\n"
                                              "smiel,front,b.png\n"
                                              "smile,sideways,c.png\n");
    const VerbRun run = cli::run({"batch", manifest});
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find(manifest + ":3:1: error: 'smiel' is neither a FACS code nor a "
                                      "dictionary entry"),
              std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find(manifest + ":4:7: error: unknown view 'sideways'"), std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find("mien batch: " + manifest + ": 2 errors; nothing was rendered"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"set.csv"}));
}

TEST(VerbBatch, AScriptIsPerformedAsAVideo) {
    ScratchFolder folder;
    const std::string manifest =
        folder.write("set.jsonl", "{\"script\": \"" + kScript +
                                      "\", \"size\": \"64x64\", \"fps\": 5, \"duration\": 1, "
                                      "\"intensity\": 0.5, \"output\": \"talk.mp4\"}\n");
    const VerbRun run = cli::run({"batch", manifest, "--no-speech"});
    ASSERT_EQ(run.code, 0) << run.err;
    const std::string sidecar = file_text(folder / "talk.mp4.json");
    EXPECT_NE(sidecar.find("\"script\": \"" + kScript + "\""), std::string::npos) << sidecar;
    EXPECT_NE(sidecar.find("{\"frame\": 4, "), std::string::npos) << sidecar;
    EXPECT_EQ(sidecar.find("{\"frame\": 5, "), std::string::npos) << sidecar;
    EXPECT_TRUE(fs::file_size(folder / "talk.mp4") > 0);

    // A script with errors fails its row, located in the manifest, and the others go on.
    const std::string broken = folder.write("broken.mien", "Hello {smiel} there.\n");
    folder.write("set.jsonl",
                 "{\"script\": \"broken.mien\", \"size\": \"64x64\", \"output\": \"b.mp4\"}\n"
                 "{\"expression\": \"smile\", \"size\": \"64x64\", \"output\": \"s.png\"}\n");
    const VerbRun failed = cli::run({"batch", manifest, "--no-speech"});
    EXPECT_EQ(failed.code, 1);
    EXPECT_NE(failed.err.find(broken + ":1:8: error:"), std::string::npos) << failed.err;
    EXPECT_NE(failed.err.find(manifest + ":1:12: error: the script 'broken.mien' has errors"),
              std::string::npos)
        << failed.err;
    EXPECT_TRUE(fs::exists(folder / "s.png.json"));
}

// A script sets a video's length when its row does not; its frames are held in memory, so a
// script of hours is refused at its row, and the same script with a duration renders.
TEST(VerbBatch, AScriptLongerThanABatchVideoNeedsADuration) {
    ScratchFolder folder;
    folder.write("long.mien", "@idle off\nHello. {pause 3000s} and {pause 2000s} Bye.\n");
    const std::string manifest =
        folder.write("set.csv", "script,size,fps,output\nlong.mien,64x64,5,long.mp4\n");
    const VerbRun refused = cli::run({"batch", manifest, "--no-speech"});
    EXPECT_EQ(refused.code, 1);
    EXPECT_NE(refused.err.find(manifest + ":2:1: error: the script lasts 5002 s, longer than a "
                                          "batch video may (3600 s)"),
              std::string::npos)
        << refused.err;
    EXPECT_FALSE(fs::exists(folder / "long.mp4"));

    folder.write("set.csv", "script,size,fps,duration,output\nlong.mien,64x64,5,1,long.mp4\n");
    const VerbRun rendered = cli::run({"batch", manifest, "--no-speech"});
    EXPECT_EQ(rendered.code, 0) << rendered.err;
    EXPECT_TRUE(fs::exists(folder / "long.mp4"));
}

// Faces by row, each loaded once: the default head and another (its rig carried by the landmark
// fit), stills and videos of both in one run.
TEST(VerbBatch, EachRowOnItsFace) {
    const std::string& ict = test::kIctHead;
    REQUIRE_SHARED(ict);
    ScratchFolder folder;
    const std::string manifest = folder.write("set.csv",
                                              "expression,face,size,duration,fps,output\n"
                                              "smile,,64x64,0.25,8,default.mp4\n"
                                              "smile," +
                                                  ict +
                                                  ",64x64,0.25,8,ict.mp4\n"
                                                  "smile," +
                                                  ict +
                                                  ",64x64,,,ict.png\n"
                                                  "smile,,64x64,,,default.png\n");
    const VerbRun run = cli::run({"batch", manifest});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_NE(run.out.find("2 stills and 2 videos rendered"), std::string::npos) << run.out;
    // One fit for the three rows of that face.
    EXPECT_EQ(run.out.find("landmarks: fitted"), run.out.rfind("landmarks: fitted")) << run.out;
    EXPECT_NE(file_text(folder / "ict.png.json").find("\"face\": \"" + ict + "\""),
              std::string::npos);
    EXPECT_NE(file_text(folder / "ict.png"), file_text(folder / "default.png"));
}

// `mien batch set.csv` in the manifest's own folder: outputs without a folder of their own.
TEST(VerbBatch, AManifestNamedFromItsOwnFolder) {
    ScratchFolder folder;
    folder.write("set.csv", "expression,size,output\nsmile,64x64,a.png\n");
    const fs::path before = fs::current_path();
    fs::current_path(folder.path());
    const VerbRun run = cli::run({"batch", "set.csv"});
    fs::current_path(before);
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_TRUE(fs::exists(folder / "a.png"));
    EXPECT_TRUE(fs::exists(folder / "a.png.json"));
}

TEST(VerbBatch, NoClobberKeepsWhatIsThere) {
    ScratchFolder folder;
    const std::string manifest =
        folder.write("set.csv", "expression,size,output\nsmile,64x64,a.png\n");
    folder.write("a.png", "not mine");
    const VerbRun run = cli::run({"batch", manifest, "--no-clobber"});
    EXPECT_EQ(run.code, 3) << run.err;
    EXPECT_NE(run.err.find(manifest + ":2:13: error:"), std::string::npos) << run.err;
    EXPECT_EQ(file_text(folder / "a.png"), "not mine");
    EXPECT_FALSE(fs::exists(folder / "a.png.json"));
}

}  // namespace
}  // namespace mien::cli
