#pragma once

#include <array>
#include <vector>

#include "blend/blend_rules.h"
#include "facs/au_frame.h"
#include "schedule/performance.h"

namespace mien {

// A source of AU values for one channel that is not made of scheduled instances, such as a
// lip-sync track sampled by its own coarticulation model. It adds into the channel's frame.
class ChannelSource {
  public:
    virtual ~ChannelSource() = default;
    virtual void add_to(Seconds t, AuFrame& channel_frame) const = 0;
};

// Samples a performance into the face's AuFrame: channels (Performance::sample_channels with
// the rules' track rules, plus any extra sources), then the mixer and the blender. Holds only
// references: the performance, rules and sources must outlive it. Never allocates; one sampler
// per thread.
class PerformanceSampler {
  public:
    PerformanceSampler(const Performance& performance, const BlendRules& rules)
        : performance_(performance), rules_(rules) {}
    // A temporary would be gone before the first sample (found by ASan in a test).
    PerformanceSampler(const Performance&, BlendRules&&) = delete;
    PerformanceSampler(Performance&&, const BlendRules&) = delete;

    // Adds a source to a channel (not owned).
    void add_source(Channel channel, const ChannelSource& source);

    AuFrame sample(Seconds t) const;
    // The channels as they enter the mixer (before overrides), for plots and tests.
    void sample_channels(Seconds t, ChannelFrames& frames) const;

  private:
    const Performance& performance_;
    const BlendRules& rules_;
    std::array<std::vector<const ChannelSource*>, kChannelCount> sources_{};
};

// Frames at `fps` from 0 to the performance's end inclusive: frame i is at i / fps seconds
// (OpenFace numbers frames from 1 and stamps frame i + 1 with that time).
std::vector<AuFrame> sample_frames(const PerformanceSampler& sampler, Seconds duration, double fps);

}  // namespace mien
