#include "cli/arguments.h"

#include <charconv>
#include <cmath>

#include "source/closest_names.h"

namespace mien::cli {

bool Arguments::has(std::string_view name) const {
    return flags.count(name) > 0 || values.count(name) > 0;
}

std::optional<std::string> Arguments::value(std::string_view name) const {
    auto it = values.find(name);
    if (it == values.end())
        return std::nullopt;
    return it->second;
}

std::vector<std::string> Arguments::values_of(std::string_view name) const {
    auto it = repeated.find(name);
    return it == repeated.end() ? std::vector<std::string>{} : it->second;
}

std::optional<Arguments> parse_arguments(std::span<const std::string> args,
                                         std::span<const OptionSpec> specs, std::string& error) {
    Arguments parsed;
    bool options_ended = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (options_ended || arg.size() < 2 || arg[0] != '-' || (arg[1] >= '0' && arg[1] <= '9')) {
            parsed.positional.push_back(arg);
            continue;
        }
        if (arg == "--") {
            options_ended = true;
            continue;
        }
        std::string name = arg;
        std::optional<std::string> inline_value;
        if (auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
            name = arg.substr(0, eq);
            inline_value = arg.substr(eq + 1);
        }
        const OptionSpec* spec = nullptr;
        for (const OptionSpec& s : specs) {
            if (s.name == name || (!s.alias.empty() && s.alias == name))
                spec = &s;
        }
        if (!spec) {
            std::vector<std::string> names;
            for (const OptionSpec& s : specs)
                names.emplace_back(s.name);
            error = "unknown option '" + name + "'";
            const std::string suggestion = did_you_mean(closest_names(name, names));
            if (!suggestion.empty())
                error += "; " + suggestion;
            return std::nullopt;
        }
        const std::string key(spec->name);
        if (!spec->takes_value) {
            if (inline_value) {
                error = "option '" + key + "' takes no value";
                return std::nullopt;
            }
            parsed.flags.insert(key);
            continue;
        }
        if (inline_value) {
            parsed.values[key] = *inline_value;
        } else if (i + 1 < args.size()) {
            parsed.values[key] = args[++i];
        } else {
            error = "option '" + key + "' needs a value";
            return std::nullopt;
        }
        parsed.repeated[key].push_back(parsed.values[key]);
    }
    return parsed;
}

namespace {

// std::from_chars for doubles and ints, whole text or nothing.
template <typename Number>
bool parse_whole(std::string_view text, Number& value) {
    if (text.empty())
        return false;
    const auto [end, problem] = std::from_chars(text.data(), text.data() + text.size(), value);
    return problem == std::errc() && end == text.data() + text.size();
}

}  // namespace

bool parse_size(std::string_view text, int low, int high, int& width, int& height) {
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos)
        return false;
    int w = 0, h = 0;
    if (!parse_whole(text.substr(0, x), w) || !parse_whole(text.substr(x + 1), h))
        return false;
    if (w < low || h < low || w > high || h > high)
        return false;
    width = w;
    height = h;
    return true;
}

bool parse_time(std::string_view text, double& seconds) {
    double minutes = 0.0;
    if (const std::size_t colon = text.find(':'); colon != std::string_view::npos) {
        if (!parse_whole(text.substr(0, colon), minutes) || minutes < 0.0)
            return false;
        text = text.substr(colon + 1);
    }
    double scale = 1.0;
    if (text.ends_with("ms")) {
        scale = 0.001;
        text.remove_suffix(2);
    } else if (text.ends_with("s")) {
        text.remove_suffix(1);
    }
    double value = 0.0;
    if (!parse_whole(text, value) || value < 0.0 || !std::isfinite(value))
        return false;
    seconds = minutes * 60.0 + value * scale;
    return true;
}

bool parse_count(std::string_view text, int low, int high, int& value) {
    int parsed = 0;
    if (!parse_whole(text, parsed) || parsed < low || parsed > high)
        return false;
    value = parsed;
    return true;
}

}  // namespace mien::cli
