#include "blend/openface_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace mien {
namespace {

constexpr std::array<int, 17> kOpenFaceAus{1,  2,  4,  5,  6,  7,  9,  10, 12,
                                           14, 15, 17, 20, 23, 25, 26, 45};
constexpr double kOpenFaceScale = 5.0;

std::string two_digit_name(int au) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "AU%02d", au);
    return buffer;
}

void put_value(std::ostream& out, double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4f", value);
    std::string text = buffer;
    while (text.back() == '0')
        text.pop_back();
    if (text.back() == '.')
        text.pop_back();
    if (text == "-0")
        text = "0";
    out << text;
}

std::string_view trim(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
        text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
        text.remove_suffix(1);
    }
    return text;
}

}  // namespace

std::span<const int> openface_intensity_aus() {
    return kOpenFaceAus;
}

void write_openface_csv(std::ostream& out, std::span<const AuFrame> frames, double fps) {
    struct Column {
        int au;
        Side side;
    };
    std::vector<Column> columns;
    for (int au : kOpenFaceAus)
        columns.push_back({au, Side::both});
    const auto catalogue = au_catalogue();
    for (std::size_t slot = 0; slot < catalogue.size(); ++slot) {
        const int au = catalogue[slot].number;
        if (std::find(kOpenFaceAus.begin(), kOpenFaceAus.end(), au) != kOpenFaceAus.end())
            continue;
        const bool driven = std::any_of(frames.begin(), frames.end(), [&](const AuFrame& f) {
            return f.left[slot] > 0.0f || f.right[slot] > 0.0f;
        });
        if (driven)
            columns.push_back({au, Side::both});
    }
    for (std::size_t slot = 0; slot < catalogue.size(); ++slot) {
        if (!catalogue[slot].can_be_unilateral)
            continue;
        const bool asymmetric = std::any_of(frames.begin(), frames.end(), [&](const AuFrame& f) {
            return std::fabs(f.left[slot] - f.right[slot]) > 1e-6f;
        });
        if (asymmetric) {
            columns.push_back({catalogue[slot].number, Side::left});
            columns.push_back({catalogue[slot].number, Side::right});
        }
    }

    out << "frame, timestamp";
    for (const Column& c : columns) {
        out << ", " << two_digit_name(c.au) << "_r"
            << (c.side == Side::left    ? "_left"
                : c.side == Side::right ? "_right"
                                        : "");
    }
    out << '\n';
    for (std::size_t i = 0; i < frames.size(); ++i) {
        out << i + 1 << ',';
        put_value(out, static_cast<double>(i) / fps);
        for (const Column& c : columns) {
            out << ',';
            put_value(out, kOpenFaceScale * frames[i].get(c.au, c.side));
        }
        out << '\n';
    }
}

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (columns[i] == name)
            return i;
    }
    return std::nullopt;
}

std::vector<double> CsvTable::values(std::string_view name) const {
    std::vector<double> out;
    const auto index = column(name);
    if (!index)
        return out;
    out.reserve(rows.size());
    for (const auto& row : rows)
        out.push_back((*index < row.size()) ? row[*index] : 0.0);
    return out;
}

CsvRead read_csv_table(const SourceFilePtr& file) {
    CsvRead read;
    bool header = true;
    // Lines as SourceFile counts them (LF, CRLF or a lone CR).
    for (int number = 1; number <= file->line_count(); ++number) {
        const std::size_t line_begin = file->line_start(number);
        const std::string_view line = file->line(number);
        const std::size_t line_end = line_begin + line.size();
        if (!trim(line).empty()) {
            std::vector<double> row;
            std::size_t cell_begin = 0;
            while (true) {
                std::size_t comma = line.find(',', cell_begin);
                if (comma == std::string_view::npos)
                    comma = line.size();
                const std::string_view raw = line.substr(cell_begin, comma - cell_begin);
                const std::string_view cell = trim(raw);
                if (header) {
                    read.table.columns.emplace_back(cell);
                } else {
                    double value = 0;
                    const auto [end, error] =
                        std::from_chars(cell.data(), cell.data() + cell.size(), value);
                    if (error != std::errc{} || end != cell.data() + cell.size() ||
                        !std::isfinite(value)) {
                        const std::size_t at = line_begin + cell_begin +
                                               static_cast<std::size_t>(cell.data() - raw.data());
                        read.diagnostics.push_back(
                            make_error(file, {at, at + cell.size()},
                                       "'" + std::string(cell) + "' is not a number"));
                        value = 0;
                    }
                    row.push_back(value);
                }
                if (comma == line.size())
                    break;
                cell_begin = comma + 1;
            }
            if (!header) {
                if (row.size() != read.table.columns.size()) {
                    read.diagnostics.push_back(make_error(
                        file, {line_begin, line_end},
                        "this row has " + std::to_string(row.size()) + " cells, the header " +
                            std::to_string(read.table.columns.size())));
                }
                read.table.rows.push_back(std::move(row));
            }
            header = false;
        }
    }
    return read;
}

}  // namespace mien
