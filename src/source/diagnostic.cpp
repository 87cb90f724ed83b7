#include "source/diagnostic.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace mien {
namespace {

constexpr const char* kReset = "\033[0m";
constexpr const char* kBold = "\033[1m";
constexpr const char* kRed = "\033[1;31m";
constexpr const char* kYellow = "\033[1;33m";
constexpr const char* kCyan = "\033[1;36m";
constexpr const char* kGreen = "\033[1;32m";

const char* severity_colour(Severity severity) {
    switch (severity) {
        case Severity::error:
            return kRed;
        case Severity::warning:
            return kYellow;
        case Severity::note:
            return kCyan;
    }
    return kReset;
}

// An excerpt shows at most this many code points of its line, this many of them before the
// column: a minified or generated file can hold a whole script on one line, and quoting it in
// full for every diagnostic on it would be quadratic output.
constexpr std::size_t kExcerptWidth = 120;
constexpr std::size_t kExcerptBefore = 50;
constexpr std::string_view kCut = "\u2026";  // "…" where the excerpt cuts the line

bool is_continuation(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// The byte `count` code points before `at` (or 0), never inside a UTF-8 sequence.
std::size_t code_points_back(std::string_view text, std::size_t at, std::size_t count) {
    while (at > 0 && count > 0) {
        --at;
        while (at > 0 && is_continuation(text[at]))
            --at;
        --count;
    }
    return at;
}

// The byte `count` code points after `at` (or the end of `text`).
std::size_t code_points_forward(std::string_view text, std::size_t at, std::size_t count) {
    while (at < text.size() && count > 0) {
        ++at;
        while (at < text.size() && is_continuation(text[at]))
            ++at;
        --count;
    }
    return at;
}

// Writes the line holding span.begin and a marker line under it. Tabs in the prefix are kept so
// the caret lines up whatever the terminal's tab width. A long line is cut to a window around
// the column, with "…" where it is cut; the cost is bounded by the window, not the line.
void write_excerpt(std::ostringstream& out, const SourceFile& file, Span span, bool colour) {
    const LineColumn at = file.line_column(span.begin);
    const std::string_view line = file.line(at.line);
    const std::string number = std::to_string(at.line);
    const std::string gutter(number.size(), ' ');
    const std::size_t line_begin = file.line_start(at.line);
    const std::size_t column_byte = std::min(span.begin - line_begin, line.size());
    std::size_t window_begin = 0;
    std::size_t window_end = line.size();
    if (line.size() > kExcerptWidth) {
        window_begin = code_points_back(line, column_byte, kExcerptBefore);
        window_end = code_points_forward(line, window_begin, kExcerptWidth);
    }
    const std::string_view text = line.substr(window_begin, window_end - window_begin);
    const std::string_view before_cut = window_begin > 0 ? kCut : std::string_view();
    const std::string_view after_cut = window_end < line.size() ? kCut : std::string_view();
    const std::size_t column = column_byte - window_begin;
    const std::size_t end_line_byte =
        span.end >= line_begin ? std::min(span.end - line_begin, window_end) : column_byte;
    const std::size_t end = std::clamp(end_line_byte, column_byte, window_end) - window_begin;

    out << ' ' << number << " | " << before_cut << text << after_cut << '\n';
    out << ' ' << gutter << " | ";
    std::string marker;
    if (!before_cut.empty())
        marker += ' ';
    for (std::size_t i = 0; i < column; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if ((c & 0xC0) == 0x80)
            continue;
        marker += c == '\t' ? '\t' : ' ';
    }
    const int width = std::max(1, count_code_points(text.substr(column, end - column)));
    if (colour)
        marker += kGreen;
    marker += '^';
    marker.append(static_cast<std::size_t>(width - 1), '~');
    if (colour)
        marker += kReset;
    out << marker << '\n';
}

std::string location_prefix(const SourceFilePtr& file, Span span) {
    if (!file)
        return "mien";
    const LineColumn at = file->line_column(span.begin);
    return file->path() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

}  // namespace

const char* severity_name(Severity severity) {
    switch (severity) {
        case Severity::error:
            return "error";
        case Severity::warning:
            return "warning";
        case Severity::note:
            return "note";
    }
    return "error";
}

LineColumn Diagnostic::start() const {
    return file ? file->line_column(span.begin) : LineColumn{};
}

std::string format_diagnostic(const Diagnostic& d, const DiagnosticFormat& format) {
    std::ostringstream out;
    const bool c = format.colour;
    if (c)
        out << kBold;
    out << location_prefix(d.file, d.span) << ": ";
    if (c)
        out << severity_colour(d.severity);
    out << severity_name(d.severity) << ": ";
    if (c)
        out << kReset << kBold;
    out << d.message;
    if (c)
        out << kReset;
    out << '\n';
    if (format.excerpt && d.file)
        write_excerpt(out, *d.file, d.span, c);
    if (!d.hint.empty()) {
        out << (c ? kCyan : "") << "  hint: " << (c ? kReset : "") << d.hint << '\n';
    }
    for (const RelatedLocation& related : d.related) {
        out << location_prefix(related.file, related.span) << ": ";
        out << (c ? severity_colour(Severity::note) : "") << "note: " << (c ? kReset : "");
        out << related.message << '\n';
        if (format.excerpt && related.file)
            write_excerpt(out, *related.file, related.span, c);
    }
    return out.str();
}

std::vector<Diagnostic> cap_diagnostics_per_file(const std::vector<Diagnostic>& diagnostics,
                                                 std::size_t per_file) {
    std::map<const SourceFile*, std::size_t> shown;
    std::map<const SourceFile*, std::size_t> left_out;
    std::vector<SourceFilePtr> files_cut;  // in the order their first cut diagnostic came
    std::vector<Diagnostic> kept;
    kept.reserve(std::min(diagnostics.size(), per_file * 4));
    for (const Diagnostic& d : diagnostics) {
        if (!d.file) {
            kept.push_back(d);
            continue;
        }
        if (shown[d.file.get()] < per_file) {
            ++shown[d.file.get()];
            kept.push_back(d);
            continue;
        }
        if (left_out[d.file.get()]++ == 0)
            files_cut.push_back(d.file);
    }
    for (const SourceFilePtr& file : files_cut) {
        const std::size_t more = left_out[file.get()];
        const std::size_t end = file->text().size();
        Diagnostic note;
        note.severity = Severity::note;
        note.file = file;
        note.span = {end, end};
        note.message = std::to_string(more) + " more diagnostic" + (more == 1 ? "" : "s") +
                       " in this file not shown";
        note.hint = "mien shows the first " + std::to_string(per_file) +
                    " of a file; fix those and check again";
        kept.push_back(std::move(note));
    }
    return kept;
}

std::string format_diagnostics(const std::vector<Diagnostic>& diagnostics,
                               const DiagnosticFormat& format) {
    std::string all;
    for (const Diagnostic& d : cap_diagnostics_per_file(diagnostics, kMaxDiagnosticsPerFile))
        all += format_diagnostic(d, format);
    return all;
}

std::string json_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size() + 2);
    for (char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        switch (ch) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (c < 0x20) {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
                    out += buffer;
                } else {
                    out += ch;
                }
        }
    }
    return out;
}

namespace {
void write_json_location(std::ostringstream& out, const SourceFilePtr& file, Span span) {
    if (!file) {
        out << "\"file\":null,\"line\":0,\"column\":0,\"end_line\":0,\"end_column\":0";
        return;
    }
    const LineColumn a = file->line_column(span.begin);
    const LineColumn b = file->line_column(span.end);
    out << "\"file\":\"" << json_escape(file->path()) << "\",\"line\":" << a.line
        << ",\"column\":" << a.column << ",\"end_line\":" << b.line
        << ",\"end_column\":" << b.column;
}
}  // namespace

std::string diagnostics_to_json(const std::vector<Diagnostic>& all) {
    const std::vector<Diagnostic> diagnostics =
        cap_diagnostics_per_file(all, kMaxDiagnosticsPerFile);
    std::ostringstream out;
    out << '[';
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
        const Diagnostic& d = diagnostics[i];
        if (i)
            out << ',';
        out << "\n  {";
        write_json_location(out, d.file, d.span);
        out << ",\"severity\":\"" << severity_name(d.severity) << "\",\"message\":\""
            << json_escape(d.message) << "\",\"hint\":\"" << json_escape(d.hint)
            << "\",\"related\":[";
        for (std::size_t r = 0; r < d.related.size(); ++r) {
            if (r)
                out << ',';
            out << '{';
            write_json_location(out, d.related[r].file, d.related[r].span);
            out << ",\"message\":\"" << json_escape(d.related[r].message) << "\"}";
        }
        out << "]}";
    }
    out << (diagnostics.empty() ? "]\n" : "\n]\n");
    return out.str();
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
    return count_severity(diagnostics, Severity::error) > 0;
}

int count_severity(const std::vector<Diagnostic>& diagnostics, Severity severity) {
    return static_cast<int>(
        std::count_if(diagnostics.begin(), diagnostics.end(),
                      [&](const Diagnostic& d) { return d.severity == severity; }));
}

void sort_diagnostics(std::vector<Diagnostic>& diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         const std::string pa = a.file ? a.file->path() : std::string();
                         const std::string pb = b.file ? b.file->path() : std::string();
                         if (pa != pb)
                             return pa < pb;
                         return a.span.begin < b.span.begin;
                     });
}

Diagnostic make_error(SourceFilePtr file, Span span, std::string message, std::string hint) {
    return Diagnostic{
        Severity::error, std::move(message), std::move(file), span, std::move(hint), {}};
}

Diagnostic make_warning(SourceFilePtr file, Span span, std::string message, std::string hint) {
    return Diagnostic{
        Severity::warning, std::move(message), std::move(file), span, std::move(hint), {}};
}

Diagnostic make_note(SourceFilePtr file, Span span, std::string message, std::string hint) {
    return Diagnostic{Severity::note, std::move(message), std::move(file),
                      span,           std::move(hint),    {}};
}

}  // namespace mien
