#include <gtest/gtest.h>

#include "face/rig_data.h"
#include "face/rig_lint.h"

namespace mien {
namespace {

std::vector<Diagnostic> lint(const std::string& text) {
    const SourceFilePtr source = make_source("test.rig", text);
    const RigDataResult parsed = parse_rig_data(source);
    EXPECT_TRUE(parsed.ok()) << format_diagnostics(parsed.diagnostics);
    return lint_rig_data(parsed.data, source);
}

std::vector<std::string> warnings(const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::string> out;
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::warning)
            out.push_back(format_diagnostic(d, {false, false}));
    return out;
}

TEST(RigLint, TheDefaultRigHasNoWarningsAndMovesEveryAu) {
    const SourceFilePtr source = make_source("default_rig.txt", std::string(default_rig_text()));
    const RigDataResult parsed = parse_rig_data(source);
    ASSERT_TRUE(parsed.ok());
    const auto found = lint_rig_data(parsed.data, source);
    EXPECT_TRUE(found.empty()) << format_diagnostics(found);
}

TEST(RigLint, ATermWithScaleZeroMovesNothing) {
    const auto w = warnings(
        lint("mien-rig 1\n\n  term 12 mirror centre 0.4 -1.1 0.2 radii 0.2 0.2 0.4 scale 0 "
             "angles -30 45\n"));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("test.rig:3:3: warning: AU12's term has scale 0 and moves nothing"),
              std::string::npos)
        << w[0];
}

TEST(RigLint, ACentreOutsideTheFaceIsNamed) {
    const auto w = warnings(
        lint("mien-rig 1\nterm 12 both centre 0 -7 0.2 radii 0.2 0.2 0.4 scale 0.1 angles 0 90\n"));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("centred outside the face (0.00, -7.00, 0.20"), std::string::npos) << w[0];
}

TEST(RigLint, OneSidedTermsOnTheOtherSideAreNamed) {
    const auto w = warnings(
        lint("mien-rig 1\n"
             "term 12 mirror centre -0.4 -1.1 0.2 radii 0.2 0.2 0.4 scale 0.1 angles -30 45\n"
             "term 12 left centre -0.4 -1.1 0.2 radii 0.2 0.2 0.4 scale 0.1 angles -30 45\n"
             "term 12 right centre 0.4 -1.1 0.2 radii 0.2 0.2 0.4 scale 0.1 angles -30 45\n"
             "term 12 left centre 0.0 -1.1 0.2 radii 0.2 0.2 0.4 scale 0.1 angles -30 45\n"));
    ASSERT_EQ(w.size(), 3u);
    EXPECT_NE(w[0].find(":2:1: warning: AU12's term is written `mirror` but centred on the "
                        "subject's right"),
              std::string::npos)
        << w[0];
    EXPECT_NE(w[1].find(":3:1: warning: AU12's term is driven by the left side"), std::string::npos)
        << w[1];
    EXPECT_NE(w[2].find(":4:1: warning: AU12's term is driven by the right side"),
              std::string::npos)
        << w[2];
}

TEST(RigLint, TwoJawMotionsForOneAuAdd) {
    const auto w =
        warnings(lint("mien-rig 1\njaw 26 rotate 10\nlid 45 upper 1\njaw 26 rotate 4\n"));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find(":4:1: warning: a second jaw motion for AU26 (the first is on line 2): "
                        "the two add"),
              std::string::npos)
        << w[0];
}

TEST(RigLint, NamesTheAusTheRigDoesNotMove) {
    const auto found = lint("mien-rig 1\njaw 26 rotate 10\n");
    ASSERT_FALSE(found.empty());
    const Diagnostic& note = found.back();
    EXPECT_EQ(note.severity, Severity::note);
    EXPECT_NE(note.message.find("not moved by this rig: 1, 2, 4,"), std::string::npos)
        << note.message;
    EXPECT_EQ(note.message.find(" 26,"), std::string::npos) << note.message;
}

}  // namespace
}  // namespace mien
