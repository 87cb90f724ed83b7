#include "facs/facs_code.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "facs/action_unit.h"

namespace mien {
namespace {

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}
char upper(char c) {
    return static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
}

class FacsCodeParser {
  public:
    FacsCodeParser(std::string_view text, const IntensityScale& scale)
        : text_(text), scale_(scale) {}

    FacsCode run() {
        skip_spaces();
        if (at_end()) {
            issue(0, text_.size(), "empty FACS code", "write action units such as 1+2+5B");
            return std::move(result_);
        }
        while (true) {
            if (!term())
                break;
            skip_spaces();
            if (at_end())
                break;
            if (text_[pos_] != '+') {
                issue(pos_, pos_ + 1, "expected '+' between action units",
                      "join action units with '+', as in 1+2");
                break;
            }
            const std::size_t plus = pos_++;
            skip_spaces();
            if (at_end()) {
                issue(plus, plus + 1, "'+' with no action unit after it",
                      "remove the trailing '+' or add an action unit");
                break;
            }
        }
        return std::move(result_);
    }

  private:
    bool at_end() const { return pos_ >= text_.size(); }
    void skip_spaces() {
        while (!at_end() && (text_[pos_] == ' ' || text_[pos_] == '\t'))
            ++pos_;
    }
    void issue(std::size_t begin, std::size_t end, std::string message, std::string hint = {},
               bool is_error = true) {
        result_.issues.push_back({is_error, begin, end, std::move(message), std::move(hint)});
    }

    bool term() {
        const std::size_t begin = pos_;
        AuActivation a;
        a.begin = begin;
        const char first = upper(text_[pos_]);
        if ((first == 'L' || first == 'R') && pos_ + 1 < text_.size() &&
            (is_digit(text_[pos_ + 1]) || upper(text_[pos_ + 1]) == 'A')) {
            a.side = first == 'L' ? Side::left : Side::right;
            ++pos_;
        }
        if (pos_ + 1 < text_.size() && upper(text_[pos_]) == 'A' && upper(text_[pos_ + 1]) == 'U') {
            pos_ += 2;
        }
        const std::size_t number_begin = pos_;
        while (!at_end() && is_digit(text_[pos_]))
            ++pos_;
        if (number_begin == pos_) {
            const std::size_t end = at_end() ? pos_ : pos_ + 1;
            issue(begin, std::max(end, begin + 1), "expected an action unit number",
                  "an action unit is a number with an optional side and letter, as in R12A");
            return false;
        }
        const std::string_view digits = text_.substr(number_begin, pos_ - number_begin);
        a.au = 0;  // more than three digits is no AU: 9999 reports it as unknown
        for (const char digit : digits.size() > 3 ? std::string_view("9999") : digits)
            a.au = a.au * 10 + (digit - '0');

        if (!at_end() && upper(text_[pos_]) >= 'A' && upper(text_[pos_]) <= 'E' &&
            !(pos_ + 1 < text_.size() &&
              std::isalpha(static_cast<unsigned char>(text_[pos_ + 1])))) {
            a.letter = upper(text_[pos_]);
            a.intensity = scale_.of_letter(*a.letter);
            a.explicit_intensity = true;
            ++pos_;
        } else if (!at_end() && text_[pos_] == '@') {
            const std::size_t at = pos_++;
            const std::size_t value_begin = pos_;
            while (!at_end() && (is_digit(text_[pos_]) || text_[pos_] == '.'))
                ++pos_;
            if (value_begin == pos_) {
                issue(at, pos_ + (at_end() ? 0 : 1), "expected a percentage after '@'",
                      "write the intensity as a number from 0 to 100, as in 12@80");
                return false;
            }
            const std::string_view written = text_.substr(value_begin, pos_ - value_begin);
            const std::optional<double> parsed = parse_percent(written);
            if (!parsed) {
                issue(value_begin, pos_, "'" + std::string(written) + "' is not a number",
                      "write the intensity as a number from 0 to 100, as in 12@80 or 12@37.5");
                return false;
            }
            const double percent = *parsed;
            if (!at_end() && text_[pos_] == '%')
                ++pos_;
            if (percent < 0.0 || percent > 100.0) {
                const std::string shown = std::isfinite(percent)
                                              ? format_number(percent)
                                              : std::string(written.substr(0, 12)) + "\u2026";
                issue(at, pos_, "intensity " + shown + "% is outside 0-100%",
                      "use a value from 0 to 100");
            }
            a.intensity = std::clamp(percent, 0.0, 100.0) / 100.0;
            a.explicit_intensity = true;
        }
        if (!at_end() && std::isalpha(static_cast<unsigned char>(text_[pos_]))) {
            const std::size_t junk = pos_;
            while (!at_end() && std::isalnum(static_cast<unsigned char>(text_[pos_])))
                ++pos_;
            issue(junk, pos_,
                  "unexpected '" + std::string(text_.substr(junk, pos_ - junk)) +
                      "' after action unit " + std::string(digits),
                  "intensity letters are A (trace) to E (maximum)");
            return false;
        }
        a.end = pos_;

        const ActionUnit* au = find_au(a.au);
        if (!au) {
            issue(number_begin, a.end - (a.letter ? 1 : 0),
                  "unknown action unit " + std::string(digits), nearest_hint(a.au));
        } else if (a.side != Side::both && !au->can_be_unilateral) {
            issue(begin, number_begin,
                  "AU" + std::to_string(a.au) + " (" + std::string(au->name) +
                      ") cannot be unilateral",
                  "remove the side prefix '" + std::string(1, first) + "'");
        } else {
            for (const AuActivation& earlier : result_.activations) {
                if (earlier.au == a.au && earlier.side == a.side) {
                    issue(begin, a.end, "AU" + std::to_string(a.au) + " appears twice in this code",
                          "the later intensity is used", false);
                }
            }
        }
        result_.activations.push_back(a);
        return true;
    }

    // The digits and points after '@' as a number: the whole text or nothing (so "1.2.3" and
    // "." are not numbers). Hundreds of digits are out of from_chars' range: too large is
    // infinite (then out of 0-100), too small (0.000...1) is 0.
    static std::optional<double> parse_percent(std::string_view written) {
        double value = 0;
        const char* last = written.data() + written.size();
        const auto [end, error] =
            std::from_chars(written.data(), last, value, std::chars_format::fixed);
        if (end != last)
            return std::nullopt;
        if (error == std::errc::result_out_of_range) {
            const std::string_view whole = written.substr(0, written.find('.'));
            return whole.find_first_not_of('0') != std::string_view::npos
                       ? std::numeric_limits<double>::infinity()
                       : 0.0;
        }
        if (error != std::errc())
            return std::nullopt;
        return value;
    }

    static std::string format_number(double value) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%g", value);
        return buffer;
    }

    static std::string nearest_hint(int number) {
        int best = -1;
        for (const ActionUnit& au : au_catalogue()) {
            if (best < 0 || std::abs(au.number - number) < std::abs(best - number))
                best = au.number;
        }
        std::string hint = "FACS has no AU" + std::to_string(number);
        if (best >= 0 && std::abs(best - number) <= 2)
            hint += "; did you mean AU" + std::to_string(best) + " (" +
                    std::string(find_au(best)->name) + ")?";
        else
            hint += "; `mien aus` lists the action units";
        return hint;
    }

    std::string_view text_;
    const IntensityScale& scale_;
    std::size_t pos_ = 0;
    FacsCode result_;
};

}  // namespace

double IntensityScale::of_letter(char letter) const {
    const int index = upper(letter) - 'A';
    if (index < 0 || index > 4)
        return 1.0;
    return letters[static_cast<std::size_t>(index)];
}

std::optional<char> IntensityScale::letter_for(double intensity) const {
    for (std::size_t i = 0; i < letters.size(); ++i) {
        if (std::abs(letters[i] - intensity) < 1e-9)
            return static_cast<char>('A' + i);
    }
    return std::nullopt;
}

bool FacsCode::ok() const {
    for (const FacsCodeIssue& i : issues) {
        if (i.is_error)
            return false;
    }
    return true;
}

FacsCode parse_facs_code(std::string_view text, const IntensityScale& scale) {
    return FacsCodeParser(text, scale).run();
}

bool looks_like_facs_code(std::string_view text) {
    std::size_t i = 0;
    if (i < text.size() && (upper(text[i]) == 'L' || upper(text[i]) == 'R'))
        ++i;
    if (i + 1 < text.size() && upper(text[i]) == 'A' && upper(text[i + 1]) == 'U')
        i += 2;
    return i < text.size() && is_digit(text[i]);
}

FaceRegion region_of_activations(const std::vector<AuActivation>& activations) {
    const AuActivation* strongest = nullptr;
    for (const AuActivation& a : activations) {
        if (!find_au(a.au))
            continue;
        if (!strongest || a.intensity > strongest->intensity)
            strongest = &a;
    }
    return strongest ? find_au(strongest->au)->region : FaceRegion::upper_face;
}

std::string format_facs_code(const std::vector<AuActivation>& activations,
                             const IntensityScale& scale) {
    std::string out;
    for (const AuActivation& a : activations) {
        if (!out.empty())
            out += '+';
        if (a.side == Side::left)
            out += 'L';
        if (a.side == Side::right)
            out += 'R';
        out += std::to_string(a.au);
        if (a.intensity >= 1.0 - 1e-9 && !a.letter)
            continue;
        if (auto letter = a.letter ? a.letter : scale.letter_for(a.intensity)) {
            out += *letter;
        } else {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "@%g", std::round(a.intensity * 1000.0) / 10.0);
            out += buffer;
        }
    }
    return out;
}

}  // namespace mien
