#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "cli/verb.h"
#include "support/scratch_folder.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

// A scratch folder with script files, removed afterwards.
class CheckVerb : public ::testing::Test {
  protected:
    std::string write(const std::string& name, const std::string& text) {
        return scratch_.write(name, text);
    }
    std::string lexicon() const { return (fs::path(MIEN_SOURCE_DIR) / "lexicon").string(); }

    test::ScratchFolder scratch_;
};

TEST_F(CheckVerb, CleanScriptExitsZeroWithASummary) {
    const VerbRun r =
        run({"check", "--lexicon", lexicon(), write("a.mien", "Hello {smile} you.\n")});
    EXPECT_EQ(r.code, kExitOk) << r.err;
    EXPECT_EQ(r.out, "checked 1 script: 0 errors, 0 warnings\n");
    EXPECT_EQ(r.err, "");
}

TEST_F(CheckVerb, ErrorsAreLocatedAndExitOne) {
    const std::string path = write("bad.mien", "Hello\n{smiel} you {}.\n");
    const VerbRun r = run({"check", "--lexicon", lexicon(), path});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find(path + ":2:2: error: unknown expression 'smiel'\n"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(" 2 | {smiel} you {}.\n   |  ^~~~~\n"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did you mean 'smile'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(path + ":2:13: error: empty emblem"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "checked 1 script: 2 errors, 0 warnings\n");
}

TEST_F(CheckVerb, WarningsPassUnlessWerror) {
    const std::string path = write("w.mien", "Hello {/smile}\n");
    EXPECT_EQ(run({"check", "--lexicon", lexicon(), path}).code, kExitOk);
    const VerbRun strict = run({"check", "--werror", "--lexicon", lexicon(), path});
    EXPECT_EQ(strict.code, kExitInputErrors);
    EXPECT_EQ(strict.out, "checked 1 script: 0 errors, 1 warning\n");
}

TEST_F(CheckVerb, JsonGoesToStdout) {
    const std::string path = write("j.mien", "{smiel}\n");
    const VerbRun r = run({"check", "--json", "--lexicon", lexicon(), path});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_EQ(r.out.substr(0, 4), "[\n  ");
    EXPECT_NE(r.out.find("\"line\":1,\"column\":2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"message\":\"unknown expression 'smiel'\""), std::string::npos);
    EXPECT_EQ(r.err, "");
}

TEST_F(CheckVerb, SeveralFilesAndAnUnreadableOne) {
    const VerbRun r = run({"check", "--lexicon", lexicon(), write("a.mien", "ok\n"),
                           (scratch_.path() / "missing.mien").string()});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("cannot read '" + (scratch_.path() / "missing.mien").string() + "'"),
              std::string::npos);
    // The unreadable script is counted: "0 errors" would say it is fine.
    EXPECT_EQ(r.out, "checked 2 scripts: 1 error, 0 warnings (1 could not be read)\n");
}

// The summary names what it checked: a table of AUs or a BML file is not called a script.
TEST_F(CheckVerb, TheSummaryNamesEachKindOfFile) {
    const std::string table =
        write("take.csv", "frame, timestamp, AU12_r\n1, 0.0, 1.0\n2, 0.033, 2.0\n");
    const std::string bml =
        write("turn.xml", "<bml id=\"b\"><speech id=\"s\"><text>Hello.</text></speech></bml>\n");
    const VerbRun one = run({"check", "--lexicon", lexicon(), table});
    EXPECT_EQ(one.out, "checked 1 capture: 0 errors, 0 warnings\n") << one.err;
    const VerbRun all = run({"check", "--lexicon", lexicon(), write("a.mien", "ok\n"), bml, table,
                             write("b.mien", "ok\n")});
    EXPECT_EQ(all.out, "checked 2 scripts, 1 BML file and 1 capture: 0 errors, 0 warnings\n")
        << all.err;
}

// Only regular files are read: a folder, a FIFO with no writer (which would block a plain
// open) and a device that never ends are refused with the reason, counted as errors.
TEST_F(CheckVerb, AFolderAsTheScriptIsRefused) {
    fs::create_directories(scratch_.path() / "checks");
    const VerbRun r = run({"check", "--lexicon", lexicon(), (scratch_.path() / "checks").string()});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("checks': is a folder, not a file"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "checked 1 script: 1 error, 0 warnings (1 could not be read)\n");
}

TEST_F(CheckVerb, AFifoAsTheScriptIsRefusedWithoutWaiting) {
    const std::string fifo = (scratch_.path() / "pipe.mien").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const VerbRun r = run({"check", "--lexicon", lexicon(), fifo});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("is a FIFO (named pipe), not a regular file"), std::string::npos) << r.err;
}

TEST_F(CheckVerb, DevZeroIsRefused) {
    const VerbRun r = run({"check", "--lexicon", lexicon(), "/dev/zero"});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("cannot read '/dev/zero': is a character device, not a regular file"),
              std::string::npos)
        << r.err;
}

TEST_F(CheckVerb, AnUnreadableScriptIsInTheJson) {
    const VerbRun r = run(
        {"check", "--json", "--lexicon", lexicon(), (scratch_.path() / "missing.mien").string()});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.out.find("\"message\":\"cannot read '"), std::string::npos) << r.out;
}

// A script saved with CR-only line ends (old Mac editors) has as many lines as it shows: the
// leading comment ends at its CR and the error on the third line is found there.
TEST_F(CheckVerb, CrOnlyLineEndsAreLines) {
    const VerbRun r = run({"check", "--lexicon", lexicon(),
                           write("mac.mien", "# a comment\rHello {smile} you.\rAnd {smiel}.\r")});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find("mac.mien:3:6: error: unknown expression"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("1 error"), std::string::npos) << r.out;
}

// The same mistake 30,000 times on one line: every one is counted, the first 100 are shown,
// each excerpt is a window around its column, and a note says how many more there are.
TEST_F(CheckVerb, ThousandsOfErrorsOnOneLineAreCappedAndCut) {
    std::string line;
    for (int i = 0; i < 30000; ++i)
        line += "{x} ";
    const VerbRun r = run({"check", "--lexicon", lexicon(), write("many.mien", line + "\n")});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_EQ(r.out, "checked 1 script: 30000 errors, 0 warnings\n");
    EXPECT_NE(r.err.find("note: 29900 more diagnostics in this file not shown"), std::string::npos);
    EXPECT_LT(r.err.size(), 100u * 1000u) << "excerpts quote the whole line";
    EXPECT_NE(r.err.find("\u2026"), std::string::npos);
}

TEST_F(CheckVerb, UsageErrors) {
    EXPECT_EQ(run({"check"}).code, kExitUsage);
    const VerbRun r = run({"check", "--jsn", "x.mien"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("did you mean '--json'?"), std::string::npos) << r.err;
}

TEST_F(CheckVerb, MissingDictionaryIsAnIoError) {
    const VerbRun r = run(
        {"check", "--lexicon", (scratch_.path() / "nowhere").string(), write("a.mien", "ok\n")});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("cannot read the dictionary"), std::string::npos);
}

TEST_F(CheckVerb, DumpAst) {
    const VerbRun r = run(
        {"check", "--dump-ast", "--lexicon", lexicon(), write("d.mien", "Hi {smile 80%} there\n")});
    EXPECT_EQ(r.code, kExitOk);
    EXPECT_NE(r.out.find("emblem open name \"smile\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("intensity \"80%\" = 80%"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("point smile intensity 0.8 at beat 1 (\"there\")"), std::string::npos)
        << r.out;
}

TEST_F(CheckVerb, TheScriptsLexiconDirectiveIsHonoured) {
    // A dictionary of one entry, copied from mien's own.
    fs::path entry;
    for (const auto& item : fs::directory_iterator(lexicon())) {
        if (item.path().extension() == ".exp") {
            entry = item.path();
            break;
        }
    }
    if (entry.empty())
        GTEST_SKIP() << "lexicon/ has no entries yet";
    fs::create_directories(scratch_.path() / "mine");
    fs::copy_file(entry, scratch_.path() / "mine" / entry.filename());
    const VerbRun own = run({"check", write("own.mien", "@lexicon mine\n{blink} Hi {smile}\n")});
    // The single entry resolves (whichever it is); at most one of the two names is known.
    EXPECT_EQ(own.code, kExitInputErrors) << own.err;
    EXPECT_NE(own.err.find("unknown expression"), std::string::npos) << own.err;
    // Without the directive, mien's dictionary knows both.
    EXPECT_EQ(run({"check", write("std.mien", "{blink} Hi {smile}\n")}).code, kExitOk);
}

}  // namespace
}  // namespace mien::cli
