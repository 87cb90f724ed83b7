// Golden tests of the script language.
//
// cases/NAME.mien: each test case. Its comment lines state every diagnostic it must give, by
// exact location and message, clox style:
//   # expect-error: LINE:COL MESSAGE
//   # expect-warning: LINE:COL MESSAGE
// A case without expectations must check clean. Beside it, NAME.ast holds the expected AST dump
// and checked form, NAME.diag the expected diagnostics as `mien check` prints them. Cases are
// checked against the fixed test dictionary (test_lexicon.h).
//
// scripts/NAME.ast and scripts/NAME.diag are the same for each example in the repository's
// scripts/, checked against the real dictionary in lexicon/; their .diag must be empty.
//
// MIEN_UPDATE_GOLDEN=1 rewrites the .ast and .diag files (never the expectations).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "script/ast_dump.h"
#include "script/check_script.h"
#include "support/file_text.h"
#include "support/golden_file.h"
#include "test_lexicon.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const fs::path& folder, const std::string& extension) {
    std::vector<fs::path> files;
    if (!fs::is_directory(folder))
        return files;
    for (const auto& item : fs::directory_iterator(folder)) {
        if (item.path().extension() == extension)
            files.push_back(item.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::string> expectations(std::string text) {
    std::vector<std::string> out;
    // A case may end its lines with a lone CR, as old Mac files do; mien counts those as lines.
    std::replace(text.begin(), text.end(), '\r', '\n');
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        for (const std::string severity : {"error", "warning"}) {
            const std::string prefix = "# expect-" + severity + ": ";
            if (line.rfind(prefix, 0) == 0) {
                const std::string rest = line.substr(prefix.size());
                const std::size_t space = rest.find(' ');
                out.push_back(rest.substr(0, space) + " " + severity + ": " +
                              rest.substr(space + 1));
            }
        }
    }
    return out;
}

std::vector<std::string> located(const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::string> out;
    for (const Diagnostic& d : diagnostics) {
        const LineColumn at = d.start();
        out.push_back(std::to_string(at.line) + ":" + std::to_string(at.column) + " " +
                      severity_name(d.severity) + ": " + d.message);
    }
    return out;
}

struct GoldenRun {
    std::vector<Diagnostic> diagnostics;
    std::string ast;
    std::string diag;
};

GoldenRun run(const fs::path& path, const std::string& shown_path, const Lexicon& lexicon) {
    const ScriptParse parse = parse_script(make_source(shown_path, file_text(path)));
    CheckOptions options;
    options.directives.base_directory = path.parent_path().string();
    const CheckedScript checked = check_script(parse.script, lexicon, options);
    GoldenRun r;
    r.diagnostics = script_diagnostics(parse, checked);
    r.ast = dump_ast(parse.script) + dump_checked(checked);
    r.diag = format_diagnostics(r.diagnostics);
    return r;
}

const fs::path kCases = fs::path(MIEN_TEST_DIR) / "cases";

TEST(GoldenCases, ThereAreAtLeastFortyBadInputs) {
    int bad = 0;
    for (const fs::path& path : files_in(kCases, ".mien")) {
        if (!expectations(file_text(path)).empty())
            ++bad;
    }
    EXPECT_GE(bad, 40);
}

TEST(GoldenCases, EachGivesExactlyItsExpectedDiagnostics) {
    const std::vector<fs::path> cases = files_in(kCases, ".mien");
    ASSERT_FALSE(cases.empty());
    for (const fs::path& path : cases) {
        SCOPED_TRACE(path.filename().string());
        const std::string name = path.stem().string();
        const GoldenRun r = run(path, "cases/" + path.filename().string(), test::test_lexicon());
        EXPECT_EQ(located(r.diagnostics), expectations(file_text(path)));
        // Every error has a hint: that is a promise of the language.
        for (const Diagnostic& d : r.diagnostics)
            EXPECT_FALSE(d.hint.empty()) << d.message;
        EXPECT_EQ(test::compare_golden((kCases / (name + ".ast")).string(), r.ast), "");
        EXPECT_EQ(test::compare_golden((kCases / (name + ".diag")).string(), r.diag), "");
    }
}

TEST(GoldenScripts, EveryExampleScriptChecksCleanAndMatchesItsDump) {
    const fs::path lexicon_dir = fs::path(MIEN_SOURCE_DIR) / "lexicon";
    const LexiconLoad load = load_lexicon_directory(lexicon_dir.string());
    ASSERT_FALSE(has_errors(load.diagnostics)) << format_diagnostics(load.diagnostics);
    const std::vector<fs::path> scripts = files_in(fs::path(MIEN_SOURCE_DIR) / "scripts", ".mien");
    ASSERT_GE(scripts.size(), 5u);
    for (const char* required : {"greeting", "story", "dialogue", "facs_study", "demo"}) {
        EXPECT_TRUE(
            fs::exists(fs::path(MIEN_SOURCE_DIR) / "scripts" / (std::string(required) + ".mien")))
            << required;
    }
    const fs::path golden = fs::path(MIEN_TEST_DIR) / "scripts";
    for (const fs::path& path : scripts) {
        SCOPED_TRACE(path.filename().string());
        const std::string name = path.stem().string();
        const GoldenRun r = run(path, "scripts/" + path.filename().string(), load.lexicon);
        EXPECT_EQ(r.diag, "");
        EXPECT_EQ(test::compare_golden((golden / (name + ".ast")).string(), r.ast), "");
        EXPECT_EQ(test::compare_golden((golden / (name + ".diag")).string(), r.diag), "");
    }
}

}  // namespace
}  // namespace mien
