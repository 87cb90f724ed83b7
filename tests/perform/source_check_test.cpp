// `mien check`'s passes of the pipeline report what performing reports: a recording's word
// mismatches and unmapped phones, a capture's notes and errors.
#include "perform/source_check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "perform/perform.h"
#include "script/parse_script.h"
#include "speech/text_grid.h"
#include "support/shared_data.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

const std::string kShared = MIEN_SHARED_DIR "/data/textgrid/";

// The errors and warnings, formatted with their locations (notes aside: performing adds notes of
// its own, such as the phonemes espeak-ng fitted).
std::string problems(const std::vector<Diagnostic>& diagnostics) {
    std::vector<Diagnostic> kept;
    for (const Diagnostic& d : diagnostics) {
        if (d.severity != Severity::note)
            kept.push_back(d);
    }
    sort_diagnostics(kept);
    return format_diagnostics(kept, {false, true});
}

// What `mien check` reports for a script beside `folder`: its check, then its recording.
std::vector<Diagnostic> check(const fs::path& folder, const std::string& text,
                              PerformCache& inputs) {
    const SourceFilePtr file = make_source((folder / "script.mien").string(), text);
    const ScriptParse parse = parse_script(file);
    const LexiconLoad lexicon = load_lexicon_directory(default_lexicon_directory());
    const CheckedScript checked = check_script(parse.script, lexicon.lexicon, {});
    std::vector<Diagnostic> diagnostics = script_diagnostics(parse, checked);
    if (!has_errors(diagnostics)) {
        const std::vector<Diagnostic> recording = check_recording(checked, file, inputs);
        diagnostics.insert(diagnostics.end(), recording.begin(), recording.end());
    }
    return diagnostics;
}

std::vector<Diagnostic> perform(const fs::path& folder, const std::string& text) {
    return perform_source(make_source((folder / "script.mien").string(), text)).diagnostics;
}

// Every shared TextGrid, against a script of its words and against one with a word changed and
// one left out: check and perform find the same located problems.
TEST(SourceCheck, ARecordingIsCheckedAsPerformingTimesIt) {
    REQUIRE_SHARED(kShared);
    PerformCache inputs;
    const std::vector<fs::path> grids = test::files_in(kShared, ".TextGrid");
    EXPECT_EQ(grids.size(), 6u);
    int mismatches = 0;
    for (const fs::path& path : grids) {
        const TextGridRead grid = read_text_grid(path.string());
        ASSERT_TRUE(grid.ok()) << path;
        std::vector<std::string> words;
        for (const AlignedInterval& i : grid.grid.word_tier()->intervals) {
            std::istringstream split(i.text);  // an utterance tier holds several words
            for (std::string word; split >> word;)
                words.push_back(word);
        }
        ASSERT_GE(words.size(), 3u) << path;
        const std::string head = "@idle off\n@timing " + path.filename().string() + "\n";
        const auto script = [&](std::size_t changed, const std::string& with) {
            std::string text = head;
            for (std::size_t i = 0; i < words.size(); ++i)
                text += (i == changed ? with : words[i]) + " ";
            return text + "\n";
        };
        for (const std::string& text :
             {script(words.size(), ""), script(1, "zebra"), script(words.size() - 1, "")}) {
            const std::vector<Diagnostic> checked = check(kShared, text, inputs);
            EXPECT_EQ(problems(checked), problems(perform(kShared, text))) << path << "\n" << text;
            if (text.find("zebra") != std::string::npos) {
                EXPECT_TRUE(has_errors(checked)) << path;
                mismatches += has_errors(checked) ? 1 : 0;
            }
        }
    }
    EXPECT_EQ(mismatches, 6);
}

TEST(SourceCheck, AMismatchIsLocatedAtTheScriptsWord) {
    REQUIRE_SHARED(kShared);
    PerformCache inputs;
    const std::vector<Diagnostic> checked = check(
        kShared, "@timing mfa_tests_mfa_michael.TextGrid\nMontreal enforced aligner.\n", inputs);
    const std::string text = format_diagnostics(checked, {false, false});
    EXPECT_NE(text.find("script.mien:2:10: error: script says 'enforced', the alignment has "
                        "'forced' at 0.55 s"),
              std::string::npos)
        << text;
}

TEST(SourceCheck, AScriptWithoutARecordingHasNothingToCompare) {
    PerformCache inputs;
    EXPECT_TRUE(check(fs::temp_directory_path(), "Hello there.\n", inputs).empty());
}

TEST(SourceCheck, ACaptureIsCheckedAsItWouldBePlayed) {
    PerformRequest request;
    const SourceFilePtr file =
        make_source("take.csv", "frame, timestamp, AU12_r\n1, 0, 1\n2, 0.1, 1.O\n");
    const std::vector<Diagnostic> checked = check_capture(file, request);
    EXPECT_EQ(problems(checked), problems(perform_source(file, request).diagnostics));
    EXPECT_NE(problems(checked).find("take.csv:3:9: error: '1.O' is not a number"),
              std::string::npos)
        << problems(checked);
}

TEST(SourceCheck, ALiveLinkFaceTakeIsCheckedAsItWouldBePlayed) {
    PerformRequest request;
    const SourceFilePtr file =
        make_source("take.txt",
                    "Timecode,BlendShapeCount,JawOpen,MouthSmilLeft\n00:00:00:00.000,2,0.5,0\n"
                    "00:00:00:01.000,2,inf,0\n");
    const std::vector<Diagnostic> checked = check_capture(file, request);
    EXPECT_EQ(problems(checked), problems(perform_source(file, request).diagnostics));
    EXPECT_NE(problems(checked).find("take.txt:1:34: error: 'MouthSmilLeft' is no ARKit shape"),
              std::string::npos)
        << problems(checked);
    EXPECT_NE(problems(checked).find("take.txt:3:19: error: 'inf' is not a finite number"),
              std::string::npos)
        << problems(checked);
}

}  // namespace
}  // namespace mien
