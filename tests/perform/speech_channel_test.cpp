#include <gtest/gtest.h>

#include <cmath>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "perform/perform.h"
#include "speech/espeak_synthesizer.h"
#include "support/default_rig.h"
#include "support/espeak.h"

namespace mien {
namespace {

// TEXT performed as the script NAME, from memory: it names no file of its own.
PerformResult load(const std::string& name, const std::string& text) {
    return perform_source(make_source(name, text));
}

bool bilabial(const std::string& label) {
    return label == "p" || label == "b" || label == "m";
}

// The skin vertices just above and just below the mouth slit on the midline.
struct LipProbe {
    std::uint32_t upper = 0, lower = 0;
    explicit LipProbe(const DefaultHead& head) {
        const glm::vec3 stomion = head.landmarks[Landmark::stomion];
        const auto& skin = head.model.parts[0].positions;
        float best_upper = 1e9f, best_lower = 1e9f;
        for (std::uint32_t i = 0; i < skin.size(); ++i) {
            const glm::vec3 d = skin[i] - stomion;
            if (std::abs(d.x) > 0.002f || d.z < -0.004f)
                continue;  // the midline, the outer lip
            const float distance = glm::length(d);
            if (d.y >= 0 && distance < best_upper)
                best_upper = distance, upper = i;
            if (d.y < 0 && distance < best_lower)
                best_lower = distance, lower = i;
        }
    }
    float gap(const Pose& pose) const {
        return pose.positions[0][upper].y - pose.positions[0][lower].y;
    }
};

// The middle of each of FILE's phonemes on the default head: LOOK(phoneme, its middle, the
// frame sampled there, how far the lips stand apart beyond their gap at rest, in metres).
template <typename Look>
void at_each_phoneme(const PerformResult& file, Look look) {
    const PerformanceSampler sampler = file.sampler();
    const FaceRig& rig = test::default_head_rig();
    Pose pose = make_pose(rig);
    const LipProbe probe(default_head());
    deform(rig, AuFrame{}, pose);
    const float rest_gap = probe.gap(pose);
    for (const PhonemeSegment& p : file.speech->phonemes) {
        const Seconds mid = (p.start + p.end) / 2.0;
        const AuFrame frame = sampler.sample(mid);
        deform(rig, frame, pose);
        look(p, mid, frame, probe.gap(pose) - rest_gap);
    }
}

TEST(SpeechChannel, BilabialsCloseTheLipsEvenInsideAnOpenMouthExpression) {
    REQUIRE_ESPEAK();
    const PerformResult file =
        load("bilabial.mien", "@idle off\n{grin} Papa, Bob bought my map, maybe. {/grin}\n");
    ASSERT_TRUE(file.ok()) << format_diagnostics(file.diagnostics);
    ASSERT_NE(file.speech, nullptr);
    int bilabials = 0;
    float widest_open = 0.0f;
    at_each_phoneme(
        file, [&](const PhonemeSegment& p, Seconds mid, const AuFrame& frame, float opening) {
            if (bilabial(p.label)) {
                ++bilabials;
                EXPECT_LT(frame.get(25, Side::both), 0.05f) << p.label << " at " << mid.count();
                EXPECT_LT(frame.get(26, Side::both), 0.05f) << p.label << " at " << mid.count();
                EXPECT_LT(frame.get(27, Side::both), 0.05f) << p.label << " at " << mid.count();
                EXPECT_LT(opening, 0.001f) << p.label << " at " << mid.count();
            } else if (!p.label.empty()) {
                widest_open = std::max(widest_open, opening);
            }
            // The grin still shows at the corners while the mouth talks.
            if (mid > Seconds(0.4) && mid < file.speech->timeline.words.back().start) {
                EXPECT_GT(frame.get(12, Side::both), 0.3f) << "at " << mid.count();
            }
        });
    EXPECT_GE(bilabials, 8);
    EXPECT_GT(widest_open, 0.004f);  // vowels open the mouth by millimetres
}

TEST(SpeechChannel, SpeechNeverPopsBetweenFrames) {
    REQUIRE_ESPEAK();
    const PerformResult file =
        load("smooth.mien", "@idle off\n{smile} Peter picked a peck of peppers. {/smile}\n");
    ASSERT_TRUE(file.ok()) << format_diagnostics(file.diagnostics);
    const PerformanceSampler sampler = file.sampler();
    // The largest change of any AU between samples `step` apart.
    auto worst_step = [&](double step) {
        AuFrame previous = sampler.sample(Seconds(0));
        float worst = 0.0f;
        for (double t = step; t < file.performance.duration().count(); t += step) {
            const AuFrame frame = sampler.sample(Seconds(t));
            for (std::size_t i = 0; i < frame.left.size(); ++i) {
                worst = std::max(worst, std::abs(frame.left[i] - previous.left[i]));
            }
            previous = frame;
        }
        return worst;
    };
    const float coarse = worst_step(1.0 / 240.0);
    const float fine = worst_step(1.0 / 960.0);
    // Continuous: a four times finer step sees about a quarter of the change (a jump would not
    // shrink). And no AU moves faster than 80 % of its range in 10 ms, even lips closing.
    EXPECT_LT(fine, coarse * 0.4f);
    EXPECT_LT(fine, 0.8f * (1.0f / 960.0f) / 0.010f);
}

TEST(SpeechChannel, TheScriptIsTimedByItsSpeech) {
    REQUIRE_ESPEAK();
    const PerformResult slow =
        load("slow.mien", "@idle off\n@rate 110wpm\nWe will see you all tomorrow morning, then.\n");
    const PerformResult fast =
        load("fast.mien", "@idle off\n@rate 220wpm\nWe will see you all tomorrow morning, then.\n");
    ASSERT_TRUE(slow.ok() && fast.ok());
    ASSERT_TRUE(slow.speech && fast.speech);
    const double ratio = slow.speech->timeline.words.back().end.count() /
                         fast.speech->timeline.words.back().end.count();
    EXPECT_GT(ratio, 1.6);
    EXPECT_LT(ratio, 2.4);
    EXPECT_EQ(slow.performance.timeline().words.size(), 8u);
    EXPECT_EQ(slow.performance.timeline().words[0].start, slow.speech->timeline.words[0].start);
}

// The same for a recorded voice: the phone tier of tests/perform/recorded/take.TextGrid, and no
// espeak-ng needed.
TEST(SpeechChannel, BilabialsOfARecordingCloseTheLipsInThePose) {
    const PerformResult file = perform_file(MIEN_TEST_DIR "/recorded/take.mien");
    ASSERT_TRUE(file.ok()) << format_diagnostics(file.diagnostics);
    ASSERT_TRUE(file.speech && file.lip_sync);
    int bilabials = 0;
    float widest_open = 0.0f;
    at_each_phoneme(file, [&](const PhonemeSegment& p, Seconds mid, const AuFrame&, float opening) {
        if (bilabial(p.label)) {
            ++bilabials;
            EXPECT_LT(opening, 0.001f) << p.label << " at " << mid.count();
        } else if (!p.label.empty()) {
            widest_open = std::max(widest_open, opening);
        }
    });
    EXPECT_GE(bilabials, 6);
    EXPECT_GT(widest_open, 0.004f);
}

TEST(SpeechChannel, UnknownVoiceListsTheInstalledOnes) {
    REQUIRE_ESPEAK();
    const PerformResult file = load("voice.mien", "@voice zz-nowhere\nHello.\n");
    ASSERT_FALSE(file.ok());
    const Diagnostic& d = file.diagnostics.back();
    EXPECT_EQ(d.message, "unknown voice 'zz-nowhere'");
    EXPECT_EQ(d.start(), (LineColumn{1, 8}));
    EXPECT_NE(d.hint.find("installed voices:"), std::string::npos);
    EXPECT_NE(d.hint.find(" en-us"), std::string::npos);
}

}  // namespace
}  // namespace mien
