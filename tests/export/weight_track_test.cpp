#include "export/weight_track.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mien {
namespace {

// Two targets at `fps`: the first a ramp up and down, the second a sine.
WeightTrack sampled(std::size_t keys, double fps) {
    WeightTrack track;
    track.target_count = 2;
    for (std::size_t k = 0; k < keys; ++k) {
        const double t = static_cast<double>(k) / fps;
        track.times.push_back(Seconds(t));
        track.weights.push_back(static_cast<float>(t < 1.0 ? t : std::max(0.0, 2.0 - t)));
        track.weights.push_back(static_cast<float>(0.5 + 0.5 * std::sin(3.0 * t)));
    }
    return track;
}

TEST(WeightTrack, AFrameTrackHasAKeyPerFrameAtTheRate) {
    const WeightTrack track =
        frame_weight_track(3, 4, 25.0, [](std::size_t k, std::span<float> weights) {
            ASSERT_EQ(weights.size(), 3u);
            for (std::size_t i = 0; i < weights.size(); ++i)
                weights[i] = static_cast<float>(10 * k + i);
        });
    EXPECT_EQ(track.target_count, 3u);
    ASSERT_EQ(track.key_count(), 4u);
    EXPECT_DOUBLE_EQ(track.times[3].count(), 3 / 25.0);
    EXPECT_EQ(track.key(2)[1], 21.0f);
    EXPECT_EQ(track.weights.size(), 12u);
}

TEST(WeightTrack, InterpolatesLinearlyAndHoldsOutside) {
    WeightTrack track;
    track.target_count = 1;
    track.times = {Seconds(0), Seconds(1), Seconds(3)};
    track.weights = {0.0f, 1.0f, 0.0f};
    EXPECT_FLOAT_EQ(track.weight_at(0, Seconds(0.25)), 0.25f);
    EXPECT_FLOAT_EQ(track.weight_at(0, Seconds(2)), 0.5f);
    EXPECT_FLOAT_EQ(track.weight_at(0, Seconds(-1)), 0.0f);
    EXPECT_FLOAT_EQ(track.weight_at(0, Seconds(9)), 0.0f);
    EXPECT_FLOAT_EQ(track.weight_at(1, Seconds(1)), 0.0f) << "no such target";
}

TEST(WeightTrack, ToleranceZeroKeepsOnlyTheCornersOfStraightLines) {
    WeightTrack track;
    track.target_count = 1;
    for (int k = 0; k <= 20; ++k) {
        track.times.push_back(Seconds(k * 0.1));
        track.weights.push_back(k <= 10 ? 0.0f : 1.0f);  // flat, a step between 10 and 11, flat
    }
    const WeightTrack kept = drop_redundant_keys(track, 0.0f);
    ASSERT_EQ(kept.key_count(), 4u);
    EXPECT_DOUBLE_EQ(kept.times[0].count(), 0.0);
    EXPECT_DOUBLE_EQ(kept.times[1].count(), 1.0);
    EXPECT_NEAR(kept.times[2].count(), 1.1, 1e-12);
    EXPECT_DOUBLE_EQ(kept.times[3].count(), 2.0);
}

TEST(WeightTrack, EveryFrameLeftOutIsWithinTheTolerance) {
    const WeightTrack track = sampled(121, 60.0);
    for (float tolerance : {0.0005f, 0.002f, 0.01f}) {
        const WeightTrack kept = drop_redundant_keys(track, tolerance);
        EXPECT_LT(kept.key_count(), track.key_count());
        EXPECT_EQ(kept.times.front(), track.times.front());
        EXPECT_EQ(kept.times.back(), track.times.back());
        for (std::size_t k = 0; k < track.key_count(); ++k) {
            for (std::size_t t = 0; t < 2; ++t)
                EXPECT_LE(std::abs(kept.weight_at(t, track.times[k]) - track.key(k)[t]),
                          tolerance + 1e-6f);
        }
    }
    // A larger tolerance never needs more keys.
    EXPECT_LE(drop_redundant_keys(track, 0.01f).key_count(),
              drop_redundant_keys(track, 0.002f).key_count());
}

TEST(WeightTrack, ShortTracksStayWhole) {
    EXPECT_EQ(drop_redundant_keys(WeightTrack{}, 0.1f).key_count(), 0u);
    EXPECT_EQ(drop_redundant_keys(sampled(1, 30.0), 0.1f).key_count(), 1u);
    EXPECT_EQ(drop_redundant_keys(sampled(2, 30.0), 0.1f).key_count(), 2u);
}

}  // namespace
}  // namespace mien
