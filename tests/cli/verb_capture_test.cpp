// The verbs on a captured AU table and on a script with a recording: what a user sees.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/verb.h"
#include "support/file_text.h"
#include "support/scratch_folder.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

const std::string kOpenFace = MIEN_SHARED_DIR "/data/openface/OpenFace_Test.csv";
const std::string kTextGrids = MIEN_SHARED_DIR "/data/textgrid";

// `mien check capture.csv` said "0 errors" of a file it read as words; `tracks` spoke them.
TEST(VerbCapture, ACaptureIsCheckedAndTrackedAsAFaceWhateverItsName) {
    if (!std::filesystem::exists(kOpenFace))
        GTEST_SKIP() << "no " << kOpenFace << " (../shared is absent)";
    const test::ScratchFolder scratch;
    const std::string renamed = scratch.write("capture.txt", file_text(kOpenFace));
    for (const std::string& path : {kOpenFace, renamed}) {
        const VerbRun check = run({"check", path});
        EXPECT_EQ(check.code, kExitOk) << check.err;
        EXPECT_NE(check.err.find(":1:2641: note: AU28_c without an intensity column"),
                  std::string::npos)
            << check.err;
        EXPECT_NE(check.out.find("0 errors, 0 warnings"), std::string::npos) << check.out;

        const VerbRun tracks = run({"tracks", path});
        EXPECT_EQ(tracks.code, kExitOk) << tracks.err;
        // 16 AUs and head, and AUs 57/58 from pose_Tz (the head's distance).
        EXPECT_NE(tracks.out.find("0 words, 0 expressions, 0 blinks, drift off, 18 key curves"),
                  std::string::npos)
            << tracks.out;
    }
    const VerbRun wrong_face = run({"tracks", kOpenFace, "--face-id", "2"});
    EXPECT_EQ(wrong_face.code, kExitOk) << "no face_id column: the option has nothing to pick";
    const VerbRun bad_option = run({"tracks", kOpenFace, "--min-confidence", "2"});
    EXPECT_EQ(bad_option.code, kExitUsage);
    EXPECT_NE(bad_option.err.find("--min-confidence: the confidence threshold is a number from 0 "
                                  "to 1, not '2'"),
              std::string::npos)
        << bad_option.err;
    const VerbRun convert = run({"convert", kOpenFace, "-o", scratch / "x.anim"});
    EXPECT_EQ(convert.code, kExitInputErrors);
    EXPECT_NE(convert.err.find("is a captured AU table: it has no expressions"), std::string::npos)
        << convert.err;
}

TEST(VerbCapture, ABadNumberFailsCheckAtItsLineAndColumn) {
    const test::ScratchFolder scratch;
    const std::string path = scratch.write(
        "take.csv", "frame, face_id, timestamp, AU12_r\n1, 0, 0, 1\n1, 1, 0, 2\n2, 0, 0.1, 2,5\n");
    const VerbRun check = run({"check", path});
    EXPECT_EQ(check.code, kExitInputErrors);
    EXPECT_NE(check.err.find("take.csv:4:1: error: this row has 5 cells, the header 4"),
              std::string::npos)
        << check.err;
    const std::string good = scratch.write(
        "good.csv", "frame, face_id, timestamp, AU12_r\n1, 0, 0, 1\n1, 1, 0, 2\n2, 0, 0.1, 2\n");
    EXPECT_EQ(run({"check", good}).code, kExitOk);
    const VerbRun other_face = run({"check", good, "--face-id", "5"});
    EXPECT_EQ(other_face.code, kExitInputErrors);
    EXPECT_NE(other_face.err.find("good.csv:1:8: error: no face_id 5 in this table"),
              std::string::npos)
        << other_face.err;
}

// `mien check` compares the script with its alignment, as `tracks` does.
TEST(VerbCapture, CheckComparesAScriptWithItsAlignment) {
    if (!std::filesystem::exists(kTextGrids))
        GTEST_SKIP() << "no " << kTextGrids << " (../shared is absent)";
    const test::ScratchFolder scratch;
    const std::string script =
        scratch.write("take.mien", "@timing " + kTextGrids +
                                       "/mfa_tests_mfa_michael.TextGrid\nMontreal enforced "
                                       "aligner.\n");
    const VerbRun check = run({"check", script, "--allow-path", kTextGrids});
    EXPECT_EQ(check.code, kExitInputErrors);
    EXPECT_NE(check.err.find("take.mien:2:10: error: script says 'enforced', the alignment has "
                             "'forced' at 0.55 s"),
              std::string::npos)
        << check.err;
    const VerbRun tracks = run({"tracks", script, "--allow-path", kTextGrids});
    EXPECT_EQ(tracks.err, check.err);

    const std::string right = scratch.write(
        "right.mien",
        "@timing " + kTextGrids + "/mfa_tests_mfa_michael.TextGrid\nMontreal forced aligner.\n");
    const VerbRun fine = run({"check", right, "--allow-path", kTextGrids});
    EXPECT_EQ(fine.code, kExitOk) << fine.err;
}

}  // namespace
}  // namespace mien::cli
