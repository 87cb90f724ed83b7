#include "schedule/animation_performance.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "facs/facs_diagnostics.h"
#include "schedule/emblem_placement.h"
#include "source/ascii_case.h"
#include "source/closest_names.h"

namespace mien {
namespace {

bool is_builtin_neutral(std::string_view name) {
    return lower_ascii(name) == "neutral";
}

constexpr std::chrono::milliseconds kNeutralDuration{1000};

// The content of an EXP item, resolved: what it moves and its timing.
struct ResolvedExpression {
    std::string name;
    std::vector<AuActivation> aus;
    FaceRegion region = FaceRegion::upper_face;
    std::chrono::milliseconds duration{1000};
    int onset_percent = 0;
    int offset_percent = 100;
};

bool resolve(const TrackItem& item, const Lexicon& lexicon, const SourceFilePtr& file,
             ResolvedExpression& out, std::vector<Diagnostic>& diagnostics) {
    if (const LexiconEntry* entry = lexicon.find(item.expression)) {
        out = {entry->name,     entry->aus,           entry->effective_region(),
               entry->duration, entry->onset_percent, entry->offset_percent};
        return true;
    }
    if (is_builtin_neutral(item.expression)) {
        out = {"Neutral", {}, FaceRegion::upper_face, kNeutralDuration, 0, 100};
        return true;
    }
    if (looks_like_facs_code(item.expression)) {
        const FacsCode code = parse_facs_code(item.expression);
        if (!code.ok()) {
            append_facs_diagnostics(code, file, item.span.begin, diagnostics);
            return false;
        }
        out = {format_facs_code(code.activations),
               code.activations,
               region_of_activations(code.activations),
               kFacsCodeDuration,
               kFacsCodeOnsetPercent,
               kFacsCodeOffsetPercent};
        return true;
    }
    std::string hint = did_you_mean(closest_names(item.expression, lexicon.names()));
    if (hint.empty())
        hint = "`mien lexicon` lists the dictionary's expressions";
    diagnostics.push_back(make_error(
        file, item.span, "unknown expression '" + item.expression + "'", std::move(hint)));
    return false;
}

void add_key_frames(const AnimationFile& animation, PerformanceDraft& draft) {
    const Seconds duration = std::chrono::duration_cast<Seconds>(
        animation.duration.value_or(std::chrono::milliseconds{1000}));
    struct Keys {
        std::vector<double> times, values;
        Span first;
    };
    std::map<std::pair<int, int>, Keys> per_au;  // (au, side) in a fixed order
    Seconds last_key{0};
    for (const AnimationFrame& frame : animation.frames) {
        const Seconds at = duration * (frame.percent / 100.0);
        last_key = std::max(last_key, at);
        for (const AnimationKey& key : frame.keys) {
            Keys& keys = per_au[{key.au, static_cast<int>(key.side)}];
            if (keys.times.empty())
                keys.first = key.span;
            keys.times.push_back(at.count());
            keys.values.push_back(key.value / 100.0);
        }
    }
    const Seconds release_start = std::max(duration, last_key);
    for (auto& [au_side, keys] : per_au) {
        AuCurve curve;
        curve.au = au_side.first;
        curve.side = static_cast<Side>(au_side.second);
        curve.curve =
            KeyCurve(std::move(keys.times), std::move(keys.values), animation.interpolation);
        curve.release_start = release_start;
        curve.release_end = release_start + kKeyFrameRelease;
        curve.file = animation.file;
        curve.source = keys.first;
        draft.curves.push_back(std::move(curve));
    }
    draft.end = release_start + kKeyFrameRelease + kNeutralTail;
}

void add_tracks(const AnimationFile& animation, const Lexicon& lexicon, PerformanceDraft& draft,
                std::vector<Diagnostic>& diagnostics) {
    for (const AnimationTrack& track : animation.tracks) {
        Seconds now{0};
        for (const TrackItem& item : track.items) {
            ResolvedExpression expression;
            if (!resolve(item, lexicon, animation.file, expression, diagnostics))
                continue;
            const Seconds length = std::chrono::duration_cast<Seconds>(expression.duration) *
                                   (item.length_percent / 100.0);
            if (!expression.aus.empty()) {
                ExpressionInstance instance;
                instance.name = expression.name;
                instance.region = expression.region;
                instance.intensity = item.intensity_percent / 100.0;
                instance.entry_duration = std::chrono::duration_cast<Seconds>(expression.duration);
                const double onset = std::clamp(expression.onset_percent, 0, 100) / 100.0;
                const double offset =
                    std::max(onset, std::clamp(expression.offset_percent, 0, 100) / 100.0);
                instance.envelope = {now, now + length * onset, now + length * offset,
                                     now + length};
                for (const AuActivation& a : expression.aus) {
                    const ActionUnit* unit = find_au(a.au);
                    if (!unit)
                        continue;
                    const auto value =
                        static_cast<float>(std::clamp(a.intensity * instance.intensity, 0.0, 1.0));
                    const Side side = unit->can_be_unilateral ? a.side : Side::both;
                    InstanceAu au{a.au, side != Side::right ? value : 0.0f,
                                  side != Side::left ? value : 0.0f};
                    instance.aus.push_back(au);
                }
                instance.file = animation.file;
                instance.source = item.span;
                draft.instances.push_back(std::move(instance));
            }
            now += length;
        }
    }
}

}  // namespace

AnimationDraft draft_from_animation(const AnimationFile& animation, const Lexicon& lexicon) {
    AnimationDraft result;
    result.draft.name = animation.name;
    result.draft.file = animation.file;
    if (animation.kind == AnimationKind::key_frames) {
        add_key_frames(animation, result.draft);
    } else {
        add_tracks(animation, lexicon, result.draft, result.diagnostics);
    }
    return result;
}

AnimationFile animation_from_performance(const Performance& performance, const Lexicon& lexicon) {
    AnimationFile animation;
    animation.kind = AnimationKind::expression_tracks;
    animation.name = performance.name().empty() ? "Performance" : performance.name();
    // Names in the seed's format are one token.
    std::replace(animation.name.begin(), animation.name.end(), ' ', '_');
    animation.interpolation = InterpolationMethod::linear;
    animation.interpolation_written = true;

    const LexiconEntry* neutral_entry = lexicon.find("Neutral");
    const Seconds neutral_length = std::chrono::duration_cast<Seconds>(
        neutral_entry && neutral_entry->aus.empty() ? neutral_entry->duration : kNeutralDuration);

    std::vector<Seconds> track_end;
    for (const ExpressionInstance& instance : performance.instances()) {
        if (instance.channel != Channel::expression)
            continue;
        const Envelope& e = instance.envelope;
        // The first track free at the instance's start (instances come in start order).
        std::size_t t = 0;
        while (t < track_end.size() && track_end[t] > e.start + Seconds{1e-9})
            ++t;
        if (t == track_end.size()) {
            track_end.push_back(Seconds{0});
            AnimationTrack track;
            track.number = static_cast<int>(t) + 1;
            animation.tracks.push_back(track);
        }
        AnimationTrack& track = animation.tracks[t];
        const Seconds gap = e.start - track_end[t];
        if (gap > Seconds{0.0005}) {
            track.items.push_back({"Neutral", 100.0, 100.0 * gap / neutral_length, {}});
        }
        const double length = instance.entry_duration > Seconds{0}
                                  ? 100.0 * (e.end - e.start) / instance.entry_duration
                                  : 100.0;
        track.items.push_back({instance.name, 100.0 * instance.intensity, length, {}});
        track_end[t] = e.end;
    }
    // Rounded to the writer's three decimals so that reading back gives the same numbers.
    for (AnimationTrack& track : animation.tracks) {
        for (TrackItem& item : track.items) {
            item.intensity_percent =
                std::round(std::min(item.intensity_percent, 100.0) * 1000.0) / 1000.0;
            item.length_percent =
                std::max(0.001, std::round(item.length_percent * 1000.0) / 1000.0);
        }
    }
    return animation;
}

}  // namespace mien
