#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "face/default_head.h"
#include "face/displacement_target.h"
#include "face/face_rig.h"
#include "face/marker_file.h"
#include "face/rig_data.h"
#include "support/file_text.h"
#include "support/skin_markers.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "mien_verb_rig_test";
    std::filesystem::create_directories(dir);
    return dir / name;
}

TEST(VerbRig, NeedsOneTarget) {
    const VerbRun r = run({"rig", "fit"});
    EXPECT_EQ(r.code, kExitUsage);
    EXPECT_NE(r.err.find("give one target"), std::string::npos) << r.err;
    EXPECT_EQ(run({"rig", "fix"}).code, kExitUsage);
}

TEST(VerbRig, ABadMappingLineIsLocated) {
    const auto mapping = scratch("bad_mapping.txt");
    std::ofstream(mapping) << "mien-shape-mapping 1\n12 L: mouthSmile_L 1.0\n12 Q: mouthSmile_R\n";
    const VerbRun r = run({"rig", "fit", "--shapes", scratch("none").string(), "--shapes-face",
                           scratch("none.obj").string(), "--mapping", mapping.string()});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find("bad_mapping.txt:3:4: error: unknown side 'Q'"), std::string::npos)
        << r.err;
}

// Markers of AU26 written from a rig whose jaw opens 16°: the verb fits the default rig's AU26
// to them and writes a rig file whose jaw line says so, the rest of the file as it was.
TEST(VerbRig, FitsMarkersAndWritesTheRig) {
    RigData known = default_rig_data().data;
    for (JawMotion& j : known.jaw)
        if (j.au == 26)
            j.rotation = 16.0f * std::numbers::pi_v<float> / 180.0f;
    const FaceRig start =
        FaceRig::build(default_head().model, default_head().landmarks, default_rig_data().data);
    const FaceRig other = FaceRig::build(default_head().model, default_head().landmarks, known);
    const DisplacementTarget field = rig_target(start, other, 26);
    const MarkerFile markers = test::skin_markers(field, 11);
    const auto path = scratch("jaw.markers");
    {
        std::ofstream out(path);
        write_marker_file(out, markers, "AU26 at 16 degrees");
    }
    const auto rig_out = scratch("fitted_rig.txt");
    const auto report = scratch("fit.md");
    const VerbRun r = run({"rig", "fit", "--markers", path.string(), "-o", rig_out.string(),
                           "--report", report.string(), "--pictures", "none"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("AU26: cos"), std::string::npos) << r.out;
    const RigDataResult fitted = load_rig_data(rig_out.string());
    ASSERT_TRUE(fitted.ok());
    for (const JawMotion& j : fitted.data.jaw) {
        if (j.au == 26) {
            EXPECT_NEAR(j.rotation * 180.0f / std::numbers::pi_v<float>, 16.0f, 0.3f);
        }
    }
    EXPECT_EQ(fitted.data.terms.size(), default_rig_data().data.terms.size());
    const std::string text = file_text(report);
    EXPECT_NE(text.find("| 26 jaw drop |"), std::string::npos) << text;
}

TEST(VerbRig, CheckReportsABadLineWithItsPlaceAndExitsOne) {
    const auto rig = scratch("bad_rig.txt");
    std::ofstream(rig) << "mien-rig 1\njaw 26 rotate 10\nterm 12 mirror centre 0.4 -1.1 0.2 "
                          "radii 0.2 -0.2 0.4 scale 0.1 angles -30 45\n";
    const VerbRun r = run({"rig", "check", rig.string()});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_NE(r.err.find("bad_rig.txt:3:46: error: radii must be positive"), std::string::npos)
        << r.err;
    EXPECT_NE(r.out.find("1 error, 0 warnings"), std::string::npos) << r.out;
}

TEST(VerbRig, CheckPassesTheDefaultRigAndWarnsOfAnUnmeantLine) {
    const VerbRun clean = run({"rig", "check", MIEN_SOURCE_DIR "/assets/rig/default_rig.txt"});
    EXPECT_EQ(clean.code, kExitOk) << clean.err;
    EXPECT_NE(clean.out.find("0 errors, 0 warnings"), std::string::npos) << clean.out;
    const auto rig = scratch("odd_rig.txt");
    std::ofstream(rig) << "mien-rig 1\njaw 26 rotate 10\njaw 26 rotate 5\n";
    const VerbRun odd = run({"rig", "check", rig.string(), "--json"});
    EXPECT_EQ(odd.code, kExitOk) << odd.err;
    EXPECT_NE(odd.out.find("\"line\":3"), std::string::npos) << odd.out;
    EXPECT_NE(odd.out.find("a second jaw motion for AU26"), std::string::npos) << odd.out;
    EXPECT_EQ(run({"rig", "check", scratch("absent.txt").string()}).code, kExitIo);
}

}  // namespace
}  // namespace mien::cli
