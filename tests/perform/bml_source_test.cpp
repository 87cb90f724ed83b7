// BML through the whole pipeline with espeak-ng's speech: every behaviour of the real files in
// ../shared/data/bml is an instance located at its element in the BML, and one that a sync
// reference puts on a word starts on that word's spoken time, within a frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "perform/perform.h"
#include "schedule/scheduler.h"
#include "support/espeak.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

const std::string kShared = MIEN_SHARED_DIR "/data/bml/";
constexpr double kFrame = 1.0 / 30.0;

struct Spoken {
    PerformResult result;
    // The instances by the line of the BML element that made them.
    std::multimap<int, const ExpressionInstance*> by_line;

    Seconds word(const std::string& text, int nth = 1) const {
        for (const TimedWord& w : result.performance.timeline().words) {
            if (w.text == text && --nth == 0)
                return w.start;
        }
        ADD_FAILURE() << "no word '" << text << "'";
        return Seconds(0);
    }
    const ExpressionInstance& at_line(int line) const {
        const auto found = by_line.find(line);
        static const ExpressionInstance none;
        if (found == by_line.end()) {
            ADD_FAILURE() << "no instance from line " << line;
            return none;
        }
        return *found->second;
    }
};

std::optional<Spoken> spoken(const std::string& name) {
    if (!fs::exists(kShared + name))
        return std::nullopt;
    PerformRequest request;
    request.idle = false;
    Spoken s;
    s.result = perform_file(kShared + name, request);
    for (const ExpressionInstance& i : s.result.performance.instances()) {
        EXPECT_TRUE(i.file) << i.name;
        if (!i.file)
            continue;
        EXPECT_EQ(i.file->path(), kShared + name) << i.name << " is not located in the BML";
        s.by_line.emplace(static_cast<int>(i.file->line_column(i.source.begin).line), &i);
    }
    return s;
}

#define SPOKEN_OR_SKIP(var, name)                                   \
    REQUIRE_ESPEAK();                                               \
    const std::optional<Spoken> var##_read = spoken(name);          \
    if (!var##_read)                                                \
        GTEST_SKIP() << "../shared/data/bml/" << name << " absent"; \
    const Spoken& var = *var##_read;                                \
    ASSERT_TRUE(var.result.ok()) << format_diagnostics(var.result.diagnostics)

const double kAnticipation = ScheduleOptions{}.anticipation.count();

TEST(BmlSource, AsapSummerSchoolPlaysOnItsSpokenWords) {
    SPOKEN_OR_SKIP(r, "asap_bmlscripts__bml1.xml");
    EXPECT_EQ(r.result.performance.instances().size(), 10u);
    // f1: AU1 from s1:starstart: it starts rising on "state-of-the-art".
    EXPECT_NEAR(r.at_line(19).envelope.start.count(),
                r.word("state-of-the-art").count() - kAnticipation, kFrame);
    // h3: NOD from s1:starstart-0.5 for 750 ms.
    const ExpressionInstance& nod = r.at_line(16);
    EXPECT_NEAR(nod.envelope.start.count(),
                r.word("state-of-the-art").count() - 0.5 - kAnticipation, kFrame);
    EXPECT_NEAR((nod.envelope.end - nod.envelope.start).count(), 0.75, kFrame);
    // g2: the gaze is turned (its apex) when "We" is said.
    EXPECT_NEAR(r.at_line(12).envelope.apex_start.count(), r.word("We").count() - kAnticipation,
                kFrame);
    // h1: TILT from and1start-0.25 to and1end+0.25 (the second "and" of the text).
    const ExpressionInstance& tilt = r.at_line(14);
    EXPECT_NEAR(tilt.envelope.start.count(), r.word("and", 2).count() - 0.25 - kAnticipation,
                kFrame);
    // The first gaze has turned by the first word, which waits for it.
    EXPECT_GT(r.at_line(11).envelope.start.count(), 0.0);
    EXPECT_NEAR(r.at_line(11).envelope.apex_start.count(), r.word("If").count() - kAnticipation,
                kFrame);
}

TEST(BmlSource, GretaWelcomeStartsItsBehavioursBeforeTheFirstSpokenWord) {
    SPOKEN_OR_SKIP(r, "BML-1-Welcome_490.xml");
    ASSERT_EQ(r.result.performance.instances().size(), 4u);
    const double hello = r.word("Hello").count();
    EXPECT_GT(hello, 0.75);  // the speech waits for the behaviours that start before it
    // joy from -0.6 to 2.125 s, Hstar (the brows) from -0.6 to 1.68, the heads from -0.564 and
    // -0.25: each on its time from the first word, none cut at the start.
    EXPECT_NEAR(r.at_line(55).envelope.start.count(), hello - 0.6 - kAnticipation, kFrame);
    EXPECT_NEAR(r.at_line(38).envelope.start.count(), hello - 0.6 - kAnticipation, kFrame);
    EXPECT_EQ(r.at_line(38).name, "question_brows");
    EXPECT_NEAR(r.at_line(25).envelope.start.count(), hello - 0.5639 - kAnticipation, kFrame);
    EXPECT_NEAR(r.at_line(58).envelope.start.count(), hello - 0.25 - kAnticipation, kFrame);
    for (const auto& [line, instance] : r.by_line)
        EXPECT_GT(instance->envelope.start.count(), 0.0) << line;
}

TEST(BmlSource, MeaningMinerGazeShiftStartsASecondAfterTheFirstSpokenWord) {
    SPOKEN_OR_SKIP(r, "MeaningMiner_BML_Example.xml");
    const ExpressionInstance& gaze = r.at_line(40);
    EXPECT_NEAR(gaze.envelope.start.count(), r.word("That").count() + 1.0 - kAnticipation, kFrame);
    // Held within one word, performed as a span over it: it turns in a FACS code's 250 ms and
    // holds until 10 s after "That" starts, then is released.
    EXPECT_NEAR((gaze.envelope.apex_start - gaze.envelope.start).count(), 0.25, kFrame);
    EXPECT_NEAR(gaze.envelope.apex_end.count(), r.word("That").count() + 10.0, kFrame);
}

TEST(BmlSource, AsapNodAloneAndEmittersPlay) {
    {
        SPOKEN_OR_SKIP(nod, "asap_bmlscripts__bml3.xml");
        ASSERT_EQ(nod.result.performance.instances().size(), 1u);
        // amount 0.2 rad (11.5 degrees, AsapRealizer's unit) is past the nod entry's 6: its AU.
        EXPECT_EQ(nod.at_line(2).name, "54@57.3");
        EXPECT_GT(nod.at_line(2).envelope.start.count(), 0.0);
    }
    {
        SPOKEN_OR_SKIP(idle, "asap_bmlscripts__blink_and_breathe.xml");
        EXPECT_TRUE(idle.result.performance.instances().empty());
    }
}

}  // namespace
}  // namespace mien
