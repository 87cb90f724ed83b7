// A Live Link Face take as a source of the pipeline, and the round trip of issue 13: a script's
// frames written as ARKit weights (`tracks --arkit`), read back as a performance, played again.
// The AUs the mapping covers come back; the others (no ARKit shape in assets/mappings/arkit.txt)
// do not, and the two pairs no weights tell apart come back as their sum.
#include "perform/arkit_capture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "blend/live_link_csv.h"
#include "perform/arkit_mapping.h"
#include "perform/perform.h"
#include "support/built_performance.h"

namespace mien {
namespace {

std::string formatted(const std::vector<Diagnostic>& diagnostics) {
    return format_diagnostics(diagnostics, {false, false});
}

std::string take_text(const std::vector<AuFrame>& frames, double fps) {
    const ShapeMappingResult mapping = default_arkit_mapping();
    std::vector<ArkitFrame> weights;
    for (const AuFrame& frame : frames)
        weights.push_back(arkit_frame(mapping.mapping, frame));
    std::ostringstream out;
    write_live_link_csv(out, weights, fps);
    return out.str();
}

// AUs whose sides have no ARKit shapes of their own (AU1's browInnerUp_L and _R are both
// BrowInnerUp; AU28's lip rolls are midline): they come back on both sides, the larger.
bool midline_only(int au) {
    static const ShapeMapping mapping = default_arkit_mapping().mapping;
    for (const ShapeLink* link : mapping.links_of(au)) {
        const std::string_view name = arkit_shape_names()[*arkit_shape_index(link->shape)];
        if (link->side != MappingSide::both && (name.ends_with("Left") || name.ends_with("Right")))
            return false;
    }
    return true;
}

struct RoundTrip {
    std::map<int, double> worst;  // per AU, the largest difference of a side in any frame
    std::set<int> moved;          // the AUs the original frames move
    double worst_jaw = 0;         // of 0.2 AU25 + 0.5 AU26 + AU27, jawOpen's weight
    double worst_lids = 0;        // of max(AU43, AU45, AU46) per side, eyeBlink's
    double worst_wink = -1;       // of AU46 in the frames with no AU43 or AU45 (-1: no wink)
    double split = 0;             // the sum of AU25's and AU26's differences over the frames
    std::size_t frames = 0;
};

RoundTrip round_trip(const std::string& script, double fps) {
    PerformRequest request;
    request.speech = false;  // the same frames on every machine, espeak-ng or not
    const PerformResult performed = perform_file(std::string(MIEN_SOURCE_DIR) + script, request);
    EXPECT_TRUE(performed.ok()) << formatted(performed.diagnostics);
    const std::vector<AuFrame> frames =
        sample_frames(performed.sampler(), performed.performance.duration(), fps);
    const PerformResult replayed = perform_source(make_source("take.csv", take_text(frames, fps)));
    EXPECT_TRUE(replayed.ok()) << formatted(replayed.diagnostics);
    const PerformanceSampler sampler = replayed.sampler();
    RoundTrip out;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const AuFrame again = sampler.sample(Seconds{static_cast<double>(i) / fps});
        const AuFrame& was = frames[i];
        for (const ActionUnit& unit : au_catalogue()) {
            for (Side side : {Side::left, Side::right}) {
                const Side kept = midline_only(unit.number) ? Side::both : side;
                const double d =
                    std::fabs(again.get(unit.number, side) - was.get(unit.number, kept));
                out.worst[unit.number] = std::max(out.worst[unit.number], d);
                if (was.get(unit.number, side) > 0)
                    out.moved.insert(unit.number);
            }
        }
        const auto jaw = [](const AuFrame& f) {
            return std::min(1.0, 0.2 * f.get(25, Side::both) + 0.5 * f.get(26, Side::both) +
                                     f.get(27, Side::both));
        };
        out.worst_jaw = std::max(out.worst_jaw, std::fabs(jaw(again) - jaw(was)));
        out.split += std::fabs(again.get(25, Side::both) - was.get(25, Side::both)) +
                     std::fabs(again.get(26, Side::both) - was.get(26, Side::both));
        ++out.frames;
        for (Side side : {Side::left, Side::right}) {
            const auto lids = [&](const AuFrame& f) {
                return static_cast<double>(
                    std::max({f.get(43, side), f.get(45, side), f.get(46, side)}));
            };
            out.worst_lids = std::max(out.worst_lids, std::fabs(lids(again) - lids(was)));
            if (was.get(43, Side::left) + was.get(43, Side::right) + was.get(45, Side::both) == 0 &&
                was.get(46, side) > 0) {
                out.worst_wink = std::max(
                    out.worst_wink, double(std::fabs(again.get(46, side) - was.get(46, side))));
            }
        }
    }
    return out;
}

// The AUs of assets/mappings/arkit.txt and the head's and eyes' (the rotation columns).
bool covered(int au) {
    static const std::set<int> aus = [] {
        const ArkitSolver solver(default_arkit_mapping().mapping);
        const std::vector<int> mapped = solver.aus();
        std::set<int> all(mapped.begin(), mapped.end());
        for (int rotation : {51, 52, 53, 54, 55, 56, 61, 62, 63, 64})
            all.insert(rotation);
        return all;
    }();
    return aus.count(au) > 0;
}

void expect_round_trip(const std::string& script) {
    const RoundTrip trip = round_trip(script, 60);
    int checked = 0;
    for (const auto& [au, worst] : trip.worst) {
        if (au == 25 || au == 26 || au == 27 || au == 43 || au == 45 || au == 46)
            continue;  // below, as their sums
        if (covered(au)) {
            // The CSV's six decimals, the solve's ridge, the rotations' float angles.
            EXPECT_LE(worst, 1e-3) << script << ": AU" << au;
            checked += trip.moved.count(au) ? 1 : 0;
        } else if (trip.moved.count(au)) {
            // No shape carries it: it is lost, whatever it did.
            EXPECT_GT(worst, 0.0) << script << ": AU" << au;
        }
    }
    EXPECT_GE(checked, 8) << script;
    EXPECT_LE(trip.worst_jaw, 1e-3) << script;
    EXPECT_LE(trip.worst_lids, 1e-3) << script;
    // jawOpen cannot tell AU25 from AU26: they come back rising together, near enough mien's
    // scripts (docs/arkit.md: a mean difference of 0.05-0.1 each with speech).
    EXPECT_LE(trip.split / (2.0 * trip.frames), 0.1) << script;
    if (trip.moved.count(46)) {  // a wink alone comes back as a wink (not AU43)
        EXPECT_LE(trip.worst_wink, 1e-3) << script;
    }
}

TEST(ArkitCapture, AScriptsArkitWeightsReadBackIntoItsAus) {
    expect_round_trip("/tests/schedule/scripts/greeting.mien");
    expect_round_trip("/scripts/facs_study.mien");
    // AU19 (tongue show) and AU46 (a wink) in it.
    expect_round_trip("/scripts/dialogue.mien");
}

TEST(ArkitCapture, ATakeIsToldByItsTextWhateverItsName) {
    // Longer than a second, so that its rate is found from its frames' numbers.
    std::vector<AuFrame> frames(45);
    for (std::size_t i = 0; i < frames.size(); ++i)
        frames[i].set(12, Side::both, static_cast<float>(i) / 30.0f);
    const PerformResult played = perform_source(make_source("take.txt", take_text(frames, 30)));
    ASSERT_TRUE(played.ok()) << formatted(played.diagnostics);
    EXPECT_TRUE(played.performance.instances().empty());
    EXPECT_FALSE(played.performance.drift().is_active());  // a capture has its own blinks
    EXPECT_NEAR(played.sampler().sample(Seconds{0.5}).get(12, Side::both), 0.5f, 1e-4);
}

// The take composed in Live Link Face's own layout (tests/blend/takes): its weights as AUs, its
// head as AUs 51-56, its eyes' Yaw and Pitch as AUs 61-64, and notes for what is left out.
TEST(ArkitCapture, ATakeInTheAppsLayoutPlays) {
    std::ifstream in(std::string(MIEN_SOURCE_DIR) + "/tests/blend/takes/live_link_face_take.csv");
    std::stringstream text;
    text << in.rdbuf();
    const CaptureRead read =
        read_arkit_capture(make_source("take.csv", text.str()), default_arkit_mapping().mapping);
    ASSERT_TRUE(read.draft) << formatted(read.diagnostics);
    const Performance performance = test::built(std::move(*read.draft));
    const BlendRules rules;
    const PerformanceSampler sampler(performance, rules);
    // Frame 3 (20:39:27:00.502, 0.0834 s after the first): JawOpen 0.5, smiles 0.6 and 0.3,
    // blinks 0.95.
    const AuFrame frame = sampler.sample(Seconds{(60.502 - 57.498) / 60});
    // JawOpen 0.5 is lips parted (AU25, 0.2) and jaw dropped (AU26, 0.5) alike: 0.5 / 0.7.
    EXPECT_NEAR(frame.get(25, Side::both), 0.5f / 0.7f, 1e-3);
    EXPECT_NEAR(frame.get(26, Side::both), 0.5f / 0.7f, 1e-3);
    EXPECT_NEAR(frame.get(12, Side::left), 0.6f, 1e-3);
    EXPECT_NEAR(frame.get(12, Side::right), 0.3f, 1e-3);
    EXPECT_NEAR(frame.get(45, Side::both), 0.95f, 1e-3);
    EXPECT_NEAR(frame.get(1, Side::both), 0.12f, 1e-3);
    // HeadYaw 0.0523 rad (3°) of AU51's 30°, HeadPitch -0.0872 (5° up) of AU53's 20°.
    EXPECT_NEAR(frame.get(51, Side::both), 0.0523 / (30 * M_PI / 180), 1e-3);
    EXPECT_NEAR(frame.get(53, Side::both), 0.0872 / (20 * M_PI / 180), 1e-3);
    EXPECT_EQ(frame.get(52, Side::both), 0.0f);
    // The eyes' Yaw 0.1 rad toward the left, of AU61's 30°.
    EXPECT_NEAR(frame.get(61, Side::both), 0.1 / (30 * M_PI / 180), 1e-3);
    const std::string notes = formatted(read.diagnostics);
    EXPECT_NE(notes.find("no AU of the ARKit mapping uses MouthClose: left out"), std::string::npos)
        << notes;
    EXPECT_NE(notes.find("timecodes read at 60 frames per second"), std::string::npos);
}

// A smile that turns on at 0.5 s, as frames of ARKit weights, 60 a second for 1 s.
std::vector<ArkitFrame> smile_step() {
    const ShapeMapping mapping = default_arkit_mapping().mapping;
    std::vector<ArkitFrame> out;
    for (int i = 0; i <= 60; ++i) {
        AuFrame frame;
        frame.set(12, Side::left, i >= 30 ? 1.0f : 0.0f);
        out.push_back(arkit_frame(mapping, frame));
    }
    return out;
}

float smile_at(const CaptureRead& read, double seconds) {
    const Performance performance = test::built(PerformanceDraft(*read.draft));
    const BlendRules rules;
    const PerformanceSampler sampler(performance, rules);
    return sampler.sample(Seconds{seconds}).get(12, Side::left);
}

TEST(ArkitCapture, AJsonTakePlaysAsItsCsvAndSmoothsAsAnAuTableDoes) {
    const std::vector<ArkitFrame> frames = smile_step();
    std::ostringstream json, csv;
    write_arkit_json(json, frames, 60);
    write_live_link_csv(csv, frames, 60);
    const ShapeMapping mapping = default_arkit_mapping().mapping;
    const SourceFilePtr json_file = make_source("take.json", json.str());
    const SourceFilePtr csv_file = make_source("take.csv", csv.str());
    EXPECT_TRUE(is_arkit_take(*json_file));
    EXPECT_TRUE(is_arkit_take(*make_source("broken.json", "{")));  // read as one, to say why
    EXPECT_FALSE(is_arkit_take(*make_source("take.txt", "{happy} hello")));
    const CaptureRead from_json = read_arkit_capture(json_file, mapping);
    const CaptureRead from_csv = read_arkit_capture(csv_file, mapping);
    ASSERT_TRUE(from_json.draft) << formatted(from_json.diagnostics);
    ASSERT_TRUE(from_csv.draft) << formatted(from_csv.diagnostics);
    // Within the solve's ridge and the JSON's six decimals of time.
    for (double t : {0.0, 0.25, 0.49, 0.5, 0.75, 1.0})
        EXPECT_NEAR(smile_at(from_json, t), smile_at(from_csv, t), 1e-4) << t;
    EXPECT_NEAR(smile_at(from_json, 0.4), 0.0f, 1e-4);
    EXPECT_NEAR(smile_at(from_json, 0.6), 1.0f, 1e-4);

    // --smooth 200 ms: the step becomes a ramp over 0.4..0.6 s, as an AU table's would.
    CaptureOptions smooth;
    smooth.smoothing = Seconds{0.2};
    for (const SourceFilePtr& file : {json_file, csv_file}) {
        const CaptureRead smoothed = read_arkit_capture(file, mapping, smooth);
        ASSERT_TRUE(smoothed.draft) << formatted(smoothed.diagnostics);
        EXPECT_EQ(formatted(smoothed.diagnostics).find("--smooth"), std::string::npos);
        EXPECT_NEAR(smile_at(smoothed, 0.3), 0.0f, 1e-4) << file->path();
        EXPECT_NEAR(smile_at(smoothed, 0.5), 0.5f, 0.05f) << file->path();
        EXPECT_GT(smile_at(smoothed, 0.45), 0.1f) << file->path();
        EXPECT_LT(smile_at(smoothed, 0.55), 0.9f) << file->path();
        EXPECT_NEAR(smile_at(smoothed, 0.7), 1.0f, 1e-4) << file->path();
    }
}

TEST(ArkitCapture, ABrokenTakeStopsThePerformanceWithItsErrors) {
    const std::string text =
        "Timecode,BlendShapeCount,JawOpen,MouthSmileLeft\n00:00:00:00.000,2,0.5,0.1\n"
        "00:00:00:01.000,2,0.5,high\n";
    const PerformResult played = perform_source(make_source("take.txt", text));
    EXPECT_FALSE(played.ok());
    EXPECT_NE(formatted(played.diagnostics).find("take.txt:3:23: error: 'high' is not a number"),
              std::string::npos)
        << formatted(played.diagnostics);
}

}  // namespace
}  // namespace mien
