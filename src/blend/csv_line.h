#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "source/source_file.h"
#include "source/span.h"

namespace mien {

// One cell of a CSV line: its text with the spaces around it trimmed (and, when it was quoted,
// without the quotes; "" inside stays doubled, as no reader here needs text with quotes in it),
// and where that text starts in the line, for located diagnostics.
struct CsvCell {
    std::string_view text;
    std::size_t offset = 0;  // bytes from the start of the line
};

struct CsvLine {
    std::vector<CsvCell> cells;
    bool unclosed_quote = false;  // a quoted cell runs to the end of the line
};

// Splits one line (without its terminator) at commas. Separators may be "," or ", " (OpenFace
// 2.2 writes the latter between values, 2.0 only in its header): spaces and tabs around a cell
// are not part of it. A cell that starts with '"' runs to the next '"' not doubled, commas and
// all (pandas quotes py-feat's file names so).
CsvLine split_csv_line(std::string_view line);

// A line of nothing but spaces, tabs and a CR: no row of a table, wherever it stands.
bool is_blank_csv_line(std::string_view line);

// The first `count` lines of `text` that are not blank (fewer when it has fewer), past a UTF-8
// byte-order mark: what the sniffers that tell a table from a script look at.
std::vector<std::string_view> first_csv_lines(std::string_view text, std::size_t count);

// A table's header: its first line that is not blank (a hand-edited table may begin with blank
// lines), split into its column names, and where it stands.
struct CsvHeader : CsvLine {
    int line = 0;  // its number in the file, from 1; the rows are below it
    Span span;     // the whole line: where a diagnostic about a missing column points
};

// nullopt when the file has no line that is not blank (an empty table).
std::optional<CsvHeader> read_csv_header(const SourceFile& file);

// A number as the tables mien writes hold it: at most `decimals` decimals, without trailing
// zeros, and never "-0" ("0.25", "0", "-0.1").
std::string csv_number_text(double value, int decimals);

}  // namespace mien
