#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace mien {

using Seconds = std::chrono::duration<double>;

// The weights of a set of morph targets over time, as an animation stores them: key times and,
// per key, one weight per target (key-major: weights[key * target_count + target]). Between keys
// a weight is interpolated linearly.
struct WeightTrack {
    std::size_t target_count = 0;
    std::vector<Seconds> times;  // strictly increasing, from 0
    std::vector<float> weights;  // times.size() * target_count

    std::size_t key_count() const { return times.size(); }
    const float* key(std::size_t k) const { return weights.data() + k * target_count; }
    // The weight of `target` at `t` as a player interpolates it (held before the first and after
    // the last key).
    float weight_at(std::size_t target, Seconds t) const;
};

// A track keyed at every frame: `frame_count` keys 1/fps seconds apart from time 0, key k's
// `target_count` weights written by `weights_of(k, weights)`.
WeightTrack frame_weight_track(
    std::size_t target_count, std::size_t frame_count, double fps,
    const std::function<void(std::size_t frame, std::span<float> weights)>& weights_of);

// The same track with the keys left out that linear interpolation between the keys kept
// reproduces within `tolerance` (every weight of every frame left out is within it), so a track
// sampled at a fixed rate becomes one keyed where it changes. Keeps the first and the last key;
// tolerance 0 drops only keys that lie exactly on the line between their neighbours.
WeightTrack drop_redundant_keys(const WeightTrack& track, float tolerance);

}  // namespace mien
