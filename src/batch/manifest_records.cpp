#include "batch/manifest_records.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "source/ascii_case.h"
#include "source/json_string.h"

namespace mien {
namespace {

bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

bool is_line_end(std::string_view text, std::size_t at) {
    return at >= text.size() || text[at] == '\n' || text[at] == '\r';
}

// Past the line end at `at` ("\n", "\r\n" or "\r"), if there is one.
std::size_t past_line_end(std::string_view text, std::size_t at) {
    if (at < text.size() && text[at] == '\r')
        ++at;
    if (at < text.size() && text[at] == '\n')
        ++at;
    return at;
}

std::size_t line_end(std::string_view text, std::size_t at) {
    while (!is_line_end(text, at))
        ++at;
    return at;
}

// One CSV field from `at`, which is after any blanks; `at` ends on the ',' or line end after it.
ManifestCell read_csv_field(const SourceFilePtr& file, std::size_t& at,
                            std::vector<Diagnostic>& diagnostics) {
    const std::string_view text = file->text();
    ManifestCell cell;
    const std::size_t start = at;
    if (at < text.size() && text[at] == '"') {
        ++at;
        cell.content = {at, at};
        bool closed = false;
        while (at < text.size()) {
            if (text[at] == '"') {
                if (at + 1 < text.size() && text[at + 1] == '"') {
                    cell.text += '"';
                    at += 2;
                    continue;
                }
                ++at;
                closed = true;
                break;
            }
            cell.text += text[at++];
        }
        cell.content.end = closed ? at - 1 : at;
        cell.span = {start, at};
        if (!closed) {
            diagnostics.push_back(
                make_error(file, {start, start + 1}, "this quote is never closed",
                           "a quote inside a quoted field is written twice: \"\""));
            return cell;
        }
        while (at < text.size() && is_blank(text[at]))
            ++at;
        if (!is_line_end(text, at) && text[at] != ',') {
            diagnostics.push_back(make_error(
                file, {at, at + 1}, "after a quoted field comes ',' or the end of the line",
                "quote the whole field, and write a quote inside it twice: \"\""));
            while (!is_line_end(text, at) && text[at] != ',')
                ++at;
        }
        return cell;
    }
    while (!is_line_end(text, at) && text[at] != ',')
        ++at;
    std::size_t end = at;
    while (end > start && is_blank(text[end - 1]))
        --end;
    cell.text = std::string(text.substr(start, end - start));
    cell.span = cell.content = {start, end};
    if (cell.text.find('"') != std::string::npos) {
        diagnostics.push_back(make_error(file, cell.span, "a quote inside an unquoted field",
                                         "quote the whole field, and write a quote inside it "
                                         "twice: \"say \"\"hi\"\"\""));
    }
    return cell;
}

// JSON Lines: one object per line.
class JsonLine {
  public:
    JsonLine(const SourceFilePtr& file, std::size_t begin, std::size_t end,
             std::vector<Diagnostic>& diagnostics)
        : file_(file), text_(file->text()), at_(begin), end_(end), diagnostics_(diagnostics) {}

    // The object's members as cells; false after reporting the first problem.
    bool read(ManifestRecord& record) {
        skip_blanks();
        if (!expect('{', "a line of a JSON Lines manifest is one object: {\"expression\": ...}"))
            return false;
        skip_blanks();
        if (peek() == '}') {
            ++at_;
        } else {
            for (;;) {
                skip_blanks();
                ManifestCell cell;
                const std::size_t key_start = at_;
                if (peek() != '"')
                    return fail({at_, at_ + 1}, "a key here, in double quotes");
                std::string key;
                Span content;
                if (!read_string(key, content))
                    return false;
                cell.column = lower_ascii(key);
                const Span key_span{key_start, at_};
                cell.name = key_span;
                for (const ManifestCell& other : record.cells) {
                    if (other.column == cell.column)
                        return fail(key_span, "'" + key + "' is given twice in this object");
                }
                skip_blanks();
                if (!expect(':', "a ':' after the key"))
                    return false;
                skip_blanks();
                if (!read_value(cell))
                    return false;
                record.cells.push_back(std::move(cell));
                skip_blanks();
                if (peek() == ',') {
                    ++at_;
                    continue;
                }
                if (!expect('}', "',' or '}' after a value"))
                    return false;
                break;
            }
        }
        skip_blanks();
        if (at_ < end_)
            return fail({at_, end_}, "one object per line: this comes after its '}'");
        return true;
    }

  private:
    char peek() const { return at_ < end_ ? text_[at_] : '\0'; }
    void skip_blanks() {
        while (at_ < end_ && (is_blank(text_[at_]) || text_[at_] == '\r'))
            ++at_;
    }
    bool fail(Span span, std::string message, std::string hint = {}) {
        span.end = std::max(span.end, span.begin + 1);
        diagnostics_.push_back(make_error(file_, span, std::move(message), std::move(hint)));
        return false;
    }
    bool expect(char c, const std::string& what) {
        if (peek() == c) {
            ++at_;
            return true;
        }
        return fail({at_, at_ + 1}, std::string("expected ") + what);
    }
    // A JSON string at `at_` (on its opening quote).
    bool read_string(std::string& out, Span& content) {
        const std::size_t start = at_;
        const JsonStringRead read =
            read_json_string(text_.substr(start + 1, end_ - start - 1), out);
        if (!read.ok) {
            if (read.unclosed)
                return fail({start, start + 1}, read.error);
            return fail({start + 1 + read.error_span.begin, start + 1 + read.error_span.end},
                        read.error, read.hint);
        }
        content = {start + 1, start + 1 + read.close};
        at_ = content.end + 1;
        return true;
    }
    bool read_value(ManifestCell& cell) {
        const std::size_t start = at_;
        const char c = peek();
        if (c == '"') {
            if (!read_string(cell.text, cell.content))
                return false;
            cell.span = {start, at_};
            return true;
        }
        if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
            while (at_ < end_ && (std::isdigit(static_cast<unsigned char>(text_[at_])) ||
                                  std::string_view("+-.eE").find(text_[at_]) != std::string::npos))
                ++at_;
            cell.text = std::string(text_.substr(start, at_ - start));
            cell.span = cell.content = {start, at_};
            return true;
        }
        if (text_.substr(at_, 4) == "null") {
            at_ += 4;
            cell.span = cell.content = {start, at_};
            return true;
        }
        return fail({start, start + 1}, "a value here is a string, a number or null",
                    "write \"512x512\" for a size, 0.5 for an intensity");
    }

    SourceFilePtr file_;
    std::string_view text_;
    std::size_t at_, end_;
    std::vector<Diagnostic>& diagnostics_;
};

}  // namespace

const ManifestCell* ManifestRecord::find(std::string_view column) const {
    for (const ManifestCell& cell : cells) {
        if (cell.column == column)
            return cell.text.empty() ? nullptr : &cell;
    }
    return nullptr;
}

bool is_json_lines_manifest(const SourceFile& file) {
    const std::string extension =
        lower_ascii(std::filesystem::path(file.path()).extension().string());
    if (extension == ".csv")
        return false;
    if (extension == ".jsonl" || extension == ".ndjson")
        return true;
    const std::string_view text = file.text();
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    return first != std::string_view::npos && text[first] == '{';
}

ManifestRecords read_csv_records(const SourceFilePtr& file) {
    ManifestRecords out;
    const std::string_view text = file->text();
    std::size_t at = 0;
    bool header_read = false;
    while (at < text.size()) {
        const std::size_t row_start = at;
        std::size_t first = at;
        while (first < text.size() && is_blank(text[first]))
            ++first;
        if (is_line_end(text, first) || text[first] == '#') {
            at = past_line_end(text, line_end(text, first));
            continue;
        }
        std::vector<ManifestCell> fields;
        at = first;
        for (;;) {
            while (at < text.size() && is_blank(text[at]))
                ++at;
            fields.push_back(read_csv_field(file, at, out.diagnostics));
            if (at < text.size() && text[at] == ',') {
                ++at;
                continue;
            }
            break;
        }
        const Span row{row_start, line_end(text, at)};
        at = past_line_end(text, at);
        if (!header_read) {
            header_read = true;
            for (const ManifestCell& field : fields) {
                const std::string name = lower_ascii(field.text);
                if (name.empty()) {
                    out.diagnostics.push_back(
                        make_error(file, {field.span.begin, field.span.begin + 1},
                                   "a column without a name", "the first row names the columns"));
                } else if (std::find(out.columns.begin(), out.columns.end(), name) !=
                           out.columns.end()) {
                    out.diagnostics.push_back(make_error(
                        file, field.span, "the column '" + field.text + "' is named twice"));
                }
                out.columns.push_back(name);
                out.header.push_back(field.span);
            }
            continue;
        }
        ManifestRecord record;
        record.span = row;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (i >= out.columns.size()) {
                if (!fields[i].text.empty()) {
                    out.diagnostics.push_back(
                        make_error(file, fields[i].span,
                                   "this row has more fields than the header has columns (" +
                                       std::to_string(out.columns.size()) + ")",
                                   "quote a field that holds a comma: \"a, b\""));
                }
                continue;
            }
            fields[i].column = out.columns[i];
            fields[i].name = out.header[i];
            record.cells.push_back(std::move(fields[i]));
        }
        out.records.push_back(std::move(record));
    }
    return out;
}

ManifestRecords read_json_lines_records(const SourceFilePtr& file) {
    ManifestRecords out;
    const std::string_view text = file->text();
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t end =
            text.find('\n', at) == std::string_view::npos ? text.size() : text.find('\n', at);
        const std::size_t first = text.find_first_not_of(" \t\r", at);
        if (first < end) {
            ManifestRecord record;
            std::size_t last = end;
            while (last > first && (text[last - 1] == '\r' || is_blank(text[last - 1])))
                --last;
            record.span = {first, last};
            JsonLine line(file, first, last, out.diagnostics);
            if (line.read(record))
                out.records.push_back(std::move(record));
        }
        at = end + 1;
    }
    return out;
}

}  // namespace mien
