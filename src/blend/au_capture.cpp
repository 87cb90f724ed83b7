// A captured AU table read back as curves (au_capture.h lists the columns and what each does).
// One pass over the rows keeps, per kept frame, only the columns it uses: an OpenFace table of
// an hour holds hundreds of landmark columns that are never parsed.
#include "blend/au_capture.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "blend/csv_line.h"
#include "blend/arkit_json_take.h"
#include "blend/live_link_csv.h"
#include "blend/openface_csv.h"
#include "schedule/animation_performance.h"

namespace mien {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kOpenFaceScale = 5.0;

double radians(double degrees) {
    return degrees * kPi / 180.0;
}

double degrees(double radians) {
    return radians * 180.0 / kPi;
}

bool ends_with_ignoring_case(std::string_view text, std::string_view suffix) {
    if (text.size() < suffix.size())
        return false;
    text.remove_prefix(text.size() - suffix.size());
    for (std::size_t i = 0; i < suffix.size(); ++i) {
        const char c = text[i] >= 'A' && text[i] <= 'Z' ? static_cast<char>(text[i] + 32) : text[i];
        if (c != suffix[i])
            return false;
    }
    return true;
}

bool is_blank_line(std::string_view line) {
    return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

// A cell that says "no value": pandas writes NaN as an empty cell, OpenFace as "nan" or "-nan".
bool is_missing(std::string_view text) {
    std::string lower;
    for (char c : text)
        lower += (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c;
    return lower.empty() || lower == "nan" || lower == "-nan" || lower == "na";
}

// What an AU column holds, from its name.
enum class AuColumnKind { intensity, presence, probability };
struct AuColumnName {
    int au = 0;
    Side side = Side::both;
    AuColumnKind kind = AuColumnKind::intensity;
};

// "AU12_r", "AU12_r_left", "AU12_r_right", "AU12_c", "AU12" (py-feat); nullopt for other names.
std::optional<AuColumnName> parse_au_column(std::string_view name) {
    if (name.size() < 3 || name.substr(0, 2) != "AU")
        return std::nullopt;
    std::size_t digits = 2;
    while (digits < name.size() && name[digits] >= '0' && name[digits] <= '9')
        ++digits;
    if (digits == 2 || digits > 4)
        return std::nullopt;
    AuColumnName out;
    std::from_chars(name.data() + 2, name.data() + digits, out.au);
    const std::string_view rest = name.substr(digits);
    if (rest.empty())
        out.kind = AuColumnKind::probability;
    else if (rest == "_r")
        out.kind = AuColumnKind::intensity;
    else if (rest == "_r_left")
        out.side = Side::left;
    else if (rest == "_r_right")
        out.side = Side::right;
    else if (rest == "_c")
        out.kind = AuColumnKind::presence;
    else
        return std::nullopt;
    return out;
}

bool is_head_au(int au) {
    return au >= 51 && au <= 58;
}
bool is_eye_au(int au) {
    return au >= 61 && au <= 64;
}

double median(std::vector<double> values) {
    if (values.empty())
        return 0.0;
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

}  // namespace

// A centred moving average `width` wide (seconds) over values at strictly increasing times.
std::vector<double> smoothed(const std::vector<double>& times, const std::vector<double>& values,
                             double width) {
    std::vector<double> out(values.size());
    std::size_t first = 0, last = 0;  // the window is [first, last)
    double sum = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        while (last < values.size() && times[last] <= times[i] + width / 2) {
            sum += values[last];
            ++last;
        }
        while (times[first] < times[i] - width / 2) {
            sum -= values[first];
            ++first;
        }
        out[i] = sum / static_cast<double>(last - first);
    }
    return out;
}

namespace {

std::string join_names(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "" : ", ") + names[i];
    return out;
}

std::string fixed(double value, int decimals) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string text = buffer;
    // "-0.0" says nothing "0.0" does not.
    if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos)
        text.erase(0, 1);
    return text;
}

// One column the reader takes a number from in every kept row.
struct UsedColumn {
    std::size_t index = 0;                    // in the header
    double low = -HUGE_VAL, high = HUGE_VAL;  // the values it may hold; others are warned of
    std::vector<double> values;               // one per kept row
    // The first value out of [low, high], for the warning.
    Span first_out{};
    double first_out_value = 0;
    int out_count = 0;
};

class CaptureReader {
  public:
    CaptureReader(const SourceFilePtr& file, const CaptureOptions& options)
        : file_(file), options_(options) {}

    CaptureRead read() {
        if (!read_header())
            return std::move(result_);
        choose_columns();
        if (au_columns_.empty() && !pose_ && !gaze_angles_ && !gaze_vectors_) {
            // What else is missing says nothing then.
            result_.diagnostics.clear();
            result_.diagnostics.push_back(make_error(
                file_, header_span_, "this table has no AU columns (AU12_r, AU12_c or AU12)",
                "mien reads OpenFace's and py-feat's AU tables and its own 'tracks --csv'"));
            return std::move(result_);
        }
        read_rows();
        if (has_errors(result_.diagnostics))
            return std::move(result_);
        if (!face_found())
            return std::move(result_);
        if (times_.empty()) {
            result_.diagnostics.push_back(
                make_error(file_, header_span_,
                           "no row of this table can be played: " + std::to_string(left_out_) +
                               " left out (success 0, confidence below " +
                               fixed(options_.min_confidence, 2) + ", or no value)",
                           "--min-confidence sets the threshold"));
            return std::move(result_);
        }
        report_rows();
        build_draft();
        sort_diagnostics(result_.diagnostics);
        return std::move(result_);
    }

  private:
    // A note at `span`, by default the start of the header (what a missing column would be).
    void note(std::string message, std::string hint = {}, std::optional<Span> span = {}) {
        Diagnostic d;
        d.severity = Severity::note;
        d.message = std::move(message);
        d.hint = std::move(hint);
        d.file = file_;
        d.span = span.value_or(Span{header_span_.begin, header_span_.begin});
        result_.diagnostics.push_back(std::move(d));
    }

    bool read_header() {
        for (header_line_ = 1; header_line_ <= file_->line_count(); ++header_line_) {
            if (!is_blank_line(file_->line(header_line_)))
                break;
        }
        if (header_line_ > file_->line_count()) {
            result_.diagnostics.push_back(
                make_error(file_, {}, "this table is empty: no header line of column names"));
            return false;
        }
        const std::size_t begin = file_->line_start(header_line_);
        const std::string_view line = file_->line(header_line_);
        header_span_ = {begin, begin + line.size()};
        header_ = split_csv_line(line);
        for (std::size_t i = 0; i < header_.cells.size(); ++i)
            columns_.emplace(std::string(header_.cells[i].text), i);  // the first of a name wins
        return true;
    }

    std::optional<std::size_t> column(std::string_view name) const {
        const auto found = columns_.find(std::string(name));
        if (found == columns_.end())
            return std::nullopt;
        return found->second;
    }

    // The slot in used_ of a column, added when first asked for.
    std::size_t use(std::size_t index, double low = -HUGE_VAL, double high = HUGE_VAL) {
        for (std::size_t i = 0; i < used_.size(); ++i) {
            if (used_[i].index == index)
                return i;
        }
        UsedColumn column;
        column.index = index;
        column.low = low;
        column.high = high;
        used_.push_back(std::move(column));
        return used_.size() - 1;
    }

    std::optional<std::size_t> use_named(std::string_view name) {
        if (const auto index = column(name))
            return use(*index);
        return std::nullopt;
    }

    Span cell_span(std::size_t index) const {
        const std::size_t at = header_span_.begin + header_.cells[index].offset;
        return {at, at + header_.cells[index].text.size()};
    }

    void choose_columns() {
        std::vector<std::string> unknown;
        bool any_head = false, any_eye = false, any_shift = false;
        for (std::size_t i = 0; i < header_.cells.size(); ++i) {
            const auto name = parse_au_column(header_.cells[i].text);
            if (!name)
                continue;
            if (!find_au(name->au)) {
                unknown.emplace_back(header_.cells[i].text);
                continue;
            }
            const double high = name->kind == AuColumnKind::intensity ? kOpenFaceScale : 1.0;
            au_columns_.push_back({*name, use(i, 0.0, high), i});
            any_head = any_head || is_head_au(name->au);
            any_eye = any_eye || is_eye_au(name->au);
            any_shift = any_shift || name->au == 57 || name->au == 58;
            if (name->kind == AuColumnKind::intensity)
                openface_style_ = true;
        }
        if (!unknown.empty()) {
            note("columns " + join_names(unknown) + " name no AU of FACS: left out", {},
                 cell_span(*column(unknown.front())));
        }
        if (openface_style_) {
            std::vector<std::string> absent;
            for (int au : openface_intensity_aus()) {
                char name[16];
                std::snprintf(name, sizeof name, "AU%02d_r", au);
                if (!column(name))
                    absent.emplace_back(name);
            }
            if (!absent.empty())
                note("no " + join_names(absent) + " column: those AUs stay at rest");
        }

        timestamp_ = use_named("timestamp");
        if (!timestamp_) {
            frame_ = use_named("frame");
            note(std::string("no timestamp column: ") + (frame_ ? "frame numbers" : "rows") +
                     " are " + fixed(options_.fps, 2) + " per second",
                 "--capture-fps sets the rate");
        }
        if (const auto index = column("face_id"))
            face_id_ = use(*index);
        success_ = use_named("success");
        confidence_ = use_named("confidence");
        if (!confidence_)
            confidence_ = use_named("FaceScore");  // py-feat's detector confidence
        if (!success_ && !confidence_)
            note("no success or confidence column: every row is played");

        // The head: AU columns win over the rotation they would be computed from.
        if (!any_head) {
            if (auto rx = column("pose_Rx"), ry = column("pose_Ry"), rz = column("pose_Rz");
                rx && ry && rz) {
                pose_ = Pose{use(*rx), use(*ry), use(*rz), 1.0};
            } else if (auto pitch = column("Pitch"), yaw = column("Yaw"), roll = column("Roll");
                       pitch && yaw && roll) {
                pose_ = Pose{use(*pitch), use(*yaw), use(*roll), radians(1.0)};
            } else {
                note("no pose_Rx, pose_Ry, pose_Rz columns: the head stays still");
            }
        }
        // The head's position (OpenFace's pose_Tx, pose_Ty, pose_Tz, millimetres from the
        // camera): its distance plays as AUs 57/58; AU columns win over it.
        if (auto tz = column("pose_Tz"); tz && !any_shift) {
            const auto tx = column("pose_Tx"), ty = column("pose_Ty");
            translation_ = Translation{tx ? std::optional(use(*tx)) : std::nullopt,
                                       ty ? std::optional(use(*ty)) : std::nullopt, use(*tz)};
        }
        if (!any_eye) {
            if (auto x = column("gaze_angle_x"), y = column("gaze_angle_y"); x && y) {
                gaze_angles_ = GazeAngles{use(*x), use(*y)};
            } else {
                std::array<std::optional<std::size_t>, 6> v{column("gaze_0_x"), column("gaze_0_y"),
                                                            column("gaze_0_z"), column("gaze_1_x"),
                                                            column("gaze_1_y"), column("gaze_1_z")};
                if (std::all_of(v.begin(), v.end(), [](const auto& c) { return c.has_value(); })) {
                    std::array<std::size_t, 6> slots{};
                    for (std::size_t i = 0; i < 6; ++i)
                        slots[i] = use(*v[i]);
                    gaze_vectors_ = slots;
                    note(
                        "no gaze_angle_x, gaze_angle_y columns: the gaze is taken from the "
                        "gaze_0 and gaze_1 vectors",
                        {}, cell_span(*v[0]));
                } else {
                    note("no gaze_angle_x, gaze_angle_y columns: the eyes stay still");
                }
            }
        }
    }

    // The number in one cell: false when it has none (missing); a cell that is not a number is
    // an error (and also false).
    bool number(std::size_t line_begin, const CsvCell& cell, double& value) {
        if (is_missing(cell.text))
            return false;
        if (parse_csv_number(cell.text, value))
            return true;
        const std::size_t at = line_begin + cell.offset;
        result_.diagnostics.push_back(make_error(
            file_, {at, at + cell.text.size()}, "'" + std::string(cell.text) + "' is not a number",
            "column '" + std::string(header_.cells[cell_column_].text) + "'"));
        return false;
    }

    void read_rows() {
        const std::size_t width = header_.cells.size();
        std::vector<double> row(used_.size());
        std::vector<bool> present(used_.size());
        for (int number_ = header_line_ + 1; number_ <= file_->line_count(); ++number_) {
            const std::string_view line = file_->line(number_);
            if (is_blank_line(line))
                continue;
            const std::size_t line_begin = file_->line_start(number_);
            const Span line_span{line_begin, line_begin + line.size()};
            const CsvLine cells = split_csv_line(line);
            if (cells.unclosed_quote) {
                result_.diagnostics.push_back(
                    make_error(file_, line_span, "a quoted cell of this row is not closed"));
                continue;
            }
            if (cells.cells.size() != width) {
                result_.diagnostics.push_back(
                    make_error(file_, line_span,
                               "this row has " + std::to_string(cells.cells.size()) +
                                   " cells, the header " + std::to_string(width)));
                continue;
            }
            bool complete = true;
            bool bad = false;
            for (std::size_t k = 0; k < used_.size(); ++k) {
                cell_column_ = used_[k].index;
                const std::size_t before = result_.diagnostics.size();
                present[k] = number(line_begin, cells.cells[used_[k].index], row[k]);
                bad = bad || result_.diagnostics.size() != before;
                if (!present[k])
                    row[k] = 0;
            }
            ++row_number_;
            if (bad)
                continue;
            if (face_id_) {
                if (!present[*face_id_]) {
                    ++rows_;
                    ++left_out_;
                    continue;
                }
                const int face = static_cast<int>(row[*face_id_]);
                if (faces_.insert(face).second)
                    face_order_.push_back(face);
                const int wanted = options_.face_id.value_or(face_order_.front());
                if (face != wanted)
                    continue;
            }
            ++rows_;
            if ((success_ && present[*success_] && row[*success_] == 0.0) ||
                (confidence_ && present[*confidence_] &&
                 row[*confidence_] < options_.min_confidence)) {
                ++left_out_;
                continue;
            }
            double time = 0;
            std::size_t time_column = 0;
            if (timestamp_) {
                time = row[*timestamp_];
                time_column = used_[*timestamp_].index;
                complete = complete && present[*timestamp_];
            } else if (frame_ && present[*frame_]) {
                if (!first_frame_)
                    first_frame_ = row[*frame_];
                time = (row[*frame_] - *first_frame_) / options_.fps;
                time_column = used_[*frame_].index;
            } else {
                time = static_cast<double>(row_number_ - 1) / options_.fps;
            }
            for (std::size_t k = 0; k < used_.size(); ++k) {
                if (k != face_id_ && k != success_ && k != confidence_ && !present[k])
                    complete = false;
            }
            if (!complete) {
                ++left_out_;
                continue;
            }
            if (!times_.empty() && !(time > times_.back())) {
                if (!face_id_ && time == times_.back()) {
                    ++other_faces_;  // py-feat writes a row per face, each with its frame's time
                    continue;
                }
                const CsvCell& cell = cells.cells[time_column];
                const std::size_t at = line_begin + cell.offset;
                result_.diagnostics.push_back(make_error(
                    file_, {at, at + cell.text.size()},
                    "this row's time (" + fixed(time, 3) + " s) is not after the row before's (" +
                        fixed(times_.back(), 3) + " s)",
                    "rows are frames in the order they were filmed"));
                continue;
            }
            if (time < 0 || time > kLongestPerformanceSeconds) {
                const CsvCell& cell = cells.cells[time_column];
                const std::size_t at = line_begin + cell.offset;
                result_.diagnostics.push_back(make_error(
                    file_, {at, at + cell.text.size()},
                    "this row's time (" + fixed(time, 3) + " s) is not between 0 and 24 hours"));
                continue;
            }
            times_.push_back(time);
            for (std::size_t k = 0; k < used_.size(); ++k) {
                UsedColumn& column = used_[k];
                const double value = row[k];
                if (value < column.low || value > column.high) {
                    if (column.out_count++ == 0) {
                        const CsvCell& cell = cells.cells[column.index];
                        const std::size_t at = line_begin + cell.offset;
                        column.first_out = {at, at + cell.text.size()};
                        column.first_out_value = value;
                    }
                }
                column.values.push_back(value);
            }
        }
    }

    bool face_found() {
        if (!face_id_)
            return true;
        const Span at = cell_span(used_[*face_id_].index);
        if (options_.face_id && !faces_.count(*options_.face_id)) {
            std::string known;
            for (int face : face_order_)
                known += (known.empty() ? "" : ", ") + std::to_string(face);
            result_.diagnostics.push_back(make_error(
                file_, at, "no face_id " + std::to_string(*options_.face_id) + " in this table",
                known.empty() ? std::string("it has no face") : "its faces: " + known));
            return false;
        }
        if (face_order_.size() > 1) {
            std::string known;
            for (int face : face_order_)
                known += (known.empty() ? "" : ", ") + std::to_string(face);
            Diagnostic d;
            d.severity = Severity::note;
            d.file = file_;
            d.span = at;
            d.message = std::to_string(face_order_.size()) + " faces in this table (face_id " +
                        known + "): face " +
                        std::to_string(options_.face_id.value_or(face_order_.front())) +
                        " is played";
            d.hint = "--face-id picks another";
            result_.diagnostics.push_back(std::move(d));
        }
        return true;
    }

    void report_rows() {
        if (left_out_ > 0) {
            note(std::to_string(left_out_) + " of " + std::to_string(rows_) +
                     " rows left out (success 0, confidence below " +
                     fixed(options_.min_confidence, 2) +
                     ", or no value): the face moves straight across them",
                 "--min-confidence sets the threshold");
        }
        if (other_faces_ > 0) {
            note(std::to_string(other_faces_) +
                 " rows repeat the time of the row before (another face in the same frame): the "
                 "first face of each frame is played");
        }
        for (const UsedColumn& column : used_) {
            if (column.out_count == 0)
                continue;
            const std::string name(header_.cells[column.index].text);
            result_.diagnostics.push_back(make_warning(
                file_, column.first_out,
                name + " is " + fixed(column.first_out_value, 3) + " here, outside " +
                    fixed(column.low, 0) + ".." + fixed(column.high, 0) + " (" +
                    std::to_string(column.out_count) + " such rows): held at the nearer end"));
        }
    }

    std::vector<double>& series(int au, Side side) {
        auto& values = curves_[{au, side}];
        if (values.empty())
            values.assign(times_.size(), 0.0);
        return values;
    }

    void build_draft() {
        const std::size_t n = times_.size();
        // AU columns: intensities first, then presences gate them or stand alone.
        std::set<int> sided;
        for (const AuColumn& c : au_columns_) {
            if (c.name.side != Side::both)
                sided.insert(c.name.au);
        }
        std::set<int> with_intensity;
        for (const AuColumn& c : au_columns_) {
            if (c.name.kind == AuColumnKind::presence)
                continue;
            if (c.name.side == Side::both && sided.count(c.name.au))
                continue;  // the larger side, when each side has its own column
            const double scale =
                c.name.kind == AuColumnKind::intensity ? 1.0 / kOpenFaceScale : 1.0;
            std::vector<double>& out = series(c.name.au, c.name.side);
            const std::vector<double>& in = used_[c.slot].values;
            for (std::size_t i = 0; i < n; ++i)
                out[i] = std::clamp(in[i] * scale, 0.0, 1.0);
            with_intensity.insert(c.name.au);
        }
        std::vector<std::string> presence_only;
        std::optional<Span> first_presence_only;
        for (const AuColumn& c : au_columns_) {
            if (c.name.kind != AuColumnKind::presence)
                continue;
            const std::vector<double>& present = used_[c.slot].values;
            if (with_intensity.count(c.name.au)) {
                for (auto& [key, values] : curves_) {
                    if (key.first != c.name.au)
                        continue;
                    for (std::size_t i = 0; i < n; ++i) {
                        if (present[i] < 0.5)
                            values[i] = 0;
                    }
                }
            } else {
                std::vector<double>& out = series(c.name.au, Side::both);
                for (std::size_t i = 0; i < n; ++i)
                    out[i] = present[i] >= 0.5 ? kPresenceIntensity : 0.0;
                presence_only.emplace_back(header_.cells[c.column].text);
                if (!first_presence_only)
                    first_presence_only = cell_span(c.column);
            }
        }
        if (!presence_only.empty()) {
            note(join_names(presence_only) + " without an intensity column: played at " +
                     fixed(100 * kPresenceIntensity, 0) + " % while present",
                 {}, first_presence_only);
        }
        std::vector<double> head_yaw(n, 0.0), head_pitch(n, 0.0);
        if (pose_)
            add_head(head_yaw, head_pitch);
        if (gaze_angles_ || gaze_vectors_)
            add_eyes(head_yaw, head_pitch);
        if (translation_)
            add_head_shift();

        PerformanceDraft draft;
        draft.name = std::filesystem::path(file_->path()).stem().string();
        draft.file = file_;
        draft.timeline.end = Seconds{times_.back()};
        const Seconds last{times_.back()};
        for (auto& [key, values] : curves_) {
            if (std::all_of(values.begin(), values.end(), [](double v) { return v == 0.0; }))
                continue;
            if (options_.smoothing.count() > 0)
                values = smoothed(times_, values, options_.smoothing.count());
            AuCurve curve;
            curve.au = key.first;
            curve.side = key.second;
            curve.curve = KeyCurve(times_, values, InterpolationMethod::linear);
            curve.release_start = last;
            curve.release_end = last + kKeyFrameRelease;
            curve.file = file_;
            curve.source = header_span_;
            for (const AuColumn& c : au_columns_) {
                if (c.name.au == key.first)
                    curve.source = cell_span(c.column);
            }
            draft.curves.push_back(std::move(curve));
        }
        result_.draft = std::move(draft);
    }

    // AUs 51-56 from the rotation, relative to its median. `yaw` and `pitch` receive the head's
    // direction in the gaze's terms (radians, + toward the subject's left, + down).
    void add_head(std::vector<double>& yaw, std::vector<double>& pitch) {
        const std::size_t n = times_.size();
        const double unit = pose_->unit;
        const std::vector<double>& rx = used_[pose_->rx].values;
        const std::vector<double>& ry = used_[pose_->ry].values;
        const std::vector<double>& rz = used_[pose_->rz].values;
        const double mx = median(rx), my = median(ry), mz = median(rz);
        note("the head's rotation is played relative to its median in the capture (" +
                 fixed(degrees(mx * unit), 1) + "° pitch down, " + fixed(degrees(my * unit), 1) +
                 "° yaw right, " + fixed(degrees(mz * unit), 1) + "° roll left)",
             {}, cell_span(used_[pose_->rx].index));
        auto& up = series(53, Side::both);
        auto& down = series(54, Side::both);
        auto& left = series(51, Side::both);
        auto& right = series(52, Side::both);
        auto& tilt_left = series(55, Side::both);
        auto& tilt_right = series(56, Side::both);
        for (std::size_t i = 0; i < n; ++i) {
            const double p = (rx[i] - mx) * unit, y = (ry[i] - my) * unit, r = (rz[i] - mz) * unit;
            down[i] = std::min(1.0, std::max(0.0, p) / radians(kHeadPitchDegrees));
            up[i] = std::min(1.0, std::max(0.0, -p) / radians(kHeadPitchDegrees));
            right[i] = std::min(1.0, std::max(0.0, y) / radians(kHeadYawDegrees));
            left[i] = std::min(1.0, std::max(0.0, -y) / radians(kHeadYawDegrees));
            tilt_left[i] = std::min(1.0, std::max(0.0, r) / radians(kHeadRollDegrees));
            tilt_right[i] = std::min(1.0, std::max(0.0, -r) / radians(kHeadRollDegrees));
            yaw[i] = -ry[i] * unit;
            pitch[i] = rx[i] * unit;
        }
    }

    // AUs 57 (forward) and 58 (back) from the head's distance to the camera relative to its
    // median: nearer is forward. FACS has no sideways or vertical shift of the head, nor has
    // mien's rig, so pose_Tx and pose_Ty are read only to say how far the head moved.
    void add_head_shift() {
        const std::vector<double>& tz = used_[translation_->z].values;
        const double mz = median(tz);
        auto& forward = series(57, Side::both);
        auto& back = series(58, Side::both);
        for (std::size_t i = 0; i < times_.size(); ++i) {
            forward[i] = std::min(1.0, std::max(0.0, mz - tz[i]) / kHeadForwardMillimetres);
            back[i] = std::min(1.0, std::max(0.0, tz[i] - mz) / kHeadForwardMillimetres);
        }
        const auto range = [&](std::size_t slot) {
            const auto [low, high] =
                std::minmax_element(used_[slot].values.begin(), used_[slot].values.end());
            return fixed(*high - *low, 1) + " mm";
        };
        std::string text = "the head's distance (pose_Tz, median " + fixed(mz, 0) +
                           " mm from the camera) is played as AUs 57/58 relative to it (" +
                           fixed(kHeadForwardMillimetres, 0) + " mm at 100 %)";
        if (translation_->x || translation_->y) {
            text += "; its shift sideways and up or down (";
            if (translation_->x)
                text += "pose_Tx across " + range(*translation_->x);
            if (translation_->x && translation_->y)
                text += ", ";
            if (translation_->y)
                text += "pose_Ty across " + range(*translation_->y);
            text += ") is not played: FACS and mien's head have no such shift";
        }
        note(text, {}, cell_span(used_[translation_->z].index));
    }

    // AUs 61-64 from the gaze less the head's direction, relative to its median.
    void add_eyes(const std::vector<double>& head_yaw, const std::vector<double>& head_pitch) {
        const std::size_t n = times_.size();
        std::vector<double> yaw(n), pitch(n);
        for (std::size_t i = 0; i < n; ++i) {
            double gx = 0, gy = 0;
            if (gaze_angles_) {
                gx = used_[gaze_angles_->x].values[i];
                gy = used_[gaze_angles_->y].values[i];
            } else {
                const auto& v = *gaze_vectors_;
                const double x = used_[v[0]].values[i] + used_[v[3]].values[i];
                const double y = used_[v[1]].values[i] + used_[v[4]].values[i];
                const double z = used_[v[2]].values[i] + used_[v[5]].values[i];
                gx = std::atan2(x, -z);
                gy = std::atan2(y, -z);
            }
            yaw[i] = gx - head_yaw[i];
            pitch[i] = gy - head_pitch[i];
        }
        const double my = median(yaw), mp = median(pitch);
        auto& left = series(61, Side::both);
        auto& right = series(62, Side::both);
        auto& up = series(63, Side::both);
        auto& down = series(64, Side::both);
        for (std::size_t i = 0; i < n; ++i) {
            const double y = yaw[i] - my, p = pitch[i] - mp;
            left[i] = std::min(1.0, std::max(0.0, y) / radians(kEyeYawDegrees));
            right[i] = std::min(1.0, std::max(0.0, -y) / radians(kEyeYawDegrees));
            down[i] = std::min(1.0, std::max(0.0, p) / radians(kEyePitchDegrees));
            up[i] = std::min(1.0, std::max(0.0, -p) / radians(kEyePitchDegrees));
        }
    }

    struct AuColumn {
        AuColumnName name;
        std::size_t slot = 0;    // in used_
        std::size_t column = 0;  // in the header
    };
    struct Pose {
        std::size_t rx = 0, ry = 0, rz = 0;  // slots in used_
        double unit = 1.0;                   // radians per value
    };
    struct GazeAngles {
        std::size_t x = 0, y = 0;
    };
    struct Translation {
        std::optional<std::size_t> x, y;  // slots in used_, read for the note only
        std::size_t z = 0;
    };

    SourceFilePtr file_;
    CaptureOptions options_;
    CaptureRead result_;

    int header_line_ = 1;
    Span header_span_{};
    CsvLine header_;
    std::map<std::string, std::size_t> columns_;

    std::vector<UsedColumn> used_;
    std::vector<AuColumn> au_columns_;
    bool openface_style_ = false;
    std::optional<std::size_t> timestamp_, frame_, face_id_, success_, confidence_;
    std::optional<Pose> pose_;
    std::optional<GazeAngles> gaze_angles_;
    std::optional<Translation> translation_;
    std::optional<std::array<std::size_t, 6>> gaze_vectors_;
    std::size_t cell_column_ = 0;  // the column of the cell being read, for its error's hint

    std::set<int> faces_;
    std::vector<int> face_order_;
    std::optional<double> first_frame_;
    int row_number_ = 0;  // rows read, of every face
    int rows_ = 0;        // of the face played
    int left_out_ = 0;
    int other_faces_ = 0;
    std::vector<double> times_;  // of the kept rows
    std::map<std::pair<int, Side>, std::vector<double>> curves_;
};

}  // namespace

CaptureRead read_au_capture(const SourceFilePtr& file, const CaptureOptions& options) {
    return CaptureReader(file, options).read();
}

bool has_capture_extension(std::string_view path) {
    return ends_with_ignoring_case(path, ".csv");
}

bool is_capture_table(std::string_view path, std::string_view text) {
    if (has_capture_extension(path) || is_live_link_table(text) || is_arkit_json_take(text))
        return true;
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    // The first two lines that are not blank.
    std::string_view lines[2];
    int found = 0;
    while (found < 2 && !text.empty()) {
        const std::size_t end = text.find_first_of("\r\n");
        const std::string_view line = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        if (!is_blank_line(line))
            lines[found++] = line;
    }
    if (found < 2)
        return false;
    const CsvLine header = split_csv_line(lines[0]);
    const CsvLine first_row = split_csv_line(lines[1]);
    if (header.cells.size() < 2 || first_row.cells.size() != header.cells.size())
        return false;
    // A row of numbers under the names: a table, AU columns or not (a table without them is an
    // error of the capture reader, never words to speak).
    bool numbers = true;
    for (const CsvCell& cell : first_row.cells) {
        double value = 0;
        numbers = numbers && (is_missing(cell.text) || parse_csv_number(cell.text, value));
    }
    bool au = false;
    for (std::size_t i = 0; i < header.cells.size(); ++i) {
        const std::string_view name = header.cells[i].text;
        // Column names are words: pandas writes an unnamed first column for its index.
        if (name.empty() && i == 0)
            continue;
        if (name.empty() || name.find_first_of(" \t\"'") != std::string_view::npos)
            return false;
        au = au || parse_au_column(name).has_value();
    }
    return au || numbers;
}

}  // namespace mien
