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
