#include "lexicon/entry_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "lexicon/entry_reader.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

LexiconEntry read_ok(const std::string& text) {
    const EntryRead read = read_entry(make_source("e.exp", text));
    EXPECT_TRUE(read.ok()) << format_diagnostics(read.diagnostics);
    return read.entry;
}

constexpr const char* kSmile =
    "FEM Expression File\n"
    "# A smile of our own, for the writer.\n"
    "NAME smile\n"
    "SYMBOL :-) :)\n"
    "MEANING friendliness\n"
    "DURATION 2000  ONSET 15   OFFSET 80\n"
    "AU6 30    # cheeks\n"
    "AU12 55\n";

TEST(FormatEntry, CanonicalLayout) {
    LexiconEntry e;
    e.name = "smirk";
    e.aliases = {"half_smile"};
    e.symbols = {"😏"};
    e.meaning = "self-satisfaction, a private joke";
    e.region = FaceRegion::lower_face;
    e.tags = {"variant", "smile"};
    e.duration = std::chrono::milliseconds(1500);
    e.onset_percent = 20;
    e.offset_percent = 75;
    e.aus = parse_facs_code("R12C+R14A").activations;
    EXPECT_EQ(format_entry(e),
              "FEM Expression File\n"
              "NAME smirk\n"
              "ALIAS half_smile\n"
              "SYMBOL 😏\n"
              "MEANING self-satisfaction, a private joke\n"
              "REGION lower_face\n"
              "TAGS variant smile\n"
              "DURATION 1500\n"
              "ONSET 20\n"
              "OFFSET 75\n"
              "AU12R 55\n"
              "AU14R 15\n");
    const LexiconEntry back = read_ok(format_entry(e));
    EXPECT_EQ(back.aliases, e.aliases);
    EXPECT_EQ(back.symbols, e.symbols);
    EXPECT_EQ(back.region, e.region);
    EXPECT_EQ(format_facs_code(back.aus), "R12C+R14A");
}

TEST(FormatEntry, FractionalIntensities) {
    LexiconEntry e;
    e.name = "trace";
    e.aus = parse_facs_code("12@12.5").activations;
    EXPECT_NE(format_entry(e).find("\nAU12 12.5\n"), std::string::npos);
}

TEST(UpdateEntry, UnchangedKeepsCommentsAndSpacing) {
    const LexiconEntry e = read_ok(kSmile);
    EXPECT_EQ(entry_text(e), kSmile);
}

TEST(UpdateEntry, EqualValuesWrittenDifferentlyAreKept) {
    const std::string text = "FEM Expression File\nNAME x\nDURATION 01000\nAU12 55.0\n";
    EXPECT_EQ(entry_text(read_ok(text)), text);
}

TEST(UpdateEntry, ChangedValuesArePatchedInPlace) {
    LexiconEntry e = read_ok(kSmile);
    e.onset_percent = 10;
    e.aus[0].intensity = 0.55;
    e.meaning = "friendliness, warmth";
    EXPECT_EQ(entry_text(e),
              "FEM Expression File\n"
              "# A smile of our own, for the writer.\n"
              "NAME smile\n"
              "SYMBOL :-) :)\n"
              "MEANING friendliness, warmth\n"
              "DURATION 2000  ONSET 10   OFFSET 80\n"
              "AU6 55    # cheeks\n"
              "AU12 55\n");
}

TEST(UpdateEntry, NewKeysAreAppendedInCanonicalOrder) {
    LexiconEntry e = read_ok(kSmile);
    e.tags = {"emotion"};
    e.region = FaceRegion::lower_face;
    e.aus.push_back(parse_facs_code("25A").activations[0]);
    e.aliases = {"smiling"};
    EXPECT_EQ(entry_text(e), std::string(kSmile) +
                                 "ALIAS smiling\n"
                                 "REGION lower_face\n"
                                 "TAGS emotion\n"
                                 "AU25 15\n");
}

TEST(UpdateEntry, AppendsInsideBracesAndKeepsWhatFollows) {
    const std::string text =
        "{\n\nFEM Expression File\n\nNAME Startled\n\nDURATION 800 ONSET 10 OFFSET 70 AU1 "
        "60\n\n}\n";
    LexiconEntry e = read_ok(text);
    e.meaning = "a sudden fright";
    EXPECT_EQ(entry_text(e),
              "{\n\nFEM Expression File\n\nNAME Startled\n\nDURATION 800 ONSET 10 OFFSET 70 AU1 "
              "60\nMEANING a sudden fright\n\n}\n");
    const std::string same_line = "{ FEM Expression File NAME x AU1 60 }";
    LexiconEntry f = read_ok(same_line);
    f.aus.push_back(parse_facs_code("2").activations[0]);
    EXPECT_EQ(entry_text(f), "{ FEM Expression File NAME x AU1 60 \nAU2 100\n}");
    EXPECT_TRUE(read_entry(make_source("f.exp", entry_text(f))).ok());
}

TEST(UpdateEntry, KeepsAMissingFinalLineBreakAndCrLf) {
    LexiconEntry e = read_ok("FEM Expression File\nNAME x\nAU1 60");
    e.meaning = "m";
    EXPECT_EQ(entry_text(e), "FEM Expression File\nNAME x\nAU1 60\nMEANING m");

    LexiconEntry crlf = read_ok("FEM Expression File\r\nNAME x\r\nAU1 60\r\n");
    crlf.meaning = "m";
    crlf.aus[0].intensity = 0.3;
    EXPECT_EQ(entry_text(crlf), "FEM Expression File\r\nNAME x\r\nAU1 30\r\nMEANING m\r\n");
}

// A lone "\r" ends a line as SourceFile counts them: the writer found lines by "\n" only, so
// a removed key left its line behind and an added one came after "\n" at the file's end.
TEST(UpdateEntry, KeepsCrOnlyLineEndings) {
    LexiconEntry e = read_ok("FEM Expression File\rNAME x\rMEANING old\rAU1 60\r");
    e.meaning.clear();
    e.aus.push_back(parse_facs_code("2").activations[0]);
    EXPECT_EQ(entry_text(e), "FEM Expression File\rNAME x\rAU1 60\rAU2 100\r");
    EXPECT_TRUE(read_entry(make_source("cr.exp", entry_text(e))).ok());
}

TEST(UpdateEntry, RemovedKeysTakeTheirLineOrTheirSpace) {
    LexiconEntry e = read_ok(kSmile);
    e.aus.erase(e.aus.begin());  // AU6, with its comment: the comment stays
    e.symbols.clear();           // alone on its line: the line goes
    e.offset_percent = 100;      // a timing key always has a value: patched
    EXPECT_EQ(entry_text(e),
              "FEM Expression File\n"
              "# A smile of our own, for the writer.\n"
              "NAME smile\n"
              "MEANING friendliness\n"
              "DURATION 2000  ONSET 15   OFFSET 100\n"
              "# cheeks\n"
              "AU12 55\n");

    LexiconEntry line =
        read_ok("FEM Expression File\nNAME x\nDURATION 1000 ONSET 5 OFFSET 65 AU1 89 AU5 88\n");
    line.aus.erase(line.aus.begin());
    EXPECT_EQ(entry_text(line),
              "FEM Expression File\nNAME x\nDURATION 1000 ONSET 5 OFFSET 65 AU5 88\n");
    line.aus.clear();
    EXPECT_EQ(entry_text(line), "FEM Expression File\nNAME x\nDURATION 1000 ONSET 5 OFFSET 65\n");
}

TEST(UpdateEntry, ListsSpreadOverLinesAreMergedWhenChanged) {
    const std::string text =
        "FEM Expression File\nNAME smile\nSYMBOL :-)\nSYMBOL :)   # short form\nAU12 55\n";
    LexiconEntry e = read_ok(text);
    EXPECT_EQ(e.symbols, (std::vector<std::string>{":-)", ":)"}));
    EXPECT_EQ(entry_text(e), text);
    e.symbols.push_back("🙂");
    EXPECT_EQ(entry_text(e),
              "FEM Expression File\nNAME smile\nSYMBOL :-) :) 🙂\n# short form\nAU12 55\n");
}

TEST(SaveEntry, WritesAndReadsBack) {
    const test::ScratchFolder folder;
    const fs::path path = folder.path() / "wink.exp";
    LexiconEntry e;
    e.name = "wink";
    e.symbols = {";-)"};
    e.duration = std::chrono::milliseconds(500);
    e.aus = parse_facs_code("R46").activations;
    ASSERT_FALSE(save_entry(e, path.string()));
    EXPECT_EQ(file_text(path), format_entry(e));
    const EntryRead back = read_entry_file(path.string());
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(format_facs_code(back.entry.aus), "R46");
    EXPECT_EQ(folder.names().size(), 1u);  // no temporary file left behind

    // Saving the loaded entry after a change patches the file it came from.
    LexiconEntry changed = back.entry;
    changed.meaning = "complicity";
    ASSERT_FALSE(save_entry(changed, path.string()));
    EXPECT_EQ(file_text(path), format_entry(e) + "MEANING complicity\n");
}

TEST(SaveEntry, RefusesAnEntryThatWouldNotReadBack) {
    const test::ScratchFolder folder;
    const fs::path path = folder.path() / "bad.exp";
    put_file(path, "old content");
    LexiconEntry e;
    e.name = "two words";
    const auto failure = save_entry(e, path.string());
    ASSERT_TRUE(failure);
    EXPECT_EQ(failure->message, "entry 'two words' not saved: unknown key 'words'");
    e.name = "fine";
    e.meaning = "first line\nsecond line";
    ASSERT_TRUE(save_entry(e, path.string()));
    e.meaning = "ok";
    e.aliases = {"has space"};
    const auto alias_failure = save_entry(e, path.string());
    ASSERT_TRUE(alias_failure);
    EXPECT_EQ(alias_failure->message,
              "entry 'fine' not saved: its text would not read back as the same entry");
    EXPECT_EQ(file_text(path), "old content");  // untouched
    EXPECT_EQ(folder.names().size(), 1u);
}

}  // namespace
}  // namespace mien
