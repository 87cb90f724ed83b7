#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "render/image.h"
#include "render/video_encoder.h"
#include "support/shared_data.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

const std::string kScript = std::string(MIEN_TEST_DIR) + "/render/short.mien";

fs::path fresh_folder(const std::string& name) {
    const fs::path folder = fs::temp_directory_path() / ("mien-render-test-" + name);
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

std::string command_output(const std::string& command) {
    std::string text;
    if (FILE* pipe = popen(command.c_str(), "r")) {
        std::array<char, 512> buffer{};
        while (std::fgets(buffer.data(), buffer.size(), pipe))
            text += buffer.data();
        pclose(pipe);
    }
    return text;
}

// ffprobe's view of a file: "video.width", "video.nb_read_frames", "audio.codec_name", ...
std::map<std::string, std::string> probe(const fs::path& file) {
    const std::string text = command_output(
        "ffprobe -v error -count_frames -show_entries "
        "stream=codec_type,codec_name,width,height,nb_read_frames,duration,color_space,"
        "color_range -of "
        "default=noprint_wrappers=0 '" +
        file.string() + "' 2>&1");
    std::map<std::string, std::string> values;
    std::istringstream lines(text);
    std::map<std::string, std::string> stream;
    for (std::string line; std::getline(lines, line);) {
        if (line == "[STREAM]") {
            stream.clear();
        } else if (line == "[/STREAM]") {
            const std::string type = stream["codec_type"];
            for (const auto& [key, value] : stream)
                values[type + "." + key] = value;
        } else if (const auto equals = line.find('='); equals != std::string::npos) {
            stream[line.substr(0, equals)] = line.substr(equals + 1);
        }
    }
    return values;
}

bool have_ffmpeg() {
    return find_program("ffmpeg") && find_program("ffprobe");
}

TEST(VerbRender, VideoHasTheFramesSizeDurationAndSpeechAsked) {
    if (!have_ffmpeg())
        GTEST_SKIP() << "ffmpeg/ffprobe are not installed";
    const fs::path out = fresh_folder("video") / "short.mp4";
    const VerbRun r = run({"render", kScript, "-o", out.string(), "--size", "320x240", "--fps",
                           "12", "--from", "0.25", "--to", "1000ms"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote 9 frames"), std::string::npos) << r.out;
    const auto info = probe(out);
    EXPECT_EQ(info.at("video.codec_name"), "h264");
    EXPECT_EQ(info.at("video.width"), "320");
    EXPECT_EQ(info.at("video.height"), "240");
    EXPECT_EQ(info.at("video.nb_read_frames"), "9");  // (1.0 - 0.25) s x 12 fps
    EXPECT_NEAR(std::stod(info.at("video.duration")), 0.75, 1.0 / 12 + 1e-6);
    // Converted with HD's matrix and tagged so that players do not guess.
    EXPECT_EQ(info.at("video.color_space"), "bt709");
    EXPECT_EQ(info.at("video.color_range"), "tv");
    if (r.out.find("with speech") != std::string::npos) {
        ASSERT_EQ(info.count("audio.codec_name"), 1u) << "the speech track is missing";
        EXPECT_EQ(info.at("audio.codec_name"), "aac");
        // The sound is cut to the video's part of the speech (which lasts longer than 1 s).
        EXPECT_NEAR(std::stod(info.at("audio.duration")), 0.75, 0.05);
    } else {
        GTEST_LOG_(INFO) << "espeak-ng did not speak here, so there is no sound track to check";
    }
}

TEST(VerbRender, WithoutSpeechThereIsNoSoundTrack) {
    if (!have_ffmpeg())
        GTEST_SKIP() << "ffmpeg/ffprobe are not installed";
    const fs::path out = fresh_folder("silent") / "silent.webm";
    const VerbRun r = run(
        {"render", kScript, "-o", out.string(), "--size", "160x120", "--fps", "5", "--no-speech"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto info = probe(out);
    EXPECT_EQ(info.at("video.codec_name"), "vp9");
    EXPECT_EQ(info.count("audio.codec_name"), 0u);
}

TEST(VerbRender, PatternWritesOnePictureAFrame) {
    const fs::path folder = fresh_folder("frames");
    const std::string pattern = (folder / "f%03d.png").string();
    const VerbRun r = run({"render", kScript, "-o", pattern, "--size", "96x64", "--fps", "4",
                           "--to", "1s", "--no-speech"});
    ASSERT_EQ(r.code, 0) << r.err;
    int count = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        std::string error;
        const auto image = read_png(entry.path().string(), error);
        ASSERT_TRUE(image) << error;
        EXPECT_EQ(image->width, 96);
        EXPECT_EQ(image->height, 64);
        ++count;
    }
    EXPECT_EQ(count, 4);
    EXPECT_TRUE(fs::exists(folder / "f000.png"));
    EXPECT_TRUE(fs::exists(folder / "f003.png"));
}

// Frames are pipelined (one drawn while the last is read back): each written picture must still
// be the picture of its own time, exactly as when that frame is rendered alone.
TEST(VerbRender, EachFrameIsThePictureOfItsTime) {
    const fs::path folder = fresh_folder("order");
    auto render_range = [&](const std::string& pattern, const std::string& from,
                            const std::string& to) {
        return run({"render", kScript, "-o", (folder / pattern).string(), "--size", "96x96",
                    "--fps", "8", "--from", from, "--to", to, "--no-speech"});
    };
    ASSERT_EQ(render_range("all%02d.png", "0.25", "0.75").code, 0);  // frames at 0.25 .. 0.625
    ASSERT_EQ(render_range("one%02d.png", "0.5", "0.625").code, 0);  // the third alone
    std::string error;
    const auto third = read_png((folder / "all02.png").string(), error);
    const auto alone = read_png((folder / "one00.png").string(), error);
    const auto second = read_png((folder / "all01.png").string(), error);
    ASSERT_TRUE(third && alone && second) << error;
    EXPECT_EQ(compare_images(*alone, *third, 0).max, 0);
    EXPECT_GT(compare_images(*alone, *second, 0).max, 0) << "the smile should move between frames";
    EXPECT_FALSE(fs::exists(folder / "all04.png"));
}

// The video's frames are those pictures, in their colours (HD's matrix, as the file declares).
TEST(VerbRender, VideoFramesKeepTheirColours) {
    if (!have_ffmpeg())
        GTEST_SKIP() << "ffmpeg/ffprobe are not installed";
    const fs::path folder = fresh_folder("colours");
    const std::vector<std::string> range = {"--size",      "160x160",   "--fps", "8",
                                            "--from",      "0.2",       "--to",  "0.7",
                                            "--no-speech", "--quality", "0"};
    std::vector<std::string> video_args = {"render", kScript, "-o", (folder / "v.mp4").string()};
    std::vector<std::string> image_args = {"render", kScript, "-o",
                                           (folder / "f%02d.png").string()};
    video_args.insert(video_args.end(), range.begin(), range.end());
    image_args.insert(image_args.end(), range.begin(), range.end());
    ASSERT_EQ(run(video_args).code, 0);
    ASSERT_EQ(run(image_args).code, 0);
    const std::string decode = "ffmpeg -v error -y -i '" + (folder / "v.mp4").string() +
                               "' -vf scale=in_color_matrix=bt709:in_range=tv '" +
                               (folder / "d%02d.png").string() + "' 2>&1";
    ASSERT_EQ(std::system(decode.c_str()), 0);
    for (int k = 0; k < 4; ++k) {
        char decoded[16], picture[16];
        std::snprintf(decoded, sizeof decoded, "d%02d.png", k + 1);  // ffmpeg counts from 1
        std::snprintf(picture, sizeof picture, "f%02d.png", k);
        std::string error;
        const auto video = read_png((folder / decoded).string(), error);
        const auto image = read_png((folder / picture).string(), error);
        ASSERT_TRUE(video && image) << error;
        // Lossless H.264 still halves the chroma resolution: about 1.5 levels on average.
        EXPECT_LT(compare_images(*image, *video, 8).mean, 2.0) << "frame " << k;
    }
}

TEST(VerbRender, MissingFfmpegIsAClearError) {
    const char* old_path = std::getenv("PATH");
    const std::string saved = old_path ? old_path : "";
    setenv("PATH", "/nonexistent-mien-test", 1);
    const fs::path out = fresh_folder("no-ffmpeg") / "x.mp4";
    const VerbRun r =
        run({"render", kScript, "-o", out.string(), "--size", "64x64", "--no-speech"});
    setenv("PATH", saved.c_str(), 1);
    EXPECT_EQ(r.code, 4);
    EXPECT_NE(r.err.find("cannot find the program 'ffmpeg'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("apt-get install ffmpeg"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(VerbRender, BadCommandLinesSayWhy) {
    struct Case {
        std::vector<std::string> args;
        std::string says;
    };
    const std::vector<Case> cases = {
        {{"render", kScript, "--size", "321x240"}, "even pixels"},
        {{"render", kScript, "--fps", "0"}, "--fps wants"},
        {{"render", kScript, "--from", "2s", "--to", "1s"}, "must come after"},
        {{"render", kScript, "--preset", "veryfst"}, "did you mean 'veryfast'"},
        {{"render", kScript, "-o", "frames/%s.png"}, "not a frame pattern"},
        {{"render", kScript, "--view", "sideways"}, "unknown view"},
        {{"render"}, "give one script"},
    };
    for (const Case& c : cases) {
        const VerbRun r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.says;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    }
}

TEST(VerbRender, ScriptErrorsAreReportedWithTheirPlace) {
    const fs::path folder = fresh_folder("bad");
    const fs::path script = folder / "bad.mien";
    { std::ofstream(script) << "Hello {smiel} there.\n"; }
    const VerbRun r = run({"render", script.string(), "-o", (folder / "x.mp4").string()});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("bad.mien:1:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(folder / "x.mp4"));
}

TEST(VerbRender, AnotherFaceGetsTheRigAndPerforms) {
    const std::string& ict = test::kIctHead;
    REQUIRE_SHARED(ict);
    const fs::path folder = fresh_folder("ict");
    const std::string pattern = (folder / "%02d.png").string();
    const VerbRun r = run({"render", kScript, "--face", ict, "-o", pattern, "--size", "128x128",
                           "--fps", "10", "--from", "0.4", "--to", "0.6", "--no-speech"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("landmarks: fitted"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(folder / "00.png"));
    EXPECT_TRUE(fs::exists(folder / "01.png"));
}

}  // namespace
}  // namespace mien::cli
