#include "source/diagnostic.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

TEST(Diagnostic, FormatHasLocationExcerptCaretAndHint) {
    auto file = make_source("greeting.mien", "Hello!\nNice {smiel} day.\n");
    const std::size_t at = std::string_view(file->text()).find("smiel");
    Diagnostic d =
        make_error(file, {at, at + 5}, "unknown expression 'smiel'", "did you mean 'smile'?");
    EXPECT_EQ(format_diagnostic(d),
              "greeting.mien:2:7: error: unknown expression 'smiel'\n"
              " 2 | Nice {smiel} day.\n"
              "   |       ^~~~~\n"
              "  hint: did you mean 'smile'?\n");
}

TEST(Diagnostic, CaretKeepsTabsAndSkipsMultibyteCharacters) {
    auto file = make_source("t", "\t\xC3\xA9 {x}");
    Diagnostic d = make_warning(file, {4, 7}, "w");
    EXPECT_EQ(format_diagnostic(d), "t:1:4: warning: w\n 1 | \t\xC3\xA9 {x}\n   | \t  ^~~\n");
}

TEST(Diagnostic, EmptySpanStillGetsOneCaret) {
    auto file = make_source("t", "abc");
    Diagnostic d = make_error(file, {3, 3}, "expected '}'");
    EXPECT_EQ(format_diagnostic(d), "t:1:4: error: expected '}'\n 1 | abc\n   |    ^\n");
}

// A long line is quoted as a window around the column with "…" where it is cut, so that many
// diagnostics on one long line cost output in proportion to their number, not to the line.
TEST(Diagnostic, ALongLineIsCutToAWindowAroundTheColumn) {
    const std::string line = std::string(500, 'a') + "X" + std::string(499, 'b');
    auto file = make_source("t", line + "\n");
    Diagnostic d = make_error(file, {500, 501}, "here");
    EXPECT_EQ(format_diagnostic(d),
              "t:1:501: error: here\n"
              " 1 | \u2026" +
                  std::string(50, 'a') + "X" + std::string(69, 'b') +
                  "\u2026\n"
                  "   | " +
                  std::string(51, ' ') + "^\n");
}

TEST(Diagnostic, ALongLineNearItsStartIsCutAtTheEndOnly) {
    const std::string line = "{x}" + std::string(300, 'c');
    auto file = make_source("t", line);
    Diagnostic d = make_error(file, {1, 2}, "here");
    EXPECT_EQ(format_diagnostic(d),
              "t:1:2: error: here\n 1 | {x}" + std::string(117, 'c') + "\u2026\n   |  ^\n");
}

// Past kMaxDiagnosticsPerFile diagnostics of one file, a note says how many more there are;
// other files and diagnostics without a file are not affected.
TEST(Diagnostic, DiagnosticsAreCappedPerFileWithANote) {
    auto a = make_source("a", "text");
    auto b = make_source("b", "text");
    std::vector<Diagnostic> all;
    for (int i = 0; i < 5; ++i)
        all.push_back(make_error(a, {0, 1}, "in a"));
    all.push_back(make_error(b, {0, 1}, "in b"));
    all.push_back(make_error(nullptr, {}, "nowhere"));
    const std::vector<Diagnostic> capped = cap_diagnostics_per_file(all, 2);
    ASSERT_EQ(capped.size(), 5u);
    EXPECT_EQ(capped[0].message, "in a");
    EXPECT_EQ(capped[1].message, "in a");
    EXPECT_EQ(capped[2].message, "in b");
    EXPECT_EQ(capped[3].message, "nowhere");
    EXPECT_EQ(capped[4].severity, Severity::note);
    EXPECT_EQ(capped[4].message, "3 more diagnostics in this file not shown");
    EXPECT_EQ(capped[4].file, a);
}

TEST(Diagnostic, FormattedAndJsonOutputAreCapped) {
    auto file = make_source("a", "text");
    std::vector<Diagnostic> all(kMaxDiagnosticsPerFile + 7, make_error(file, {0, 1}, "again"));
    const std::string text = format_diagnostics(all);
    EXPECT_NE(text.find("a:1:5: note: 7 more diagnostics in this file not shown"),
              std::string::npos);
    const std::string json = diagnostics_to_json(all);
    EXPECT_NE(json.find("7 more diagnostics in this file not shown"), std::string::npos);
}

TEST(Diagnostic, RelatedLocationsPrintAsNotes) {
    auto file = make_source("s", "{smile} hi\nthere\n");
    Diagnostic d = make_error(file, {16, 16}, "span 'smile' is never closed");
    d.related.push_back({file, {0, 7}, "opened here"});
    EXPECT_EQ(format_diagnostic(d),
              "s:2:6: error: span 'smile' is never closed\n"
              " 2 | there\n"
              "   |      ^\n"
              "s:1:1: note: opened here\n"
              " 1 | {smile} hi\n"
              "   | ^~~~~~~\n");
}

TEST(Diagnostic, WithoutFileUsesProgramName) {
    Diagnostic d = make_error(nullptr, {}, "no input files");
    EXPECT_EQ(format_diagnostic(d), "mien: error: no input files\n");
}

TEST(Diagnostic, ColourOnlyWhenAsked) {
    auto file = make_source("t", "x");
    Diagnostic d = make_error(file, {0, 1}, "m");
    EXPECT_EQ(format_diagnostic(d).find('\033'), std::string::npos);
    EXPECT_NE(format_diagnostic(d, {true, true}).find("\033[1;31m"), std::string::npos);
}

TEST(Diagnostic, JsonEscapesAndLocates) {
    auto file = make_source("a\"b", "line one\n  \"x\"\n");
    std::vector<Diagnostic> list{make_error(file, {11, 14}, "bad \"x\"\n", "tab\there")};
    EXPECT_EQ(diagnostics_to_json(list),
              "[\n  {\"file\":\"a\\\"b\",\"line\":2,\"column\":3,\"end_line\":2,\"end_column\":6,"
              "\"severity\":\"error\",\"message\":\"bad \\\"x\\\"\\n\",\"hint\":\"tab\\there\","
              "\"related\":[]}\n]\n");
    EXPECT_EQ(diagnostics_to_json({}), "[]\n");
}

TEST(Diagnostic, CountsAndSorting) {
    auto file = make_source("t", "0123456789");
    std::vector<Diagnostic> list{make_warning(file, {5, 6}, "b"), make_error(file, {1, 2}, "a")};
    EXPECT_TRUE(has_errors(list));
    EXPECT_EQ(count_severity(list, Severity::warning), 1);
    sort_diagnostics(list);
    EXPECT_EQ(list[0].message, "a");
}

}  // namespace
}  // namespace mien
