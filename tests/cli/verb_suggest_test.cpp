#include <gtest/gtest.h>

#include <filesystem>

#include "support/file_text.h"
#include "support/scratch_folder.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

const std::string kText = "Are you there? I am not happy.\nOf course I will come!\n";

TEST(SuggestVerb, PrintsEachProposalAsANoteOnItsWord) {
    const ScratchFolder scratch;
    const std::string script = scratch.write("plain.mien", kText);
    const VerbRun r = run({"suggest", script});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_NE(r.out.find(script + ":1:9: note: suggest {question_brows}: 'there' is the last "
                                  "stressed word of a question\n"
                                  " 1 | Are you there? I am not happy.\n"
                                  "   |         ^~~~~\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(":1:21: note: suggest {shake}: 'not' is a negation"), std::string::npos);
    EXPECT_NE(r.out.find(":2:1: note: suggest {nod}: 'Of course' is an affirmation"),
              std::string::npos);
    EXPECT_EQ(r.out.find("{happy}"), std::string::npos) << "'not happy' is no smile";
    EXPECT_NE(r.out.find("suggestions for " + script + " (held back: 1 negated)\n"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(file_text(script), kText);  // only read
}

TEST(SuggestVerb, ApplyWritesANewScriptThatChecks) {
    const ScratchFolder scratch;
    const std::string script = scratch.write("plain.mien", kText);
    const std::string applied = scratch / "applied.mien";
    const VerbRun r = run({"suggest", script, "--apply", "-o", applied});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("wrote " + applied + " with 4 emblems inserted\n"), std::string::npos)
        << r.out;
    EXPECT_EQ(file_text(applied),
              "Are you {question_brows} there? I am {shake} not happy.\n"
              "{nod} {eyebrow_flash} Of course I will come!\n");
    EXPECT_EQ(file_text(script), kText);
    const VerbRun check = run({"check", applied});
    EXPECT_EQ(check.code, kExitOk) << check.err;
    EXPECT_EQ(check.out, "checked 1 script: 0 errors, 0 warnings\n");
    // Suggested again, nothing more: every proposal is now written.
    const VerbRun again = run({"suggest", applied});
    EXPECT_NE(again.out.find("0 suggestions for"), std::string::npos) << again.out;
}

TEST(SuggestVerb, NeverWritesOverTheScriptAndHonoursNoClobber) {
    const ScratchFolder scratch;
    const std::string script = scratch.write("plain.mien", kText);
    VerbRun r = run({"suggest", script, "--apply", "-o", script});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("is SCRIPT itself"), std::string::npos) << r.err;
    // Through another name of the same file too.
    const std::string link = scratch.link("other.mien", "plain.mien");
    r = run({"suggest", script, "--apply", "-o", link});
    EXPECT_EQ(r.code, kExitUsage) << r.err;
    EXPECT_EQ(file_text(script), kText);

    const std::string taken = scratch.write("taken.mien", "keep me\n");
    r = run({"suggest", script, "--apply", "-o", taken, "--no-clobber"});
    EXPECT_EQ(r.code, kExitIo);
    EXPECT_NE(r.err.find("--no-clobber"), std::string::npos) << r.err;
    EXPECT_EQ(file_text(taken), "keep me\n");

    r = run({"suggest", script, "--apply"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("give it with -o NEW"), std::string::npos) << r.err;
    r = run({"suggest", script, "-o", taken});
    EXPECT_EQ(r.code, kExitUsage);
}

TEST(SuggestVerb, AScriptWithErrorsGetsNoSuggestions) {
    const ScratchFolder scratch;
    const std::string script = scratch.write("bad.mien", "Are you {smiel} there?\n");
    const VerbRun r = run({"suggest", script});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find("bad.mien:1:10: error: "), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(SuggestVerb, ADictionaryWithItsOwnRulesHasThemReadAndLocated) {
    const ScratchFolder scratch;
    const std::string dictionary = scratch.folder("faces");
    fs::copy_file(std::string(MIEN_SOURCE_DIR) + "/lexicon/shake.exp", dictionary + "/shake.exp");
    scratch.write("faces/rules/suggest.rules", "negation shake\nnegation_words not\nquestoin x\n");
    scratch.write("faces/rules/emotive.words", "shake grr\n");
    const std::string script = scratch.write("s.mien", "Not now.\n");
    VerbRun r = run({"suggest", script, "--lexicon", dictionary});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find("rules/suggest.rules:3:1: error: unknown statement 'questoin'"),
              std::string::npos)
        << r.err;
    scratch.write("faces/rules/suggest.rules", "negation shake\nnegation_words not\n");
    r = run({"suggest", script, "--lexicon", dictionary});
    EXPECT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("suggest {shake}: 'Not' is a negation"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 suggestion for"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace mien::cli
