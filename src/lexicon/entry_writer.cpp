#include "lexicon/entry_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "files/output_file.h"
#include "lexicon/entry_reader.h"

namespace mien {
namespace {

constexpr double kIntensityTolerance = 5e-5;  // half of the 0.01 % the writer prints

std::string au_key(const AuActivation& a) {
    std::string key = "AU" + std::to_string(a.au);
    if (a.side == Side::left)
        key += 'L';
    if (a.side == Side::right)
        key += 'R';
    return key;
}

std::string format_intensity(double intensity) {
    const double percent = std::round(intensity * 10000.0) / 100.0;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", percent);
    return buffer;
}

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& word : words)
        out += (out.empty() ? "" : " ") + word;
    return out;
}

std::optional<double> number_of(std::string_view text) {
    double value = 0;
    const auto [end, error] =
        std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::fixed);
    if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

// One key of the entry with its value as the writer prints it.
struct KeyLine {
    EntryKey key;
    std::string value;
    const AuActivation* au = nullptr;
};

// Every key `entry` gives a value, in canonical order.
std::vector<KeyLine> canonical_lines(const LexiconEntry& entry) {
    std::vector<KeyLine> lines;
    lines.push_back({EntryKey::name, entry.name});
    if (!entry.aliases.empty())
        lines.push_back({EntryKey::alias, join(entry.aliases)});
    if (!entry.symbols.empty())
        lines.push_back({EntryKey::symbol, join(entry.symbols)});
    if (!entry.meaning.empty())
        lines.push_back({EntryKey::meaning, entry.meaning});
    if (entry.region)
        lines.push_back({EntryKey::region, std::string(region_name(*entry.region))});
    if (!entry.picture.empty())
        lines.push_back({EntryKey::picture, entry.picture});
    if (!entry.tags.empty())
        lines.push_back({EntryKey::tags, join(entry.tags)});
    lines.push_back({EntryKey::duration, std::to_string(entry.duration.count())});
    lines.push_back({EntryKey::onset, std::to_string(entry.onset_percent)});
    lines.push_back({EntryKey::offset, std::to_string(entry.offset_percent)});
    for (const AuActivation& a : entry.aus) {
        lines.push_back({EntryKey::au, format_intensity(a.intensity), &a});
    }
    return lines;
}

std::string key_text(const KeyLine& line) {
    return line.au ? au_key(*line.au) : std::string(entry_key_name(line.key));
}

// Timing keys that hold their default need not be added to a file that lacks them: absent, they
// read as the default already.
bool is_default(const KeyLine& line) {
    switch (line.key) {
        case EntryKey::duration:
            return line.value == "1000";
        case EntryKey::onset:
            return line.value == "0";
        case EntryKey::offset:
            return line.value == "100";
        default:
            return false;
    }
}

struct Edit {
    Span span;  // bytes replaced (empty for an insertion)
    std::string text;
};

class DocumentUpdate {
  public:
    DocumentUpdate(const EntryDocument& document, const LexiconEntry& entry)
        : doc_(document), entry_(entry), text_(document.text()) {}

    std::string run() {
        std::vector<KeyLine> added;
        for (const KeyLine& line : canonical_lines(entry_)) {
            const std::vector<const EntryField*> fields = fields_for(line);
            if (fields.empty()) {
                if (!is_default(line))
                    added.push_back(line);
                continue;
            }
            update(line, fields);
        }
        remove_dropped();
        if (!added.empty())
            insert(added);
        return apply();
    }

  private:
    std::vector<const EntryField*> fields_for(const KeyLine& line) {
        std::vector<const EntryField*> found;
        for (const EntryField& field : doc_.fields) {
            if (field.key != line.key)
                continue;
            if (line.au && (field.au != line.au->au || field.side != line.au->side))
                continue;
            found.push_back(&field);
            used_.push_back(&field);
            // Single-valued keys: only the first counts (a duplicate is an error in the file).
            if (value_shape(line.key) != ValueShape::list)
                break;
        }
        return found;
    }

    bool reads_as(const KeyLine& line, const std::vector<const EntryField*>& fields) const {
        if (value_shape(line.key) == ValueShape::list) {
            std::vector<std::string> words;
            for (const EntryField* field : fields) {
                for (const Span item : field->items)
                    words.emplace_back(doc_.text_of(item));
            }
            return join(words) == line.value;
        }
        const EntryField& field = *fields.front();
        if (!field.has_value())
            return false;
        const std::string_view written = doc_.text_of(field.value_span);
        if (line.key == EntryKey::au) {
            const auto value = number_of(written);
            return value && std::abs(*value / 100.0 - line.au->intensity) < 1e-9;
        }
        if (line.key == EntryKey::duration || line.key == EntryKey::onset ||
            line.key == EntryKey::offset) {
            const auto value = number_of(written);
            return value && std::to_string(static_cast<long long>(*value)) == line.value &&
                   written.find('.') == std::string_view::npos;
        }
        return written == line.value;
    }

    void update(const KeyLine& line, const std::vector<const EntryField*>& fields) {
        if (reads_as(line, fields))
            return;
        const EntryField& first = *fields.front();
        edits_.push_back({first.value_span, first.has_value() ? line.value : " " + line.value});
        for (std::size_t i = 1; i < fields.size(); ++i)
            remove(*fields[i]);
    }

    // Fields of keys the entry no longer has.
    void remove_dropped() {
        for (const EntryField& field : doc_.fields) {
            if (std::find(used_.begin(), used_.end(), &field) != used_.end())
                continue;
            const bool duplicate =
                std::any_of(used_.begin(), used_.end(), [&](const EntryField* u) {
                    return u->key == field.key && (field.key != EntryKey::au ||
                                                   (u->au == field.au && u->side == field.side));
                });
            // A second copy of a key the entry has is a file error; leave it for the reader.
            if (!duplicate)
                remove(field);
        }
    }

    // Removes a field with its line when nothing else is on it, else with the blanks before it.
    // The line holding byte `offset`, as SourceFile counts lines ("\n", "\r\n" or a lone "\r").
    struct Line {
        std::size_t begin = 0;
        std::size_t end = 0;   // where its terminator begins (or the text ends)
        std::size_t next = 0;  // after its terminator: where the next line begins
    };
    Line line_at(std::size_t offset) const {
        if (!doc_.source)
            return {0, text_.size(), text_.size()};
        const SourceFile& source = *doc_.source;
        const int number = source.line_column(offset).line;
        const std::size_t begin = source.line_start(number);
        return {begin, begin + source.line(number).size(), source.line_start(number + 1)};
    }

    void remove(const EntryField& field) {
        const std::size_t end = std::max(field.value_span.end, field.key_span.end);
        const std::size_t line_begin = line_at(field.key_span.begin).begin;
        const Line last = line_at(end);
        const std::size_t line_end = last.end;
        auto blank = [&](std::size_t from, std::size_t to) {
            for (std::size_t i = from; i < to; ++i) {
                if (!is_blank(text_[i]))
                    return false;
            }
            return true;
        };
        if (blank(line_begin, field.key_span.begin) && blank(end, line_end)) {
            edits_.push_back({{line_begin, last.next}, {}});
            return;
        }
        std::size_t begin = field.key_span.begin;
        while (begin > line_begin && is_blank(text_[begin - 1]))
            --begin;
        std::size_t stop = end;
        if (begin == line_begin) {
            while (stop < line_end && is_blank(text_[stop]))
                ++stop;
        }
        edits_.push_back({{begin, stop}, {}});
    }

    // New keys go after the line of the last key (or of the header), inside the braces.
    void insert(const std::vector<KeyLine>& added) {
        const std::string newline(doc_.newline());
        std::size_t anchor = 0;
        if (!doc_.fields.empty()) {
            const EntryField& last = doc_.fields.back();
            anchor = std::max(last.key_span.end, last.value_span.end);
        } else if (doc_.header) {
            anchor = doc_.header->end;
        } else if (doc_.open_brace) {
            anchor = doc_.open_brace->end;
        }
        const std::size_t limit = doc_.close_brace ? doc_.close_brace->begin : text_.size();
        std::string lines;
        for (const KeyLine& line : added)
            lines += key_text(line) + " " + line.value + newline;

        const Line anchor_line = line_at(anchor);
        const bool ends_a_line = limit == 0 || text_[limit - 1] == '\n' || text_[limit - 1] == '\r';
        if (anchor_line.next > anchor_line.end && anchor_line.next <= limit) {
            edits_.push_back({{anchor_line.next, anchor_line.next}, lines});
        } else if (ends_a_line) {
            edits_.push_back({{limit, limit}, lines});
        } else if (doc_.close_brace) {
            edits_.push_back({{limit, limit}, newline + lines});
        } else {
            // The file ends without a line break: keep it that way.
            lines.resize(lines.size() - newline.size());
            edits_.push_back({{limit, limit}, newline + lines});
        }
    }

    std::string apply() {
        std::stable_sort(edits_.begin(), edits_.end(), [](const Edit& a, const Edit& b) {
            return a.span.begin != b.span.begin ? a.span.begin < b.span.begin
                                                : a.span.end < b.span.end;
        });
        std::string out;
        std::size_t cursor = 0;
        for (const Edit& edit : edits_) {
            // Removals of two fields of one line may share the blanks between them.
            const std::size_t begin = std::max(edit.span.begin, cursor);
            out.append(text_.substr(cursor, begin - cursor));
            out += edit.text;
            cursor = std::max(cursor, edit.span.end);
        }
        out.append(text_.substr(cursor));
        return out;
    }

    const EntryDocument& doc_;
    const LexiconEntry& entry_;
    std::string_view text_;
    std::vector<const EntryField*> used_;
    std::vector<Edit> edits_;
};

bool same_aus(const std::vector<AuActivation>& a, const std::vector<AuActivation>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].au != b[i].au || a[i].side != b[i].side ||
            std::abs(a[i].intensity - b[i].intensity) > kIntensityTolerance) {
            return false;
        }
    }
    return true;
}

// Whether `read` holds what `entry` says (the order of AUs included).
bool reads_back_as(const LexiconEntry& read, const LexiconEntry& entry) {
    return read.name == entry.name && read.aliases == entry.aliases &&
           read.symbols == entry.symbols && read.meaning == entry.meaning &&
           read.region == entry.region && read.picture == entry.picture &&
           read.tags == entry.tags && read.duration == entry.duration &&
           read.onset_percent == entry.onset_percent &&
           read.offset_percent == entry.offset_percent && same_aus(read.aus, entry.aus);
}

}  // namespace

std::string format_entry(const LexiconEntry& entry) {
    std::string text = "FEM Expression File\n";
    for (const KeyLine& line : canonical_lines(entry)) {
        text += key_text(line) + " " + line.value + "\n";
    }
    return text;
}

std::string update_entry_text(const EntryDocument& document, const LexiconEntry& entry) {
    return DocumentUpdate(document, entry).run();
}

std::string entry_text(const LexiconEntry& entry) {
    if (!entry.file)
        return format_entry(entry);
    const EntryDocumentParse parse = parse_entry_document(entry.file);
    return update_entry_text(parse.document, entry);
}

std::optional<Diagnostic> save_entry(const LexiconEntry& entry, const std::string& path) {
    const std::string text = entry_text(entry);
    const EntryRead check = read_entry(make_source(path, text));
    for (const Diagnostic& d : check.diagnostics) {
        if (d.severity != Severity::error)
            continue;
        Diagnostic refusal = d;
        refusal.message = "entry '" + entry.name + "' not saved: " + d.message;
        return refusal;
    }
    if (!reads_back_as(check.entry, entry)) {
        return Diagnostic{Severity::error,
                          "entry '" + entry.name +
                              "' not saved: its text would not read back as "
                              "the same entry",
                          nullptr,
                          {},
                          "a value cannot be written in the entry format (a line break in MEANING, "
                          "a space in an alias or symbol?)",
                          {}};
    }
    // Saving an entry replaces the file it was read from: that is the point of an editor.
    OutputOptions output;
    output.replaces_its_input = true;
    if (const auto failure = write_file_atomically(path, text, output)) {
        return Diagnostic{Severity::error,
                          "cannot save entry '" + entry.name + "': " + *failure,
                          nullptr,
                          {},
                          {},
                          {}};
    }
    return std::nullopt;
}

}  // namespace mien
