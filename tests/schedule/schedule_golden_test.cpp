// Golden schedules: the text summary of every test script's performance (and of every script in
// the repository's scripts/ folder), compared byte for byte with NAME.schedule beside it.
// Regenerate with MIEN_UPDATE_GOLDEN=1 and review the diff like code.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "schedule/performance_summary.h"
#include "schedule/script_performance.h"
#include "script/check_script.h"
#include "script/parse_script.h"
#include "support/golden_file.h"
#include "support/mien_process.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

const Lexicon& dictionary() {
    static const LexiconLoad load =
        load_lexicon_directory(std::string(MIEN_SOURCE_DIR) + "/lexicon");
    return load.lexicon;
}

struct Scheduled {
    std::string summary;
    Performance performance;
};

Scheduled schedule_file(const fs::path& path) {
    std::string error;
    const SourceFilePtr file = read_source_file(path.string(), input_limits::kScript, error);
    EXPECT_TRUE(file) << error;
    if (!file)
        return {};
    const ScriptParse parse = parse_script(file);
    CheckOptions check;
    check.directives.check_files = false;
    const CheckedScript checked = check_script(parse.script, dictionary(), check);
    const std::vector<Diagnostic> diagnostics = script_diagnostics(parse, checked);
    EXPECT_FALSE(has_errors(diagnostics)) << format_diagnostics(diagnostics);
    PerformanceBuild built = perform_script(checked);
    EXPECT_TRUE(built.ok()) << format_diagnostics(built.diagnostics);
    Performance performance = built.ok() ? std::move(*built.performance) : Performance{};
    SummaryOptions options;
    options.words = true;
    options.idle_instances = true;
    return {summarise_performance(performance, options), std::move(performance)};
}

std::vector<fs::path> scripts_in(const fs::path& folder) {
    std::vector<fs::path> scripts;
    if (!fs::is_directory(folder))
        return scripts;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.path().extension() == ".mien")
            scripts.push_back(entry.path());
    }
    std::sort(scripts.begin(), scripts.end());
    return scripts;
}

void check_golden(const fs::path& script, const fs::path& golden) {
    const std::string actual = schedule_file(script).summary;
    EXPECT_EQ(test::compare_golden(golden, actual), "") << script;
}

TEST(ScheduleGolden, TestScripts) {
    const auto scripts = scripts_in(fs::path(MIEN_TEST_DIR) / "scripts");
    ASSERT_GE(scripts.size(), 5u);
    for (const fs::path& script : scripts) {
        SCOPED_TRACE(script.string());
        fs::path golden = script;
        golden.replace_extension(".schedule");
        check_golden(script, golden);
    }
}

TEST(ScheduleGolden, RepositoryScripts) {
    const auto scripts = scripts_in(fs::path(MIEN_SOURCE_DIR) / "scripts");
    if (scripts.empty())
        GTEST_SKIP() << "no .mien scripts in scripts/ yet";
    for (const fs::path& script : scripts) {
        SCOPED_TRACE(script.string());
        check_golden(script,
                     fs::path(MIEN_TEST_DIR) / "golden" / (script.stem().string() + ".schedule"));
    }
}

// The same script gives the same schedule when run again in this process and in two fresh
// processes (`mien tracks` prints the same summary), byte for byte.
TEST(ScheduleGolden, RepeatedRunsGiveTheSameSchedule) {
    const fs::path script = fs::path(MIEN_TEST_DIR) / "scripts" / "greeting.mien";
    const std::string here = schedule_file(script).summary;
    EXPECT_EQ(schedule_file(script).summary, here);
    const ScratchFolder folder("schedule-runs");
    for (const std::string name : {"first.txt", "second.txt"}) {
        MienLaunch launch({"tracks", script.string(), "--no-speech", "--words", "--blinks"},
                          folder / name, folder / "errors.txt");
        ASSERT_EQ(run_mien_process(launch), 0) << file_text(folder / "errors.txt");
        EXPECT_EQ(file_text(folder / name), here) << name;
    }
}

TEST(ScheduleGolden, TwiceTheRateHalvesTheWordAnchors) {
    const Scheduled slow =
        schedule_file(fs::path(MIEN_TEST_DIR) / "scripts" / "slow_and_fast.mien");
    const Scheduled fast =
        schedule_file(fs::path(MIEN_TEST_DIR) / "scripts" / "slow_and_fast_240.mien");
    const Timeline& a = slow.performance.timeline();
    const Timeline& b = fast.performance.timeline();
    ASSERT_EQ(a.words.size(), b.words.size());
    for (std::size_t i = 0; i < a.words.size(); ++i) {
        EXPECT_NEAR(a.words[i].start.count(), 2 * b.words[i].start.count(), 1e-9);
    }
    const auto ia = slow.performance.instances();
    const auto ib = fast.performance.instances();
    ASSERT_EQ(ia.size(), 2u);
    ASSERT_EQ(ib.size(), 2u);
    const ScheduleOptions options;
    // The point emblem (smile) starts its anticipation before its word at both rates...
    EXPECT_NEAR(ia[0].envelope.start.count() + options.anticipation.count(),
                2 * (ib[0].envelope.start.count() + options.anticipation.count()), 1e-9);
    // ...and the span (surprise) holds its apex from its first to the end of its last word.
    EXPECT_NEAR(ia[1].envelope.apex_start.count() + options.anticipation.count(),
                2 * (ib[1].envelope.apex_start.count() + options.anticipation.count()), 1e-9);
    EXPECT_NEAR(ia[1].envelope.apex_end.count(), 2 * ib[1].envelope.apex_end.count(), 1e-9);
    // Dictionary lengths do not scale.
    EXPECT_NEAR((ia[0].envelope.end - ia[0].envelope.start).count(),
                (ib[0].envelope.end - ib[0].envelope.start).count(), 1e-9);
}

}  // namespace
}  // namespace mien
