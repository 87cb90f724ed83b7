#include "blend/openface_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "blend/au_capture.h"
#include "blend/csv_line.h"

namespace mien {
namespace {

constexpr std::array<int, 17> kOpenFaceAus{1,  2,  4,  5,  6,  7,  9,  10, 12,
                                           14, 15, 17, 20, 23, 25, 26, 45};
constexpr double kOpenFaceScale = 5.0;

double radians(double degrees) {
    return degrees * 3.14159265358979323846 / 180.0;
}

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

OpenFaceAngles openface_angles(const AuFrame& frame) {
    const auto both = [&](int au) { return static_cast<double>(frame.get(au, Side::both)); };
    OpenFaceAngles angles;
    angles.pose_rx = (both(54) - both(53)) * radians(kHeadPitchDegrees);
    angles.pose_ry = (both(52) - both(51)) * radians(kHeadYawDegrees);
    angles.pose_rz = (both(55) - both(56)) * radians(kHeadRollDegrees);
    // The gaze in the camera's frame: the eyes' turn in the head plus the head's direction.
    angles.gaze_x = (both(61) - both(62)) * radians(kEyeYawDegrees) - angles.pose_ry;
    angles.gaze_y = (both(64) - both(63)) * radians(kEyePitchDegrees) + angles.pose_rx;
    angles.pose_tz = (both(58) - both(57)) * kHeadForwardMillimetres;
    return angles;
}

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

    out << "frame, timestamp, confidence, success, gaze_angle_x, gaze_angle_y, pose_Tx, pose_Ty, "
           "pose_Tz, pose_Rx, pose_Ry, pose_Rz";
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
        // A performed face is always found: confidence 1, success 1.
        out << ",1,1";
        const OpenFaceAngles angles = openface_angles(frames[i]);
        for (double angle : {angles.gaze_x, angles.gaze_y, angles.pose_tx, angles.pose_ty,
                             angles.pose_tz, angles.pose_rx, angles.pose_ry, angles.pose_rz}) {
            out << ',';
            put_value(out, angle);
        }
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
        if (trim(line).empty())
            continue;
        const CsvLine cells = split_csv_line(line);
        if (header) {
            for (const CsvCell& cell : cells.cells)
                read.table.columns.emplace_back(cell.text);
            header = false;
            continue;
        }
        std::vector<double> row;
        for (const CsvCell& cell : cells.cells) {
            double value = 0;
            if (!parse_csv_number(cell.text, value)) {
                const std::size_t at = line_begin + cell.offset;
                read.diagnostics.push_back(
                    make_error(file, {at, at + cell.text.size()},
                               "'" + std::string(cell.text) + "' is not a number"));
                value = 0;
            }
            row.push_back(value);
        }
        if (row.size() != read.table.columns.size()) {
            read.diagnostics.push_back(make_error(file, {line_begin, line_begin + line.size()},
                                                  "this row has " + std::to_string(row.size()) +
                                                      " cells, the header " +
                                                      std::to_string(read.table.columns.size())));
        }
        read.table.rows.push_back(std::move(row));
    }
    return read;
}

bool parse_csv_number(std::string_view text, double& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && std::isfinite(value);
}

}  // namespace mien
