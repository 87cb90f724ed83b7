#include "schedule/performance_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mien {
namespace {

std::string seconds(Seconds t, int width = 0) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%*.3f", width, t.count());
    return buffer;
}

// The width of a column of times: eight characters ("   9.800", " 120.000") while every time is
// below 1000 s, else one more than the longest, so that columns never run together.
int time_width(const Performance& performance) {
    double latest = performance.duration().count();
    for (const TimedWord& word : performance.timeline().words)
        latest = std::max(latest, word.end.count());
    for (const ExpressionInstance& instance : performance.instances())
        latest = std::max(latest, instance.envelope.end.count());
    for (const AuCurve& curve : performance.curves())
        latest = std::max(latest, curve.release_end.count());
    return std::max(8, static_cast<int>(seconds(Seconds(latest)).size()) + 1);
}

int percent(float value) {
    return static_cast<int>(std::lround(value * 100.0f));
}

std::string location(const ExpressionInstance& instance) {
    if (!instance.file)
        return "-";
    const LineColumn lc = instance.file->line_column(instance.source.begin);
    return std::to_string(lc.line) + ":" + std::to_string(lc.column);
}

std::string padded(std::string text, std::size_t width) {
    if (text.size() < width)
        text.append(width - text.size(), ' ');
    return text;
}

}  // namespace

std::string format_instance_aus(const ExpressionInstance& instance) {
    std::string code;
    auto term = [&](const char* side, int au, float value) {
        if (!code.empty())
            code += '+';
        code += side;
        code += std::to_string(au) + "@" + std::to_string(percent(value));
    };
    for (const InstanceAu& a : instance.aus) {
        if (percent(a.left) == percent(a.right)) {
            term("", a.au, a.left);
        } else {
            if (a.left > 0.0f)
                term("L", a.au, a.left);
            if (a.right > 0.0f)
                term("R", a.au, a.right);
        }
    }
    return code.empty() ? "-" : code;
}

std::string summarise_performance(const Performance& performance, const SummaryOptions& options) {
    std::ostringstream out;
    const int width = time_width(performance);
    std::size_t per_channel[kChannelCount] = {};
    for (const ExpressionInstance& instance : performance.instances()) {
        ++per_channel[channel_index(instance.channel)];
    }
    out << "performance";
    if (!performance.name().empty())
        out << " '" << performance.name() << "'";
    out << ": " << seconds(performance.duration()) << " s, " << performance.timeline().words.size()
        << " words, " << per_channel[channel_index(Channel::expression)] << " expressions, ";
    if (per_channel[channel_index(Channel::speech)] > 0) {
        out << per_channel[channel_index(Channel::speech)] << " viseme instances, ";
    }
    out << per_channel[channel_index(Channel::idle)] << " blinks, drift "
        << (performance.drift().is_active() ? "on" : "off");
    if (!performance.curves().empty())
        out << ", " << performance.curves().size() << " key curves";
    out << '\n';

    if (options.words && !performance.timeline().words.empty()) {
        out << "words:\n";
        for (const TimedWord& word : performance.timeline().words) {
            out << seconds(word.start, width) << seconds(word.end, width) << "  " << word.text
                << '\n';
        }
    }
    out << "instances:\n";
    const auto heading = [&](const char* name) { return std::string(width - 8, ' ') + name; };
    out << heading("   start") << heading("   apex>") << heading("   <apex") << heading("     end")
        << "  " << padded("region", 11) << padded("channel", 11) << padded("from", 8)
        << padded("name", 17) << "AUs at apex\n";
    for (const ExpressionInstance& instance : performance.instances()) {
        if (instance.channel == Channel::idle && !options.idle_instances)
            continue;
        const Envelope& e = instance.envelope;
        out << seconds(e.start, width) << seconds(e.apex_start, width) << seconds(e.apex_end, width)
            << seconds(e.end, width) << "  "
            << padded(std::string(region_name(instance.region)), 11)
            << padded(std::string(channel_name(instance.channel)), 11)
            << padded(location(instance), 8) << padded(instance.name, 16) << ' '
            << format_instance_aus(instance);
        if (instance.rule)
            out << "  (" << overlap_rule_name(*instance.rule) << ")";
        out << '\n';
    }
    for (const AuCurve& curve : performance.curves()) {
        out << "curve AU" << curve.au
            << (curve.side == Side::left    ? "L"
                : curve.side == Side::right ? "R"
                                            : "")
            << ": " << curve.curve.times().size() << " keys, "
            << interpolation_name(curve.curve.method()) << ", release"
            << seconds(curve.release_start, width) << " to" << seconds(curve.release_end, width)
            << '\n';
    }
    return out.str();
}

}  // namespace mien
