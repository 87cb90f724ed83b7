#include "face/wrinkles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <glm/geometric.hpp>

#include "face/data_file.h"
#include "facs/action_unit.h"
#include "source/closest_names.h"
#include "source/line_words.h"

namespace mien {
namespace {

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;
// Depths are written for mien's head, whose eyeball centres are 63 mm apart.
constexpr float kReferenceInterocularMm = 63.0f;

using Word = LineWord;

std::optional<Landmark> landmark_named(std::string_view name) {
    for (std::size_t l = 0; l < kLandmarkCount; ++l) {
        if (landmark_name(static_cast<Landmark>(l)) == name)
            return static_cast<Landmark>(l);
    }
    return std::nullopt;
}

std::vector<std::string> landmark_names() {
    std::vector<std::string> names;
    for (std::size_t l = 0; l < kLandmarkCount; ++l)
        names.emplace_back(landmark_name(static_cast<Landmark>(l)));
    return names;
}

// The same landmark on the other side of the face (itself on the midline).
Landmark mirror_landmark(Landmark l) {
    std::string name(landmark_name(l));
    const auto swap = [&](std::string_view from, std::string_view to) {
        if (name.size() > from.size() && name.ends_with(from)) {
            name.replace(name.size() - from.size(), from.size(), to);
            return true;
        }
        return false;
    };
    if (!swap("_left", "_right"))
        swap("_right", "_left");
    return landmark_named(name).value_or(l);
}

WrinkleSpec mirror_spec(const WrinkleSpec& s) {
    WrinkleSpec m = s;
    m.side = RigSide::right;
    m.at[0] = mirror_landmark(s.at[0]);
    m.at[1] = mirror_landmark(s.at[1]);
    m.offset.x = -s.offset.x;
    m.facing = -s.facing;
    m.direction = std::numbers::pi_v<float> - s.direction;
    return m;
}

class Parser {
  public:
    explicit Parser(SourceFilePtr source) : source_(std::move(source)) {}

    WrinkleDataResult run() {
        const std::string_view text = source_->text();
        bool header_seen = false;
        std::size_t offset = 0;
        int line_number = 0;
        while (offset <= text.size()) {
            std::size_t end = text.find('\n', offset);
            if (end == std::string_view::npos)
                end = text.size();
            ++line_number;
            words_ = split_line_words(text.substr(offset, end - offset), offset);
            line_ = line_number;
            if (!words_.empty()) {
                if (!header_seen) {
                    header_seen = true;
                    if (words_[0].text != "mien-wrinkles" || words_.size() != 2 ||
                        words_[1].text != "1") {
                        error(words_[0], "a wrinkle file starts with the line 'mien-wrinkles 1'",
                              "this file is not a mien wrinkle file, or of a version this mien "
                              "cannot read");
                        break;
                    }
                } else {
                    statement();
                }
            }
            if (end == text.size())
                break;
            offset = end + 1;
        }
        if (!header_seen) {
            result_.diagnostics.push_back(
                make_error(source_, Span{0, 0}, "empty wrinkle file",
                           "a wrinkle file starts with the line 'mien-wrinkles 1'"));
        }
        return std::move(result_);
    }

  private:
    void error(const Word& w, std::string message, std::string hint = {}) {
        result_.diagnostics.push_back(make_error(source_, Span{w.offset, w.offset + w.text.size()},
                                                 std::move(message), std::move(hint)));
    }

    // The number after words_[i] (the key, or the word before the value of `named`), or an
    // error at the key or the word.
    bool number_after(std::size_t i, float& value, std::string_view named = {}) {
        const Word& key = words_[i];
        const std::string_view name = named.empty() ? key.text : named;
        if (i + 1 >= words_.size()) {
            error(key, "'" + std::string(name) + "' needs a number after it");
            return false;
        }
        const Word& w = words_[i + 1];
        if (!finite_float(w.text, value)) {
            error(w, "'" + std::string(name) + "' takes a number; '" + std::string(w.text) +
                         "' is not one");
            return false;
        }
        return true;
    }

    bool positive_after(std::size_t i, float& value, const char* what) {
        if (!number_after(i, value))
            return false;
        if (!(value > 0.0f)) {
            error(words_[i + 1], "'" + std::string(words_[i].text) + "' must be positive", what);
            return false;
        }
        // The patch's axes are divided by these: a length too small to be one (or a subnormal
        // float) would make them infinite.
        if (value < 1e-3f || value > 10.0f) {
            error(words_[i + 1],
                  "'" + std::string(words_[i].text) + "' must be from 0.001 to 10 face units",
                  what);
            return false;
        }
        return true;
    }

    std::optional<Landmark> landmark_at(std::size_t i) {
        if (i >= words_.size()) {
            error(words_[i - 1], "'at' needs a landmark name after it",
                  "one landmark, or two for their midpoint (see docs/face.md, \"Landmarks\")");
            return std::nullopt;
        }
        const Word& w = words_[i];
        if (auto l = landmark_named(w.text))
            return l;
        error(w, "unknown landmark '" + std::string(w.text) + "'",
              did_you_mean(closest_names(w.text, landmark_names())));
        return std::nullopt;
    }

    void statement() {
        const Word& kind = words_[0];
        if (kind.text != "wrinkle") {
            error(kind, "unknown statement '" + std::string(kind.text) + "'",
                  did_you_mean(closest_names(kind.text, {"wrinkle"})));
            return;
        }
        if (words_.size() < 3) {
            error(kind, "a wrinkle needs a name and a side: 'wrinkle NAME left|right|both|mirror'");
            return;
        }
        WrinkleSpec s;
        s.line = line_;
        s.name = std::string(words_[1].text);
        for (const WrinkleSpec& other : result_.data.wrinkles) {
            if (other.name == s.name) {
                error(words_[1], "a wrinkle named '" + s.name + "' is already on line " +
                                     std::to_string(other.line));
                return;
            }
        }
        const Word& side_word = words_[2];
        bool mirror = false;
        if (side_word.text == "left")
            s.side = RigSide::left;
        else if (side_word.text == "right")
            s.side = RigSide::right;
        else if (side_word.text == "both")
            s.side = RigSide::both;
        else if (side_word.text == "mirror")
            s.side = RigSide::left, mirror = true;
        else {
            error(side_word, "unknown side '" + std::string(side_word.text) + "'",
                  did_you_mean(closest_names(side_word.text, {"left", "right", "both", "mirror"})));
            return;
        }
        static const std::vector<std::string> keys{"at",      "offset", "facing", "direction",
                                                   "length",  "width",  "reach",  "spacing",
                                                   "pattern", "depth",  "onset",  "au"};
        bool has_at = false, has_length = false, has_width = false, has_depth = false;
        std::size_t i = 3;
        while (i < words_.size()) {
            const Word key = words_[i];
            float v = 0.0f;
            if (key.text == "at") {
                const auto first = landmark_at(i + 1);
                if (!first)
                    return;
                s.at[0] = s.at[1] = *first;
                i += 2;
                if (i < words_.size() && landmark_named(words_[i].text)) {
                    s.at[1] = *landmark_named(words_[i].text);
                    ++i;
                }
                has_at = true;
            } else if (key.text == "offset") {
                for (int k = 0; k < 3; ++k) {
                    if (i + 1 + k >= words_.size()) {
                        error(key, "'offset' takes 3 numbers (face units: X Y Z), the line has " +
                                       std::to_string(k));
                        return;
                    }
                    float c = 0.0f;
                    if (!number_after(i + k, c, "offset"))
                        return;
                    s.offset[k] = c;
                }
                i += 4;
            } else if (key.text == "facing" || key.text == "direction") {
                if (!number_after(i, v))
                    return;
                (key.text == "facing" ? s.facing : s.direction) = v * kDegree;
                i += 2;
            } else if (key.text == "length" || key.text == "width" || key.text == "reach" ||
                       key.text == "spacing") {
                if (!positive_after(i, v, "a length in face units (the eyes' distance is 1)"))
                    return;
                if (key.text == "length")
                    s.half_length = v, has_length = true;
                else if (key.text == "width")
                    s.half_width = v, has_width = true;
                else if (key.text == "reach")
                    s.reach = v;
                else
                    s.spacing = v;
                i += 2;
            } else if (key.text == "pattern") {
                if (i + 1 >= words_.size()) {
                    error(key, "'pattern' needs a value: lines or dimples");
                    return;
                }
                const Word& p = words_[i + 1];
                if (p.text == "lines")
                    s.pattern = WrinklePattern::lines;
                else if (p.text == "dimples")
                    s.pattern = WrinklePattern::dimples;
                else {
                    error(p, "unknown pattern '" + std::string(p.text) + "'",
                          did_you_mean(closest_names(p.text, {"lines", "dimples"})));
                    return;
                }
                i += 2;
            } else if (key.text == "depth") {
                if (!number_after(i, v))
                    return;
                if (std::abs(v) > 5.0f) {
                    error(words_[i + 1],
                          "a wrinkle " + std::string(v > 0 ? "deeper" : "higher") +
                              " than 5 mm is not a wrinkle",
                          "depth is in millimetres on a face with 63 mm between the eyes");
                    return;
                }
                s.depth_mm = v;
                has_depth = true;
                i += 2;
            } else if (key.text == "onset") {
                if (!number_after(i, v))
                    return;
                if (!(v >= 0.0f && v < 1.0f)) {
                    error(words_[i + 1], "'onset' must be from 0 up to (not including) 1",
                          "the drive (0..1) below which the wrinkle does not show");
                    return;
                }
                s.onset = v;
                i += 2;
            } else if (key.text == "au") {
                if (i + 2 >= words_.size()) {
                    error(key, "'au' takes an action unit and a weight: 'au 4 1.0'");
                    return;
                }
                float number = 0.0f;
                if (!number_after(i, number))
                    return;
                if (number != std::floor(number) || !find_au(static_cast<int>(number))) {
                    error(words_[i + 1],
                          "'" + std::string(words_[i + 1].text) +
                              "' is not an action unit mien knows",
                          "see `mien aus` for the catalogue");
                    return;
                }
                float weight = 0.0f;
                if (!number_after(i + 1, weight, "au"))
                    return;
                if (!(weight > 0.0f && weight <= 4.0f)) {
                    error(words_[i + 2], "an AU's weight must be above 0 and at most 4");
                    return;
                }
                s.drives.push_back({static_cast<int>(number), weight});
                i += 3;
            } else {
                error(key, "unknown key '" + std::string(key.text) + "'",
                      did_you_mean(closest_names(key.text, keys)));
                return;
            }
        }
        std::string missing;
        for (auto [ok, name] : {std::pair{has_at, "at"},
                                {has_length, "length"},
                                {has_width, "width"},
                                {has_depth, "depth"},
                                {!s.drives.empty(), "au"}}) {
            if (!ok)
                missing += (missing.empty() ? "" : ", ") + std::string(name);
        }
        if (!missing.empty()) {
            error(words_[1], "wrinkle '" + s.name + "' lacks " + missing,
                  "a wrinkle needs at, length, width, depth and at least one au");
            return;
        }
        if (s.pattern == WrinklePattern::dimples && s.spacing == 0.0f) {
            error(words_[1], "wrinkle '" + s.name + "' has dimples but no spacing",
                  "give the distance between the pits: 'spacing 0.07'");
            return;
        }
        result_.data.wrinkles.push_back(s);
        if (mirror)
            result_.data.wrinkles.push_back(mirror_spec(s));
    }

    SourceFilePtr source_;
    WrinkleDataResult result_;
    std::vector<Word> words_;
    int line_ = 0;
};

// The outermost point of the skin on the line through `centre` along `out`, within `near` of
// it: where the patch lies on this head. `centre` itself when no vertex is that near.
glm::vec3 onto_skin(const std::vector<glm::vec3>& skin, glm::vec3 centre, glm::vec3 out,
                    float near) {
    float best = std::numeric_limits<float>::lowest();
    glm::vec3 found = centre;
    for (const glm::vec3& p : skin) {
        const glm::vec3 d = p - centre;
        const float along = glm::dot(d, out);
        const glm::vec3 aside = d - along * out;
        if (glm::dot(aside, aside) < near * near && along > best) {
            best = along;
            found = centre + along * out;
        }
    }
    return found;
}

}  // namespace

WrinkleDataResult parse_wrinkle_data(const SourceFilePtr& source) {
    return Parser(source).run();
}

WrinkleDataResult load_wrinkle_data(const std::string& path) {
    return load_data_file<WrinkleDataResult>(path, input_limits::kWrinkles, "wrinkle file",
                                             parse_wrinkle_data);
}

const WrinkleDataResult& default_wrinkle_data() {
    static const WrinkleDataResult result = parse_wrinkle_data(
        make_source("assets/face/wrinkles.txt", std::string(default_wrinkle_text())));
    return result;
}

WrinkleRig WrinkleRig::build(const FaceModel& model, const FaceLandmarks& landmarks,
                             const WrinkleData& data) {
    WrinkleRig rig;
    const FaceFrame frame = face_frame(landmarks);
    const MeshPart* skin = nullptr;
    for (const MeshPart& part : model.parts) {
        if (part.kind == PartKind::skin) {
            skin = &part;
            break;
        }
    }
    for (const WrinkleSpec& s : data.wrinkles) {
        // The patch's axes in the frame: its plane faces +Z turned about Y by `facing`; the
        // creases run at `direction` within it.
        const glm::vec3 out_f(std::sin(s.facing), 0.0f, std::cos(s.facing));
        const glm::vec3 x_f(std::cos(s.facing), 0.0f, -std::sin(s.facing));
        const glm::vec3 y_f(0.0f, 1.0f, 0.0f);
        const glm::vec3 along_f = std::cos(s.direction) * x_f + std::sin(s.direction) * y_f;
        const glm::vec3 across_f = -std::sin(s.direction) * x_f + std::cos(s.direction) * y_f;

        const glm::vec3 anchor =
            0.5f * (frame.to_frame(landmarks[s.at[0]]) + frame.to_frame(landmarks[s.at[1]]));
        glm::vec3 centre = frame.to_model(anchor + s.offset);
        const glm::vec3 out = frame.direction_to_model(out_f);
        if (skin)
            centre = onto_skin(skin->positions, centre, out, 0.05f * frame.scale);

        Placed p;
        p.side = s.side;
        p.onset = s.onset;
        const float half_width = s.half_width * frame.scale;
        p.shape.centre = centre;
        p.shape.across = frame.direction_to_model(across_f) / half_width;
        p.shape.along = frame.direction_to_model(along_f) / (s.half_length * frame.scale);
        p.shape.out = out / (s.reach * frame.scale);
        // One furrow: a period of twice the half-width, so only the centre crease is inside.
        const float spacing = s.spacing > 0.0f ? s.spacing : 2.0f * s.half_width;
        p.shape.creases_across = s.half_width / spacing;
        p.shape.creases_along =
            s.pattern == WrinklePattern::dimples ? s.half_length / spacing : 0.0f;
        p.shape.depth = s.depth_mm / kReferenceInterocularMm * frame.scale;
        p.shape.depth_mm = s.depth_mm;
        for (const WrinkleDrive& d : s.drives)
            p.drives.push_back({au_slot(d.au), d.weight});
        rig.wrinkles.push_back(p);
    }
    return rig;
}

float wrinkle_drive(const WrinkleRig::Placed& w, const AuFrame& frame) {
    float drive = 0.0f;
    for (const WrinkleRig::Drive& d : w.drives) {
        const auto slot = static_cast<std::size_t>(d.slot);
        float intensity = 0.0f;
        switch (w.side) {
            case RigSide::left:
                intensity = frame.left[slot];
                break;
            case RigSide::right:
                intensity = frame.right[slot];
                break;
            case RigSide::both:
                intensity = std::max(frame.left[slot], frame.right[slot]);
                break;
        }
        drive += d.weight * intensity;
    }
    drive = std::min(drive, 1.0f);
    return std::max(0.0f, drive - w.onset) / (1.0f - w.onset);
}

void shape_wrinkles(const WrinkleRig& rig, const AuFrame& frame, std::vector<WrinkleShape>& out) {
    out.clear();
    for (const WrinkleRig::Placed& w : rig.wrinkles) {
        const float drive = wrinkle_drive(w, frame);
        if (drive <= 0.0f)
            continue;
        WrinkleShape s = w.shape;
        s.depth *= drive;
        s.depth_mm *= drive;
        out.push_back(s);
    }
}

}  // namespace mien
