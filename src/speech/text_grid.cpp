#include "speech/text_grid.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "source/limits.h"
#include "source/utf16.h"

namespace mien {
namespace {

struct Token {
    enum Kind { number, string, flag } kind;
    Span span;
    double value = 0;
    std::string text;
};

// Splits the file into the values Praat reads, skipping labels ("xmin =", "intervals [3]:").
class TextGridTokens {
  public:
    TextGridTokens(const SourceFilePtr& file, std::vector<Diagnostic>& diagnostics)
        : file_(file), text_(file->text()), diagnostics_(diagnostics) {
        scan();
    }

    bool at_end() const { return next_ >= tokens_.size(); }
    const Token* peek() const { return at_end() ? nullptr : &tokens_[next_]; }
    std::size_t end_offset() const { return text_.size(); }

    bool take_number(double& value, const char* what) {
        if (at_end() || tokens_[next_].kind != Token::number)
            return fail(what, "a number");
        value = tokens_[next_++].value;
        return true;
    }
    bool take_string(std::string& value, const char* what, Span* span = nullptr) {
        if (at_end() || tokens_[next_].kind != Token::string)
            return fail(what, "a quoted text");
        if (span)
            *span = tokens_[next_].span;
        value = tokens_[next_++].text;
        return true;
    }
    // A time of the grid: finite (the scan makes sure) and within the longest performance.
    bool take_time(double& value, const char* what) {
        if (!take_number(value, what))
            return false;
        if (std::abs(value) > kLongestPerformanceSeconds) {
            diagnostics_.push_back(make_error(
                file_, tokens_[next_ - 1].span,
                "the time " +
                    std::string(text_.substr(tokens_[next_ - 1].span.begin,
                                             tokens_[next_ - 1].span.size())) +
                    " of " + what + " is beyond 24 hours",
                "mien makes performances of at most 24 hours; is this a TextGrid in seconds?"));
            return false;
        }
        return true;
    }
    // A count of things that follow: each takes at least one value of the file, so a count
    // larger than the values left is damage, reported before anything is sized by it (a cut-off
    // file with a plausible count is reported where it ends).
    bool take_count(std::size_t& count, const char* what) {
        double value = 0;
        if (!take_number(value, what))
            return false;
        const Span span = tokens_[next_ - 1].span;
        if (value < 0 || value != std::floor(value)) {
            diagnostics_.push_back(
                make_error(file_, span, std::string("expected a count for ") + what));
            return false;
        }
        const std::size_t left = tokens_.size() - next_;
        if (value > static_cast<double>(left)) {
            diagnostics_.push_back(make_error(
                file_, span,
                "the file says " + std::string(text_.substr(span.begin, span.size())) + " for " +
                    what + ", but only " + std::to_string(left) + " values follow",
                "the TextGrid is damaged or cut off"));
            return false;
        }
        count = static_cast<std::size_t>(value);
        return true;
    }
    void skip_flag() {
        if (!at_end() && tokens_[next_].kind == Token::flag)
            ++next_;
    }

  private:
    bool fail(const char* what, const char* expected) {
        const Span span = at_end() ? Span{text_.size(), text_.size()} : tokens_[next_].span;
        diagnostics_.push_back(make_error(
            file_, span, std::string("expected ") + expected + " for " + what,
            at_end() ? "the TextGrid ends early; was it cut off?" : "is this a Praat TextGrid?"));
        return false;
    }

    void scan() {
        std::size_t i = 0;
        while (i < text_.size()) {
            const char c = text_[i];
            if (c == '"') {
                scan_string(i);
            } else if (c == '[') {
                while (i < text_.size() && text_[i] != ']' && text_[i] != '\n' && text_[i] != '\r')
                    ++i;
            } else if (c == '<') {
                const std::size_t begin = i;
                while (i < text_.size() && text_[i] != '>' && text_[i] != '\n' && text_[i] != '\r')
                    ++i;
                tokens_.push_back({Token::flag, {begin, i + 1}, 0, {}});
                ++i;
            } else if (c == '!') {  // a comment to the end of the line
                while (i < text_.size() && text_[i] != '\n' && text_[i] != '\r')
                    ++i;
            } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.') {
                const bool after_word =
                    i > 0 &&
                    (std::isalnum(static_cast<unsigned char>(text_[i - 1])) || text_[i - 1] == '_');
                const std::size_t begin = i;
                while (i < text_.size() && !std::isspace(static_cast<unsigned char>(text_[i])))
                    ++i;
                if (after_word)
                    continue;
                double value = 0;
                const auto [end, error] =
                    std::from_chars(text_.data() + begin, text_.data() + i, value);
                if (end != text_.data() + i)
                    continue;  // not a number: a label's text
                if (error != std::errc() || !std::isfinite(value)) {
                    diagnostics_.push_back(
                        make_error(file_, {begin, i},
                                   "'" + std::string(text_.substr(begin, i - begin)) +
                                       "' is not a finite number",
                                   "TextGrid times are seconds, such as 1.25"));
                    continue;
                }
                tokens_.push_back({Token::number, {begin, i}, value, {}});
            } else {
                ++i;
            }
        }
    }

    void scan_string(std::size_t& i) {
        const std::size_t begin = i++;
        std::string value;
        while (true) {
            if (i >= text_.size()) {
                diagnostics_.push_back(make_error(file_, {begin, begin + 1}, "unterminated text",
                                                  "a label must end with '\"'"));
                return;
            }
            if (text_[i] == '"') {
                if (i + 1 < text_.size() && text_[i + 1] == '"') {  // Praat doubles quotes
                    value += '"';
                    i += 2;
                    continue;
                }
                ++i;
                break;
            }
            value += text_[i++];
        }
        tokens_.push_back({Token::string, {begin, i}, 0, std::move(value)});
    }

    SourceFilePtr file_;
    std::string_view text_;
    std::vector<Diagnostic>& diagnostics_;
    std::vector<Token> tokens_;
    std::size_t next_ = 0;
};

std::string lower(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

const AlignmentTier* TextGrid::find_tier(const std::string& name) const {
    for (const AlignmentTier& tier : tiers) {
        if (lower(tier.name) == lower(name))
            return &tier;
    }
    return nullptr;
}

const AlignmentTier* TextGrid::word_tier() const {
    for (const char* name : {"words", "word"}) {
        if (const AlignmentTier* tier = find_tier(name))
            return tier;
    }
    for (const AlignmentTier& tier : tiers) {
        if (!tier.is_point_tier && &tier != phone_tier())
            return &tier;
    }
    return nullptr;
}

const AlignmentTier* TextGrid::phone_tier() const {
    for (const char* name : {"phones", "phone", "phonemes", "segments"}) {
        if (const AlignmentTier* tier = find_tier(name))
            return tier;
    }
    return nullptr;
}

TextGridRead parse_text_grid(const SourceFilePtr& file) {
    TextGridRead read;
    TextGridTokens tokens(file, read.diagnostics);
    if (!read.diagnostics.empty())
        return read;
    std::string header;
    std::string object_class;
    if (!tokens.take_string(header, "the file type") ||
        !tokens.take_string(object_class, "the object class")) {
        return read;
    }
    if (header != "ooTextFile" || object_class != "TextGrid") {
        read.diagnostics.push_back(
            make_error(file, {0, file->line(1).size()}, "not a Praat TextGrid text file",
                       "expected File type = \"ooTextFile\" and Object class = \"TextGrid\""));
        return read;
    }
    double start = 0, end = 0;
    std::size_t tier_count = 0;
    if (!tokens.take_time(start, "the start time") || !tokens.take_time(end, "the end time")) {
        return read;
    }
    tokens.skip_flag();
    if (!tokens.take_count(tier_count, "the number of tiers"))
        return read;
    read.grid.start = Seconds(start);
    read.grid.end = Seconds(end);
    for (std::size_t t = 0; t < tier_count; ++t) {
        AlignmentTier tier;
        std::string kind;
        double tier_start = 0, tier_end = 0;
        std::size_t count = 0;
        Span kind_span;
        if (!tokens.take_string(kind, "the tier class", &kind_span) ||
            !tokens.take_string(tier.name, "the tier name") ||
            !tokens.take_time(tier_start, "the tier start") ||
            !tokens.take_time(tier_end, "the tier end") ||
            !tokens.take_count(count, "the number of intervals")) {
            return read;
        }
        if (kind != "IntervalTier" && kind != "TextTier") {
            read.diagnostics.push_back(make_error(file, kind_span,
                                                  "unknown tier class '" + kind + "'",
                                                  "TextGrid tiers are IntervalTier or TextTier"));
            return read;
        }
        tier.is_point_tier = kind == "TextTier";
        tier.intervals.reserve(count);
        for (std::size_t i = 0; i < count; ++i) {
            AlignedInterval interval;
            double a = 0, b = 0;
            if (!tokens.take_time(a, "an interval start"))
                return read;
            if (!tier.is_point_tier && !tokens.take_time(b, "an interval end"))
                return read;
            if (!tokens.take_string(interval.text, "an interval label", &interval.span))
                return read;
            if (tier.is_point_tier)
                b = a;
            if (b < a) {
                read.diagnostics.push_back(make_error(file, interval.span,
                                                      "interval ends before it starts",
                                                      "xmax must not be smaller than xmin"));
            }
            interval.start = Seconds(a);
            interval.end = Seconds(b);
            tier.intervals.push_back(std::move(interval));
        }
        read.grid.tiers.push_back(std::move(tier));
    }
    return read;
}

TextGridRead read_text_grid(const std::string& path) {
    std::string error;
    SourceFilePtr file = read_source_file(path, input_limits::kTextGrid, error);
    if (!file) {
        TextGridRead read;
        read.diagnostics.push_back(make_error(nullptr, {}, "cannot read '" + path + "': " + error));
        return read;
    }
    if (auto utf8 = utf16_to_utf8_if_marked(file->text()))
        file = make_source(path, *utf8);
    return parse_text_grid(file);
}

}  // namespace mien
