#include "lexicon/entry_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "facs/action_unit.h"
#include "lexicon/name_key.h"
#include "source/closest_names.h"

namespace mien {
namespace {

constexpr long long kMaxDurationMs = 3'600'000;  // an hour: anything longer is a typo

std::string au_key_text(int au, Side side) {
    std::string text = "AU" + std::to_string(au);
    if (side == Side::left)
        text += 'L';
    if (side == Side::right)
        text += 'R';
    return text;
}

std::optional<long long> parse_whole(std::string_view text) {
    long long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size())
        return std::nullopt;
    return value;
}

std::optional<double> parse_decimal(std::string_view text) {
    double value = 0;
    const auto [end, error] =
        std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::fixed);
    if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

// "did you mean AU2 (outer brow raiser) or AU4 (brow lowerer)?" for the known AUs at most two
// numbers away, since a wrong AU number is most often a slip of one digit.
std::string unknown_au_hint(int number) {
    std::vector<const ActionUnit*> near;
    for (const ActionUnit& au : au_catalogue()) {
        if (std::abs(au.number - number) <= 2)
            near.push_back(&au);
    }
    std::stable_sort(near.begin(), near.end(), [number](const ActionUnit* a, const ActionUnit* b) {
        return std::abs(a->number - number) < std::abs(b->number - number);
    });
    std::string hint = "FACS has no AU" + std::to_string(number);
    if (near.empty())
        return hint + "; `mien aus` lists the action units";
    auto describe = [](const ActionUnit* au) {
        return "AU" + std::to_string(au->number) + " (" + std::string(au->name) + ")";
    };
    hint += "; did you mean " + describe(near[0]);
    if (near.size() > 1)
        hint += " or " + describe(near[1]);
    return hint + "?";
}

class EntryReader {
  public:
    explicit EntryReader(SourceFilePtr source) {
        EntryDocumentParse parse = parse_entry_document(std::move(source));
        result_.document = std::move(parse.document);
        result_.diagnostics = std::move(parse.diagnostics);
        result_.entry.file = result_.document.source;
    }

    EntryRead run() {
        for (const EntryField& field : result_.document.fields) {
            if (!field.has_value())
                continue;  // already reported by the document parser
            if (field.key == EntryKey::au) {
                action_unit(field);
            } else if (claim(field)) {
                value(field);
            }
        }
        check_timing();
        // A file in which nothing was recognised has had its error already.
        const bool recognised = result_.document.header || !result_.document.fields.empty();
        if (!name_field_ && recognised) {
            const EntryDocument& doc = result_.document;
            const Span at = doc.header ? *doc.header : Span{0, 0};
            error(at, "entry has no NAME", "add a line such as 'NAME smile' after the header");
        }
        sort_diagnostics(result_.diagnostics);
        return std::move(result_);
    }

  private:
    std::string_view text(Span span) const { return result_.document.text_of(span); }

    void error(Span span, std::string message, std::string hint = {},
               std::vector<RelatedLocation> related = {}) {
        result_.diagnostics.push_back(Diagnostic{Severity::error, std::move(message),
                                                 result_.document.source, span, std::move(hint),
                                                 std::move(related)});
    }
    void warning(Span span, std::string message, std::string hint = {}) {
        result_.diagnostics.push_back(Diagnostic{Severity::warning,
                                                 std::move(message),
                                                 result_.document.source,
                                                 span,
                                                 std::move(hint),
                                                 {}});
    }
    RelatedLocation note(Span span, std::string message) const {
        return {result_.document.source, span, std::move(message)};
    }

    // Single-valued keys may appear once; list keys (ALIAS, SYMBOL, TAGS) may repeat and add up.
    bool claim(const EntryField& field) {
        if (value_shape(field.key) == ValueShape::list)
            return true;
        const auto [it, inserted] = first_of_key_.emplace(field.key, &field);
        if (inserted)
            return true;
        const std::string key(entry_key_name(field.key));
        error(field.key_span, "duplicate " + key,
              "an entry sets " + key + " once; remove one of them",
              {note(it->second->key_span, key + " is first set here")});
        return false;
    }

    void value(const EntryField& field) {
        LexiconEntry& entry = result_.entry;
        switch (field.key) {
            case EntryKey::name:
                name(field);
                break;
            case EntryKey::alias:
                for (const Span item : field.items)
                    alias(item);
                break;
            case EntryKey::symbol:
                for (const Span item : field.items)
                    symbol(item);
                break;
            case EntryKey::meaning:
                if (no_braces(field, "MEANING"))
                    entry.meaning = std::string(text(field.value_span));
                break;
            case EntryKey::picture:
                if (no_braces(field, "PICTURE"))
                    entry.picture = std::string(text(field.value_span));
                break;
            case EntryKey::region:
                region(field);
                break;
            case EntryKey::tags:
                for (const Span item : field.items)
                    tag(item);
                break;
            case EntryKey::duration:
                duration(field);
                break;
            case EntryKey::onset:
            case EntryKey::offset:
                percent(field);
                break;
            case EntryKey::au:
                break;
        }
    }

    void name(const EntryField& field) {
        const Span span = field.items.front();
        const std::string_view name = text(span);
        name_field_ = &field;
        if (!is_valid_entry_name(name)) {
            error(span, "invalid entry name '" + std::string(name) + "'", kNameHint);
            return;
        }
        result_.entry.name = std::string(name);
        result_.entry.name_span = span;
        remember_name(span);
    }

    static constexpr const char* kNameHint =
        "a name starts with a letter and uses letters, digits, '_' and '-'";

    // Names and aliases of one entry must differ in the form used for look-up.
    bool remember_name(Span span) {
        const auto [it, inserted] = own_names_.emplace(name_key(text(span)), span);
        if (inserted)
            return true;
        error(span,
              "'" + std::string(text(span)) + "' repeats the name '" +
                  std::string(text(it->second)) + "' of this entry",
              "names compare ignoring case, '-', '_' and spaces; remove the repetition",
              {note(it->second, "first given here")});
        return false;
    }

    void alias(Span span) {
        const std::string_view alias = text(span);
        if (!is_valid_entry_name(alias)) {
            error(span, "invalid alias '" + std::string(alias) + "'", kNameHint);
            return;
        }
        if (remember_name(span)) {
            result_.entry.aliases.emplace_back(alias);
        }
    }

    void symbol(Span span) {
        const std::string_view symbol = text(span);
        if (const std::string problem = symbol_problem(symbol); !problem.empty()) {
            error(span, "symbol '" + std::string(symbol) + "' " + problem, symbol_hint(symbol));
            return;
        }
        const auto [it, inserted] = own_symbols_.emplace(std::string(symbol), span);
        if (!inserted) {
            error(span, "symbol '" + std::string(symbol) + "' is listed twice",
                  "remove one of them", {note(it->second, "first listed here")});
            return;
        }
        result_.entry.symbols.emplace_back(symbol);
    }

    static std::string symbol_hint(std::string_view symbol) {
        if (!symbol.empty() && is_valid_entry_name(symbol)) {
            return "a word is a name: list it under ALIAS";
        }
        return "symbols are emoticon-like marks such as :-) or ;-) that scripts write inside "
               "braces";
    }

    void tag(Span span) {
        const std::string_view tag = text(span);
        bool ok = !tag.empty();
        for (char c : tag) {
            ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-');
        }
        if (!ok) {
            error(span, "invalid tag '" + std::string(tag) + "'",
                  "tags are lower-case words of letters, digits, '_' and '-'");
            return;
        }
        for (const std::string& earlier : result_.entry.tags) {
            if (earlier == tag) {
                warning(span, "tag '" + std::string(tag) + "' is listed twice",
                        "remove one of them");
                return;
            }
        }
        result_.entry.tags.emplace_back(tag);
    }

    bool no_braces(const EntryField& field, std::string_view key) {
        const std::string_view value = text(field.value_span);
        const std::size_t brace = value.find_first_of("{}");
        if (brace == std::string_view::npos)
            return true;
        const std::size_t at = field.value_span.begin + brace;
        error({at, at + 1}, std::string(key) + " cannot contain '" + value[brace] + "'",
              "braces delimit an entry and script emblems; rephrase without them");
        return false;
    }

    void region(const EntryField& field) {
        const Span span = field.items.front();
        const std::string_view name = text(span);
        FaceRegion region{};
        if (parse_region(name, region)) {
            result_.entry.region = region;
            return;
        }
        std::vector<std::string> regions;
        for (FaceRegion r :
             {FaceRegion::upper_face, FaceRegion::lower_face, FaceRegion::eyes, FaceRegion::head}) {
            regions.emplace_back(region_name(r));
        }
        std::string hint = did_you_mean(closest_names(name, regions));
        if (hint.empty())
            hint = "the regions are upper_face, lower_face, eyes and head";
        error(span, "unknown region '" + std::string(name) + "'", hint);
    }

    void duration(const EntryField& field) {
        const Span span = field.items.front();
        const std::string value(text(span));
        const auto number = parse_whole(value);
        if (!number) {
            error(span, "DURATION must be a whole number of milliseconds, found '" + value + "'",
                  "write the duration in milliseconds without a unit, as in 'DURATION 1500'");
            return;
        }
        if (*number < 1 || *number > kMaxDurationMs) {
            error(span,
                  "DURATION must be from 1 to " + std::to_string(kMaxDurationMs) + " ms, found '" +
                      value + "'",
                  "the duration is the whole expression, onset to end, in milliseconds");
            return;
        }
        result_.entry.duration = std::chrono::milliseconds(*number);
    }

    void percent(const EntryField& field) {
        const Span span = field.items.front();
        const std::string value(text(span));
        const std::string key(entry_key_name(field.key));
        const auto number = parse_whole(value);
        if (!number || *number < 0 || *number > 100) {
            error(span, key + " must be a whole percentage from 0 to 100, found '" + value + "'",
                  key + " is the point of the duration, in percent, at which the apex is " +
                      (field.key == EntryKey::onset ? "reached" : "left"));
            return;
        }
        if (field.key == EntryKey::onset) {
            result_.entry.onset_percent = static_cast<int>(*number);
            onset_span_ = span;
        } else {
            result_.entry.offset_percent = static_cast<int>(*number);
            offset_span_ = span;
        }
    }

    void check_timing() {
        const LexiconEntry& entry = result_.entry;
        if (entry.onset_percent <= entry.offset_percent)
            return;
        // Only reachable with both keys read successfully (the defaults are 0 and 100).
        error(*offset_span_,
              "OFFSET " + std::to_string(entry.offset_percent) + "% comes before ONSET " +
                  std::to_string(entry.onset_percent) + "%",
              "the apex is reached at ONSET and left at OFFSET: 0 <= ONSET <= OFFSET <= 100",
              {note(*onset_span_, "ONSET is set here")});
    }

    void action_unit(const EntryField& field) {
        const std::string key = au_key_text(field.au, field.side);
        const ActionUnit* au = find_au(field.au);
        if (!au) {
            error(field.key_span, "unknown action unit AU" + std::to_string(field.au),
                  unknown_au_hint(field.au));
            return;
        }
        if (field.side != Side::both && !au->can_be_unilateral) {
            error(field.key_span,
                  "AU" + std::to_string(field.au) + " (" + std::string(au->name) +
                      ") cannot be one-sided",
                  "remove the side suffix: write 'AU" + std::to_string(field.au) + "'");
            return;
        }
        const Span value_span = field.items.front();
        const std::string value(text(value_span));
        const auto percent = parse_decimal(value);
        if (!percent) {
            error(value_span, key + " intensity '" + value + "' is not a number",
                  "write a percentage from 0 to 100, as in '" + key + " 55'");
            return;
        }
        if (*percent < 0.0 || *percent > 100.0) {
            error(value_span, key + " intensity " + value + " is outside 0-100",
                  "intensities are percentages: 0 (absent) to 100 (maximum)");
            return;
        }
        if (!claim_au(field, key))
            return;
        AuActivation activation;
        activation.au = field.au;
        activation.side = field.side;
        activation.intensity = *percent / 100.0;
        activation.explicit_intensity = true;
        activation.begin = field.key_span.begin;
        activation.end = value_span.end;
        result_.entry.aus.push_back(activation);
    }

    // An AU may be set once per side; a both-sides key excludes the one-sided keys of that AU.
    bool claim_au(const EntryField& field, const std::string& key) {
        const auto [it, inserted] = first_au_.emplace(std::pair{field.au, field.side}, &field);
        if (!inserted) {
            error(field.key_span, "duplicate " + key,
                  "an entry sets " + key + " once; remove one of them",
                  {note(it->second->key_span, key + " is first set here")});
            return false;
        }
        for (const auto& [other, other_field] : first_au_) {
            if (other.first != field.au || other.second == field.side)
                continue;
            if (other.second != Side::both && field.side != Side::both)
                continue;
            const std::string both = "AU" + std::to_string(field.au);
            error(field.key_span,
                  key + " overlaps " + au_key_text(other.first, other.second) +
                      (field.side == Side::both ? ", which already moves one side"
                                                : ", which already moves both sides"),
                  "use " + both + "L and " + both + "R for an asymmetric action",
                  {note(other_field->key_span,
                        au_key_text(other.first, other.second) + " is set here")});
            first_au_.erase(std::pair{field.au, field.side});
            return false;
        }
        return true;
    }

    EntryRead result_;
    const EntryField* name_field_ = nullptr;
    std::map<EntryKey, const EntryField*> first_of_key_;
    std::map<std::pair<int, Side>, const EntryField*> first_au_;
    std::map<std::string, Span> own_names_;
    std::map<std::string, Span> own_symbols_;
    std::optional<Span> onset_span_;
    std::optional<Span> offset_span_;
};

}  // namespace

std::string symbol_problem(std::string_view symbol) {
    if (symbol.empty())
        return "is empty";
    for (char c : symbol) {
        if (c == '{' || c == '}')
            return std::string("contains '") + c + "'";
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
            return "contains whitespace";
    }
    bool word_like = true;
    for (char c : symbol) {
        const bool letter_or_digit =
            (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
        word_like = word_like && (letter_or_digit || c == '_' || c == '-');
    }
    if (word_like)
        return "is a word, not a symbol";
    if (looks_like_facs_code(symbol))
        return "would be read as a FACS code";
    if (symbol.front() == '/')
        return "starts with '/', which closes a span in scripts";
    if (symbol.front() == '#')
        return "starts with '#', which begins a comment";
    return {};
}

EntryRead read_entry(SourceFilePtr source) {
    return EntryReader(std::move(source)).run();
}

EntryRead read_entry_file(const std::string& path) {
    std::string reason;
    SourceFilePtr source = read_source_file(path, input_limits::kDictionaryEntry, reason);
    if (!source) {
        EntryRead failed;
        failed.diagnostics.push_back(Diagnostic{Severity::error,
                                                "cannot read entry file '" + path + "': " + reason,
                                                nullptr,
                                                {},
                                                {},
                                                {}});
        return failed;
    }
    return read_entry(std::move(source));
}

}  // namespace mien
