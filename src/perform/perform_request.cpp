#include "perform/perform_request.h"

#include <charconv>

namespace mien {
namespace {

bool parse_number(std::string_view text, double& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size();
}

}  // namespace

std::string set_perform_option(std::string_view name, std::string_view value,
                               PerformRequest& request) {
    const std::string text(value);
    if (name == "lexicon") {
        request.lexicon_directory = text;
    } else if (name == "rules") {
        request.rules_path = text;
    } else if (name == "idle") {
        if (value != "on" && value != "off")
            return "idle is 'on' or 'off', not '" + text + "'";
        request.idle = value == "on";
    } else if (name == "seed") {
        std::uint64_t seed = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), seed);
        if (error != std::errc{} || end != value.data() + value.size()) {
            return "the seed is a whole number, not '" + text + "'";
        }
        request.seed = seed;
    } else if (name == "rate") {
        double rate = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), rate);
        if (error != std::errc{} || end != value.data() + value.size() ||
            !(rate >= 40 && rate <= 600)) {  // so that nan is out of range too
            return "the rate is words per minute between 40 and 600, not '" + text + "'";
        }
        request.words_per_minute = rate;
    } else if (name == "speech") {
        if (value != "on" && value != "off")
            return "speech is 'on' or 'off', not '" + text + "'";
        request.speech = value == "on";
    } else if (name == "lips") {
        if (value != "speech" && value != "bml")
            return "the lips follow 'speech' or 'bml', not '" + text + "'";
        request.lips_from_bml = value == "bml";
    } else if (name == "face-id") {
        int face = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), face);
        if (error != std::errc{} || end != value.data() + value.size() || face < 0)
            return "the face id is a whole number, 0 or more, not '" + text + "'";
        request.capture.face_id = face;
    } else if (name == "min-confidence") {
        double confidence = 0;
        if (!parse_number(value, confidence) || !(confidence >= 0 && confidence <= 1))
            return "the confidence threshold is a number from 0 to 1, not '" + text + "'";
        request.capture.min_confidence = confidence;
    } else if (name == "smooth") {
        double milliseconds = 0;
        if (!parse_number(value, milliseconds) || !(milliseconds >= 0 && milliseconds <= 10000))
            return "smoothing is a width in milliseconds from 0 (off) to 10000, not '" + text + "'";
        request.capture.smoothing = Seconds{milliseconds / 1000.0};
    } else if (name == "capture-fps") {
        double fps = 0;
        if (!parse_number(value, fps) || !(fps >= 1 && fps <= 1000))
            return "the capture's frame rate is 1 to 1000 frames per second, not '" + text + "'";
        request.capture.fps = fps;
        request.capture.fps_given = true;
    } else {
        return "unknown option '" + std::string(name) + "'";
    }
    return {};
}

}  // namespace mien
