#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "facs/au_frame.h"
#include "facs/facs_code.h"
#include "schedule/channel.h"
#include "schedule/expression_instance.h"
#include "schedule/idle_life.h"
#include "schedule/interpolation.h"
#include "schedule/track_rules.h"
#include "source/diagnostic.h"
#include "source/limits.h"
#include "source/source_file.h"
#include "timing/timeline.h"

namespace mien {

// One key-framed AU of a key-frame animation, on the expression channel. After `release_start`
// the curve fades to 0 by `release_end` (eased), so a performance ends neutral even when the
// last key is not 0.
struct AuCurve {
    int au = 0;
    Side side = Side::both;
    KeyCurve curve;  // seconds -> intensity 0..1
    Seconds release_start{0};
    Seconds release_end{0};
    SourceFilePtr file;
    Span source;  // the first key of this AU in its file
};

// The raw, editable form of a performance: passes (scheduler, idle life, .anim loading) add to
// it; Performance::build turns it into the immutable runtime object.
struct PerformanceDraft {
    std::string name;
    Timeline timeline;
    std::vector<ExpressionInstance> instances;
    std::vector<AuCurve> curves;
    IdleDrift drift;
    std::optional<Seconds> end;  // set by add_idle_life; else the natural end
    SourceFilePtr file;
};

// After the last word, instance and curve, the face rests this long before the performance ends,
// so the last frame is neutral.
inline constexpr Seconds kNeutralTail{0.25};

// The latest end of the draft's words, instances and curve releases, plus kNeutralTail.
Seconds natural_end(const PerformanceDraft& draft);

// The longest performance mien makes (source/limits.h): 24 hours.
inline constexpr Seconds kLongestPerformance{kLongestPerformanceSeconds};

// A located error when the draft would play longer than kLongestPerformance (at the word,
// emblem or .anim item that goes past it), else nullopt. Loaders call it before idle life and
// Performance::build; both are bounded by the limit anyway, so an unchecked draft costs no more
// than a day's performance.
std::optional<Diagnostic> performance_length_error(const PerformanceDraft& draft);

// Adds blinks and drift to the draft (nothing when idle life is off) and fixes its end.
void add_idle_life(PerformanceDraft& draft, const IdleOptions& options);

// The AU values of each channel at one instant, before the mixer combines them.
using ChannelFrames = std::array<AuFrame, kChannelCount>;

// Why a draft cannot be built, each error located at the emblem or .anim item that made the
// instance or curve (idle life has no file): an envelope whose times are not finite or not in
// order (start <= apex start <= apex end <= end), an AU mien does not know, an intensity outside
// 0..1 or not a number, a curve release that ends before it starts, and a draft longer than
// kLongestPerformance (performance_length_error). Empty: the draft is valid. Every pass that
// makes a draft keeps to this (the scheduler clamps intensities, as the language promises);
// Performance::build refuses what does not, rather than mending it.
std::vector<Diagnostic> draft_errors(const PerformanceDraft& draft);

class Performance;
struct PerformanceBuild;

// A scheduled performance: immutable, cheap to sample. Sampling never fails and never allocates:
// instances are stored per channel and region track as separate arrays (times, AU targets), with
// a time-bucket index so a sample touches only the instances that play at that time.
class Performance {
  public:
    Performance() = default;
    // The draft as an immutable performance, or no performance and draft_errors' diagnostics.
    static PerformanceBuild build(PerformanceDraft draft);

    const std::string& name() const { return name_; }
    Seconds duration() const { return end_; }
    const Timeline& timeline() const { return timeline_; }
    // Every instance, sorted by start time (ties keep the draft's order).
    std::span<const ExpressionInstance> instances() const { return instances_; }
    std::span<const AuCurve> curves() const { return curves_; }
    const IdleDrift& drift() const { return drift_; }
    const SourceFilePtr& file() const { return file_; }

    // Each channel's AU values at t: the region tracks folded by `rules` (or an instance's own
    // rule), combined across regions by the larger value per AU and side; key-frame curves join
    // the expression channel the same way; drift adds to the idle channel. Zero outside
    // [0, duration()].
    void sample_channels(Seconds t, const TrackRules& rules, ChannelFrames& frames) const;

  private:
    struct Track {
        Channel channel = Channel::expression;
        FaceRegion region = FaceRegion::upper_face;
        // Per instance of the track, in start order.
        std::vector<double> start, apex_start, apex_end, end;
        std::vector<std::uint8_t> rule;  // OverlapRule, or kTrackRule
        std::vector<std::uint32_t> au_first, au_count;
        // Per AU target, indexed through au_first/au_count.
        std::vector<std::uint8_t> au_slot;
        std::vector<float> au_left, au_right;
        // Time buckets of kBucketSeconds: bucket b lists (in start order) every instance that
        // plays somewhere in [b, b + 1) * kBucketSeconds.
        std::vector<std::uint32_t> bucket_first;  // size buckets + 1
        std::vector<std::uint32_t> bucket_items;
    };
    static constexpr std::uint8_t kTrackRule = 0xFF;
    static constexpr double kBucketSeconds = 0.25;

    void sample_track(const Track& track, double t, OverlapRule track_rule, AuFrame& out) const;

    std::string name_;
    Seconds end_{0};
    Timeline timeline_;
    std::vector<ExpressionInstance> instances_;
    std::vector<AuCurve> curves_;
    IdleDrift drift_;
    SourceFilePtr file_;
    std::vector<Track> tracks_;  // only tracks that have instances
};

struct PerformanceBuild {
    std::optional<Performance> performance;  // none when the draft was refused
    std::vector<Diagnostic> diagnostics;     // why it was refused
    bool ok() const { return performance.has_value(); }
};

}  // namespace mien
