#include "cli/verb.h"
#include "support/scratch_folder.h"
#include "support/verb_run.h"

#include <gtest/gtest.h>

#include <sstream>

namespace mien::cli {
namespace {

TEST(Verbs, HelpListsEveryVerb) {
    const VerbRun r = run({"help"});
    EXPECT_EQ(r.code, kExitOk);
    for (const Verb& verb : verbs()) {
        EXPECT_NE(r.out.find("  " + std::string(verb.name)), std::string::npos) << verb.name;
    }
}

TEST(Verbs, UnknownVerbSuggests) {
    const VerbRun r = run({"ause"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("unknown command 'ause'; did you mean 'aus'?"), std::string::npos);
}

TEST(Verbs, NoArgumentsIsUsage) {
    EXPECT_EQ(run({}).code, kExitUsage);
}

TEST(Verbs, AusDecodesACode) {
    const VerbRun r = run({"aus", "R12A+R14A"});
    EXPECT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("lip corner puller"), std::string::npos);
    EXPECT_NE(r.out.find("right"), std::string::npos);
    EXPECT_NE(r.out.find("canonical: R12A+R14A"), std::string::npos);
}

TEST(Verbs, AusReportsALocatedError) {
    const VerbRun r = run({"aus", "1+2+40"});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "<code>:1:5: error: unknown action unit 40");
}

// The number after '@' is read whole with from_chars: std::stod threw on these (exit 134) and
// read 12@1.2.3 as 12@1.2.
TEST(Verbs, AusAndPoseReportBadIntensitiesWhereTheyAre) {
    const std::string nines(310, '9');
    struct Case {
        std::string code;
        std::string first_line;
    };
    const Case cases[] = {
        {"12@.", "<code>:1:4: error: '.' is not a number"},
        {"12@1.2.3", "<code>:1:4: error: '1.2.3' is not a number"},
        {"12@" + nines, "<code>:1:3: error: intensity 999999999999\u2026% is outside 0-100%"},
    };
    for (const Case& c : cases) {
        const VerbRun aus = run({"aus", c.code});
        EXPECT_EQ(aus.code, kExitInputErrors) << c.code << "\n" << aus.err;
        EXPECT_EQ(aus.err.substr(0, aus.err.find('\n')), c.first_line);
        const VerbRun pose = run({"pose", c.code, "--output", testing::TempDir() + "/never.png"});
        EXPECT_NE(pose.code, kExitOk) << c.code;
        EXPECT_EQ(pose.err.substr(0, pose.err.find('\n')), c.first_line);
    }
}

TEST(Verbs, AusReadsATinyIntensityAsZero) {
    const VerbRun r = run({"aus", "12@0." + std::string(400, '0') + "1"});
    EXPECT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("lip corner puller"), std::string::npos);
}

TEST(Verbs, AusListsTheCatalogue) {
    const VerbRun r = run({"aus"});
    EXPECT_EQ(r.code, kExitOk);
    EXPECT_NE(r.out.find("mouth stretch"), std::string::npos);
}

TEST(Verbs, AFaceThatCannotBeFollowedIsAClearError) {
    // --face with a link loop, an over-long name or a FIFO: an error naming the file, exit 3,
    // before anything is rendered.
    const test::ScratchFolder scratch;
    const std::string loop = scratch.link("loop.obj", "loop.obj");
    const std::string long_name = scratch / (std::string(256, 'f') + ".obj");
    const std::string fifo = scratch.fifo("head.obj");
    for (const auto& [face, why] :
         {std::pair{loop, "a symbolic link loop"},
          std::pair{long_name, "a name in it is longer than the file system allows"},
          std::pair{fifo, "not a regular file (a FIFO, a device or a socket)"}}) {
        const VerbRun r = run({"pose", "12", "--face", face, "-o", scratch / "x.png"});
        if (r.code == kExitUnavailable)
            GTEST_SKIP() << "built without graphics: " << r.err;
        EXPECT_EQ(r.code, kExitIo) << r.err;
        EXPECT_EQ(r.err.rfind(face + ":1:1: error: cannot read the face model: " + why, 0), 0u)
            << r.err;
    }
}

}  // namespace
}  // namespace mien::cli
