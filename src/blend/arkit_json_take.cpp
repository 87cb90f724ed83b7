#include "blend/arkit_json_take.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "source/closest_names.h"
#include "source/json_string.h"
#include "source/limits.h"

namespace mien {
namespace {

// A JSON value with the span of its text, for located errors. An array of numbers only (a
// frame's weights) keeps them flat, with where each begins, so that a take of 100,000 frames
// costs a few bytes a weight.
struct Json {
    enum class Kind { null, boolean, number, string, array, object };
    Kind kind = Kind::null;
    Span span{};
    double number = 0;
    std::string text;                    // a string's value
    std::vector<Json> items;             // an array's, when not all numbers
    std::vector<double> numbers;         // an array's, while all numbers
    std::vector<std::size_t> number_at;  // where each of `numbers` begins
    // An object's members, in order, as two lists: a vector of pairs holding Json would need Json
    // complete where it is declared (clang's libstdc++ refuses it; a vector of Json may not).
    std::vector<std::string> member_names;
    std::vector<Json> member_values;

    const Json* member(std::string_view key) const {
        for (std::size_t i = 0; i < member_names.size(); ++i) {
            if (member_names[i] == key)
                return &member_values[i];
        }
        return nullptr;
    }
    std::size_t size() const { return items.empty() ? numbers.size() : items.size(); }
};

const char* kind_name(Json::Kind kind) {
    switch (kind) {
        case Json::Kind::null:
            return "null";
        case Json::Kind::boolean:
            return "true or false";
        case Json::Kind::number:
            return "a number";
        case Json::Kind::string:
            return "a string";
        case Json::Kind::array:
            return "an array";
        case Json::Kind::object:
            return "an object";
    }
    return "a value";
}

// JSON (RFC 8259) by recursive descent; the first mistake stops it, located.
class JsonParser {
  public:
    explicit JsonParser(std::string_view text) : text_(text) {}

    std::optional<Json> parse(std::string& error, std::size_t& at) {
        if (text_.substr(0, 3) == "\xEF\xBB\xBF")
            pos_ = 3;
        Json value;
        if (!value_into(value, 0) ||
            (blanks(), pos_ != text_.size() && fail("text after the JSON value"))) {
            error = error_;
            at = error_at_;
            return std::nullopt;
        }
        return value;
    }

  private:
    static constexpr int kDeepest = 64;

    bool fail(std::string message) {
        if (error_.empty()) {
            error_ = std::move(message);
            error_at_ = std::min(pos_, text_.size());
        }
        return false;
    }
    void blanks() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                       text_[pos_] == '\n' || text_[pos_] == '\r'))
            ++pos_;
    }
    bool literal(std::string_view word) {
        if (text_.substr(pos_, word.size()) != word)
            return fail("expected a JSON value");
        pos_ += word.size();
        return true;
    }
    bool value_into(Json& out, int depth) {
        blanks();
        if (pos_ >= text_.size())
            return fail("the JSON ends where a value was expected");
        out.span.begin = pos_;
        bool ok = true;
        switch (text_[pos_]) {
            case '{':
                ok = object_into(out, depth);
                break;
            case '[':
                ok = array_into(out, depth);
                break;
            case '"':
                out.kind = Json::Kind::string;
                ok = string_into(out.text);
                break;
            case 't':
                out.kind = Json::Kind::boolean;
                ok = literal("true");
                break;
            case 'f':
                out.kind = Json::Kind::boolean;
                ok = literal("false");
                break;
            case 'n':
                ok = literal("null");
                break;
            default:
                out.kind = Json::Kind::number;
                ok = number_into(out.number);
        }
        out.span.end = pos_;
        return ok;
    }
    bool number_into(double& out) {
        const std::size_t begin = pos_;
        const auto digits = [&] {
            const std::size_t from = pos_;
            while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9')
                ++pos_;
            return pos_ > from;
        };
        if (pos_ < text_.size() && text_[pos_] == '-')
            ++pos_;
        if (!digits())
            return fail("expected a JSON value");
        if (pos_ < text_.size() && text_[pos_] == '.') {
            ++pos_;
            if (!digits())
                return fail("expected digits after the decimal point");
        }
        if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
            ++pos_;
            if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-'))
                ++pos_;
            if (!digits())
                return fail("expected the exponent's digits");
        }
        const auto [end, ec] = std::from_chars(text_.data() + begin, text_.data() + pos_, out);
        if (ec != std::errc() || !std::isfinite(out)) {
            pos_ = begin;
            return fail("a number too large for a double");
        }
        (void)end;
        return true;
    }
    bool string_into(std::string& out) {
        const JsonStringRead read = read_json_string(text_.substr(pos_ + 1), out);
        if (!read.ok) {
            if (read.unclosed) {
                pos_ = text_.size();
                return fail("the JSON ends inside a string (a '\"' missing?)");
            }
            pos_ += 1 + read.error_span.begin;
            return fail(read.error);
        }
        pos_ += 1 + read.close + 1;
        return true;
    }
    bool array_into(Json& out, int depth) {
        if (depth >= kDeepest)
            return fail("arrays and objects nested deeper than 64");
        out.kind = Json::Kind::array;
        ++pos_;
        blanks();
        if (pos_ < text_.size() && text_[pos_] == ']') {
            ++pos_;
            return true;
        }
        while (true) {
            Json item;
            if (!value_into(item, depth + 1))
                return false;
            if (item.kind == Json::Kind::number && out.items.empty()) {
                out.numbers.push_back(item.number);
                out.number_at.push_back(item.span.begin);
            } else {
                // Not all numbers: the ones before become items too.
                for (std::size_t i = 0; i < out.numbers.size(); ++i) {
                    Json n;
                    n.kind = Json::Kind::number;
                    n.number = out.numbers[i];
                    n.span = {out.number_at[i], out.number_at[i]};
                    out.items.push_back(std::move(n));
                }
                out.numbers.clear();
                out.number_at.clear();
                out.items.push_back(std::move(item));
            }
            blanks();
            if (pos_ < text_.size() && text_[pos_] == ',') {
                ++pos_;
                continue;
            }
            if (pos_ < text_.size() && text_[pos_] == ']') {
                ++pos_;
                return true;
            }
            return fail("expected ',' or ']' in the array");
        }
    }
    bool object_into(Json& out, int depth) {
        if (depth >= kDeepest)
            return fail("arrays and objects nested deeper than 64");
        out.kind = Json::Kind::object;
        ++pos_;
        blanks();
        if (pos_ < text_.size() && text_[pos_] == '}') {
            ++pos_;
            return true;
        }
        while (true) {
            blanks();
            if (pos_ >= text_.size() || text_[pos_] != '"')
                return fail("expected a member's name in quotes");
            std::string key;
            if (!string_into(key))
                return false;
            blanks();
            if (pos_ >= text_.size() || text_[pos_] != ':')
                return fail("expected ':' after the member's name");
            ++pos_;
            Json value;
            if (!value_into(value, depth + 1))
                return false;
            out.member_names.push_back(std::move(key));
            out.member_values.push_back(std::move(value));
            blanks();
            if (pos_ < text_.size() && text_[pos_] == ',') {
                ++pos_;
                continue;
            }
            if (pos_ < text_.size() && text_[pos_] == '}') {
                ++pos_;
                return true;
            }
            return fail("expected ',' or '}' in the object");
        }
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::string error_;
    std::size_t error_at_ = 0;
};

std::vector<std::string> all_shape_names() {
    std::vector<std::string> out;
    for (std::string_view name : arkit_shape_names())
        out.emplace_back(name);
    return out;
}

std::vector<std::string> all_rotation_names() {
    std::vector<std::string> out;
    for (std::string_view name : live_link_rotation_names())
        out.emplace_back(name);
    return out;
}

std::string number_text(double value) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

// Reads one of the two layouts from the parsed root into a LiveLinkTable.
class TakeReader {
  public:
    TakeReader(const SourceFilePtr& file, LiveLinkRead& out) : file_(file), out_(out) {}

    void read(const Json& root) {
        if (root.kind != Json::Kind::object) {
            error(root.span,
                  std::string("an ARKit take in JSON is an object, not ") + kind_name(root.kind),
                  kLayouts);
            return;
        }
        if (root.member("facsNames") || root.member("weightMat"))
            read_audio2face(root);
        else if (root.member("format"))
            read_mien(root);
        else
            error({root.span.begin, root.span.begin + 1},
                  "a JSON object of no ARKit take layout mien reads", kLayouts);
        if (!table_.frames.empty() && !failed_) {
            if (clamped_ > 0) {
                warning(first_clamped_,
                        std::to_string(clamped_) + (clamped_ == 1 ? " weight" : " weights") +
                            " outside 0..1 held at the nearer end",
                        "ARKit's weights are 0..1; the first is here");
            }
            out_.table = std::move(table_);
        }
    }

  private:
    static constexpr const char* kLayouts =
        "mien reads NVIDIA Audio2Face's export (\"exportFps\", \"facsNames\", \"weightMat\") and "
        "its own `tracks --arkit-json` (\"format\": \"mien-arkit 1\"): docs/arkit.md";

    void diagnose(Severity severity, Span span, std::string message, std::string hint) {
        Diagnostic d = severity == Severity::error
                           ? make_error(file_, span, std::move(message), std::move(hint))
                           : make_warning(file_, span, std::move(message), std::move(hint));
        d.severity = severity;
        out_.diagnostics.push_back(std::move(d));
        failed_ = failed_ || severity == Severity::error;
    }
    void error(Span span, std::string message, std::string hint = {}) {
        diagnose(Severity::error, span, std::move(message), std::move(hint));
    }
    void warning(Span span, std::string message, std::string hint = {}) {
        diagnose(Severity::warning, span, std::move(message), std::move(hint));
    }
    void note(Span span, std::string message) {
        Diagnostic d;
        d.severity = Severity::note;
        d.file = file_;
        d.span = {span.begin, span.begin};
        d.message = std::move(message);
        out_.diagnostics.push_back(std::move(d));
    }

    // The member `key` of `object` of the kind asked for, or an error at the object.
    const Json* required(const Json& object, std::string_view key, Json::Kind kind) {
        const Json* value = object.member(key);
        if (!value) {
            error({object.span.begin, object.span.begin + 1},
                  "the take has no \"" + std::string(key) + "\" member", kLayouts);
            return nullptr;
        }
        if (value->kind != kind) {
            error(value->span, "\"" + std::string(key) + "\" must be " + kind_name(kind) +
                                   ", not " + kind_name(value->kind));
            return nullptr;
        }
        return value;
    }
    std::optional<double> rate(const Json& object, std::string_view key) {
        const Json* fps = required(object, key, Json::Kind::number);
        if (!fps)
            return std::nullopt;
        if (!(fps->number > 0 && fps->number <= 1000)) {
            error(fps->span, "\"" + std::string(key) +
                                 "\" must be above 0 and at most 1000 frames per second");
            return std::nullopt;
        }
        return fps->number;
    }
    // Each name's shape (or, with `rotations`, rotation) index; errors for the others.
    std::vector<std::size_t> indices(const Json& names, bool rotations) {
        std::vector<std::size_t> out;
        std::set<std::size_t> seen;
        if (!names.numbers.empty()) {
            error(names.span, "the names must be strings");
            return out;
        }
        for (const Json& name : names.items) {
            if (name.kind != Json::Kind::string) {
                error(name.span,
                      std::string("a name must be a string, not ") + kind_name(name.kind));
                continue;
            }
            const auto index =
                rotations ? live_link_rotation_index(name.text) : arkit_shape_index(name.text);
            if (!index) {
                error(name.span,
                      "'" + name.text + "' is no ARKit " + (rotations ? "rotation" : "blend shape"),
                      did_you_mean(closest_names(
                          name.text, rotations ? all_rotation_names() : all_shape_names())));
                continue;
            }
            if (!seen.insert(*index).second) {
                error(name.span, "'" + name.text + "' is named twice");
                continue;
            }
            out.push_back(*index);
        }
        return out;
    }
    // A row of numbers as weights (held to 0..1) or rotations (radians, within ±π).
    bool row_into(const Json& row, const std::vector<std::size_t>& indices, bool rotations,
                  ArkitFrame& frame, const char* what) {
        if (row.kind != Json::Kind::array || !row.items.empty()) {
            error(row.span, std::string(what) + " must be an array of numbers");
            return false;
        }
        if (row.numbers.size() != indices.size()) {
            error(row.span, std::string(what) + " has " + std::to_string(row.numbers.size()) +
                                " values for " + std::to_string(indices.size()) + " names");
            return false;
        }
        for (std::size_t k = 0; k < indices.size(); ++k) {
            double value = row.numbers[k];
            const Span at{row.number_at[k], row.number_at[k] + 1};
            if (rotations) {
                if (std::fabs(value) > std::numbers::pi + 1e-6) {
                    error(at, "a rotation of " + number_text(value) + " is beyond ±π",
                          "rotations are radians");
                    return false;
                }
                frame.rotations[indices[k]] = static_cast<float>(value);
                continue;
            }
            if (value < 0 || value > 1) {
                if (clamped_++ == 0)
                    first_clamped_ = at;
                value = std::clamp(value, 0.0, 1.0);
            }
            frame.shapes[indices[k]] = static_cast<float>(value);
        }
        return true;
    }
    void set_channels(const std::vector<std::size_t>& shapes,
                      const std::vector<std::size_t>& rotations) {
        for (std::size_t s : shapes)
            table_.has_shape[s] = true;
        const auto has = [&](std::string_view name) {
            const std::size_t index = *live_link_rotation_index(name);
            return std::find(rotations.begin(), rotations.end(), index) != rotations.end();
        };
        table_.has_head = has("HeadYaw") && has("HeadPitch") && has("HeadRoll");
        table_.has_eyes =
            has("LeftEyeYaw") && has("LeftEyePitch") && has("RightEyeYaw") && has("RightEyePitch");
    }
    // A frame's time from the take's start: within the longest performance mien makes (the
    // rate and the times come from the file).
    bool within_a_day(double time, Span frame) {
        if (time <= kLongestPerformanceSeconds)
            return true;
        error({frame.begin, frame.begin + 1},
              "this frame is " + number_text(time) + " s into the take, past 24 hours",
              "a take is at most 24 hours long: check the rate and the frames' times");
        return false;
    }
    void count_check(const Json& object, std::string_view key, std::size_t found,
                     const char* what) {
        const Json* count = object.member(key);
        if (count &&
            (count->kind != Json::Kind::number || count->number != static_cast<double>(found)))
            warning(count->span, "\"" + std::string(key) + "\" is not the " + what + " found (" +
                                     std::to_string(found) + ")");
    }

    void read_audio2face(const Json& root) {
        const std::optional<double> fps = rate(root, "exportFps");
        const Json* names = required(root, "facsNames", Json::Kind::array);
        const Json* rows = required(root, "weightMat", Json::Kind::array);
        if (!fps || !names || !rows)
            return;
        const std::vector<std::size_t> shapes = indices(*names, false);
        if (failed_)
            return;
        table_.header = names->span;
        table_.fps = *fps;
        set_channels(shapes, {});
        if (!rows->numbers.empty()) {
            error(rows->span, "\"weightMat\" must be an array of rows, one per frame");
            return;
        }
        for (std::size_t i = 0; i < rows->items.size() && !failed_; ++i) {
            ArkitFrame frame;
            const double time = static_cast<double>(i) / *fps;
            if (!within_a_day(time, rows->items[i].span))
                return;
            if (row_into(rows->items[i], shapes, false, frame, "a row of \"weightMat\"")) {
                table_.times.push_back(time);
                table_.frames.push_back(frame);
            }
        }
        if (failed_)
            return;
        if (rows->items.empty()) {
            error(rows->span, "\"weightMat\" has no frames");
            return;
        }
        count_check(root, "numFrames", rows->items.size(), "count of weightMat's rows");
        count_check(root, "numPoses", shapes.size(), "count of facsNames");
        const Json* joints = root.member("joints");
        if (joints && joints->size() > 0)
            note(joints->span,
                 "the joints' rotations and translations are not read: the head and "
                 "eyes come from the shapes alone");
    }

    void read_mien(const Json& root) {
        const Json* format = required(root, "format", Json::Kind::string);
        if (!format)
            return;
        if (format->text != "mien-arkit 1") {
            error(format->span, "'" + format->text + "' is no format mien reads", kLayouts);
            return;
        }
        const std::optional<double> fps = rate(root, "fps");
        const Json* shape_names = required(root, "shapes", Json::Kind::array);
        const Json* frames = required(root, "frames", Json::Kind::array);
        if (!fps || !shape_names || !frames)
            return;
        const std::vector<std::size_t> shapes = indices(*shape_names, false);
        std::vector<std::size_t> rotations;
        if (const Json* names = root.member("rotations"))
            rotations = indices(*names, true);
        if (failed_)
            return;
        table_.header = shape_names->span;
        table_.fps = *fps;
        set_channels(shapes, rotations);
        if (!frames->numbers.empty()) {
            error(frames->span, "\"frames\" must be an array of objects, one per frame");
            return;
        }
        std::optional<double> first;
        for (std::size_t i = 0; i < frames->items.size() && !failed_; ++i) {
            const Json& object = frames->items[i];
            if (object.kind != Json::Kind::object) {
                error(object.span,
                      std::string("a frame must be an object, not ") + kind_name(object.kind));
                return;
            }
            ArkitFrame frame;
            const Json* weights = required(object, "shapes", Json::Kind::array);
            if (!weights || !row_into(*weights, shapes, false, frame, "a frame's \"shapes\""))
                return;
            if (!rotations.empty()) {
                const Json* angles = required(object, "rotations", Json::Kind::array);
                if (!angles ||
                    !row_into(*angles, rotations, true, frame, "a frame's \"rotations\""))
                    return;
            }
            double time = static_cast<double>(i) / *fps;
            if (const Json* given = object.member("time")) {
                if (given->kind != Json::Kind::number) {
                    error(given->span, "a frame's \"time\" must be a number of seconds");
                    return;
                }
                first = first.value_or(given->number);
                time = given->number - *first;
                if (!table_.times.empty() && !(time > table_.times.back())) {
                    error(given->span, "this frame's time (" + number_text(given->number) +
                                           " s) is not after the last one's");
                    return;
                }
            }
            if (!within_a_day(time, object.span))
                return;
            table_.times.push_back(time);
            table_.frames.push_back(frame);
        }
        if (!failed_ && frames->items.empty())
            error(frames->span, "\"frames\" has no frames");
    }

    const SourceFilePtr& file_;
    LiveLinkRead& out_;
    LiveLinkTable table_;
    bool failed_ = false;
    std::size_t clamped_ = 0;
    Span first_clamped_{};
};

}  // namespace

LiveLinkRead read_arkit_json_take(const SourceFilePtr& file) {
    LiveLinkRead out;
    std::string message;
    std::size_t at = 0;
    const std::optional<Json> root = JsonParser(file->text()).parse(message, at);
    if (!root) {
        out.diagnostics.push_back(make_error(file, {at, std::min(at + 1, file->text().size())},
                                             "malformed JSON: " + message));
        return out;
    }
    TakeReader(file, out).read(*root);
    sort_diagnostics(out.diagnostics);
    return out;
}

bool is_arkit_json_take(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos || text[first] != '{')
        return false;
    const std::string_view head = text.substr(0, 64 * 1024);
    if (head.find("\"facsNames\"") != std::string_view::npos)
        return true;
    const std::size_t format = head.find("\"format\"");
    if (format == std::string_view::npos)
        return false;
    const std::size_t value = head.find_first_not_of(" \t\r\n:", format + 8);
    return value != std::string_view::npos && head.substr(value, 14) == "\"mien-arkit 1\"";
}

}  // namespace mien
