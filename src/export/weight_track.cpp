#include "export/weight_track.h"

#include <algorithm>
#include <cmath>

namespace mien {

float WeightTrack::weight_at(std::size_t target, Seconds t) const {
    if (times.empty() || target >= target_count)
        return 0.0f;
    if (t <= times.front())
        return key(0)[target];
    if (t >= times.back())
        return key(times.size() - 1)[target];
    const auto after = std::upper_bound(times.begin(), times.end(), t);
    const std::size_t b = static_cast<std::size_t>(after - times.begin()), a = b - 1;
    const double f = (t - times[a]) / (times[b] - times[a]);
    return static_cast<float>(key(a)[target] + f * (key(b)[target] - key(a)[target]));
}

namespace {

// Whether every key strictly between `a` and `b` lies within `tolerance` of the line from a to b,
// in every target.
bool line_holds(const WeightTrack& track, std::size_t a, std::size_t b, float tolerance) {
    const double span = (track.times[b] - track.times[a]).count();
    const float* wa = track.key(a);
    const float* wb = track.key(b);
    for (std::size_t k = a + 1; k < b; ++k) {
        const double f = (track.times[k] - track.times[a]).count() / span;
        const float* wk = track.key(k);
        for (std::size_t t = 0; t < track.target_count; ++t) {
            if (std::abs(wa[t] + f * (wb[t] - wa[t]) - wk[t]) > tolerance)
                return false;
        }
    }
    return true;
}

}  // namespace

WeightTrack drop_redundant_keys(const WeightTrack& track, float tolerance) {
    WeightTrack kept;
    kept.target_count = track.target_count;
    const std::size_t n = track.key_count();
    auto keep = [&](std::size_t k) {
        kept.times.push_back(track.times[k]);
        kept.weights.insert(kept.weights.end(), track.key(k), track.key(k) + track.target_count);
    };
    if (n == 0)
        return kept;
    // Greedy: from each kept key, reach as far as the line still holds; the key before the first
    // that breaks it is kept next.
    std::size_t anchor = 0;
    keep(anchor);
    while (anchor + 1 < n) {
        std::size_t reach = anchor + 1;
        while (reach + 1 < n && line_holds(track, anchor, reach + 1, tolerance))
            ++reach;
        keep(reach);
        anchor = reach;
    }
    return kept;
}

WeightTrack frame_weight_track(
    std::size_t target_count, std::size_t frame_count, double fps,
    const std::function<void(std::size_t frame, std::span<float> weights)>& weights_of) {
    WeightTrack track;
    track.target_count = target_count;
    track.times.reserve(frame_count);
    track.weights.resize(frame_count * target_count);
    for (std::size_t k = 0; k < frame_count; ++k) {
        track.times.push_back(Seconds(static_cast<double>(k) / fps));
        weights_of(k, std::span<float>(track.weights.data() + k * target_count, target_count));
    }
    return track;
}

}  // namespace mien
