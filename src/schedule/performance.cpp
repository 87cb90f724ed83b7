#include "schedule/performance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mien {
namespace {

Seconds content_end(const PerformanceDraft& draft) {
    Seconds end = draft.timeline.end;
    for (const ExpressionInstance& instance : draft.instances) {
        end = std::max(end, instance.envelope.end);
    }
    for (const AuCurve& curve : draft.curves)
        end = std::max(end, curve.release_end);
    return end;
}

bool finite(Seconds t) {
    return std::isfinite(t.count());
}

Diagnostic draft_error(const SourceFilePtr& file, Span span, std::string message) {
    Diagnostic d = make_error(file, span, std::move(message),
                              "this is a defect of the pass that made the performance, not of "
                              "the input: please report it with the file");
    return d;
}

}  // namespace

Seconds natural_end(const PerformanceDraft& draft) {
    return content_end(draft) + kNeutralTail;
}

std::optional<Diagnostic> performance_length_error(const PerformanceDraft& draft) {
    const Seconds end = natural_end(draft);
    if (end <= kLongestPerformance)
        return std::nullopt;
    // What crosses the limit: the first word that ends past it, else the earliest-starting
    // instance or curve that does (an .anim item with a huge LENGTH, an emblem's duration).
    SourceFilePtr file;
    Span span;
    bool found = false;
    for (const TimedWord& word : draft.timeline.words) {
        if (!(word.end <= kLongestPerformance)) {
            file = draft.file;
            span = word.source;
            found = true;
            break;
        }
    }
    Seconds earliest{std::numeric_limits<double>::infinity()};
    if (!found) {
        for (const ExpressionInstance& instance : draft.instances) {
            if (instance.file && !(instance.envelope.end <= kLongestPerformance) &&
                instance.envelope.start < earliest) {
                earliest = instance.envelope.start;
                file = instance.file;
                span = instance.source;
            }
        }
        for (const AuCurve& curve : draft.curves) {
            if (curve.file && !(curve.release_end <= kLongestPerformance) &&
                curve.release_end < earliest) {
                earliest = curve.release_end;
                file = curve.file;
                span = curve.source;
            }
        }
    }
    if (!file)
        file = draft.file;
    char hours[32];
    std::snprintf(hours, sizeof hours, "%.4g", end.count() / 3600.0);
    return make_error(std::move(file), span,
                      std::string("the performance would last ") + hours +
                          " hours, more than the 24 hours mien makes",
                      "check the times and lengths written here; a performance of more than a "
                      "day is a mistake in a number");
}

void add_idle_life(PerformanceDraft& draft, const IdleOptions& options) {
    // Bounded even for a draft nobody checked with performance_length_error: blinks are
    // scheduled up to the end, one every few seconds.
    const Seconds natural = natural_end(draft);
    const Seconds end =
        std::min(std::max(draft.end.value_or(Seconds{0}),
                          natural <= kLongestPerformance ? natural : kLongestPerformance),
                 kLongestPerformance);
    draft.end = end;
    if (!options.enabled)
        return;
    std::vector<ExpressionInstance> blinks = schedule_blinks(draft.instances, end, options);
    for (ExpressionInstance& blink : blinks)
        draft.instances.push_back(std::move(blink));
    draft.drift = make_idle_drift(options, end);
}

std::vector<Diagnostic> draft_errors(const PerformanceDraft& draft) {
    std::vector<Diagnostic> errors;
    for (const ExpressionInstance& instance : draft.instances) {
        const Envelope& e = instance.envelope;
        const std::string what = "the instance of '" + instance.name + "'";
        if (!finite(e.start) || !finite(e.apex_start) || !finite(e.apex_end) || !finite(e.end))
            errors.push_back(draft_error(instance.file, instance.source,
                                         what + " has a time that is not finite"));
        else if (!e.is_ordered())
            errors.push_back(draft_error(instance.file, instance.source,
                                         what + "'s envelope is out of order (start " +
                                             std::to_string(e.start.count()) + " s, apex " +
                                             std::to_string(e.apex_start.count()) + " to " +
                                             std::to_string(e.apex_end.count()) + " s, end " +
                                             std::to_string(e.end.count()) + " s)"));
        for (const InstanceAu& a : instance.aus) {
            if (au_slot(a.au) < 0)
                errors.push_back(draft_error(
                    instance.file, instance.source,
                    what + " moves AU" + std::to_string(a.au) + ", which mien does not know"));
            else if (!(a.left >= 0.0f && a.left <= 1.0f && a.right >= 0.0f && a.right <= 1.0f))
                errors.push_back(draft_error(
                    instance.file, instance.source,
                    what + " gives AU" + std::to_string(a.au) + " an intensity outside 0..1 (" +
                        std::to_string(a.left) + " left, " + std::to_string(a.right) + " right)"));
        }
    }
    for (const AuCurve& curve : draft.curves) {
        const std::string what = "the curve of AU" + std::to_string(curve.au);
        if (au_slot(curve.au) < 0)
            errors.push_back(
                draft_error(curve.file, curve.source, what + ": mien does not know that AU"));
        if (!finite(curve.release_start) || !finite(curve.release_end) ||
            curve.release_end < curve.release_start)
            errors.push_back(draft_error(curve.file, curve.source,
                                         what + "'s release does not end after it starts"));
    }
    if (auto too_long = performance_length_error(draft))
        errors.push_back(std::move(*too_long));
    else if (draft.end && !(*draft.end <= kLongestPerformance))
        errors.push_back(draft_error(draft.file, {},
                                     "the performance is set to end after the longest one mien "
                                     "makes (24 hours)"));
    return errors;
}

PerformanceBuild Performance::build(PerformanceDraft draft) {
    PerformanceBuild built;
    built.diagnostics = draft_errors(draft);
    if (!built.diagnostics.empty())
        return built;
    Performance p;
    p.name_ = std::move(draft.name);
    p.end_ = draft.end ? std::max(*draft.end, content_end(draft)) : natural_end(draft);
    // The time index has a bucket per kBucketSeconds of the performance, bounded because
    // draft_errors refused anything longer than the longest performance.
    p.file_ = std::move(draft.file);
    p.drift_ = draft.drift;

    std::stable_sort(draft.instances.begin(), draft.instances.end(),
                     [](const ExpressionInstance& a, const ExpressionInstance& b) {
                         return a.envelope.start < b.envelope.start;
                     });
    p.instances_ = std::move(draft.instances);
    p.timeline_ = std::move(draft.timeline);
    p.curves_ = std::move(draft.curves);

    const std::size_t buckets =
        static_cast<std::size_t>(std::ceil(p.end_.count() / kBucketSeconds)) + 1;
    for (Channel channel : kChannels) {
        for (FaceRegion region : kRegions) {
            Track track;
            track.channel = channel;
            track.region = region;
            std::vector<std::vector<std::uint32_t>> per_bucket;  // made for a track in use
            for (const ExpressionInstance& instance : p.instances_) {
                if (instance.channel != channel || instance.region != region)
                    continue;
                if (per_bucket.empty())
                    per_bucket.resize(buckets);
                const auto index = static_cast<std::uint32_t>(track.start.size());
                const Envelope& e = instance.envelope;
                track.start.push_back(e.start.count());
                track.apex_start.push_back(e.apex_start.count());
                track.apex_end.push_back(e.apex_end.count());
                track.end.push_back(e.end.count());
                track.rule.push_back(instance.rule ? static_cast<std::uint8_t>(*instance.rule)
                                                   : kTrackRule);
                track.au_first.push_back(static_cast<std::uint32_t>(track.au_slot.size()));
                track.au_count.push_back(static_cast<std::uint32_t>(instance.aus.size()));
                for (const InstanceAu& a : instance.aus) {
                    track.au_slot.push_back(static_cast<std::uint8_t>(au_slot(a.au)));
                    track.au_left.push_back(a.left);
                    track.au_right.push_back(a.right);
                }
                const double first = std::max(0.0, e.start.count()) / kBucketSeconds;
                const double last = std::max(0.0, e.end.count()) / kBucketSeconds;
                const std::size_t b0 = std::min(buckets - 1, static_cast<std::size_t>(first));
                const std::size_t b1 = std::min(buckets - 1, static_cast<std::size_t>(last));
                for (std::size_t b = b0; b <= b1; ++b)
                    per_bucket[b].push_back(index);
            }
            if (track.start.empty())
                continue;
            track.bucket_first.reserve(buckets + 1);
            for (const auto& items : per_bucket) {
                track.bucket_first.push_back(static_cast<std::uint32_t>(track.bucket_items.size()));
                track.bucket_items.insert(track.bucket_items.end(), items.begin(), items.end());
            }
            track.bucket_first.push_back(static_cast<std::uint32_t>(track.bucket_items.size()));
            p.tracks_.push_back(std::move(track));
        }
    }
    built.performance = std::move(p);
    return built;
}

void Performance::sample_track(const Track& track, double t, OverlapRule track_rule,
                               AuFrame& out) const {
    const std::size_t buckets = track.bucket_first.size() - 1;
    const auto bucket = static_cast<std::size_t>(t / kBucketSeconds);
    if (bucket >= buckets)
        return;

    // The fold's state (docs/scheduling.md): per touched AU and side the weighted sum `sum`, and
    // the total weight `total` and union `coverage` of the instances folded so far. The track's
    // value is sum * coverage / total.
    std::array<float, kAuCount> sum_left;
    std::array<float, kAuCount> sum_right;
    std::array<std::uint8_t, kAuCount> touched;
    std::array<bool, kAuCount> is_touched{};
    std::size_t touched_count = 0;
    double total = 0.0;
    double coverage = 0.0;
    auto touch = [&](std::uint8_t slot) {
        if (!is_touched[slot]) {
            is_touched[slot] = true;
            sum_left[slot] = 0.0f;
            sum_right[slot] = 0.0f;
            touched[touched_count++] = slot;
        }
    };

    for (std::uint32_t item = track.bucket_first[bucket]; item < track.bucket_first[bucket + 1];
         ++item) {
        const std::uint32_t i = track.bucket_items[item];
        const double w = envelope_weight(t, track.start[i], track.apex_start[i], track.apex_end[i],
                                         track.end[i]);
        if (w <= 0.0)
            continue;
        const auto rule =
            track.rule[i] == kTrackRule ? track_rule : static_cast<OverlapRule>(track.rule[i]);
        const std::uint32_t first = track.au_first[i];
        const std::uint32_t last = first + track.au_count[i];
        const auto wf = static_cast<float>(w);
        if (rule == OverlapRule::blend) {
            for (std::uint32_t k = first; k < last; ++k) {
                const std::uint8_t slot = track.au_slot[k];
                touch(slot);
                sum_left[slot] += wf * track.au_left[k];
                sum_right[slot] += wf * track.au_right[k];
            }
            total += w;
        } else {
            // Resolve the state to values first (sum = value, total = coverage), then apply.
            const auto scale = static_cast<float>(total > 0.0 ? coverage / total : 0.0);
            for (std::size_t k = 0; k < touched_count; ++k) {
                sum_left[touched[k]] *= scale;
                sum_right[touched[k]] *= scale;
            }
            if (rule == OverlapRule::replace) {
                for (std::size_t k = 0; k < touched_count; ++k) {
                    sum_left[touched[k]] *= 1.0f - wf;
                    sum_right[touched[k]] *= 1.0f - wf;
                }
                for (std::uint32_t k = first; k < last; ++k) {
                    const std::uint8_t slot = track.au_slot[k];
                    touch(slot);
                    sum_left[slot] += wf * track.au_left[k];
                    sum_right[slot] += wf * track.au_right[k];
                }
            } else {
                for (std::uint32_t k = first; k < last; ++k) {
                    const std::uint8_t slot = track.au_slot[k];
                    touch(slot);
                    sum_left[slot] = std::max(sum_left[slot], wf * track.au_left[k]);
                    sum_right[slot] = std::max(sum_right[slot], wf * track.au_right[k]);
                }
            }
            total = coverage + w - coverage * w;
        }
        coverage = coverage + w - coverage * w;
    }
    if (touched_count == 0)
        return;
    const auto scale = static_cast<float>(total > 0.0 ? coverage / total : 0.0);
    for (std::size_t k = 0; k < touched_count; ++k) {
        const std::uint8_t slot = touched[k];
        out.left[slot] = std::max(out.left[slot], std::min(1.0f, sum_left[slot] * scale));
        out.right[slot] = std::max(out.right[slot], std::min(1.0f, sum_right[slot] * scale));
    }
}

void Performance::sample_channels(Seconds time, const TrackRules& rules,
                                  ChannelFrames& frames) const {
    for (AuFrame& frame : frames)
        frame = AuFrame{};
    const double t = time.count();
    if (t < 0.0 || t > end_.count())
        return;
    for (const Track& track : tracks_) {
        sample_track(track, t, rules.of(track.channel, track.region),
                     frames[channel_index(track.channel)]);
    }
    AuFrame& expression = frames[channel_index(Channel::expression)];
    for (const AuCurve& curve : curves_) {
        double value = curve.curve(t);
        if (time > curve.release_start) {
            const double length = (curve.release_end - curve.release_start).count();
            value *= length > 0.0 ? 1.0 - ease((time - curve.release_start).count() / length) : 0.0;
        }
        const int slot = au_slot(curve.au);
        if (slot < 0 || value <= 0.0)
            continue;
        const auto s = static_cast<std::size_t>(slot);
        const auto v = static_cast<float>(value);
        if (curve.side != Side::right)
            expression.left[s] = std::max(expression.left[s], v);
        if (curve.side != Side::left)
            expression.right[s] = std::max(expression.right[s], v);
    }
    drift_.add_to(time, frames[channel_index(Channel::idle)]);
}

}  // namespace mien
