#pragma once

#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mien::cli {

struct OptionSpec {
    std::string_view name;  // long name with dashes: "--fps"; a short alias may follow in `alias`
    bool takes_value = false;
    std::string_view alias = {};  // "-o"
};

// A verb's command line after parsing: positionals in order, options by their long name.
struct Arguments {
    std::vector<std::string> positional;
    std::map<std::string, std::string, std::less<>> values;
    std::set<std::string, std::less<>> flags;
    // Every value of each option, in order, for options that may repeat (`--allow-path`);
    // `values` keeps the last.
    std::map<std::string, std::vector<std::string>, std::less<>> repeated;

    bool has(std::string_view name) const;
    std::optional<std::string> value(std::string_view name) const;
    std::vector<std::string> values_of(std::string_view name) const;
};

// Accepts `--name value`, `--name=value`, `-o value`, and `--` to end options. On a bad command
// line returns nullopt with `error` set ("unknown option '--fsp'; did you mean '--fps'?").
std::optional<Arguments> parse_arguments(std::span<const std::string> args,
                                         std::span<const OptionSpec> specs, std::string& error);

// Values that several verbs take, each false for anything it does not accept.
// "1280x720" within [low, high] pixels in each direction.
bool parse_size(std::string_view text, int low, int high, int& width, int& height);
// "2.5", "2.5s", "2500ms", "1:02.5" (minutes) in seconds, not negative.
bool parse_time(std::string_view text, double& seconds);
// A whole number within [low, high].
bool parse_count(std::string_view text, int low, int high, int& value);

}  // namespace mien::cli
