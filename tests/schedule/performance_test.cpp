#include "schedule/performance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "schedule/random_sequence.h"
#include "support/built_performance.h"

namespace mien {
namespace {

ExpressionInstance instance(double start, double apex_start, double apex_end, double end,
                            std::vector<InstanceAu> aus,
                            FaceRegion region = FaceRegion::lower_face) {
    ExpressionInstance i;
    i.name = "test";
    i.region = region;
    i.envelope = {Seconds{start}, Seconds{apex_start}, Seconds{apex_end}, Seconds{end}};
    i.aus = std::move(aus);
    return i;
}

TrackRules all(OverlapRule rule) {
    TrackRules rules;
    for (Channel c : kChannels) {
        for (FaceRegion r : kRegions)
            rules.set(c, r, rule);
    }
    return rules;
}

AuFrame expression_at(const Performance& p, double t, const TrackRules& rules) {
    ChannelFrames frames;
    p.sample_channels(Seconds{t}, rules, frames);
    return frames[channel_index(Channel::expression)];
}

// Two instances: A (12 at 1.0) fully up over [1, 3], B (12 at 0.4, 15 at 0.6) over [2, 4].
Performance two_overlapping() {
    PerformanceDraft draft;
    draft.instances.push_back(instance(0.5, 1.0, 3.0, 3.5, {{12, 1.0f, 1.0f}}));
    draft.instances.push_back(instance(1.5, 2.0, 4.0, 4.5, {{12, 0.4f, 0.4f}, {15, 0.6f, 0.6f}}));
    return test::built(std::move(draft));
}

TEST(Performance, BlendAveragesFullyOverlappingInstances) {
    const Performance p = two_overlapping();
    const AuFrame f = expression_at(p, 2.5, all(OverlapRule::blend));
    EXPECT_NEAR(f.get(12, Side::left), 0.7, 1e-6);  // (1.0 + 0.4) / 2
    EXPECT_NEAR(f.get(15, Side::left), 0.3, 1e-6);  // (0 + 0.6) / 2
    // Alone, an instance plays as it is, scaled by its weight.
    const AuFrame alone = expression_at(p, 1.5, all(OverlapRule::blend));
    EXPECT_NEAR(alone.get(12, Side::left), 1.0, 1e-6);
    const Envelope a{Seconds{0.5}, Seconds{1.0}, Seconds{3.0}, Seconds{3.5}};
    EXPECT_NEAR(expression_at(p, 0.7, all(OverlapRule::blend)).get(12, Side::left),
                a.weight(Seconds{0.7}), 1e-6);
}

TEST(Performance, BlendWithPartialWeightsFollowsTheFormula) {
    const Performance p = two_overlapping();
    const double t = 1.7;  // A at full weight, B rising
    const Envelope b{Seconds{1.5}, Seconds{2.0}, Seconds{4.0}, Seconds{4.5}};
    const double wb = b.weight(Seconds{t});
    const double union_weight = 1.0 - (1.0 - 1.0) * (1.0 - wb);
    const double expected12 = (1.0 * 1.0 + wb * 0.4) / (1.0 + wb) * union_weight;
    const double expected15 = (wb * 0.6) / (1.0 + wb) * union_weight;
    const AuFrame f = expression_at(p, t, all(OverlapRule::blend));
    EXPECT_NEAR(f.get(12, Side::left), expected12, 1e-6);
    EXPECT_NEAR(f.get(15, Side::left), expected15, 1e-6);
}

TEST(Performance, ReplaceLetsTheNewerInstanceCoverTheOlder) {
    const Performance p = two_overlapping();
    const AuFrame full = expression_at(p, 2.5, all(OverlapRule::replace));
    EXPECT_NEAR(full.get(12, Side::left), 0.4, 1e-6);
    EXPECT_NEAR(full.get(15, Side::left), 0.6, 1e-6);
    const Envelope b{Seconds{1.5}, Seconds{2.0}, Seconds{4.0}, Seconds{4.5}};
    const double wb = b.weight(Seconds{1.7});
    const AuFrame partial = expression_at(p, 1.7, all(OverlapRule::replace));
    EXPECT_NEAR(partial.get(12, Side::left), 1.0 * (1 - wb) + wb * 0.4, 1e-6);
}

TEST(Performance, MaxKeepsTheLargerValuePerAu) {
    const Performance p = two_overlapping();
    const AuFrame f = expression_at(p, 2.5, all(OverlapRule::max));
    EXPECT_NEAR(f.get(12, Side::left), 1.0, 1e-6);
    EXPECT_NEAR(f.get(15, Side::left), 0.6, 1e-6);
}

TEST(Performance, AnInstanceCanOverrideItsTracksRule) {
    PerformanceDraft draft;
    draft.instances.push_back(instance(0.5, 1.0, 3.0, 3.5, {{12, 1.0f, 1.0f}}));
    ExpressionInstance b = instance(1.5, 2.0, 4.0, 4.5, {{15, 0.6f, 0.6f}});
    b.rule = OverlapRule::max;
    draft.instances.push_back(b);
    const Performance p = test::built(std::move(draft));
    const AuFrame f = expression_at(p, 2.5, all(OverlapRule::blend));
    EXPECT_NEAR(f.get(12, Side::left), 1.0, 1e-6);  // not diluted: B folds in by max
    EXPECT_NEAR(f.get(15, Side::left), 0.6, 1e-6);
}

TEST(Performance, RegionsCoOccurWithoutDiluting) {
    PerformanceDraft draft;
    draft.instances.push_back(instance(0.5, 1.0, 3.0, 3.5, {{12, 1.0f, 1.0f}}));
    draft.instances.push_back(
        instance(0.5, 1.0, 3.0, 3.5, {{1, 0.5f, 0.5f}, {2, 0.5f, 0.5f}}, FaceRegion::upper_face));
    const Performance p = test::built(std::move(draft));
    const AuFrame f = expression_at(p, 2.0, all(OverlapRule::blend));
    EXPECT_NEAR(f.get(12, Side::left), 1.0, 1e-6);
    EXPECT_NEAR(f.get(1, Side::left), 0.5, 1e-6);
}

// The documented fold, written out naively over every instance (no buckets, doubles).
std::array<double, kAuCount> reference_fold(const std::vector<ExpressionInstance>& sorted, double t,
                                            OverlapRule rule) {
    std::array<double, kAuCount> sum{};
    double total = 0, coverage = 0;
    for (const ExpressionInstance& i : sorted) {
        const double w = i.envelope.weight(Seconds{t});
        if (w <= 0)
            continue;
        std::array<double, kAuCount> a{};
        for (const InstanceAu& x : i.aus)
            a[static_cast<std::size_t>(au_slot(x.au))] = x.left;
        if (rule == OverlapRule::blend) {
            for (std::size_t s = 0; s < kAuCount; ++s)
                sum[s] += w * a[s];
            total += w;
        } else {
            const double scale = total > 0 ? coverage / total : 0;
            for (std::size_t s = 0; s < kAuCount; ++s) {
                const double v = sum[s] * scale;
                sum[s] =
                    rule == OverlapRule::replace ? v * (1 - w) + w * a[s] : std::max(v, w * a[s]);
            }
            total = coverage + w - coverage * w;
        }
        coverage = coverage + w - coverage * w;
    }
    const double scale = total > 0 ? coverage / total : 0;
    for (double& v : sum)
        v = std::min(1.0, v * scale);
    return sum;
}

TEST(Performance, BucketedSamplingMatchesTheNaiveFold) {
    RandomSequence random(7);
    std::vector<ExpressionInstance> instances;
    for (int i = 0; i < 60; ++i) {
        const double start = random.uniform(0, 30);
        const double rise = random.uniform(0.04, 1.0);
        const double hold = random.uniform(0, 3.0);
        const double decay = random.uniform(0.04, 1.0);
        std::vector<InstanceAu> aus;
        for (int au : {1, 12, 15, 26}) {
            if (random.uniform() < 0.6) {
                const auto v = static_cast<float>(random.uniform(0.1, 1.0));
                aus.push_back({au, v, v});
            }
        }
        instances.push_back(
            instance(start, start + rise, start + rise + hold, start + rise + hold + decay, aus));
    }
    PerformanceDraft draft;
    draft.instances = instances;
    const Performance p = test::built(std::move(draft));
    const std::vector<ExpressionInstance> sorted(p.instances().begin(), p.instances().end());
    for (OverlapRule rule : {OverlapRule::blend, OverlapRule::replace, OverlapRule::max}) {
        for (int k = 0; k <= 3400; ++k) {
            const double t = k * 0.01;
            const AuFrame f = expression_at(p, t, all(rule));
            const auto expected = reference_fold(sorted, t, rule);
            for (int au : {1, 12, 15, 26}) {
                ASSERT_NEAR(f.get(au, Side::left), expected[static_cast<std::size_t>(au_slot(au))],
                            2e-5)
                    << overlap_rule_name(rule) << " t=" << t << " AU" << au;
            }
        }
    }
}

TEST(Performance, NeutralAtTheEndAndOutside) {
    PerformanceDraft draft;
    draft.timeline.end = Seconds{3};
    draft.instances.push_back(instance(0.5, 1.0, 3.0, 3.5, {{12, 1.0f, 1.0f}}));
    add_idle_life(draft, {});
    const Performance p = test::built(std::move(draft));
    EXPECT_EQ(p.duration(), Seconds{3.5} + kNeutralTail);
    ChannelFrames frames;
    for (Seconds t : {p.duration(), p.duration() + Seconds{1}, Seconds{-1}}) {
        p.sample_channels(t, {}, frames);
        for (const AuFrame& f : frames)
            EXPECT_TRUE(f.is_neutral()) << t.count();
    }
}

TEST(Performance, BuildRefusesWhatItUsedToMend) {
    // Each a draft no pass of mien makes: build says where, and builds nothing.
    const SourceFilePtr file = make_source("made.mien", "Hello {smile} there.");
    auto refused = [&](ExpressionInstance instance) {
        instance.name = "smile";
        instance.file = file;
        instance.source = Span{6, 13};
        PerformanceDraft draft;
        draft.instances.push_back(std::move(instance));
        const PerformanceBuild build = Performance::build(std::move(draft));
        EXPECT_FALSE(build.ok());
        EXPECT_EQ(count_severity(build.diagnostics, Severity::error), 1)
            << format_diagnostics(build.diagnostics);
        return build.diagnostics.empty() ? std::string()
                                         : format_diagnostic(build.diagnostics[0], {false, false});
    };
    EXPECT_NE(refused(instance(2.0, 1.0, 0.5, 3.0, {{12, 1.0f, 1.0f}}))
                  .find("made.mien:1:7: error: the instance of 'smile''s envelope is out of order"),
              std::string::npos);
    EXPECT_NE(refused(instance(0.0, 0.5, 1.0, 1.5, {{40, 1.0f, 1.0f}}))
                  .find("moves AU40, which mien does not know"),
              std::string::npos);
    EXPECT_NE(refused(instance(0.0, 0.5, 1.0, 1.5, {{12, 2.0f, -1.0f}}))
                  .find("gives AU12 an intensity outside 0..1"),
              std::string::npos);
    EXPECT_NE(refused(instance(0.0, 0.5, std::nan(""), 1.5, {{12, 1.0f, 1.0f}}))
                  .find("has a time that is not finite"),
              std::string::npos);
    // The draft that was mended before is built as given once it is valid.
    PerformanceDraft valid;
    valid.instances.push_back(instance(0.5, 1.0, 2.0, 3.0, {{12, 1.0f, 0.0f}}));
    const PerformanceBuild build = Performance::build(std::move(valid));
    ASSERT_TRUE(build.ok());
    EXPECT_EQ(build.performance->instances()[0].aus[0], (InstanceAu{12, 1.0f, 0.0f}));
}

TEST(Performance, KeyCurvesJoinTheExpressionChannelAndRelease) {
    PerformanceDraft draft;
    AuCurve curve;
    curve.au = 7;
    curve.curve = KeyCurve({0.0, 1.0}, {0.0, 0.8}, InterpolationMethod::linear);
    curve.release_start = Seconds{1.0};
    curve.release_end = Seconds{1.4};
    draft.curves.push_back(curve);
    const Performance p = test::built(std::move(draft));
    EXPECT_NEAR(expression_at(p, 0.5, {}).get(7, Side::left), 0.4, 1e-6);
    EXPECT_NEAR(expression_at(p, 1.0, {}).get(7, Side::left), 0.8, 1e-6);
    EXPECT_NEAR(expression_at(p, 1.2, {}).get(7, Side::left), 0.4, 1e-6);
    EXPECT_EQ(expression_at(p, 1.4, {}).get(7, Side::left), 0.0f);
    EXPECT_EQ(p.duration(), Seconds{1.4} + kNeutralTail);
}

}  // namespace
}  // namespace mien
