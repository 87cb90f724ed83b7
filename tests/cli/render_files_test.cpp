// `mien render` and its files: a killed render leaves the old video and its temporary files
// only until the next run sweeps them; SIGTERM leaves nothing; Ctrl-C cuts the video and its
// sound to what was rendered.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "render/video_encoder.h"
#include "support/mien_process.h"
#include "support/scratch_folder.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;
using Names = std::vector<std::string>;

const std::string kShort = std::string(MIEN_TEST_DIR) + "/render/short.mien";

bool have_ffmpeg() {
    return find_program("ffmpeg") && find_program("ffprobe");
}

// A spoken script of about ten seconds.
void put_spoken_script(const std::string& path) {
    put_file(path,
             "Hello {smile} there, my friend. This sentence is here to make the speech long "
             "enough to stop a render in the middle of it, and then some more words follow, "
             "and still more, until the end.\n");
}

// Seconds of each stream of a video: "video" and "audio".
std::map<std::string, double> stream_seconds(const std::string& file) {
    std::map<std::string, double> seconds;
    FILE* pipe =
        ::popen(("ffprobe -v error -show_entries stream=codec_type,duration -of csv=p=0 '" + file +
                 "' 2>&1")
                    .c_str(),
                "r");
    std::array<char, 256> line{};
    while (pipe && std::fgets(line.data(), line.size(), pipe)) {
        std::string text = line.data();
        const auto comma = text.find(',');
        if (comma != std::string::npos)
            seconds[text.substr(0, comma)] = std::atof(text.c_str() + comma + 1);
    }
    if (pipe)
        ::pclose(pipe);
    return seconds;
}

std::vector<std::string> render_args(const std::string& script, const std::string& out) {
    return {"render", script, "-o", out, "--size", "160x120", "--fps", "10"};
}

// The temporary video exists and ffmpeg has written some of it.
bool writing_video(const ScratchFolder& folder) {
    for (const auto& entry : fs::directory_iterator(folder.path())) {
        std::error_code error;
        if (entry.path().filename().string().find(".mien-tmp-") != std::string::npos &&
            entry.file_size(error) > 0)
            return true;
    }
    return false;
}

// `mien render` of a long spoken script started over FOLDER's out.mp4 ("the old video"), with
// its scratch files in TEMPORARY.
pid_t start_render_over_old_video(const ScratchFolder& folder, const ScratchFolder& temporary) {
    put_spoken_script(folder / "long.mien");
    put_file(folder / "out.mp4", "the old video");
    MienLaunch launch{render_args(folder / "long.mien", folder / "out.mp4")};
    launch.environment = {{"TMPDIR", temporary.path().string()}};
    return start_mien(launch);
}

TEST(RenderFiles, AKilledRenderLeavesTheOldVideoAndTheNextRunSweeps) {
    if (!have_ffmpeg())
        GTEST_SKIP() << "ffmpeg/ffprobe are not installed";
    ScratchFolder folder("render-files");
    ScratchFolder temporary("render-tmp");
    const pid_t pid = start_render_over_old_video(folder, temporary);
    ASSERT_TRUE(wait_until([&] { return writing_video(folder); }));
    ::kill(pid, SIGKILL);
    wait_status(pid);
    EXPECT_EQ(file_text(folder / "out.mp4"), "the old video");
    // What a kill leaves (nothing can run on SIGKILL): the speech, ffmpeg's log, the video.
    const Names left = temporary.names();
    ASSERT_EQ(left.size(), 2u) << ::testing::PrintToString(left);
    EXPECT_EQ(left[0].rfind("mien-ffmpeg-" + std::to_string(pid) + "-", 0), 0u) << left[0];
    EXPECT_EQ(left[1].rfind("mien-speech-" + std::to_string(pid) + "-", 0), 0u) << left[1];
    EXPECT_EQ(folder.names().size(), 3u);

    // The next render there sweeps them (ffmpeg, left alone, ends when its input does).
    MienLaunch next{render_args(kShort, folder / "short.mp4")};
    next.environment = {{"TMPDIR", temporary.path().string()}};
    ASSERT_EQ(run_mien_process(next), 0);
    EXPECT_EQ(temporary.names(), Names{});
    EXPECT_EQ(folder.names(), (Names{"long.mien", "out.mp4", "short.mp4"}));
}

TEST(RenderFiles, SigtermLeavesTheOldVideoAndNoTemporaryFile) {
    if (!have_ffmpeg())
        GTEST_SKIP() << "ffmpeg/ffprobe are not installed";
    ScratchFolder folder("render-files");
    ScratchFolder temporary("render-tmp");
    const pid_t pid = start_render_over_old_video(folder, temporary);
    ASSERT_TRUE(wait_until([&] { return writing_video(folder); }));
    ::kill(pid, SIGTERM);
    const int status = wait_status(pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
    EXPECT_EQ(file_text(folder / "out.mp4"), "the old video");
    EXPECT_EQ(temporary.names(), Names{});
    // ffmpeg may still be ending; it creates nothing new.
    EXPECT_TRUE(wait_until(
        [&] {
            return folder.names() == Names{"long.mien", "out.mp4"};
        },
        10))
        << ::testing::PrintToString(folder.names());
}

// Ctrl-C: a complete, playable video of the frames rendered, its sound cut to their length.
TEST(RenderFiles, SigintCutsTheVideoAndItsSoundToWhatWasRendered) {
    if (!have_ffmpeg())
        GTEST_SKIP() << "ffmpeg/ffprobe are not installed";
    ScratchFolder folder("render-files");
    ScratchFolder temporary("render-tmp");
    put_spoken_script(folder / "long.mien");
    MienLaunch launch{render_args(folder / "long.mien", folder / "out.mp4"), folder / "out.txt",
                      folder / "err.txt"};
    launch.environment = {{"TMPDIR", temporary.path().string()}};
    const pid_t pid = start_mien(launch);
    ASSERT_TRUE(wait_until([&] { return writing_video(folder); }));
    ::kill(pid, SIGINT);
    const int status = wait_status(pid);
    ASSERT_TRUE(WIFEXITED(status)) << status;
    const std::string said = file_text(folder / "out.txt");
    ASSERT_EQ(said.rfind("interrupted: wrote the first ", 0), 0u)
        << said << file_text(folder / "err.txt");
    const int frames =
        std::atoi(said.c_str() + std::string("interrupted: wrote the first ").size());
    const auto seconds = stream_seconds(folder / "out.mp4");
    ASSERT_EQ(seconds.count("video"), 1u);
    ASSERT_EQ(seconds.count("audio"), 1u);
    EXPECT_NEAR(seconds.at("video"), frames / 10.0, 0.11);
    // AAC comes in frames of 1024 samples: the sound ends within two of the picture's end.
    EXPECT_NEAR(seconds.at("audio"), seconds.at("video"), 0.1);
    EXPECT_LT(seconds.at("audio"), 8.0);  // not the whole speech
    EXPECT_EQ(temporary.names(), Names{});
    EXPECT_EQ(folder.names(), (Names{"err.txt", "long.mien", "out.mp4", "out.txt"}));
}

TEST(RenderFiles, RenderRefusesItsInputsDevicesAndWithNoClobberAnExistingVideo) {
    ScratchFolder folder("render-files");
    fs::copy_file(kShort, folder / "short.mien");
    put_file(folder / "old.mp4", "the old video");
    const VerbRun own = run({"render", folder / "short.mien", "-o", folder / "short.mien"});
    EXPECT_EQ(own.code, 2);  // not a video name
    EXPECT_NE(own.err.find("is not a video name mien writes"), std::string::npos) << own.err;
    if (!have_ffmpeg())
        return;
    const VerbRun keep = run({"render", folder / "short.mien", "-o", folder / "old.mp4",
                              "--no-clobber", "--size", "160x120"});
    EXPECT_EQ(keep.code, 3) << keep.err;
    EXPECT_NE(keep.err.find("--no-clobber"), std::string::npos) << keep.err;
    EXPECT_EQ(file_text(folder / "old.mp4"), "the old video");
    fs::create_symlink("/dev/null", folder.path() / "null.mp4");
    const VerbRun device = run({"render", folder / "short.mien", "-o", folder / "null.mp4"});
    EXPECT_EQ(device.code, 3) << device.err;
    EXPECT_NE(device.err.find("is a character device"), std::string::npos) << device.err;
    // Frames: --no-clobber keeps an existing one.
    fs::create_directory(folder / "frames");
    put_file(folder / "frames/00000.png", "old frame");
    const VerbRun frames = run({"render", folder / "short.mien", "-o", folder / "frames/%05d.png",
                                "--no-clobber", "--size", "160x120", "--fps", "2"});
    EXPECT_EQ(frames.code, 3) << frames.err;
    EXPECT_EQ(file_text(folder / "frames/00000.png"), "old frame");
    EXPECT_EQ(folder.names(), (Names{"frames", "null.mp4", "old.mp4", "short.mien"}));
}

}  // namespace
}  // namespace mien::cli
