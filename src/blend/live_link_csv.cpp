// Live Link Face's CSV, written and read (live_link_csv.h). Every number of a read file is
// untrusted: timecode fields are checked field by field, weights and rotations for NaN, infinity
// and range, and nothing in the file sizes an allocation (rows are as many as the file, which
// read_input_file has already bounded).
#include "blend/live_link_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "blend/csv_line.h"
#include "blend/openface_csv.h"
#include "source/ascii_case.h"
#include "source/closest_names.h"

namespace mien {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSecondsPerDay = 86400;
// The rates a take's timecodes are counted in, for a take that does not say (its JSON sidecar
// does; the CSV does not).
constexpr double kUsualRates[] = {24, 25, 30, 48, 50, 60, 100, 120, 240};
constexpr double kLiveLinkDefaultRate = 60;      // the app's recording rate
constexpr std::size_t kLongestSuggestible = 32;  // characters; the longest name has 19
constexpr std::size_t kMostSuggested = 4;        // unknown names given a "did you mean"

// A weight or an angle with at most six decimals and no trailing zeros ("0.25", "0", "-0.1").
std::string number_text(double value) {
    return csv_number_text(value, 6);
}

std::string fixed(double value, int decimals) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

// "nan", "-nan", "inf", "-infinity" (any case): numbers, but none a weight can be.
bool is_not_finite_text(std::string_view text) {
    std::string word = lower_ascii(text);
    if (!word.empty() && (word[0] == '-' || word[0] == '+'))
        word.erase(0, 1);
    return word == "nan" || word == "inf" || word == "infinity";
}

// A whole number of at most `digits` digits, all of `text`.
bool whole(std::string_view text, std::size_t digits, int& value) {
    if (text.empty() || text.size() > digits)
        return false;
    for (char c : text) {
        if (c < '0' || c > '9')
            return false;
    }
    std::from_chars(text.data(), text.data() + text.size(), value);
    return true;
}

struct Timecode {
    int hours = 0, minutes = 0, seconds = 0;
    double frames = 0;  // the frame in its second, with its fraction
};

// "HH:MM:SS:FF" with an optional ".fff": the reason it is not one, or "".
std::string parse_timecode(std::string_view text, Timecode& out) {
    std::string_view fields[4];
    std::size_t count = 0;
    while (count < 4) {
        const std::size_t colon = text.find(':');
        fields[count++] = text.substr(0, colon);
        if (colon == std::string_view::npos) {
            text = {};
            break;
        }
        text.remove_prefix(colon + 1);
        if (count == 4)
            return "it has more than four fields";
    }
    if (count != 4)
        return "it has " + std::to_string(count) + " field" + (count == 1 ? "" : "s") +
               ", not four (HH:MM:SS:FF)";
    if (!whole(fields[0], 2, out.hours) || out.hours > 23)
        return "its hours are not 00..23";
    if (!whole(fields[1], 2, out.minutes) || out.minutes > 59)
        return "its minutes are not 00..59";
    if (!whole(fields[2], 2, out.seconds) || out.seconds > 59)
        return "its seconds are not 00..59";
    const std::string_view frame = fields[3];
    const std::size_t dot = frame.find('.');
    int whole_frames = 0;
    if (!whole(frame.substr(0, dot), 3, whole_frames))
        return "its frame is not a whole number of at most three digits";
    out.frames = whole_frames;
    if (dot != std::string_view::npos) {
        const std::string_view fraction = frame.substr(dot + 1);
        // Its first nine digits are more than a subframe needs.
        const std::string_view kept = fraction.substr(0, std::min<std::size_t>(9, fraction.size()));
        int digits = 0;
        if (fraction.find_first_not_of("0123456789") != std::string_view::npos ||
            !whole(kept, 9, digits))
            return "its frame's fraction is not digits";
        out.frames += digits / std::pow(10.0, static_cast<double>(kept.size()));
    }
    return {};
}

class LiveLinkReader {
  public:
    LiveLinkReader(const SourceFilePtr& file, std::optional<double> fps) : file_(file), fps_(fps) {}

    LiveLinkRead read() {
        if (!read_header())
            return std::move(result_);
        read_rows();
        report();
        if (has_errors(result_.diagnostics)) {
            sort_diagnostics(result_.diagnostics);
            return std::move(result_);
        }
        if (rows_.empty()) {
            result_.diagnostics.push_back(
                make_error(file_, table_.header, "this take has a header but no frames"));
            return std::move(result_);
        }
        if (!times()) {
            sort_diagnostics(result_.diagnostics);
            return std::move(result_);
        }
        result_.table = std::move(table_);
        sort_diagnostics(result_.diagnostics);
        return std::move(result_);
    }

  private:
    struct Row {
        Timecode timecode;
        Span timecode_span{};
        ArkitFrame frame;
    };
    // What a column of the header holds.
    struct Column {
        enum Kind { shape, rotation } kind = shape;
        std::size_t index = 0;  // in arkit_shape_names() or live_link_rotation_names()
    };

    Span cell_span(std::size_t line_begin, const CsvCell& cell) const {
        const std::size_t at = line_begin + cell.offset;
        return {at, at + cell.text.size()};
    }

    void note(std::string message, std::string hint = {}) {
        result_.diagnostics.push_back(make_note(file_, {table_.header.begin, table_.header.begin},
                                                std::move(message), std::move(hint)));
    }

    bool read_header() {
        const std::optional<CsvHeader> found = read_csv_header(*file_);
        if (!found) {
            result_.diagnostics.push_back(
                make_error(file_, {}, "this take is empty: no header line of column names"));
            return false;
        }
        const CsvHeader& header = *found;
        header_line_ = header.line;
        table_.header = header.span;
        const std::size_t begin = header.span.begin;
        width_ = header.cells.size();
        if (width_ < 2 || lower_ascii(header.cells[0].text) != "timecode" ||
            lower_ascii(header.cells[1].text) != "blendshapecount") {
            result_.diagnostics.push_back(make_error(
                file_, table_.header, "a Live Link Face take starts with Timecode,BlendShapeCount",
                "then the 52 ARKit shapes (EyeBlinkLeft ... TongueOut) and the rotations"));
            return false;
        }
        std::vector<std::string> known;
        for (std::string_view name : arkit_shape_names())
            known.emplace_back(name);
        for (std::string_view name : live_link_rotation_names())
            known.emplace_back(name);
        std::array<bool, kLiveLinkRotationCount> has_rotation{};
        columns_.assign(width_, std::nullopt);
        std::size_t suggested = 0;
        for (std::size_t i = 2; i < width_; ++i) {
            const CsvCell& cell = header.cells[i];
            const Span span = cell_span(begin, cell);
            Column column;
            if (const auto shape = arkit_shape_index(cell.text)) {
                column = {Column::shape, *shape};
            } else if (const auto rotation = live_link_rotation_index(cell.text)) {
                column = {Column::rotation, *rotation};
            } else {
                // A name much longer than any of the 61 is no typo of one, and past the first
                // few unknown names the rest are no typos either: no suggestion, and no edit
                // distances over a long header of garbage.
                const bool suggest =
                    cell.text.size() <= kLongestSuggestible && ++suggested <= kMostSuggested;
                const std::string suggestion =
                    suggest ? did_you_mean(closest_names(cell.text, known)) : std::string();
                result_.diagnostics.push_back(make_error(
                    file_, span, "'" + std::string(cell.text) + "' is no ARKit shape or rotation",
                    suggestion.empty() ? std::string("Live Link Face's columns: EyeBlinkLeft ... "
                                                     "TongueOut, HeadYaw ... RightEyeRoll")
                                       : suggestion));
                continue;
            }
            bool& seen = column.kind == Column::shape ? table_.has_shape[column.index]
                                                      : has_rotation[column.index];
            if (seen) {
                result_.diagnostics.push_back(make_error(
                    file_, span, "'" + std::string(cell.text) + "' is named twice in the header"));
                continue;
            }
            seen = true;
            columns_[i] = column;
        }
        // Unknown and repeated names are errors, but the rows are still read (their columns
        // left out), so that one run reports every broken cell.
        table_.has_head = has_rotation[0] && has_rotation[1] && has_rotation[2];
        table_.has_eyes = has_rotation[3] && has_rotation[4] && has_rotation[6] && has_rotation[7];
        std::vector<std::string> missing;
        for (std::size_t i = 0; i < kArkitShapeCount; ++i) {
            if (!table_.has_shape[i])
                missing.emplace_back(arkit_shape_names()[i]);
        }
        if (!missing.empty()) {
            std::string names;
            for (std::size_t i = 0; i < missing.size() && i < 6; ++i)
                names += (i == 0 ? "" : ", ") + missing[i];
            if (missing.size() > 6)
                names += " and " + std::to_string(missing.size() - 6) + " more";
            note("no column for " + names + ": read as 0");
        }
        if (!table_.has_head)
            note("no HeadYaw, HeadPitch, HeadRoll columns: the head stays still");
        return true;
    }

    // The number in a cell, or an error located at it.
    bool number(std::size_t line_begin, const CsvCell& cell, std::string_view column,
                double& value) {
        const Span span = cell_span(line_begin, cell);
        if (cell.text.empty()) {
            result_.diagnostics.push_back(
                make_error(file_, span, "this " + std::string(column) + " cell is empty"));
            return false;
        }
        if (is_not_finite_text(cell.text)) {
            result_.diagnostics.push_back(
                make_error(file_, span, "'" + std::string(cell.text) + "' is not a finite number",
                           "column '" + std::string(column) + "'"));
            return false;
        }
        if (!parse_csv_number(cell.text, value)) {
            result_.diagnostics.push_back(
                make_error(file_, span, "'" + std::string(cell.text) + "' is not a number",
                           "column '" + std::string(column) + "'"));
            return false;
        }
        return true;
    }

    void read_rows() {
        for (int number_ = header_line_ + 1; number_ <= file_->line_count(); ++number_) {
            const std::string_view line = file_->line(number_);
            if (is_blank_csv_line(line))
                continue;
            const std::size_t begin = file_->line_start(number_);
            const CsvLine cells = split_csv_line(line);
            if (cells.cells.size() != width_ || cells.unclosed_quote) {
                result_.diagnostics.push_back(make_error(
                    file_, {begin, begin + line.size()},
                    cells.unclosed_quote ? std::string("a quoted cell of this row is not closed")
                                         : "this row has " + std::to_string(cells.cells.size()) +
                                               " cells, the header " + std::to_string(width_)));
                continue;
            }
            const std::size_t errors_before = result_.diagnostics.size();
            Row row;
            const CsvCell& timecode = cells.cells[0];
            row.timecode_span = cell_span(begin, timecode);
            if (const std::string why = parse_timecode(timecode.text, row.timecode); !why.empty()) {
                result_.diagnostics.push_back(
                    make_error(file_, row.timecode_span,
                               "'" + std::string(timecode.text) + "' is not a timecode: " + why,
                               "Live Link Face writes HH:MM:SS:FF.fff, e.g. 00:00:01:30.000"));
            }
            double count = 0;
            if (number(begin, cells.cells[1], "BlendShapeCount", count) &&
                count != static_cast<double>(width_ - 2) && !count_warned_) {
                count_warned_ = true;
                result_.diagnostics.push_back(make_warning(
                    file_, cell_span(begin, cells.cells[1]),
                    "BlendShapeCount is " + number_text(count) + " here, but the row has " +
                        std::to_string(width_ - 2) + " values after it",
                    "the values are read by their columns' names"));
            }
            for (std::size_t i = 2; i < width_; ++i) {
                if (!columns_[i])
                    continue;
                const Column column = *columns_[i];
                const CsvCell& cell = cells.cells[i];
                const std::string_view name = column.kind == Column::shape
                                                  ? arkit_shape_names()[column.index]
                                                  : live_link_rotation_names()[column.index];
                double value = 0;
                if (!number(begin, cell, name, value))
                    continue;
                if (column.kind == Column::shape) {
                    if (value < 0 || value > 1) {
                        if (out_of_range_++ == 0) {
                            first_out_ = cell_span(begin, cell);
                            first_out_text_ = std::string(name) + " is " + number_text(value);
                        }
                        value = std::clamp(value, 0.0, 1.0);
                    }
                    row.frame.shapes[column.index] = static_cast<float>(value);
                } else {
                    if (std::abs(value) > kPi) {
                        result_.diagnostics.push_back(
                            make_error(file_, cell_span(begin, cell),
                                       std::string(name) + " is " + number_text(value) +
                                           ", beyond a half turn (±3.1416)",
                                       "rotations are radians, as Live Link Face writes them"));
                        continue;
                    }
                    row.frame.rotations[column.index] = static_cast<float>(value);
                }
            }
            bool bad = false;
            for (std::size_t k = errors_before; k < result_.diagnostics.size(); ++k)
                bad = bad || result_.diagnostics[k].severity == Severity::error;
            if (!bad)
                rows_.push_back(std::move(row));
        }
    }

    // The rows' times, from their timecodes at the take's rate; false after an error.
    bool times() {
        double largest_frame = 0;
        bool crosses_a_second = false;
        for (std::size_t i = 0; i < rows_.size(); ++i) {
            largest_frame = std::max(largest_frame, rows_[i].timecode.frames);
            if (i > 0 && rows_[i].timecode.seconds != rows_[i - 1].timecode.seconds)
                crosses_a_second = true;
        }
        double fps = kLiveLinkDefaultRate;
        if (fps_) {
            fps = *fps_;
        } else if (crosses_a_second) {
            fps = 0;
            for (double rate : kUsualRates) {
                if (rate > largest_frame) {
                    fps = rate;
                    break;
                }
            }
        }
        for (const Row& row : rows_) {
            // Past any usual rate: the row with the largest frame is the one to show.
            if (fps > 0 ? !(row.timecode.frames < fps) : row.timecode.frames == largest_frame) {
                result_.diagnostics.push_back(make_error(
                    file_, row.timecode_span,
                    "frame " + number_text(row.timecode.frames) + " of its second is past " +
                        (fps > 0 ? "the take's rate (" + number_text(fps) + " per second)"
                                 : std::string("any usual rate (240 per second at most)")),
                    "--capture-fps gives the rate the take was recorded at"));
                return false;
            }
        }
        if (!fps_) {
            note("timecodes read at " + number_text(fps) + " frames per second" +
                     (crosses_a_second ? " (their largest frame is " +
                                             number_text(std::floor(largest_frame)) + ")"
                                       : std::string(", Live Link Face's rate")),
                 "--capture-fps gives another");
        }
        table_.fps = fps;
        double day_offset = 0;  // a take recorded across midnight
        double first = 0;
        for (std::size_t i = 0; i < rows_.size(); ++i) {
            const Timecode& t = rows_[i].timecode;
            if (i > 0 && t.hours == 0 && rows_[i - 1].timecode.hours == 23)
                day_offset += kSecondsPerDay;
            const double seconds =
                day_offset + t.hours * 3600.0 + t.minutes * 60.0 + t.seconds + t.frames / fps;
            if (i == 0)
                first = seconds;
            const double time = seconds - first;
            if (!table_.times.empty() && !(time > table_.times.back())) {
                result_.diagnostics.push_back(make_error(
                    file_, rows_[i].timecode_span,
                    "this frame's time (" + fixed(time, 3) + " s) is not after the frame " +
                        "before's (" + fixed(table_.times.back(), 3) + " s)",
                    "rows are frames in the order they were recorded"));
                return false;
            }
            table_.times.push_back(time);
            table_.frames.push_back(rows_[i].frame);
        }
        return true;
    }

    void report() {
        if (out_of_range_ > 0) {
            result_.diagnostics.push_back(make_warning(
                file_, first_out_,
                first_out_text_ + " here, outside 0..1 (" + std::to_string(out_of_range_) +
                    " such values): held at the nearer end"));
        }
    }

    SourceFilePtr file_;
    std::optional<double> fps_;
    LiveLinkRead result_;
    LiveLinkTable table_;
    int header_line_ = 1;
    std::size_t width_ = 0;
    std::vector<std::optional<Column>> columns_;  // per header cell; none for the first two
    std::vector<Row> rows_;
    bool count_warned_ = false;
    int out_of_range_ = 0;
    Span first_out_{};
    std::string first_out_text_;
};

}  // namespace

std::string live_link_timecode(double seconds, double fps) {
    // Whole seconds, then the frame in that second with its fraction: exact for frames on the
    // grid of an integer rate, and read back to the same time at any rate.
    const double whole_seconds = std::floor(seconds + 1e-9);
    double frames = (seconds - whole_seconds) * fps;
    if (frames < 0)
        frames = 0;
    const long total = static_cast<long>(whole_seconds);
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%02ld:%02ld:%02ld:%06.3f", (total / 3600) % 24,
                  (total / 60) % 60, total % 60, frames);
    return buffer;
}

void write_live_link_csv(std::ostream& out, std::span<const ArkitFrame> frames, double fps) {
    out << "Timecode,BlendShapeCount";
    for (std::string_view name : arkit_shape_names())
        out << ',' << name;
    for (std::string_view name : live_link_rotation_names())
        out << ',' << name;
    out << '\n';
    const std::size_t count = kArkitShapeCount + kLiveLinkRotationCount;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        out << live_link_timecode(static_cast<double>(i) / fps, fps) << ',' << count;
        for (float weight : frames[i].shapes)
            out << ',' << number_text(weight);
        for (float angle : frames[i].rotations)
            out << ',' << number_text(angle);
        out << '\n';
    }
}

void write_arkit_json(std::ostream& out, std::span<const ArkitFrame> frames, double fps) {
    out << "{\n  \"format\": \"mien-arkit 1\",\n  \"fps\": " << number_text(fps)
        << ",\n  \"shapes\": [";
    for (std::size_t i = 0; i < kArkitShapeCount; ++i)
        out << (i == 0 ? "" : ", ") << '"' << arkit_shape_names()[i] << '"';
    out << "],\n  \"rotations\": [";
    for (std::size_t i = 0; i < kLiveLinkRotationCount; ++i)
        out << (i == 0 ? "" : ", ") << '"' << live_link_rotation_names()[i] << '"';
    out << "],\n  \"frames\": [";
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const double time = static_cast<double>(i) / fps;
        out << (i == 0 ? "\n" : ",\n") << "    {\"time\": " << number_text(time)
            << ", \"timecode\": \"" << live_link_timecode(time, fps) << "\", \"shapes\": [";
        for (std::size_t k = 0; k < kArkitShapeCount; ++k)
            out << (k == 0 ? "" : ", ") << number_text(frames[i].shapes[k]);
        out << "], \"rotations\": [";
        for (std::size_t k = 0; k < kLiveLinkRotationCount; ++k)
            out << (k == 0 ? "" : ", ") << number_text(frames[i].rotations[k]);
        out << "]}";
    }
    out << (frames.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

LiveLinkRead read_live_link_csv(const SourceFilePtr& file, std::optional<double> fps) {
    return LiveLinkReader(file, fps).read();
}

bool is_live_link_table(std::string_view text) {
    const std::vector<std::string_view> lines = first_csv_lines(text, 1);
    if (lines.empty())
        return false;
    const CsvLine header = split_csv_line(lines[0]);
    return header.cells.size() >= 2 && lower_ascii(header.cells[0].text) == "timecode" &&
           lower_ascii(header.cells[1].text) == "blendshapecount";
}

}  // namespace mien
