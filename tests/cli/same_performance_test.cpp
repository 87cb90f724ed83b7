#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/file_text.h"
#include "support/scratch_folder.h"
#include "support/verb_run.h"

// The performance options mean one performance in every verb: what `tracks` plotted with
// --rules and --seed is what `render` draws and `export` writes with them (the player's side is
// in tests/app/player_window_test.cpp).
namespace mien::cli {
namespace {

namespace fs = std::filesystem;
using test::ScratchFolder;

// The text of `verb`'s output file (tracks --csv, export -o), run with `options`.
std::string output_of(const std::string& verb, const std::string& script, const std::string& out,
                      std::vector<std::string> options) {
    std::vector<std::string> args = {verb, script, verb == "tracks" ? "--csv" : "-o", out};
    args.insert(args.end(), options.begin(), options.end());
    const VerbRun r = run(args);
    EXPECT_EQ(r.code, kExitOk) << verb << ": " << r.err;
    return file_text(out);
}

// The frames `render` draws into `folder`, small and few, each as its PNG's bytes.
std::vector<std::string> frames_of(const std::string& script, const std::string& folder,
                                   std::vector<std::string> options) {
    fs::create_directories(folder);
    std::vector<std::string> args = {"render", script,  "-o", folder + "/%03d.png", "--size",
                                     "64x64",  "--fps", "5",  "--no-speech"};
    args.insert(args.end(), options.begin(), options.end());
    const VerbRun r = run(args);
    EXPECT_EQ(r.code, kExitOk) << r.err;
    std::vector<std::string> frames;
    for (int i = 0;; ++i) {
        char name[16];
        std::snprintf(name, sizeof name, "/%03d.png", i);
        if (!fs::exists(folder + name))
            break;
        frames.push_back(file_text(folder + name));
    }
    EXPECT_GT(frames.size(), 5u);
    return frames;
}

// Rules that cap AU12 at 0 make a script that shows AU12 perform as the same script without
// it. tracks says so first; render's frames and export's file then agree byte for byte.
TEST(SamePerformance, RenderAndExportFollowTheRulesTracksFollows) {
    const ScratchFolder scratch;
    std::string rules = file_text(std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/blend.rules");
    rules += "cap 12 at 0%\n";
    const std::string capped = scratch.write("capped.rules", rules);
    // The same name in two folders, so that the GLB's extras name the same script.
    const std::string smiling =
        scratch.write("a/talk.mien", "@idle off\n{12} Hello there, how are you today?\n");
    const std::string plain =
        scratch.write("b/talk.mien", "@idle off\nHello there, how are you today?\n");

    const std::string with_rules = output_of("tracks", smiling, scratch / "a.csv",
                                             {"--no-speech", "--fps", "10", "--rules", capped});
    const std::string without =
        output_of("tracks", smiling, scratch / "a0.csv", {"--no-speech", "--fps", "10"});
    const std::string reference =
        output_of("tracks", plain, scratch / "b.csv", {"--no-speech", "--fps", "10"});
    ASSERT_NE(without, reference) << "AU12 shows without the rules";
    ASSERT_EQ(with_rules, reference) << "the rules leave AU12 at 0 in tracks";

    EXPECT_EQ(frames_of(smiling, scratch / "ra", {"--rules", capped}),
              frames_of(plain, scratch / "rb", {}));
    EXPECT_NE(frames_of(smiling, scratch / "ra0", {}), frames_of(plain, scratch / "rb0", {}));

    EXPECT_EQ(output_of("export", smiling, scratch / "a/talk.glb",
                        {"--no-speech", "--fps", "10", "--rules", capped}),
              output_of("export", plain, scratch / "b/talk.glb", {"--no-speech", "--fps", "10"}));
}

// Idle life follows --seed in every verb: another seed moves tracks' curves, render's frames and
// export's keys; the default seed named is the default.
TEST(SamePerformance, RenderAndExportFollowTheSeedTracksFollows) {
    const ScratchFolder scratch;
    const std::string script =
        scratch.write("idle.mien", "@idle on\nHello there, how are you today? {pause 3s}\n");
    const auto tracks = [&](const std::string& name, std::vector<std::string> seed) {
        seed.insert(seed.end(), {"--no-speech", "--fps", "10"});
        return output_of("tracks", script, scratch / name, seed);
    };
    ASSERT_NE(tracks("1.csv", {}), tracks("2.csv", {"--seed", "2"}));
    ASSERT_EQ(tracks("1.csv", {}), tracks("1b.csv", {"--seed", "1"}));

    const std::vector<std::string> first = frames_of(script, scratch / "f1", {});
    EXPECT_NE(first, frames_of(script, scratch / "f2", {"--seed", "2"}));
    EXPECT_EQ(first, frames_of(script, scratch / "f1b", {"--seed", "1"}));

    const auto glb = [&](const std::string& name, std::vector<std::string> seed) {
        seed.insert(seed.end(), {"--no-speech", "--fps", "10"});
        return output_of("export", script, scratch / name, seed);
    };
    const std::string default_seed = glb("1.glb", {});
    EXPECT_NE(default_seed, glb("2.glb", {"--seed", "2"}));
    EXPECT_EQ(default_seed, glb("1b.glb", {"--seed", "1"}));
}

}  // namespace
}  // namespace mien::cli
