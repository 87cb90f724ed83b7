#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "face/rig_data.h"
#include "face/rig_document.h"

namespace mien {
namespace {

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    std::istringstream in(text);
    while (std::getline(in, line))
        lines.push_back(line);
    return lines;
}

// The 1-based numbers of the lines where two texts differ (same line count assumed by callers
// that edit in place).
std::vector<int> changed_lines(const std::string& a, const std::string& b) {
    const auto la = lines_of(a), lb = lines_of(b);
    std::vector<int> out;
    for (std::size_t i = 0; i < std::max(la.size(), lb.size()); ++i) {
        const std::string x = i < la.size() ? la[i] : "<none>";
        const std::string y = i < lb.size() ? lb[i] : "<none>";
        if (x != y)
            out.push_back(static_cast<int>(i) + 1);
    }
    return out;
}

std::string default_text() {
    return std::string(default_rig_text());
}

std::size_t first_term_of(const RigData& data, int au, bool copy = false) {
    for (std::size_t i = 0; i < data.terms.size(); ++i)
        if (data.terms[i].au == au && data.terms[i].mirror_copy == copy)
            return i;
    return data.terms.size();
}

TEST(RigDocument, OpensTheDefaultRigWithoutWarnings) {
    RigDocument doc("default_rig.txt", default_text());
    EXPECT_TRUE(doc.has_rig());
    EXPECT_TRUE(doc.text_ok());
    EXPECT_TRUE(doc.diagnostics().empty());
    EXPECT_EQ(doc.data().terms.size(), default_rig_data().data.terms.size());
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(doc.modified());
}

TEST(RigDocument, MovingACentreChangesExactlyThatLine) {
    RigDocument doc("r.txt", default_text());
    const std::size_t t = first_term_of(doc.data(), 12);
    ASSERT_LT(t, doc.data().terms.size());
    const int line = doc.data().terms[t].line;
    const glm::vec3 centre(0.5f, -1.1f, 0.25f);
    ASSERT_TRUE(doc.move_centre(t, centre));
    EXPECT_EQ(changed_lines(default_text(), doc.text()), std::vector<int>{line});
    EXPECT_EQ(doc.text().size() > 0, true);
    // The rig parsed again from the new text has the new centre, and its mirror copy follows.
    EXPECT_EQ(doc.data().terms[t].centre, centre);
    EXPECT_TRUE(doc.data().terms[t + 1].mirror_copy);
    EXPECT_FLOAT_EQ(doc.data().terms[t + 1].centre.x, -0.5f);
    EXPECT_TRUE(doc.modified());
}

TEST(RigDocument, UndoReturnsTheTextByteForByteAndRedoTheEdit) {
    RigDocument doc("r.txt", default_text());
    const std::size_t t = first_term_of(doc.data(), 4);
    ASSERT_TRUE(doc.move_centre(t, glm::vec3(0.3f, 0.4f, 0.35f)));
    ASSERT_TRUE(doc.scale_radii(t, glm::vec3(1.5f, 0.5f, 1.0f)));
    ASSERT_TRUE(doc.set_scale(t, 0.2f));
    const std::string edited = doc.text();
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.undo());
    EXPECT_FALSE(doc.undo());
    EXPECT_EQ(doc.text(), default_text());
    EXPECT_FALSE(doc.modified());
    ASSERT_TRUE(doc.redo());
    ASSERT_TRUE(doc.redo());
    ASSERT_TRUE(doc.redo());
    EXPECT_FALSE(doc.redo());
    EXPECT_EQ(doc.text(), edited);
    // A new edit after an undo drops what could have been redone.
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.set_scale(t, 0.3f));
    EXPECT_FALSE(doc.can_redo());
}

TEST(RigDocument, EachTermEditWritesTheNumbersItWasGiven) {
    RigDocument doc("r.txt", default_text());
    const std::size_t t = first_term_of(doc.data(), 1);
    const LinearTerm before = doc.data().terms[t];
    ASSERT_TRUE(doc.scale_radii(t, glm::vec3(2.0f, 1.0f, 0.5f)));
    const LinearTerm& after = doc.data().terms[t];
    EXPECT_NEAR(after.precision[0][0], before.precision[0][0] / 4.0f,
                1e-3f * before.precision[0][0]);
    EXPECT_NEAR(after.precision[1][1], before.precision[1][1], 1e-3f * before.precision[1][1]);
    EXPECT_NEAR(after.precision[2][2], before.precision[2][2] * 4.0f,
                1e-3f * before.precision[2][2] * 4);
    ASSERT_TRUE(doc.set_angles(t, glm::vec2(45.0f, -30.0f) * kDegree));
    EXPECT_NEAR(doc.data().terms[t].angles.x, 45.0f * kDegree, 1e-4f);
    EXPECT_NEAR(doc.data().terms[t].angles.y, -30.0f * kDegree, 1e-4f);
    ASSERT_TRUE(doc.set_scale(t, 0.125f));
    EXPECT_FLOAT_EQ(doc.data().terms[t].scale, 0.125f);
    // Only that one line differs from the file, after three edits of it.
    EXPECT_EQ(changed_lines(default_text(), doc.text()), std::vector<int>{before.line});
    // An edit that changes nothing is no undo step.
    EXPECT_FALSE(doc.set_scale(t, 0.125f));
}

TEST(RigDocument, EditingTheRightHalfOfAMirrorLineRewritesItsLeftHalf) {
    RigDocument doc("r.txt", default_text());
    const std::size_t copy = first_term_of(doc.data(), 12, true);
    ASSERT_LT(copy, doc.data().terms.size());
    const int line = doc.data().terms[copy].line;
    ASSERT_TRUE(doc.move_centre(copy, glm::vec3(-0.6f, -1.0f, 0.2f)));
    EXPECT_EQ(changed_lines(default_text(), doc.text()), std::vector<int>{line});
    EXPECT_FLOAT_EQ(doc.data().terms[copy - 1].centre.x, 0.6f);
    EXPECT_FLOAT_EQ(doc.data().terms[copy].centre.x, -0.6f);
    EXPECT_NE(doc.text().find("term 12 mirror centre 0.6 -1 0.2"), std::string::npos);
}

TEST(RigDocument, KeepsATrailingCommentAndCrlfLineEndings) {
    const std::string text =
        "mien-rig 1\r\n# a comment\r\nterm 12 left centre 0.4 -1.1 0.2 radii 0.2 0.2 0.3 "
        "scale 0.1 angles 90 80   # the smile\r\njaw 26 rotate 11\r\n";
    RigDocument doc("r.txt", text);
    ASSERT_TRUE(doc.text_ok()) << format_diagnostics(doc.diagnostics());
    ASSERT_TRUE(doc.set_scale(0, 0.2f));
    EXPECT_EQ(doc.text(),
              "mien-rig 1\r\n# a comment\r\nterm 12 left centre 0.4 -1.1 0.2  radii 0.2 0.2 0.3  "
              "scale 0.2  angles 90 80   # the smile\r\njaw 26 rotate 11\r\n");
    JawMotion jaw = doc.data().jaw[0];
    jaw.rotation = 15.0f * kDegree;
    ASSERT_TRUE(doc.set_jaw(0, jaw));
    EXPECT_NE(doc.text().find("\r\njaw 26 rotate 15\r\n"), std::string::npos);
    ASSERT_TRUE(doc.duplicate_term(0));
    EXPECT_EQ(doc.data().terms.size(), 2u);
    EXPECT_EQ(lines_of(doc.text()).size(), 5u);
    EXPECT_NE(doc.text().find("# the smile\r\nterm 12 left"), std::string::npos);
}

TEST(RigDocument, AddsDuplicatesMirrorsAndRemovesTerms) {
    const std::string text =
        "mien-rig 1\nterm 12 left centre 0.4 -1.1 0.2 radii 0.2 0.2 0.3 scale 0.1 angles 60 80\n"
        "# the jaw\njaw 26 rotate 11\n";
    RigDocument doc("r.txt", text);
    ASSERT_TRUE(doc.text_ok());
    ASSERT_TRUE(doc.mirror_term(0));
    ASSERT_EQ(doc.data().terms.size(), 2u);
    EXPECT_EQ(doc.data().terms[1].side, RigSide::right);
    EXPECT_FLOAT_EQ(doc.data().terms[1].centre.x, -0.4f);
    EXPECT_NEAR(doc.data().terms[1].angles.x, 120.0f * kDegree, 1e-4f);
    EXPECT_EQ(doc.data().terms[1].line, 3);  // right below the original
    ASSERT_TRUE(doc.remove_term(1));
    EXPECT_EQ(doc.text(), text);  // removing the added line gives the file back

    LinearTerm added;
    added.au = 26;
    added.centre = glm::vec3(0.0f, -1.6f, 0.4f);
    added.precision = glm::mat3(25.0f);
    added.scale = 0.05f;
    added.angles = glm::vec2(90.0f, -90.0f) * kDegree;
    ASSERT_TRUE(doc.add_term(added));
    // After AU26's last statement, which is the file's last line.
    EXPECT_EQ(lines_of(doc.text()).back(),
              "term 26 both centre 0 -1.6 0.4  radii 0.2 0.2 0.2  scale 0.05  angles 90 -90");
    EXPECT_EQ(doc.data().terms.back().au, 26);
    // A mirror line moves both sides already.
    RigDocument def("r.txt", default_text());
    EXPECT_FALSE(def.mirror_term(first_term_of(def.data(), 12)));
    // Removing a mirror line removes both halves.
    const std::size_t n = def.data().terms.size();
    ASSERT_TRUE(def.remove_term(first_term_of(def.data(), 12, true)));
    EXPECT_EQ(def.data().terms.size(), n - 2);
}

TEST(RigDocument, EditsEveryKindOfNonLinearAmountOnItsOwnLine) {
    RigDocument doc("r.txt", default_text());
    const RigData& d = doc.data();
    std::string before = doc.text();
    auto one_line_changed = [&](int line) {
        EXPECT_EQ(changed_lines(before, doc.text()), std::vector<int>{line});
        before = doc.text();
    };
    LidMotion lid = d.lids[0];
    lid.upper = -0.5f;
    ASSERT_TRUE(doc.set_lid(0, lid));
    one_line_changed(lid.line);
    EXPECT_FLOAT_EQ(doc.data().lids[0].upper, -0.5f);
    EyeMotion eye = doc.data().eyes[0];
    eye.yaw = 20.0f * kDegree;
    ASSERT_TRUE(doc.set_eye(0, eye));
    one_line_changed(eye.line);
    HeadMotion head = doc.data().head[0];
    head.yaw = 25.0f * kDegree;
    head.roll = 5.0f * kDegree;
    ASSERT_TRUE(doc.set_head(0, head));
    one_line_changed(head.line);
    EXPECT_NEAR(doc.data().head[0].roll, 5.0f * kDegree, 1e-5f);
    TongueMotion tongue = doc.data().tongue[0];
    tongue.jaw_opening = 12.0f * kDegree;
    ASSERT_TRUE(doc.set_tongue(0, tongue));
    one_line_changed(tongue.line);
    EXPECT_NEAR(doc.data().tongue[0].jaw_opening, 12.0f * kDegree, 1e-5f);
    EXPECT_NEAR(doc.data().tongue[0].translation.z, tongue.translation.z, 1e-5f);
}

TEST(RigDocument, ABadTextKeepsTheLastGoodRigAndRefusesEdits) {
    RigDocument doc("r.txt", default_text());
    const std::size_t terms = doc.data().terms.size();
    std::string broken = default_text();
    broken.replace(broken.find("term 12 mirror centre"), 21, "term 12 mirror centr");
    ASSERT_TRUE(doc.replace_text(broken));
    EXPECT_FALSE(doc.text_ok());
    EXPECT_TRUE(doc.has_rig());
    EXPECT_EQ(doc.data().terms.size(), terms);
    ASSERT_FALSE(doc.diagnostics().empty());
    EXPECT_NE(format_diagnostics(doc.diagnostics()).find("r.txt:"), std::string::npos);
    EXPECT_FALSE(doc.set_scale(0, 0.5f));
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(doc.text_ok());
    EXPECT_EQ(doc.text(), default_text());

    RigDocument bad("bad.txt", "mien-rig 1\nterm 12 left centre 0 0\n");
    EXPECT_FALSE(bad.has_rig());
    EXPECT_FALSE(bad.diagnostics().empty());
}

TEST(RigDocument, SavesAtomicallyWhatItShows) {
    const std::string path = testing::TempDir() + "/rig_document_save.txt";
    std::ofstream(path, std::ios::binary) << default_text();
    RigDocument doc(path, default_text());
    ASSERT_TRUE(doc.set_scale(first_term_of(doc.data(), 12), 0.3f));
    EXPECT_TRUE(doc.modified());
    ASSERT_EQ(doc.save(), std::nullopt);
    EXPECT_FALSE(doc.modified());
    std::ifstream in(path, std::ios::binary);
    const std::string on_disk{std::istreambuf_iterator<char>(in), {}};
    EXPECT_EQ(on_disk, doc.text());
    // No temporary file is left beside it.
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(testing::TempDir()))
        files += entry.path().filename().string().starts_with("rig_document_save") ? 1 : 0;
    EXPECT_EQ(files, 1);
    // A folder that is not there: an error naming the path, nothing written.
    RigDocument nowhere(testing::TempDir() + "/no/such/folder/rig.txt", default_text());
    const auto error = nowhere.save();
    ASSERT_TRUE(error);
    EXPECT_NE(error->find("no/such/folder"), std::string::npos) << *error;
}

}  // namespace
}  // namespace mien
