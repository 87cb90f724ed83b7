#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/scratch_folder.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

const std::string kGreeting = std::string(MIEN_SOURCE_DIR) + "/scripts/greeting.mien";

std::string head_of(const fs::path& file, std::size_t n) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes(n, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(n));
    return bytes.substr(0, static_cast<std::size_t>(in.gcount()));
}

TEST(ExportVerb, WritesAGlbWithTheRigsTargetsAndTheSpeechBesideIt) {
    const ScratchFolder scratch;
    const fs::path& dir = scratch.path();
    const std::string glb = (dir / "greeting.glb").string();
    const VerbRun r = run({"export", kGreeting, "-o", glb, "--fps", "25"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_EQ(head_of(glb, 4), "glTF");
    EXPECT_NE(r.out.find("wrote " + glb + " ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("mien's default head, 103 morph targets"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("at 25 fps"), std::string::npos) << r.out;
    if (r.out.find("greeting.wav") != std::string::npos) {  // espeak-ng spoke it
        EXPECT_EQ(head_of(dir / "greeting.wav", 4), "RIFF");
    }
}

TEST(ExportVerb, WithoutSpeechOrWithNoAudioThereIsNoWav) {
    const ScratchFolder scratch;
    const fs::path& dir = scratch.path();
    const std::string glb = (dir / "g.glb").string();
    for (const char* flag : {"--no-speech", "--no-audio"}) {
        const VerbRun r = run({"export", kGreeting, "-o", glb, flag});
        ASSERT_EQ(r.code, kExitOk) << r.err;
        EXPECT_TRUE(fs::exists(glb));
        EXPECT_FALSE(fs::exists(dir / "g.wav")) << flag;
        EXPECT_EQ(r.out.find(".wav"), std::string::npos) << r.out;
    }
}

TEST(ExportVerb, ToleranceKeepsFewerKeys) {
    const ScratchFolder scratch;
    const fs::path& dir = scratch.path();
    const std::string glb = (dir / "g.glb").string();
    auto keys = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = {"export",      kGreeting, "-o", glb,
                                         "--no-speech", "--fps",   "60"};
        args.insert(args.end(), extra.begin(), extra.end());
        const VerbRun r = run(args);
        EXPECT_EQ(r.code, kExitOk) << r.err;
        const std::size_t at = r.out.find(" keys over");
        const std::size_t from = r.out.rfind(", ", at) + 2;
        return std::stoi(r.out.substr(from, at - from));
    };
    const int every_frame = keys({});
    const int keyed = keys({"--tolerance", "0.005"});
    EXPECT_GT(every_frame, 60);
    EXPECT_LT(keyed, every_frame);
    EXPECT_GE(keyed, 2);
}

// Every frame is sampled before keys are thinned, so a long performance at a high rate is
// refused before its frames are sampled and held (20 hours at 240 fps: over 4 GB of weights).
TEST(ExportVerb, AnAnimationTooLargeForAGlbIsRefusedBeforeItIsSampled) {
    const ScratchFolder scratch;
    std::string text = "@idle off\nHi.";
    for (int hour = 0; hour < 20; ++hour)
        text += " {pause 3600s}";  // a pause lasts at most an hour
    const std::string script = scratch.write("long.mien", text + "\n");
    const std::string glb = scratch / "long.glb";
    const VerbRun r = run({"export", script, "-o", glb, "--no-speech", "--fps", "240"});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find("more than a GLB's animation may hold"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("give a lower --fps"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(glb));
}

TEST(ExportVerb, HelpShowsTheFaceOptions) {
    const VerbRun r = run({"help", "export"});
    EXPECT_EQ(r.code, kExitOk);
    EXPECT_NE(r.out.find("  --face FILE"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("%FACE%"), std::string::npos) << r.out;
}

TEST(ExportVerb, BadCommandLinesSayWhy) {
    VerbRun r = run({"export"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("give one script"), std::string::npos) << r.err;
    r = run({"export", kGreeting, "-o", "out.gltf"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("ends in .glb, not 'out.gltf'"), std::string::npos) << r.err;
    r = run({"export", kGreeting, "--tolerance", "0.5"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("--tolerance wants a weight from 0 to 0.1"), std::string::npos) << r.err;
    r = run({"export", kGreeting, "--fps", "0"});
    EXPECT_EQ(r.code, kExitUsage);
    r = run({"export", "no-such-script.mien", "-o", "x.glb"});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_FALSE(fs::exists("x.glb"));
}

TEST(ExportVerb, AnUnwritableOutputIsAnIoError) {
    const VerbRun r =
        run({"export", kGreeting, "--no-speech", "-o", "/no/such/folder/greeting.glb"});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("mien export: cannot write '/no/such/folder/greeting.glb'"),
              std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace mien::cli
