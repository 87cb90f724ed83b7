#include "schedule/animation_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "facs/action_unit.h"
#include "schedule/file_tokens.h"
#include "source/closest_names.h"
#include "source/limits.h"

namespace mien {
namespace {

const std::vector<std::string> kKeywords = {"NAME", "DURATION", "INTERPOLATION_METHOD", "FRAMEnn",
                                            "TRACKnn"};

bool starts_with(std::string_view text, std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix;
}

bool all_digits(std::string_view text) {
    return !text.empty() &&
           std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The value of at most four digits (callers check all_digits and the length first).
int small_number(std::string_view digits) {
    int value = 0;
    for (const char c : digits.substr(0, 4))
        value = value * 10 + (c - '0');
    return value;
}

class AnimationReader {
  public:
    explicit AnimationReader(SourceFilePtr file)
        : file_(std::move(file)), tokens_(split_file_tokens(file_->text())) {}

    AnimationRead run() {
        AnimationFile animation;
        animation.file = file_;
        read(animation);
        AnimationRead result;
        if (!has_errors(diagnostics_))
            result.animation = std::move(animation);
        result.diagnostics = std::move(diagnostics_);
        return result;
    }

  private:
    bool at_end() const { return pos_ >= tokens_.size(); }
    const FileToken& peek() const { return tokens_[pos_]; }
    Span end_span() const {
        const std::size_t n = file_->text().size();
        return {n, n};
    }
    Span here() const { return at_end() ? end_span() : peek().span; }

    void error(Span span, std::string message, std::string hint = {}) {
        diagnostics_.push_back(make_error(file_, span, std::move(message), std::move(hint)));
    }

    bool expect(std::string_view word, std::string_view hint) {
        if (!at_end() && peek().text == word) {
            ++pos_;
            return true;
        }
        error(here(),
              at_end() ? "expected '" + std::string(word) + "' before the end of the file"
                       : "expected '" + std::string(word) + "', found '" +
                             std::string(peek().text) + "'",
              std::string(hint));
        return false;
    }

    // A number token after a keyword; reports and returns false when missing or malformed.
    bool number_after(const FileToken& keyword, double& value) {
        if (at_end() || peek().text == "{" || peek().text == "}") {
            error(keyword.span, "'" + std::string(keyword.text) + "' needs a number after it");
            return false;
        }
        const FileToken& token = tokens_[pos_++];
        if (!parse_file_number(token.text, value)) {
            error(token.span, "'" + std::string(token.text) + "' is not a number",
                  "write a decimal number such as 56 or 12.5");
            return false;
        }
        return true;
    }

    void read(AnimationFile& animation) {
        if (!expect("{", "an animation file starts with '{' and 'FEM Animation File'"))
            return;
        const Span open = tokens_[pos_ - 1].span;
        const std::size_t header = pos_;
        if (!(expect("FEM", "the second line of an animation file is 'FEM Animation File'") &&
              expect("Animation", "the header is 'FEM Animation File'") &&
              expect("File", "the header is 'FEM Animation File'"))) {
            // Recover after a bad header: carry on from the next keyword.
            pos_ = header;
            while (!at_end() && !is_keyword(peek().text))
                ++pos_;
        }
        bool seen_name = false, seen_duration = false, seen_interpolation = false;
        while (!at_end() && peek().text != "}") {
            const FileToken& token = tokens_[pos_++];
            const std::string_view word = token.text;
            if (word == "NAME") {
                if (seen_name)
                    error(token.span, "NAME is given twice");
                seen_name = true;
                if (at_end() || peek().text == "{" || peek().text == "}" ||
                    is_keyword(peek().text)) {
                    error(token.span, "NAME needs a name after it");
                    continue;
                }
                animation.name = std::string(tokens_[pos_++].text);
            } else if (word == "DURATION") {
                if (seen_duration)
                    error(token.span, "DURATION is given twice");
                seen_duration = true;
                double ms = 0;
                if (!number_after(token, ms))
                    continue;
                if (ms <= 0 || ms != std::floor(ms)) {
                    error(tokens_[pos_ - 1].span,
                          "DURATION must be a whole number of milliseconds above 0");
                    continue;
                }
                if (ms > kLongestPerformanceSeconds * 1000.0) {
                    error(tokens_[pos_ - 1].span,
                          "DURATION " + format_file_number(ms) + " is more than 24 hours",
                          "DURATION is in milliseconds; mien makes performances of at most 24 "
                          "hours");
                    continue;
                }
                animation.duration = std::chrono::milliseconds{static_cast<long long>(ms)};
            } else if (word == "INTERPOLATION_METHOD") {
                if (seen_interpolation)
                    error(token.span, "INTERPOLATION_METHOD is given twice");
                seen_interpolation = true;
                if (at_end() || peek().text == "{" || peek().text == "}") {
                    error(token.span, "INTERPOLATION_METHOD needs a method after it",
                          "one of Linear, Lagrange, Newton, MonotoneCubic");
                    continue;
                }
                const FileToken& method = tokens_[pos_++];
                if (!parse_interpolation(method.text, animation.interpolation)) {
                    error(method.span,
                          "unknown interpolation method '" + std::string(method.text) + "'",
                          hint_for(method.text, interpolation_names(),
                                   "one of Linear, Lagrange, Newton, MonotoneCubic"));
                    continue;
                }
                animation.interpolation_written = true;
            } else if (starts_with(word, "FRAME") && all_digits(word.substr(5))) {
                frame(token, animation);
            } else if (starts_with(word, "TRACK") && all_digits(word.substr(5))) {
                track(token, animation);
            } else if (word == "{") {
                error(token.span, "a block '{' without FRAMEnn or TRACKnn before it");
                skip_block();
            } else {
                error(token.span, "unknown keyword '" + std::string(word) + "'",
                      hint_for(word, kKeywords,
                               "animation files contain NAME, DURATION, INTERPOLATION_METHOD, "
                               "FRAMEnn { ... } or TRACKnn { ... }"));
            }
        }
        if (at_end()) {
            Diagnostic d = make_error(file_, end_span(), "the animation is not closed with '}'");
            d.related.push_back({file_, open, "to close the '{' opened here"});
            diagnostics_.push_back(std::move(d));
        } else {
            ++pos_;
            if (!at_end()) {
                error(peek().span, "text after the end of the animation",
                      "an animation file holds one animation between '{' and '}'");
            }
        }
        if (!animation.frames.empty() && !animation.tracks.empty()) {
            error(animation.tracks.front().span,
                  "an animation has either key frames (FRAMEnn) or expression tracks (TRACKnn), "
                  "not both");
        }
        animation.kind =
            animation.frames.empty() ? AnimationKind::expression_tracks : AnimationKind::key_frames;
        if (animation.kind == AnimationKind::key_frames && !animation.duration) {
            error(animation.frames.front().span, "key frames need a DURATION",
                  "FRAMEnn numbers are percentages of DURATION; add e.g. DURATION 3500");
        }
    }

    static bool is_keyword(std::string_view word) {
        return word == "NAME" || word == "DURATION" || word == "INTERPOLATION_METHOD" ||
               (starts_with(word, "FRAME") && all_digits(word.substr(5))) ||
               (starts_with(word, "TRACK") && all_digits(word.substr(5)));
    }

    static std::string hint_for(std::string_view word, const std::vector<std::string>& candidates,
                                std::string otherwise) {
        const std::string suggestion = did_you_mean(closest_names(word, candidates));
        return suggestion.empty() ? otherwise : suggestion;
    }

    // Consumes `{` ... matching `}` (reporting a missing `}`); false if no `{` follows.
    bool open_block(const FileToken& owner, Span& open) {
        if (at_end() || peek().text != "{") {
            error(owner.span, "'" + std::string(owner.text) + "' must be followed by a '{' block");
            return false;
        }
        open = peek().span;
        ++pos_;
        return true;
    }

    void unclosed(const FileToken& owner, Span open) {
        Diagnostic d = make_error(file_, here(),
                                  "the block of '" + std::string(owner.text) + "' is not closed");
        d.related.push_back({file_, open, "to close the '{' opened here"});
        d.hint = "end each FRAMEnn or TRACKnn block with '}'";
        diagnostics_.push_back(std::move(d));
    }

    void skip_block() {
        int depth = 1;
        while (!at_end() && depth > 0) {
            if (peek().text == "{")
                ++depth;
            if (peek().text == "}")
                --depth;
            ++pos_;
        }
    }

    // True when the token ends the current block's contents (its `}` or the next top-level
    // keyword, which means the `}` was forgotten).
    bool block_ends() const { return at_end() || peek().text == "}" || is_keyword(peek().text); }

    void frame(const FileToken& token, AnimationFile& animation) {
        AnimationFrame frame;
        frame.span = token.span;
        const std::string_view digits = token.text.substr(5);
        frame.percent = digits.size() > 3 ? 1000 : small_number(digits);
        if (frame.percent > 100) {
            error(token.span, "FRAME" + std::string(digits) + " is past the end of the animation",
                  "FRAMEnn is a percentage of DURATION, from FRAME00 to FRAME100");
        }
        if (!animation.frames.empty() && frame.percent <= animation.frames.back().percent) {
            Diagnostic d = make_error(
                file_, token.span,
                "FRAME" + std::string(digits) + " does not come after the frame before it");
            d.related.push_back({file_, animation.frames.back().span, "the frame before it"});
            d.hint = "key frames are listed in increasing time";
            diagnostics_.push_back(std::move(d));
        }
        Span open;
        if (!open_block(token, open))
            return;
        while (!block_ends()) {
            const FileToken& key = tokens_[pos_++];
            AnimationKey parsed;
            if (!parse_key(key, parsed)) {
                if (!at_end() && peek().text != "}" && !is_keyword(peek().text)) {
                    double ignored = 0;
                    if (parse_file_number(peek().text, ignored))
                        ++pos_;
                }
                continue;
            }
            double value = 0;
            if (!number_after(key, value))
                continue;
            if (value < 0 || value > 100) {
                error(tokens_[pos_ - 1].span,
                      "AU intensity " + format_file_number(value) + " is outside 0..100");
                continue;
            }
            parsed.value = value;
            const auto same = std::find_if(
                frame.keys.begin(), frame.keys.end(),
                [&](const AnimationKey& k) { return k.au == parsed.au && k.side == parsed.side; });
            if (same != frame.keys.end()) {
                Diagnostic d =
                    make_error(file_, key.span,
                               "AU" + std::to_string(parsed.au) + " is given twice in this frame");
                d.related.push_back({file_, same->span, "first given here"});
                diagnostics_.push_back(std::move(d));
                continue;
            }
            frame.keys.push_back(parsed);
        }
        if (at_end() || peek().text != "}") {
            unclosed(token, open);
        } else {
            ++pos_;
        }
        animation.frames.push_back(std::move(frame));
    }

    bool parse_key(const FileToken& key, AnimationKey& parsed) {
        std::string_view text = key.text;
        if (!starts_with(text, "AU")) {
            error(key.span,
                  "expected an action unit such as AU12, found '" + std::string(text) + "'",
                  "a key frame lists AUn value pairs, values 0..100");
            return false;
        }
        text.remove_prefix(2);
        if (!text.empty() && (text.back() == 'L' || text.back() == 'R')) {
            parsed.side = text.back() == 'L' ? Side::left : Side::right;
            text.remove_suffix(1);
        }
        if (!all_digits(text) || text.size() > 3) {
            error(key.span, "'" + std::string(key.text) + "' is not an action unit",
                  "write AU and a number, as in AU12 (or AU12L / AU12R for one side)");
            return false;
        }
        parsed.au = small_number(text);
        parsed.span = key.span;
        const ActionUnit* unit = find_au(parsed.au);
        if (!unit) {
            error(key.span, "unknown action unit " + std::to_string(parsed.au),
                  "`mien aus` lists the action units mien knows");
            return false;
        }
        if (parsed.side != Side::both && !unit->can_be_unilateral) {
            error(key.span, "AU" + std::to_string(parsed.au) + " (" + std::string(unit->name) +
                                ") has no left or right side");
            return false;
        }
        return true;
    }

    void track(const FileToken& token, AnimationFile& animation) {
        AnimationTrack track;
        track.span = token.span;
        const std::string_view digits = token.text.substr(5);
        track.number = digits.size() > 4 ? 9999 : small_number(digits);
        for (const AnimationTrack& other : animation.tracks) {
            if (other.number == track.number) {
                Diagnostic d = make_error(file_, token.span,
                                          "TRACK" + std::string(digits) + " is given twice");
                d.related.push_back({file_, other.span, "first given here"});
                diagnostics_.push_back(std::move(d));
            }
        }
        Span open;
        if (!open_block(token, open))
            return;
        while (!block_ends()) {
            const FileToken& word = tokens_[pos_++];
            if (word.text == "EXP") {
                if (block_ends() || peek().text == "EXP" || peek().text == "INTENSITY" ||
                    peek().text == "LENGTH") {
                    error(word.span, "EXP needs an expression name after it");
                    continue;
                }
                const FileToken& name = tokens_[pos_++];
                track.items.push_back({std::string(name.text), 100.0, 100.0, name.span});
            } else if (word.text == "INTENSITY" || word.text == "LENGTH") {
                double value = 0;
                if (!number_after(word, value))
                    continue;
                if (track.items.empty()) {
                    error(word.span, std::string(word.text) + " before any EXP",
                          "INTENSITY and LENGTH follow the EXP they modify");
                    continue;
                }
                if (value < 0 || (word.text == "INTENSITY" && value > 100)) {
                    error(tokens_[pos_ - 1].span,
                          std::string(word.text) + " " + format_file_number(value) +
                              (word.text == "INTENSITY" ? " is outside 0..100" : " is negative"));
                    continue;
                }
                if (word.text == "LENGTH" && value == 0) {
                    error(tokens_[pos_ - 1].span, "LENGTH 0 would play nothing",
                          "LENGTH is a percentage of the expression's DURATION; remove the EXP "
                          "instead");
                    continue;
                }
                (word.text == "INTENSITY" ? track.items.back().intensity_percent
                                          : track.items.back().length_percent) = value;
            } else {
                error(word.span, "unknown track keyword '" + std::string(word.text) + "'",
                      hint_for(word.text, {"EXP", "INTENSITY", "LENGTH"},
                               "a track lists EXP name INTENSITY i LENGTH l"));
            }
        }
        if (at_end() || peek().text != "}") {
            unclosed(token, open);
        } else {
            ++pos_;
        }
        animation.tracks.push_back(std::move(track));
    }

    SourceFilePtr file_;
    std::vector<FileToken> tokens_;
    std::size_t pos_ = 0;
    std::vector<Diagnostic> diagnostics_;
};

std::string two_digits(int number) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%02d", number);
    return buffer;
}

constexpr const char* kIndent = "     ";

}  // namespace

std::string format_file_number(double value) {
    if (value == std::floor(value) && std::fabs(value) < 1e15) {
        return std::to_string(static_cast<long long>(value));
    }
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3f", value);
    std::string text = buffer;
    while (!text.empty() && text.back() == '0')
        text.pop_back();
    if (!text.empty() && text.back() == '.')
        text.pop_back();
    return text;
}

AnimationRead read_animation(SourceFilePtr file) {
    return AnimationReader(std::move(file)).run();
}

void write_animation(const AnimationFile& animation, std::ostream& out) {
    out << "{\n";
    out << "FEM Animation File\n";
    out << "NAME " << (animation.name.empty() ? "Animation" : animation.name) << '\n';
    if (animation.duration)
        out << "DURATION " << animation.duration->count() << '\n';
    if (animation.interpolation_written) {
        out << "INTERPOLATION_METHOD " << interpolation_name(animation.interpolation) << '\n';
    }
    if (animation.kind == AnimationKind::key_frames) {
        for (const AnimationFrame& frame : animation.frames) {
            out << "FRAME" << two_digits(frame.percent) << "\n{\n";
            for (const AnimationKey& key : frame.keys) {
                out << kIndent << "AU" << key.au
                    << (key.side == Side::left    ? "L"
                        : key.side == Side::right ? "R"
                                                  : "")
                    << ' ' << format_file_number(key.value) << '\n';
            }
            out << "}\n";
        }
    } else {
        for (const AnimationTrack& track : animation.tracks) {
            out << "TRACK" << two_digits(track.number) << "\n{\n";
            for (const TrackItem& item : track.items) {
                out << kIndent << "EXP " << item.expression << '\n';
                out << kIndent << "INTENSITY " << format_file_number(item.intensity_percent)
                    << '\n';
                out << kIndent << "LENGTH " << format_file_number(item.length_percent) << '\n';
            }
            out << "}\n";
        }
    }
    out << "}\n";
}

std::string animation_text(const AnimationFile& animation) {
    std::ostringstream out;
    write_animation(animation, out);
    return out.str();
}

}  // namespace mien
