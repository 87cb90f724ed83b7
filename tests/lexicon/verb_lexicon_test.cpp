// `mien lexicon` run in-process on the repository's dictionary and on the bad fixtures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cli/verb.h"
#include "lexicon/lexicon.h"
#include "support/golden_file.h"
#include "support/scratch_folder.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

const std::string kLexicon = std::string(MIEN_SOURCE_DIR) + "/lexicon";
const std::string kBad = std::string(MIEN_TEST_DIR) + "/bad_entries";
const std::string kDuplicates = std::string(MIEN_TEST_DIR) + "/duplicates";

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        lines.push_back(line);
    return lines;
}

// The first column of a table (after its header row).
std::set<std::string> names_in_table(const std::string& table) {
    std::set<std::string> names;
    const std::vector<std::string> lines = lines_of(table);
    for (std::size_t i = 1; i < lines.size(); ++i)
        names.insert(lines[i].substr(0, lines[i].find(' ')));
    return names;
}

TEST(VerbLexicon, ListIsATableOfEveryEntry) {
    const VerbRun r = run({"lexicon", "list", "--lexicon", kLexicon, "--width", "0"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_EQ(r.err, "");
    const LexiconLoad load = load_lexicon_directory(kLexicon);
    const std::vector<std::string> lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), load.lexicon.size() + 1);
    EXPECT_EQ(lines[0].substr(0, 4), "name");
    const std::size_t facs_column = lines[0].find("FACS");
    const std::size_t meaning_column = lines[0].find("meaning");
    bool found_fear = false;
    for (const std::string& line : lines) {
        if (line.rfind("fear ", 0) != 0)
            continue;
        found_fear = true;
        EXPECT_NE(line.find("D: 😨"), std::string::npos);
        // Aligned: the FACS code starts under its heading (the emoji's bytes shift the meaning).
        EXPECT_EQ(line.find("1+2@70+4@50+5+7@40+20+25+26@25"),
                  facs_column + 2);  // "😨": 4 bytes, 2 columns
        EXPECT_NE(line.find("threat: danger is near, 'watch out'"), std::string::npos);
    }
    EXPECT_TRUE(found_fear);
    const std::string ascii_row = lines[1];  // "agreement": no symbols, all ASCII
    EXPECT_EQ(ascii_row.find("54B+12A"), facs_column);
    EXPECT_EQ(ascii_row.find("'yes, I agree'"), meaning_column);
}

TEST(VerbLexicon, ListCutsTheMeaningToTheWidth) {
    const VerbRun r = run({"lexicon", "list", "--lexicon", kLexicon, "--width", "90"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    bool cut = false;
    for (const std::string& line : lines_of(r.out)) {
        EXPECT_LE(count_code_points(line), 90) << line;
        cut = cut || line.ends_with("...");
    }
    EXPECT_TRUE(cut);
    EXPECT_EQ(run({"lexicon", "list", "--width", "wide"}).code, kExitUsage);
}

TEST(VerbLexicon, MarkdownIsTheDictionaryPage) {
    const VerbRun r = run({"lexicon", "list", "--markdown", "--lexicon", kLexicon});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find(" | `fear`<br>scared, afraid, fearful | `D:` `😨` | threat: danger is "
                         "near, 'watch out'"),
              std::string::npos);
    EXPECT_NE(
        r.out.find(
            "**1+2@70+4@50+5+7@40+20+25+26@25**<br>1 inner brow raiser<br>2 outer brow raiser<br>"),
        std::string::npos);
    EXPECT_NE(r.out.find("`:-\\|`"), std::string::npos);  // '|' escaped inside the table
    // A picture that exists is shown; one still to be rendered says so.
    const bool rendered = fs::exists(fs::path(MIEN_SOURCE_DIR) / "docs/images/lexicon/smile.png");
    EXPECT_NE(
        r.out.find(rendered
                       ? "| <img src=\"images/lexicon/smile.png\" width=\"160\" alt=\"smile\"><img "
                         "src=\"images/lexicon/smile-3q.png\" width=\"160\" alt=\"smile from "
                         "three-quarters\"> |"
                       : "| `images/lexicon/smile.png` (not rendered yet) |"),
        std::string::npos);

    const fs::path page = fs::path(MIEN_SOURCE_DIR) / "docs" / "lexicon.md";
    EXPECT_EQ(test::compare_golden(page, r.out), "") << "docs/lexicon.md is out of date";
}

// Every entry of the repository's dictionary has its picture committed, so the gallery page
// never says "not rendered yet".
TEST(VerbLexicon, EveryEntryHasItsPicture) {
    const LexiconLoad load = load_lexicon_directory(kLexicon);
    for (const LexiconEntry& e : load.lexicon.entries()) {
        const fs::path picture =
            fs::path(MIEN_SOURCE_DIR) / "docs" / "images" / "lexicon" / (e.name + ".png");
        EXPECT_TRUE(fs::exists(picture)) << picture << ": run 'mien lexicon render'";
    }
}

TEST(VerbLexicon, ShowNamesThePicture) {
    const VerbRun r = run({"lexicon", "show", "smile", "--lexicon", kLexicon});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    const std::size_t at = r.out.find("picture   ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_NE(line.find("docs/images/lexicon/smile.png"), std::string::npos) << line;
}

TEST(VerbLexicon, RenderWritesOnePicturePerEntry) {
    const fs::path out = fs::path(testing::TempDir()) / "mien_lexicon_render";
    fs::remove_all(out);
    const VerbRun r = run({"lexicon", "render", "smile", "fear", "--out", out.string(), "--size",
                           "64x64", "--lexicon", kLexicon});
    if (r.code == kExitUnavailable)
        GTEST_SKIP() << "no rendering here: " << r.err;
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_TRUE(fs::exists(out / "smile.png"));
    EXPECT_TRUE(fs::exists(out / "fear.png"));
    EXPECT_NE(r.err.find("[1/2] smile -> "), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("wrote 4 pictures (64x64, front and 3q-left, "), std::string::npos)
        << r.out;
    fs::remove_all(out);
}

TEST(VerbLexicon, CheckRefusesALinkToASecretWithoutQuotingIt) {
    const test::ScratchFolder scratch;
    scratch.write("secret.txt", "root:x:0:0:hunter2\nAU99 1\n");
    scratch.write("dict/smile.exp", "FEM Expression File\nNAME smile\nMEANING m\nAU12 50\n");
    const std::string link = scratch.link("dict/leak.exp", "../secret.txt");
    const VerbRun r = run({"lexicon", "check", scratch / "dict"});
    EXPECT_EQ(r.code, kExitInputErrors) << r.err;
    EXPECT_NE(r.err.find(link + ":1:1: error: entry file 'leak.exp' is a symbolic link out of the "
                                "dictionary folder"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("hunter2"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "2 entries, 1 error, 0 warnings\n");
}

TEST(VerbLexicon, RenderRefusesAPictureOutsideTheDictionary) {
    const test::ScratchFolder scratch;
    const std::string victim = scratch.write("victim.png", "precious");
    const std::string entry = scratch.write(
        "a/dict/smile.exp", "FEM Expression File\nNAME smile\nPICTURE ../../victim.png\nAU12 50\n");
    const VerbRun check = run({"lexicon", "check", scratch / "a/dict"});
    EXPECT_EQ(check.code, kExitInputErrors);
    EXPECT_NE(check.err.find(entry + ":3:9: error: PICTURE '../../victim.png' leads out of the "
                                     "dictionary folder"),
              std::string::npos)
        << check.err;
    for (const std::vector<std::string>& extra :
         {std::vector<std::string>{}, std::vector<std::string>{"smile"}}) {
        std::vector<std::string> args = {"lexicon", "render",    "--size",
                                         "32x32",   "--lexicon", scratch / "a/dict"};
        args.insert(args.begin() + 2, extra.begin(), extra.end());
        const VerbRun r = run(args);
        if (r.code == kExitUnavailable)
            GTEST_SKIP() << "no rendering here: " << r.err;
        EXPECT_EQ(r.code, kExitInputErrors) << r.err;
        EXPECT_NE(r.err.find(entry + ":3:9: error: PICTURE"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("mien lexicon render: refused"), std::string::npos) << r.err;
    }
    EXPECT_EQ(file_text(victim), "precious");
}

TEST(VerbLexicon, RenderShowsAnotherFaceWhereAsked) {
    const std::string ict = MIEN_SHARED_DIR "/faces/ict-facekit/generic_neutral_mesh.obj";
    // Another head's pictures never replace the dictionary's own: --out is required.
    const VerbRun unplaced =
        run({"lexicon", "render", "smile", "--face", ict, "--lexicon", kLexicon});
    if (unplaced.code == kExitUnavailable)
        GTEST_SKIP() << "no rendering here: " << unplaced.err;
    EXPECT_EQ(unplaced.code, kExitUsage);
    EXPECT_NE(unplaced.err.find("--out DIR"), std::string::npos) << unplaced.err;
    if (!fs::exists(ict))
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent";
    const fs::path out = fs::path(testing::TempDir()) / "mien_lexicon_render_ict";
    fs::remove_all(out);
    const VerbRun r = run({"lexicon", "render", "smile", "--face", ict, "--out", out.string(),
                           "--size", "64x64", "--lexicon", kLexicon});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_NE(r.out.find("landmarks: fitted"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(out / "smile.png"));
    fs::remove_all(out);
}

TEST(VerbLexicon, RenderRejectsBadArguments) {
    EXPECT_EQ(run({"lexicon", "render", "--size", "big", "--lexicon", kLexicon}).code, kExitUsage);
    const VerbRun unknown =
        run({"lexicon", "render", "smiel", "--out", testing::TempDir(), "--lexicon", kLexicon});
    if (unknown.code == kExitUnavailable)
        GTEST_SKIP() << "no rendering here: " << unknown.err;
    EXPECT_EQ(unknown.code, kExitInputErrors);
    EXPECT_NE(unknown.err.find("did you mean 'smile'?"), std::string::npos) << unknown.err;
    const VerbRun view = run({"lexicon", "render", "--view", "frnt", "--lexicon", kLexicon});
    EXPECT_EQ(view.code, kExitUsage);
    EXPECT_NE(view.err.find("did you mean 'front'?"), std::string::npos) << view.err;
}

TEST(VerbLexicon, ShowPrintsEverything) {
    const VerbRun r = run({"lexicon", "show", "Scared", "--lexicon", kLexicon});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    for (const char* part :
         {"name      fear\n", "aliases   scared, afraid, fearful\n",
          "FACS      1+2@70+4@50+5+7@40+20+25+26@25\n", "duration  2000 ms\n",
          "onset     apex reached at 15% (300 ms)\n", "offset    apex left at 75% (1500 ms)\n",
          "  AU20   lip stretcher           both   100%   E\n"}) {
        EXPECT_NE(r.out.find(part), std::string::npos) << part << "\nin\n" << r.out;
    }
    EXPECT_NE(r.out.find("file      " + kLexicon + "/fear.exp\n"), std::string::npos);

    const VerbRun wink = run({"lexicon", "show", ";-)", "--lexicon", kLexicon});
    EXPECT_NE(wink.out.find("  AU46R  wink                    right  100%   E\n"),
              std::string::npos)
        << wink.out;
    const VerbRun turn = run({"lexicon", "show", "HeadTurnRight", "--lexicon", kLexicon});
    EXPECT_NE(turn.out.find("name      head_turn_right\n"), std::string::npos);
}

TEST(VerbLexicon, ShowUnknownSuggests) {
    const VerbRun r = run({"lexicon", "show", "smiel", "--lexicon", kLexicon});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_EQ(r.err,
              "mien lexicon show: no entry 'smiel' in " + kLexicon + "; did you mean 'smile'?\n");
    EXPECT_EQ(run({"lexicon", "show", "--lexicon", kLexicon}).code, kExitUsage);
}

TEST(VerbLexicon, SearchByActionUnitListsEveryUser) {
    const LexiconLoad load = load_lexicon_directory(kLexicon);
    std::set<std::string> using_12;
    for (const LexiconEntry& e : load.lexicon.entries()) {
        for (const AuActivation& a : e.aus) {
            if (a.au == 12)
                using_12.insert(e.name);
        }
    }
    ASSERT_GE(using_12.size(), 10u);
    for (const char* query : {"12", "AU12", "au12"}) {
        const VerbRun r = run({"lexicon", "search", query, "--lexicon", kLexicon});
        ASSERT_EQ(r.code, kExitOk) << r.err;
        EXPECT_EQ(names_in_table(r.out), using_12) << query;
    }
}

TEST(VerbLexicon, SearchByNameSymbolMeaningAndTag) {
    auto found = [](const std::string& query) {
        return names_in_table(run({"lexicon", "search", query, "--lexicon", kLexicon}).out);
    };
    EXPECT_TRUE(found(":-)").contains("smile"));
    EXPECT_TRUE(found("HeadTurn").contains("head_turn_right"));  // like names: case and '_'
    EXPECT_TRUE(found("scared").contains("fear"));               // an alias
    EXPECT_TRUE(found("just between us").contains("wink"));      // the meaning
    EXPECT_TRUE(found("compound").contains("appalled"));         // a tag
    EXPECT_EQ(run({"lexicon", "search", "zzzz", "--lexicon", kLexicon}).out,
              "no entry matches 'zzzz'\n");
}

TEST(VerbLexicon, CheckTheRepositoryLexicon) {
    const VerbRun r = run({"lexicon", "check", kLexicon});
    EXPECT_EQ(r.code, kExitOk) << r.err;
    EXPECT_EQ(r.err, "");
    const std::size_t count = load_lexicon_directory(kLexicon).files_read;
    EXPECT_EQ(r.out, std::to_string(count) + " entries, 0 errors, 0 warnings\n");
}

TEST(VerbLexicon, CheckTheBadEntries) {
    // The fixtures state their diagnostics; count them independently of the loader.
    int errors = 0, warnings = 0, files = 0;
    for (const auto& item : fs::directory_iterator(kBad)) {
        if (item.path().extension() != ".exp")
            continue;
        ++files;
        std::ifstream in(item.path());
        std::string line;
        while (std::getline(in, line)) {
            if (line.rfind("# expect: ", 0) != 0)
                continue;
            if (line.find(" error: ") != std::string::npos)
                ++errors;
            if (line.find(" warning: ") != std::string::npos)
                ++warnings;
        }
    }
    const VerbRun r = run({"lexicon", "check", kBad});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_EQ(r.out, std::to_string(files) + " entries, " + std::to_string(errors) + " errors, " +
                         std::to_string(warnings) + (warnings == 1 ? " warning\n" : " warnings\n"));
    EXPECT_NE(r.err.find(kBad + "/unknown_key.exp:4:1: error: unknown key 'DURATON'\n"
                                " 4 | DURATON 1000 ONSET 5 OFFSET 65 AU1 89\n"
                                "   | ^~~~~~~\n"
                                "  hint: did you mean 'DURATION'?\n"),
              std::string::npos)
        << r.err;
}

TEST(VerbLexicon, CheckDuplicatesPointsAtTheFirst) {
    const VerbRun r = run({"lexicon", "check", "--lexicon", kDuplicates});
    EXPECT_EQ(r.code, kExitInputErrors);
    EXPECT_EQ(r.out, "6 entries, 3 errors, 2 warnings\n");
    EXPECT_NE(r.err.find(kDuplicates + "/horror.exp:3:8: error: symbol 'D:' is already a symbol of "
                                       "entry 'fear'\n"
                                       " 3 | SYMBOL D: D-:\n"
                                       "   |        ^~\n"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(kDuplicates + "/fear.exp:4:8: note: entry 'fear' declares it here\n"),
              std::string::npos);

    const VerbRun json = run({"lexicon", "check", kDuplicates, "--json"});
    EXPECT_EQ(json.code, kExitInputErrors);
    EXPECT_EQ(json.out.front(), '[');
    EXPECT_NE(json.out.find("\"message\":\"symbol 'D:' is already a symbol of entry 'fear'\""),
              std::string::npos)
        << json.out;

    // The other sub-commands still work on what loaded, and say that some entries were left out.
    const VerbRun list = run({"lexicon", "list", "--lexicon", kDuplicates});
    EXPECT_EQ(list.code, kExitOk);
    EXPECT_EQ(names_in_table(list.out), (std::set<std::string>{"fear", "frown", "smile"}));
    EXPECT_EQ(list.err, "mien lexicon: 3 errors in " + kDuplicates +
                            "; entries with errors are left out (run 'mien lexicon check' for "
                            "details)\n");
}

TEST(VerbLexicon, BadCommandLines) {
    const VerbRun unknown = run({"lexicon", "lsit"});
    EXPECT_EQ(unknown.code, kExitUsage);
    EXPECT_EQ(unknown.err.substr(0, unknown.err.find('\n')),
              "mien lexicon: unknown sub-command 'lsit'; did you mean 'list'?");
    EXPECT_EQ(run({"lexicon"}).code, kExitUsage);
    EXPECT_EQ(run({"lexicon", "list", "--lexcon", kLexicon}).code, kExitUsage);
    EXPECT_EQ(run({"lexicon", "list", "extra"}).code, kExitUsage);
    EXPECT_EQ(run({"lexicon", "check", "/nonexistent/lexicon"}).code, kExitIo);
    EXPECT_EQ(run({"lexicon", "list", "--lexicon", "/nonexistent/lexicon"}).code, kExitIo);
    EXPECT_EQ(run({"lexicon", "--help"}).code, kExitOk);
}

}  // namespace
}  // namespace mien::cli
