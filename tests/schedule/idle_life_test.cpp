#include "schedule/idle_life.h"

#include <gtest/gtest.h>

#include "schedule/performance.h"
#include "support/built_performance.h"

namespace mien {
namespace {

ExpressionInstance wide_eyes(double start, double end) {
    ExpressionInstance i;
    i.name = "surprise";
    i.region = FaceRegion::eyes;
    i.envelope = {Seconds{start}, Seconds{start + 0.2}, Seconds{end - 0.2}, Seconds{end}};
    i.aus = {{5, 0.8f, 0.8f}};
    return i;
}

TEST(IdleLife, BlinksAreDeterministicForASeed) {
    IdleOptions options;
    options.seed = 42;
    const auto a = schedule_blinks({}, Seconds{120}, options);
    const auto b = schedule_blinks({}, Seconds{120}, options);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].envelope.start, b[i].envelope.start);
    }
    options.seed = 43;
    const auto c = schedule_blinks({}, Seconds{120}, options);
    EXPECT_NE(a.front().envelope.start, c.front().envelope.start);
}

TEST(IdleLife, BlinkRateIsPhysiologicalAndIntervalsVary) {
    IdleOptions options;
    const auto blinks = schedule_blinks({}, Seconds{600}, options);
    const double per_minute = static_cast<double>(blinks.size()) / 10.0;
    EXPECT_GT(per_minute, 14.0);
    EXPECT_LT(per_minute, 20.0);
    double shortest = 1e9, longest = 0;
    for (std::size_t i = 1; i < blinks.size(); ++i) {
        const double gap = (blinks[i].envelope.start - blinks[i - 1].envelope.start).count();
        shortest = std::min(shortest, gap);
        longest = std::max(longest, gap);
        EXPECT_GE(gap, 0.8) << i;
    }
    EXPECT_GT(longest, 2.5 * shortest);
    for (const ExpressionInstance& blink : blinks) {
        EXPECT_EQ(blink.channel, Channel::idle);
        EXPECT_EQ(blink.aus[0].au, 45);
        EXPECT_LT(blink.envelope.end, Seconds{600});
    }
}

TEST(IdleLife, NoBlinkWhileTheEyesAreWidened) {
    const std::vector<ExpressionInstance> expressions = {wide_eyes(2.0, 9.0), wide_eyes(20, 31)};
    const auto blinks = schedule_blinks(expressions, Seconds{60}, {});
    ASSERT_FALSE(blinks.empty());
    for (const ExpressionInstance& blink : blinks) {
        for (const ExpressionInstance& e : expressions) {
            const bool overlaps =
                blink.envelope.start < e.envelope.end && blink.envelope.end > e.envelope.start;
            EXPECT_FALSE(overlaps) << blink.envelope.start.count();
        }
    }
}

TEST(IdleLife, OffMeansNoBlinksAndNoDrift) {
    IdleOptions options;
    options.enabled = false;
    EXPECT_TRUE(schedule_blinks({}, Seconds{60}, options).empty());
    EXPECT_FALSE(make_idle_drift(options, Seconds{60}).is_active());
}

TEST(IdleLife, DriftIsSmallSmoothAndEndsNeutral) {
    IdleOptions options;
    const IdleDrift drift = make_idle_drift(options, Seconds{30});
    double previous_turn = 0.0;
    double largest = 0.0;
    for (int i = 0; i <= 30000; ++i) {
        const Seconds t{i / 1000.0};
        AuFrame frame;
        drift.add_to(t, frame);
        const double turn = frame.get(52, Side::both) - frame.get(51, Side::both);
        EXPECT_LE(std::abs(turn - previous_turn), 0.001) << t.count();
        previous_turn = turn;
        for (int au : {51, 52, 53, 54, 55, 56})
            largest = std::max<double>(largest, frame.get(au, Side::both));
        EXPECT_LE(frame.get(61, Side::both), options.gaze_drift + 1e-6);
    }
    EXPECT_GT(largest, 0.01);
    EXPECT_LE(largest, options.head_drift + 1e-6);
    AuFrame end;
    drift.add_to(Seconds{30}, end);
    EXPECT_TRUE(end.is_neutral());
}

TEST(IdleLife, AddedToADraftWithinItsEnd) {
    PerformanceDraft draft;
    draft.timeline.end = Seconds{20};
    draft.instances.push_back(wide_eyes(3, 6));
    add_idle_life(draft, {});
    ASSERT_TRUE(draft.end.has_value());
    EXPECT_EQ(*draft.end, Seconds{20} + kNeutralTail);
    EXPECT_GT(draft.instances.size(), 3u);
    const Performance p = test::built(std::move(draft));
    EXPECT_EQ(p.duration(), Seconds{20} + kNeutralTail);
}

}  // namespace
}  // namespace mien
