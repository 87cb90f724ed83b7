#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "perform/perform.h"
#include "schedule/scheduler.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;

// A scratch folder with BML files, removed afterwards.
class BmlVerbs : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ =
            fs::temp_directory_path() /
            ("mien-bml-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& text) {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << text;
        return path.string();
    }
    static std::string read(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    fs::path dir_;
};

constexpr const char* kBml =
    "<bml id=\"b\" xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\">\n"
    "  <speech id=\"s\"><text>Hello <sync id=\"w\"/>world, how are you?</text></speech>\n"
    "  <faceLexeme id=\"f\" lexeme=\"smile\" start=\"s:w\" end=\"s:end\"/>\n"
    "  <gesture id=\"g\" lexeme=\"BEAT\" stroke=\"s:w\"/>\n"
    "</bml>\n";

TEST_F(BmlVerbs, CheckReportsWhatIsNotRealisedAtItsLocation) {
    const std::string path = write("turn.xml", kBml);
    const VerbRun r = run({"check", path});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find(path + ":4:4: warning: <gesture>"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("0 errors, 1 warning"), std::string::npos) << r.out;
}

TEST_F(BmlVerbs, CheckReportsMalformedXmlAsAnError) {
    const std::string path = write("bad.xml", "<bml>\n  <speech>hi</bml>\n");
    const VerbRun r = run({"check", path});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(path + ":2:13: error: the end tag </bml> does not match <speech>"),
              std::string::npos)
        << r.err;
}

TEST_F(BmlVerbs, ContentMakesAnXmlFileBmlWhateverItsName) {
    // Never read as a script: the markup would be spoken.
    const std::string path = write("turn.mien", kBml);
    const VerbRun r = run({"check", path});
    EXPECT_NE(r.err.find(":4:4: warning: <gesture>"), std::string::npos) << r.err;
}

TEST_F(BmlVerbs, ConvertWritesTheScriptThatChecksClean) {
    const std::string path = write("turn.xml", kBml);
    const std::string out = (dir_ / "turn.mien").string();
    const VerbRun r = run({"convert", path, "-o", out});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string script = read(out);
    // The smile starts at "world" and reaches its apex 400 ms (its rise) later.
    EXPECT_NE(script.find("Hello {smile +400ms} world, how are you? {/smile}"), std::string::npos)
        << script;
    const VerbRun check = run({"check", out});
    EXPECT_EQ(check.code, 0) << check.err;
    EXPECT_NE(check.out.find("0 errors, 0 warnings"), std::string::npos) << check.out;
}

TEST_F(BmlVerbs, TracksPerformsBml) {
    const std::string path = write("turn.xml", kBml);
    const VerbRun r = run({"tracks", path, "--no-speech"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("smile"), std::string::npos) << r.out;
}

// The summary's "from" column names the behaviour's start tag in the BML (<faceLexeme at 3:4),
// not a line of the realised script, which is no file the user has.
TEST_F(BmlVerbs, TracksSaysWhereInTheBmlEachInstanceComesFrom) {
    const std::string path = write("turn.xml", kBml);
    const VerbRun r = run({"tracks", path, "--no-speech", "--idle", "off"});
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    int smiles = 0;
    while (std::getline(lines, line)) {
        if (line.find(" smile ") == std::string::npos)
            continue;
        ++smiles;
        EXPECT_NE(line.find(" 3:4 "), std::string::npos) << line;
    }
    EXPECT_EQ(smiles, 1) << r.out;
}

// A <before>/<after> whose order depends on how long the words take is decided by the words'
// times of the speech that performs the file (espeak-ng's, else the rate model's): the gaze ends
// as "there" starts, the frown starts 400 ms into it, each within a frame; `convert` writes the
// same placing.
TEST_F(BmlVerbs, PerformingPlacesBeforeAndAfterByTheSpeechsWordTimes) {
    const std::string path = write(
        "order.xml",
        "<bml id=\"b\">\n"
        "<speech id=\"s1\"><text>Hello <sync id=\"a\"/>there my <sync id=\"b\"/>dear "
        "friend.</text></speech>\n"
        "<gaze id=\"g1\" offsetDirection=\"LEFT\" offsetAngle=\"20\" start=\"1\" end=\"1.5\"/>\n"
        "<faceLexeme id=\"f2\" lexeme=\"frown\" start=\"s1:b-0.6\" end=\"s1:b-0.2\"/>\n"
        "<constraint>\n"
        "  <before ref=\"s1:a\"><sync ref=\"g1:end\"/></before>\n"
        "  <after ref=\"s1:a+0.4\"><sync ref=\"f2:start\"/></after>\n"
        "</constraint>\n"
        "</bml>\n");
    PerformRequest request;
    request.idle = false;
    const PerformResult performed = perform_file(path, request);
    ASSERT_TRUE(performed.ok()) << format_diagnostics(performed.diagnostics);
    EXPECT_EQ(count_severity(performed.diagnostics, Severity::note), 0)
        << format_diagnostics(performed.diagnostics);
    const Performance& p = performed.performance;
    ASSERT_GE(p.timeline().words.size(), 2u);
    const double there = p.timeline().words[1].start.count();
    const double anticipation = ScheduleOptions{}.anticipation.count();
    const ExpressionInstance* gaze = nullptr;
    const ExpressionInstance* frown = nullptr;
    for (const ExpressionInstance& i : p.instances()) {
        const int line = p.file()->line_column(i.source.begin).line;  // of the behaviour
        if (line == 3)
            gaze = &i;
        else if (line == 4)
            frown = &i;
    }
    ASSERT_NE(gaze, nullptr);
    ASSERT_NE(frown, nullptr);
    // Both moved: the gaze (written 1.0-1.5 s after "Hello" began) ends as "there" starts; the
    // frown (written 0.6 s before "dear") starts 0.4 s after "there" starts.
    EXPECT_NEAR(gaze->envelope.end.count(), there - anticipation, 1.0 / 30);
    // Moved back that far it would start before the performance: the speech waits for it.
    EXPECT_NEAR(gaze->envelope.start.count(), there - 0.5 - anticipation, 1.0 / 30);
    EXPECT_GE(gaze->envelope.start.count(), 0.0);
    EXPECT_NEAR(frown->envelope.start.count(), there + 0.4 - anticipation, 1.0 / 30);
    EXPECT_NEAR((frown->envelope.end - frown->envelope.start).count(), 0.4, 1.0 / 30);

    const std::string out = (dir_ / "order.mien").string();
    const VerbRun convert = run({"convert", path, "-o", out});
    ASSERT_EQ(convert.code, 0) << convert.err;
    EXPECT_NE(read(out).find("{frown ~400ms +400ms} there"), std::string::npos) << read(out);
}

// A recording beside the BML, named as it is (SmartBody's convention: utt.bml and utt.wav), and
// its alignment: the speech is heard and timed from them, the behaviours placed by its words.
TEST_F(BmlVerbs, ARecordingNamedAsTheFileTimesItsSpeech) {
    const fs::path recorded = fs::path(MIEN_SOURCE_DIR) / "tests/perform/recorded";
    fs::copy_file(recorded / "take.wav", dir_ / "take.wav");
    fs::copy_file(recorded / "take.TextGrid", dir_ / "take.TextGrid");
    const std::string path =
        write("take.xml",
              "<bml id=\"b\"><speech id=\"s\"><text>Hello, my name is <sync id=\"bob\"/>Bob. Maybe "
              "we meet again?</text></speech>\n"
              "<faceLexeme id=\"f\" lexeme=\"smile\" start=\"s:bob\" end=\"s:end\"/>\n</bml>\n");
    const VerbRun check = run({"check", path});
    EXPECT_EQ(check.code, 0) << check.err;
    EXPECT_NE(check.out.find("0 errors, 0 warnings"), std::string::npos) << check.out << check.err;

    PerformRequest request;
    request.idle = false;
    const PerformResult performed = perform_file(path, request);
    ASSERT_TRUE(performed.ok()) << format_diagnostics(performed.diagnostics);
    ASSERT_NE(performed.speech, nullptr);
    EXPECT_EQ(performed.speech->origin, SpeechOrigin::recorded);
    const Performance& p = performed.performance;
    ASSERT_EQ(p.timeline().words.size(), 9u);
    // "bob" as the TextGrid aligns it (its fourth interval of words, after "is").
    const TimedWord& bob = p.timeline().words[4];
    EXPECT_EQ(bob.text, "Bob");
    EXPECT_NEAR(bob.start.count(), 1.29, 1e-6);  // take.TextGrid's xmin of "bob"
    ASSERT_EQ(p.instances().size(), 1u);
    const ExpressionInstance& smile = p.instances()[0];
    EXPECT_EQ(smile.first_word, 4u);

    const std::string out = (dir_ / "take.mien").string();
    const VerbRun convert = run({"convert", path, "-o", out});
    ASSERT_EQ(convert.code, 0) << convert.err;
    EXPECT_NE(read(out).find("@audio \"take.wav\"\n@timing \"take.TextGrid\"\n"), std::string::npos)
        << read(out);
}

// MeaningMiner's gaze shift, held from 1 s to 10 s after the first word (which lasts a fraction
// of a second): performed, it is a span over that word that turns the eyes and head in a FACS
// code's 250 ms and holds them to 10 s, not a point that would rise for 2.25 s.
TEST_F(BmlVerbs, MeaningMinersHeldGazeRisesInItsOwnTimeAndHolds) {
    const std::string path =
        std::string(MIEN_SHARED_DIR) + "/data/bml/MeaningMiner_BML_Example.xml";
    if (!fs::exists(path))
        GTEST_SKIP() << "no " << path << " (../shared is absent)";
    PerformRequest request;
    request.idle = false;
    const PerformResult performed = perform_file(path, request);
    ASSERT_TRUE(performed.ok()) << format_diagnostics(performed.diagnostics);
    const Performance& p = performed.performance;
    ASSERT_EQ(p.instances().size(), 1u);
    const ExpressionInstance& gaze = p.instances()[0];
    ASSERT_FALSE(p.timeline().words.empty());
    const double first = p.timeline().words[0].start.count();
    const double anticipation = ScheduleOptions{}.anticipation.count();
    EXPECT_NEAR(gaze.envelope.start.count(), first + 1.0 - anticipation, 1.0 / 30);
    EXPECT_NEAR((gaze.envelope.apex_start - gaze.envelope.start).count(), 0.25, 1.0 / 30);
    EXPECT_NEAR(gaze.envelope.apex_end.count(), first + 10.0, 1.0 / 30);
}

// With --lips bml the mouth follows NVBG's visemes: the lips shut for BMP from 0.25 to 0.33 s
// after the first word (here, without a voice, at 0). Without it they are a warning, and the mouth
// of a performance without speech stays still.
TEST_F(BmlVerbs, LipsBmlMovesTheMouthByTheVisemeLists) {
    const std::string path =
        write("lips.xml",
              "<bml><speech id=\"sp1\"><text>Come on</text></speech>\n"
              "<lips viseme=\"Kg\" start=\"0.05\" end=\"0.12\"/><lips viseme=\"Ah\" start=\"0.12\" "
              "end=\"0.25\"/><lips viseme=\"BMP\" start=\"0.25\" end=\"0.33\"/><lips viseme=\"Ao\" "
              "start=\"0.4\" end=\"0.55\"/><lips viseme=\"_\" start=\"0.7\" end=\"0.8\"/></bml>\n");
    const auto lip_columns = [](const std::string& csv, double at) {
        std::istringstream rows(csv);
        std::string header;
        std::getline(rows, header);
        std::vector<std::string> names;
        std::stringstream h(header);
        for (std::string name; std::getline(h, name, ',');)
            names.push_back(name.substr(name.find_first_not_of(' ')));
        std::map<std::string, double> values;
        for (std::string row; std::getline(rows, row);) {
            std::vector<std::string> cells;
            std::stringstream r(row);
            for (std::string cell; std::getline(r, cell, ',');)
                cells.push_back(cell);
            if (cells.size() < names.size() || std::abs(std::stod(cells[1]) - at) > 1e-6)
                continue;
            for (std::size_t i = 0; i < names.size(); ++i)
                values[names[i]] = std::stod(cells[i]);
        }
        return values;
    };
    const VerbRun moved = run({"tracks", path, "--no-speech", "--idle", "off", "--lips", "bml",
                               "--fps", "20", "--csv", "-"});
    ASSERT_EQ(moved.code, 0) << moved.err;
    EXPECT_EQ(moved.err.find("<lips>"), std::string::npos) << moved.err;
    const auto closed = lip_columns(moved.out, 0.3);
    ASSERT_TRUE(closed.count("AU24_r")) << moved.out.substr(0, 400);
    EXPECT_GT(closed.at("AU24_r"), 3.0);  // lip pressor: BMP shuts the lips
    EXPECT_LT(closed.at("AU25_r"), 0.5);
    EXPECT_GT(lip_columns(moved.out, 0.45).at("AU25_r"), 1.0);  // Ao opens them

    const VerbRun left =
        run({"tracks", path, "--no-speech", "--idle", "off", "--fps", "20", "--csv", "-"});
    ASSERT_EQ(left.code, 0) << left.err;
    EXPECT_NE(left.err.find(":2:2: warning: <lips>"), std::string::npos) << left.err;
    const auto still = lip_columns(left.out, 0.45);
    ASSERT_TRUE(still.count("AU25_r")) << left.out.substr(0, 400);
    EXPECT_EQ(still.at("AU25_r"), 0.0);
    EXPECT_EQ(still.count("AU24_r") ? still.at("AU24_r") : 0.0, 0.0);
}

}  // namespace
}  // namespace mien::cli
