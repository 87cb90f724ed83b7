#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lexicon/entry_writer.h"
#include "lexicon/lexicon.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

std::string located(const Diagnostic& d) {
    const LineColumn at = d.start();
    return fs::path(d.file->path()).filename().string() + ":" + std::to_string(at.line) + ":" +
           std::to_string(at.column) + ": " + severity_name(d.severity) + ": " + d.message;
}

std::string repository_lexicon() {
    return std::string(MIEN_SOURCE_DIR) + "/lexicon";
}

TEST(LexiconDirectory, DuplicatesAcrossEntriesAreErrorsOnTheSecond) {
    const LexiconLoad load = load_lexicon_directory(std::string(MIEN_TEST_DIR) + "/duplicates");
    EXPECT_EQ(load.files_read, 6u);  // README.md is not an entry
    std::vector<std::string> all;
    for (const Diagnostic& d : load.diagnostics)
        all.push_back(located(d));
    EXPECT_EQ(all, (std::vector<std::string>{
                       "bad.exp:3:1: error: unknown action unit AU3",
                       "horror.exp:3:8: error: symbol 'D:' is already a symbol of entry 'fear'",
                       "scared.exp:2:6: error: name 'Scared' is already an alias of entry 'fear'",
                       "smile.exp:2:6: warning: entry 'smile' has no MEANING",
                       "wrong_file.exp:2:6: warning: entry 'frown' is in a file named "
                       "'wrong_file.exp'",
                   }));
    ASSERT_EQ(load.diagnostics[1].related.size(), 1u);
    const RelatedLocation& first = load.diagnostics[1].related[0];
    EXPECT_EQ(fs::path(first.file->path()).filename(), "fear.exp");
    EXPECT_EQ(first.file->line_column(first.span.begin), (LineColumn{4, 8}));
    EXPECT_EQ(first.message, "entry 'fear' declares it here");
    EXPECT_EQ(load.diagnostics[2].related.at(0).file->line_column(
                  load.diagnostics[2].related.at(0).span.begin),
              (LineColumn{3, 7}));

    // Entries with errors are left out; the others load.
    std::vector<std::string> names;
    for (const LexiconEntry& e : load.lexicon.entries())
        names.push_back(e.name);
    EXPECT_EQ(names, (std::vector<std::string>{"fear", "smile", "frown"}));
    EXPECT_EQ(load.lexicon.find("D-:"), nullptr);  // horror's own symbol went with it
    EXPECT_EQ(load.lexicon.find("Scared")->name, "fear");
}

TEST(LexiconDirectory, MissingFolder) {
    const LexiconLoad load = load_lexicon_directory("/nonexistent/lexicon");
    EXPECT_EQ(load.files_read, 0u);
    ASSERT_EQ(load.diagnostics.size(), 1u);
    EXPECT_EQ(load.diagnostics[0].file, nullptr);
    EXPECT_EQ(load.diagnostics[0].message.rfind(
                  "cannot read the lexicon folder '/nonexistent/lexicon'", 0),
              0u);
}

// An entry file in the dictionary's own format, with `extra` lines after its NAME.
std::string entry_text(const std::string& name, const std::string& extra = {}) {
    return "FEM Expression File\nNAME " + name + "\n" + extra + "MEANING a test\nAU12 50\n";
}

TEST(LexiconDirectory, AnEntryLinkedFromOutsideIsRefusedAndNeverQuoted) {
    const test::ScratchFolder scratch;
    scratch.write("secret.txt", "password: hunter2\nNAME the secret\n");
    scratch.write("dict/smile.exp", entry_text("smile"));
    scratch.write("dict/variants/grin.exp", entry_text("grin"));
    const std::string link = scratch.link("dict/leak.exp", "../secret.txt");
    scratch.link("dict/grin.exp", "variants/grin.exp");  // inside: read
    const std::string loop = scratch.link("dict/loop.exp", "loop.exp");
    const LexiconLoad load = load_lexicon_directory(scratch / "dict");
    ASSERT_EQ(load.diagnostics.size(), 2u) << format_diagnostics(load.diagnostics);
    EXPECT_EQ(located(load.diagnostics[0]),
              "leak.exp:1:1: error: entry file 'leak.exp' is a symbolic link out of the "
              "dictionary folder (to '" +
                  fs::canonical(scratch / "secret.txt").string() + "'); it is not read");
    EXPECT_EQ(load.diagnostics[0].file->path(), link);
    EXPECT_EQ(located(load.diagnostics[1]),
              "loop.exp:1:1: error: entry file 'loop.exp' is a symbolic link that cannot be "
              "followed: a symbolic link loop (too many levels of symbolic links)");
    EXPECT_EQ(load.diagnostics[1].file->path(), loop);
    EXPECT_EQ(format_diagnostics(load.diagnostics).find("hunter2"), std::string::npos);
    EXPECT_EQ(load.lexicon.size(), 2u);
    EXPECT_NE(load.lexicon.find("grin"), nullptr);
    EXPECT_EQ(load.files_read, 4u);
}

TEST(LexiconDirectory, APictureMustStayInsideTheDictionary) {
    const test::ScratchFolder scratch;
    scratch.folder("elsewhere");
    scratch.link("dict/pictures-out", "../elsewhere");
    scratch.write("dict/climb.exp", entry_text("climb", "PICTURE ../../x.png\n"));
    scratch.write("dict/absolute.exp", entry_text("absolute", "PICTURE /tmp/x.png\n"));
    scratch.write("dict/linked.exp", entry_text("linked", "PICTURE pictures-out/linked.png\n"));
    scratch.write("dict/fine.exp", entry_text("fine", "PICTURE pictures/fine.png\n"));
    scratch.write("dict/back.exp", entry_text("back", "PICTURE pictures/../back.png\n"));
    const LexiconLoad load = load_lexicon_directory(scratch / "dict");
    std::vector<std::string> all;
    for (const Diagnostic& d : load.diagnostics)
        all.push_back(located(d));
    EXPECT_EQ(all, (std::vector<std::string>{
                       "absolute.exp:3:9: error: PICTURE '/tmp/x.png' is an absolute path",
                       "climb.exp:3:9: error: PICTURE '../../x.png' leads out of the dictionary "
                       "folder",
                       "linked.exp:3:9: error: PICTURE 'pictures-out/linked.png' leads out of the "
                       "dictionary folder through a symbolic link (to '" +
                           fs::canonical(scratch / "elsewhere").string() + "/linked.png')",
                   }));
    EXPECT_EQ(load.refused_pictures.size(), 3u);
    std::vector<std::string> names;
    for (const LexiconEntry& e : load.lexicon.entries())
        names.push_back(e.name);
    EXPECT_EQ(names, (std::vector<std::string>{"back", "fine"}));
}

TEST(LexiconDirectory, AFolderBehindALinkLoopIsAnErrorNotACrash) {
    const test::ScratchFolder scratch;
    const std::string loop = scratch.link("loop", "loop");
    const LexiconLoad load = load_lexicon_directory(loop);
    ASSERT_EQ(load.diagnostics.size(), 1u);
    EXPECT_EQ(load.diagnostics[0].message,
              "cannot read the lexicon folder '" + loop +
                  "': a symbolic link loop (too many levels of symbolic links)");
    const LexiconLoad long_name = load_lexicon_directory(scratch / std::string(256, 'x'));
    ASSERT_EQ(long_name.diagnostics.size(), 1u);
    EXPECT_NE(long_name.diagnostics[0].message.find("longer than the file system allows"),
              std::string::npos);
}

TEST(LexiconDirectory, DefaultFolder) {
    const char* saved = std::getenv("MIEN_LEXICON");
    const std::string saved_value = saved ? saved : "";
    ::setenv("MIEN_LEXICON", "/some/where", 1);
    EXPECT_EQ(default_lexicon_directory(), "/some/where");
    ::unsetenv("MIEN_LEXICON");
    // The test program lives in the build tree, beside no dictionary: the source tree's is used.
    EXPECT_EQ(fs::canonical(default_lexicon_directory()), fs::canonical(repository_lexicon()));
    if (saved)
        ::setenv("MIEN_LEXICON", saved_value.c_str(), 1);
}

class RepositoryLexicon : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        load_ = new LexiconLoad(load_lexicon_directory(repository_lexicon()));
    }
    static void TearDownTestSuite() {
        delete load_;
        load_ = nullptr;
    }
    static const Lexicon& lexicon() { return load_->lexicon; }
    static LexiconLoad* load_;
};
LexiconLoad* RepositoryLexicon::load_ = nullptr;

TEST_F(RepositoryLexicon, ChecksCleanWithAtLeastSixtyEntries) {
    EXPECT_TRUE(load_->diagnostics.empty()) << format_diagnostics(load_->diagnostics);
    EXPECT_EQ(load_->files_read, lexicon().size());
    EXPECT_GE(lexicon().size(), 60u);
}

// The prototypes of ../shared/data/FACS.md, term for term: AU, side and intensity.
void expect_code(const Lexicon& lexicon, const std::string& name, const std::string& code) {
    SCOPED_TRACE(name + " = " + code);
    const LexiconEntry* e = lexicon.find(name);
    ASSERT_NE(e, nullptr);
    const FacsCode expected = parse_facs_code(code);
    ASSERT_TRUE(expected.ok());
    ASSERT_EQ(e->aus.size(), expected.activations.size());
    for (std::size_t i = 0; i < e->aus.size(); ++i) {
        EXPECT_EQ(e->aus[i].au, expected.activations[i].au);
        EXPECT_EQ(e->aus[i].side, expected.activations[i].side);
        EXPECT_DOUBLE_EQ(e->aus[i].intensity, expected.activations[i].intensity);
    }
    EXPECT_EQ(format_facs_code(e->aus), code);
}

// The seven basic emotions as mien shows them: the EMFACS prototypes of ../shared/data/FACS.md
// adjusted until each read as its emotion on mien's head at 512 px, front and three-quarter
// (issue 12; every entry's comment says what changed and why). Fear and surprise were each
// other's second choice in a blind test: fear's brows now go straight (2 at 70, 4 at 50) over
// tensed lower lids (7) and a stretched slot; surprise's round brows over a dropped oval (27).
TEST_F(RepositoryLexicon, SevenBasicEmotionsAreMiensReadingsOfThePrototypes) {
    expect_code(lexicon(), "happy", "6+12+25B");
    expect_code(lexicon(), "sad", "1+4@80+15+17@40+64@25");
    expect_code(lexicon(), "surprise", "1+2+5@60+26+27@25");
    expect_code(lexicon(), "fear", "1+2@70+4@50+5+7@40+20+25+26@25");
    expect_code(lexicon(), "anger", "4+5@60+7+17@60+23");
    expect_code(lexicon(), "disgust", "4B+9+10@70+15B+17@60");
    expect_code(lexicon(), "contempt", "R12@50+R14+53@25");
}

// Each keeps its prototype's action units from the table in ../shared/data/FACS.md, on the same
// side, except the one that made it read as another emotion on mien's head: disgust's 16 (an
// open mouth: surprise).
TEST_F(RepositoryLexicon, BasicEmotionsKeepTheirPrototypesActionUnits) {
    std::ifstream in(std::string(MIEN_SHARED_DIR) + "/data/FACS.md");
    if (!in)
        GTEST_SKIP() << "../shared/data/FACS.md is absent";
    std::string line;
    bool in_table = false;
    int rows = 0;
    while (std::getline(in, line)) {
        if (line.rfind("| emotion | AUs |", 0) == 0) {
            in_table = true;
            continue;
        }
        if (!in_table || line.rfind("|---", 0) == 0)
            continue;
        if (line.empty() || line[0] != '|')
            break;
        std::istringstream cells(line);
        std::string skip, emotion, code;
        std::getline(cells, skip, '|');
        std::getline(cells, emotion, '|');
        std::getline(cells, code, '|');
        auto trim = [](std::string s) {
            s.erase(0, s.find_first_not_of(' '));
            s.erase(s.find_last_not_of(' ') + 1);
            return s;
        };
        const std::string name = trim(emotion);  // "happiness" is an alias of happy
        SCOPED_TRACE(name);
        const LexiconEntry* e = lexicon().find(name);
        ASSERT_NE(e, nullptr);
        const FacsCode prototype = parse_facs_code(trim(code));
        ASSERT_TRUE(prototype.ok());
        for (const AuActivation& a : prototype.activations) {
            if (e->name == "disgust" && a.au == 16)
                continue;
            const bool kept = std::any_of(e->aus.begin(), e->aus.end(), [&](const AuActivation& b) {
                return b.au == a.au && b.side == a.side && b.intensity > 0.0;
            });
            EXPECT_TRUE(kept) << "AU" << a.au;
        }
        ++rows;
    }
    EXPECT_EQ(rows, 7);
}

TEST_F(RepositoryLexicon, SeedNamesResolve) {
    EXPECT_EQ(lexicon().find("Scared")->name, "fear");  // the seed's .exp example
    EXPECT_EQ(lexicon().find("Smile")->name, "smile");  // the seed's .anim examples
    EXPECT_EQ(lexicon().find("Happy")->name, "happy");
    EXPECT_EQ(lexicon().find("HeadTurnRight")->name, "head_turn_right");
    EXPECT_EQ(lexicon().find("angry")->name, "anger");
    EXPECT_EQ(lexicon().find("sadness")->name, "sad");
    EXPECT_EQ(lexicon().find(":-)")->name, "smile");
    EXPECT_EQ(lexicon().find(":-(")->name, "sad");
    EXPECT_EQ(lexicon().find(":-O")->name, "surprise");
    EXPECT_EQ(lexicon().find(";-)")->name, "wink");
    EXPECT_EQ(lexicon().find(":-|")->name, "neutral");
    EXPECT_EQ(lexicon().find(">:(")->name, "anger");
    EXPECT_EQ(lexicon().find(":-/")->name, "skepticism");
}

TEST_F(RepositoryLexicon, HasTheRequiredFamilies) {
    for (const char* name : {"slight_smile",
                             "broad_smile",
                             "duchenne_smile",
                             "polite_smile",
                             "smirk",
                             "grin",
                             "eyebrow_flash",
                             "question_brows",
                             "concentration",
                             "doubt",
                             "interest",
                             "thinking",
                             "confusion",
                             "boredom",
                             "relief",
                             "embarrassment",
                             "pride",
                             "agreement",
                             "disagreement",
                             "skepticism",
                             "blink",
                             "wink",
                             "eyes_closed",
                             "squint",
                             "look_left",
                             "look_right",
                             "look_up",
                             "look_down",
                             "nod",
                             "shake",
                             "tilt_left",
                             "tilt_right",
                             "head_turn_left",
                             "head_turn_right",
                             "head_up",
                             "head_down",
                             "happily_surprised",
                             "sadly_angry"}) {
        EXPECT_NE(lexicon().find(name), nullptr) << name;
    }
    // Variants differ where FACS says they differ.
    expect_code(lexicon(), "duchenne_smile", "6C+12C");
    expect_code(lexicon(), "polite_smile", "12C");  // no AU6
    expect_code(lexicon(), "grin", "6C+12D+25C+26B");
    expect_code(lexicon(), "blink", "45");
    expect_code(lexicon(), "wink", "R46");
    expect_code(lexicon(), "eyes_closed", "43");
    expect_code(lexicon(), "squint", "44C");
    expect_code(lexicon(), "look_left", "61C");
    expect_code(lexicon(), "look_right", "62C");
    expect_code(lexicon(), "look_up", "63C");
    expect_code(lexicon(), "look_down", "64C");
    expect_code(lexicon(), "head_turn_left", "51C");
    expect_code(lexicon(), "head_turn_right", "52C");
    expect_code(lexicon(), "tilt_left", "55B");
    expect_code(lexicon(), "tilt_right", "56B");
    const LexiconEntry* smirk = lexicon().find("smirk");
    for (const AuActivation& a : smirk->aus)
        EXPECT_NE(a.side, Side::both);
}

TEST_F(RepositoryLexicon, EveryEntryIsComplete) {
    for (const LexiconEntry& e : lexicon().entries()) {
        SCOPED_TRACE(e.name);
        EXPECT_FALSE(e.meaning.empty());
        EXPECT_FALSE(e.tags.empty());
        EXPECT_EQ(fs::path(e.file->path()).filename().string(), e.name + ".exp");
        for (char c : e.name)
            EXPECT_TRUE((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
        // Onset early, offset late, as the seed's timing has it.
        EXPECT_LE(e.onset_percent, 40);
        EXPECT_GE(e.offset_percent, 45);
        EXPECT_GE(e.duration.count(), 150);
        EXPECT_LE(e.duration.count(), 4000);
    }
}

TEST_F(RepositoryLexicon, TimingFitsTheAction) {
    EXPECT_GE(lexicon().find("blink")->duration.count(), 150);
    EXPECT_LE(lexicon().find("blink")->duration.count(), 250);
    EXPECT_GE(lexicon().find("nod")->duration.count(), 400);
    EXPECT_LE(lexicon().find("nod")->duration.count(), 800);
    for (const char* smile : {"smile", "slight_smile", "broad_smile", "duchenne_smile", "grin"}) {
        EXPECT_GE(lexicon().find(smile)->duration.count(), 1500) << smile;
        EXPECT_LE(lexicon().find(smile)->duration.count(), 2500) << smile;
    }
    EXPECT_LT(lexicon().find("eyebrow_flash")->duration,
              lexicon().find("question_brows")->duration);
}

TEST_F(RepositoryLexicon, EveryFileSavesBackByteIdentical) {
    for (const LexiconEntry& e : lexicon().entries()) {
        EXPECT_EQ(entry_text(e), e.file->text()) << e.name;
    }
}

}  // namespace
}  // namespace mien
