#pragma once

#include <string>
#include <vector>

#include "source/source_file.h"
#include "source/span.h"

namespace mien {

enum class Severity { error, warning, note };

const char* severity_name(Severity severity);

// A secondary location that explains a diagnostic ("the span was opened here").
struct RelatedLocation {
    SourceFilePtr file;
    Span span;
    std::string message;
};

// A problem found in some input, as a value: where it is, what is wrong, and how to fix it.
// `file` may be null for problems that belong to no file (a missing file, a bad option).
struct Diagnostic {
    Severity severity = Severity::error;
    std::string message;
    SourceFilePtr file;
    Span span;
    std::string hint;
    std::vector<RelatedLocation> related;

    LineColumn start() const;
};

struct DiagnosticFormat {
    bool colour = false;
    bool excerpt = true;  // source line with caret underline
};

// A file can hold a mistake repeated thousands of times ({x} 30,000 times on one line); past
// this many diagnostics of one file, the formatted output and the JSON end with a note saying
// how many more there are. Counts (n errors) still count them all.
inline constexpr std::size_t kMaxDiagnosticsPerFile = 100;

// The first `per_file` diagnostics of each file, in order (those without a file all kept),
// then one note per file that had more: "N more diagnostics in this file not shown".
std::vector<Diagnostic> cap_diagnostics_per_file(const std::vector<Diagnostic>& diagnostics,
                                                 std::size_t per_file);

// `path:line:col: error: message`, the source line (a window of at most 120 code points around
// the column, "…" where it is cut), a caret under the span, then the hint and related notes; the
// form used by compilers so that editors can jump to it.
std::string format_diagnostic(const Diagnostic& diagnostic, const DiagnosticFormat& format = {});
std::string format_diagnostics(const std::vector<Diagnostic>& diagnostics,
                               const DiagnosticFormat& format = {});

// A JSON array of objects {file, line, column, end_line, end_column, severity, message, hint,
// related}; stable keys for editor integrations.
std::string diagnostics_to_json(const std::vector<Diagnostic>& diagnostics);

bool has_errors(const std::vector<Diagnostic>& diagnostics);
int count_severity(const std::vector<Diagnostic>& diagnostics, Severity severity);

// Orders by file, then position, keeping the discovery order of ties.
void sort_diagnostics(std::vector<Diagnostic>& diagnostics);

// Convenience builders.
Diagnostic make_error(SourceFilePtr file, Span span, std::string message, std::string hint = {});
Diagnostic make_warning(SourceFilePtr file, Span span, std::string message, std::string hint = {});
Diagnostic make_note(SourceFilePtr file, Span span, std::string message, std::string hint = {});

std::string json_escape(std::string_view text);

}  // namespace mien
