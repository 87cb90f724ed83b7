#include "lexicon/entry_document.h"

#include <array>
#include <string>

#include "source/ascii_case.h"
#include "source/closest_names.h"

namespace mien {
namespace {

struct KeyInfo {
    EntryKey key;
    std::string_view name;
    ValueShape shape;
};

// Canonical order: identity, semantics, then the seed's timing and action units.
constexpr std::array<KeyInfo, 11> kKeys{{
    {EntryKey::name, "NAME", ValueShape::token},
    {EntryKey::alias, "ALIAS", ValueShape::list},
    {EntryKey::symbol, "SYMBOL", ValueShape::list},
    {EntryKey::meaning, "MEANING", ValueShape::text},
    {EntryKey::region, "REGION", ValueShape::token},
    {EntryKey::picture, "PICTURE", ValueShape::text},
    {EntryKey::tags, "TAGS", ValueShape::list},
    {EntryKey::duration, "DURATION", ValueShape::token},
    {EntryKey::onset, "ONSET", ValueShape::token},
    {EntryKey::offset, "OFFSET", ValueShape::token},
    {EntryKey::au, "AU", ValueShape::token},
}};

bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}
bool is_line_end(char c) {
    return c == '\n' || c == '\r';
}
bool is_space(char c) {
    return is_blank(c) || is_line_end(c);
}
bool is_brace(char c) {
    return c == '{' || c == '}';
}
bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

// `AU12`, `AU12L`, `AU12R`: the number and the side, or false when `word` is not of that form.
bool parse_au_key(std::string_view word, int& number, Side& side) {
    if (word.size() < 3 || word[0] != 'A' || word[1] != 'U' || !is_digit(word[2]))
        return false;
    std::size_t i = 2;
    number = 0;
    while (i < word.size() && is_digit(word[i])) {
        number = std::min(number * 10 + (word[i] - '0'), 9999);
        ++i;
    }
    side = Side::both;
    if (i < word.size() && (word[i] == 'L' || word[i] == 'R')) {
        side = word[i] == 'L' ? Side::left : Side::right;
        ++i;
    }
    return i == word.size();
}

bool looks_like_number(std::string_view word) {
    std::size_t i = 0;
    if (i < word.size() && (word[i] == '-' || word[i] == '+'))
        ++i;
    return i < word.size() && (is_digit(word[i]) || word[i] == '.');
}

class DocumentParser {
  public:
    explicit DocumentParser(SourceFilePtr source)
        : source_(std::move(source)), text_(source_->text()) {
        result_.document.source = source_;
    }

    EntryDocumentParse run() {
        skip_trivia();
        if (at_end()) {
            error({0, 0}, "empty entry file: expected the header 'FEM Expression File'",
                  "an entry starts with the line 'FEM Expression File', then 'NAME <name>'");
            return std::move(result_);
        }
        Span token = read_token();
        if (word(token) == "{") {
            result_.document.open_brace = token;
            skip_trivia();
            if (at_end()) {
                finish();
                return std::move(result_);
            }
            token = read_token();
        }
        std::optional<Span> pending = header(token);
        if (stop_)
            return std::move(result_);
        while (true) {
            if (!pending) {
                skip_trivia();
                if (at_end())
                    break;
                pending = read_token();
            }
            const Span current = *pending;
            pending.reset();
            if (!element(current))
                break;
        }
        finish();
        return std::move(result_);
    }

  private:
    bool at_end() const { return pos_ >= text_.size(); }
    std::string_view word(Span span) const { return text_.substr(span.begin, span.size()); }

    void error(Span span, std::string message, std::string hint = {},
               std::vector<RelatedLocation> related = {}) {
        result_.diagnostics.push_back(Diagnostic{Severity::error, std::move(message), source_, span,
                                                 std::move(hint), std::move(related)});
    }

    // Whitespace, a byte-order mark at the very start, and comments: a `#` that begins a word
    // runs to the end of its line.
    void skip_trivia() {
        if (pos_ == 0 && text_.substr(0, 3) == "\xEF\xBB\xBF")
            pos_ = 3;
        while (!at_end()) {
            if (is_space(text_[pos_])) {
                ++pos_;
            } else if (text_[pos_] == '#') {
                while (!at_end() && text_[pos_] != '\n' && text_[pos_] != '\r')
                    ++pos_;
            } else {
                break;
            }
        }
    }

    void skip_blanks() {
        while (!at_end() && is_blank(text_[pos_]))
            ++pos_;
    }

    // A brace on its own, or a run of anything but whitespace and braces.
    Span read_token() {
        const std::size_t begin = pos_;
        if (is_brace(text_[pos_])) {
            ++pos_;
        } else {
            while (!at_end() && !is_space(text_[pos_]) && !is_brace(text_[pos_]))
                ++pos_;
        }
        return {begin, pos_};
    }

    // Reads the three header words; returns the token after which parsing must continue when the
    // header is missing or broken (that token is then read as a key).
    std::optional<Span> header(Span first) {
        static constexpr std::string_view kHint =
            "an entry starts with the line 'FEM Expression File', then 'NAME <name>'";
        if (word(first) != "FEM") {
            error(first, "expected the header 'FEM Expression File'", std::string(kHint));
            return first;
        }
        skip_trivia();
        if (at_end()) {
            error({first.end, first.end}, "expected 'Expression' after 'FEM'", std::string(kHint));
            return std::nullopt;
        }
        const Span second = read_token();
        if (word(second) == "Animation") {
            error({first.begin, second.end},
                  "this is a FEM animation file, not an expression entry",
                  "dictionary entries start with 'FEM Expression File'; animations (.anim) are "
                  "scripts for the player, not entries");
            stop_ = true;
            return std::nullopt;
        }
        if (word(second) != "Expression") {
            error(second, "expected 'Expression' after 'FEM'", std::string(kHint));
            return second;
        }
        skip_trivia();
        if (at_end()) {
            error({second.end, second.end}, "expected 'File' after 'FEM Expression'",
                  std::string(kHint));
            return std::nullopt;
        }
        const Span third = read_token();
        if (word(third) != "File") {
            error(third, "expected 'File' after 'FEM Expression'", std::string(kHint));
            return third;
        }
        result_.document.header = Span{first.begin, third.end};
        return std::nullopt;
    }

    // One element after the header: a brace or a key with its value. False to stop.
    bool element(Span token) {
        EntryDocument& doc = result_.document;
        const std::string_view text = word(token);
        if (doc.close_brace) {
            error(token, "text after the closing '}'",
                  "the closing brace ends the entry; move this inside it or remove it",
                  {{source_, *doc.close_brace, "the entry was closed here"}});
            return false;
        }
        if (text == "}") {
            if (doc.open_brace) {
                doc.close_brace = token;
            } else {
                error(token, "'}' without an opening '{'",
                      "put '{' before the header, or remove this brace");
            }
            return true;
        }
        if (text == "{") {
            error(token, "unexpected '{'", "only one pair of braces may surround the whole entry");
            return true;
        }
        if (const auto key = find_entry_key(text)) {
            field(*key, token);
            return true;
        }
        int number = 0;
        Side side = Side::both;
        if (parse_au_key(text, number, side)) {
            au_field(token, number, side);
            return true;
        }
        const std::string upper = upper_ascii(text);
        if (upper != text) {
            if (const auto key = find_entry_key(upper)) {
                error(token, "key '" + std::string(text) + "' must be written in upper case",
                      "write '" + upper + "'");
                field(*key, token);
                return true;
            }
            if (parse_au_key(upper, number, side)) {
                error(token, "key '" + std::string(text) + "' must be written in upper case",
                      "write '" + upper + "'");
                au_field(token, number, side);
                return true;
            }
        }
        if (text.size() >= 2 && text[0] == 'A' && text[1] == 'U') {
            error(token, "malformed action-unit key '" + std::string(text) + "'",
                  "write AU, the number and an optional side L or R, as in AU12 or AU12R");
            skip_token_value();
            return true;
        }
        if (looks_like_number(text)) {
            error(token, "unexpected value '" + std::string(text) + "' without a key",
                  "every value follows its key, as in 'AU12 50'");
            return true;
        }
        const std::vector<std::string> suggestions = closest_names(text, entry_key_names());
        std::string hint = did_you_mean(suggestions);
        if (hint.empty())
            hint = "the keys are " + key_list();
        error(token, "unknown key '" + std::string(text) + "'", hint);
        // Skip the value the way the intended key would take it, so the rest of the line is read.
        const auto intended =
            suggestions.empty() ? std::nullopt : find_entry_key(suggestions.front());
        if (intended && value_shape(*intended) == ValueShape::token) {
            skip_token_value();
        } else {
            line_value();
        }
        return true;
    }

    static std::string key_list() {
        std::string list;
        const auto& names = entry_key_names();
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (i)
                list += ", ";
            list += names[i];
        }
        return list + " and AUn (AU1, AU12R, ...)";
    }

    // The value token on the key's line, if there is one.
    std::optional<Span> token_value() {
        skip_blanks();
        if (at_end() || is_line_end(text_[pos_]) || is_brace(text_[pos_]) || text_[pos_] == '#') {
            return std::nullopt;
        }
        return read_token();
    }

    void skip_token_value() { token_value(); }

    // The rest of the line, without surrounding blanks; braces and '#' are part of it (the reader
    // rejects braces).
    Span line_value() {
        skip_blanks();
        const std::size_t begin = pos_;
        std::size_t end = begin;
        while (!at_end() && !is_line_end(text_[pos_])) {
            ++pos_;
            if (!is_blank(text_[pos_ - 1]))
                end = pos_;
        }
        pos_ = end;
        return {begin, end};
    }

    // The words up to the end of the line or to a word that starts with '#', which begins a
    // comment (no alias, symbol or tag may start with '#').
    Span list_value() {
        skip_blanks();
        const std::size_t begin = pos_;
        std::size_t end = begin;
        while (!at_end() && !is_line_end(text_[pos_]) && text_[pos_] != '#') {
            while (!at_end() && !is_space(text_[pos_]))
                ++pos_;
            end = pos_;
            skip_blanks();
        }
        pos_ = end;
        return {begin, end};
    }

    void missing_value(const EntryField& field, std::string_view key_text) {
        std::string example;
        switch (field.key) {
            case EntryKey::name:
                example = "NAME smile";
                break;
            case EntryKey::alias:
                example = "ALIAS grin";
                break;
            case EntryKey::symbol:
                example = "SYMBOL :-) :)";
                break;
            case EntryKey::meaning:
                example = "MEANING friendliness, pleasure";
                break;
            case EntryKey::region:
                example = "REGION lower_face";
                break;
            case EntryKey::picture:
                example = "PICTURE smile.png";
                break;
            case EntryKey::tags:
                example = "TAGS emotion";
                break;
            case EntryKey::duration:
                example = "DURATION 1000";
                break;
            case EntryKey::onset:
                example = "ONSET 20";
                break;
            case EntryKey::offset:
                example = "OFFSET 80";
                break;
            case EntryKey::au:
                example = std::string(key_text) + " 50";
                break;
        }
        error(field.key_span, std::string(key_text) + " has no value",
              "write the value on the same line, as in '" + example + "'");
    }

    void field(EntryKey key, Span key_span) {
        EntryField f;
        f.key = key;
        f.key_span = key_span;
        if (value_shape(key) == ValueShape::token) {
            if (const auto value = token_value()) {
                f.value_span = *value;
                f.items.push_back(*value);
            }
        } else {
            f.value_span = value_shape(key) == ValueShape::text ? line_value() : list_value();
            if (!f.value_span.empty()) {
                if (value_shape(key) == ValueShape::text) {
                    f.items.push_back(f.value_span);
                } else {
                    split_words(f.value_span, f.items);
                }
            }
        }
        if (!f.has_value()) {
            f.value_span = {key_span.end, key_span.end};
            missing_value(f, word(key_span));
        }
        result_.document.fields.push_back(std::move(f));
    }

    void au_field(Span key_span, int number, Side side) {
        EntryField f;
        f.key = EntryKey::au;
        f.key_span = key_span;
        f.au = number;
        f.side = side;
        if (const auto value = token_value()) {
            f.value_span = *value;
            f.items.push_back(*value);
        } else {
            f.value_span = {key_span.end, key_span.end};
            missing_value(f, word(key_span));
        }
        result_.document.fields.push_back(std::move(f));
    }

    void split_words(Span span, std::vector<Span>& out) const {
        std::size_t i = span.begin;
        while (i < span.end) {
            while (i < span.end && is_blank(text_[i]))
                ++i;
            const std::size_t begin = i;
            while (i < span.end && !is_blank(text_[i]))
                ++i;
            if (i > begin)
                out.push_back({begin, i});
        }
    }

    void finish() {
        EntryDocument& doc = result_.document;
        if (doc.open_brace && !doc.close_brace) {
            error({text_.size(), text_.size()}, "missing '}' at the end of the entry",
                  "close the brace opened before the header, or remove it",
                  {{source_, *doc.open_brace, "the entry was opened here"}});
        }
    }

    SourceFilePtr source_;
    std::string_view text_;
    std::size_t pos_ = 0;
    bool stop_ = false;  // the file is not an entry at all; reading on would only add noise
    EntryDocumentParse result_;
};

}  // namespace

ValueShape value_shape(EntryKey key) {
    for (const KeyInfo& info : kKeys) {
        if (info.key == key)
            return info.shape;
    }
    return ValueShape::token;
}

std::string_view entry_key_name(EntryKey key) {
    for (const KeyInfo& info : kKeys) {
        if (info.key == key)
            return info.name;
    }
    return "AU";
}

std::optional<EntryKey> find_entry_key(std::string_view word) {
    for (const KeyInfo& info : kKeys) {
        if (info.key != EntryKey::au && info.name == word)
            return info.key;
    }
    return std::nullopt;
}

const std::vector<std::string>& entry_key_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> all;
        for (const KeyInfo& info : kKeys) {
            if (info.key != EntryKey::au)
                all.emplace_back(info.name);
        }
        return all;
    }();
    return names;
}

std::string_view EntryDocument::newline() const {
    const std::string_view all = text();
    if (all.find("\r\n") != std::string_view::npos)
        return "\r\n";
    // Old Mac files end their lines with a lone "\r" (SourceFile counts those lines too).
    if (all.find('\r') != std::string_view::npos && all.find('\n') == std::string_view::npos)
        return "\r";
    return "\n";
}

EntryDocumentParse parse_entry_document(SourceFilePtr source) {
    return DocumentParser(std::move(source)).run();
}

}  // namespace mien
