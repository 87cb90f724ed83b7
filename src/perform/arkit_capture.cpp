#include "perform/arkit_capture.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "blend/arkit_json_take.h"
#include "blend/live_link_csv.h"
#include "perform/arkit_mapping.h"
#include "schedule/animation_performance.h"

namespace mien {
namespace {

void note(CaptureRead& read, const SourceFilePtr& file, Span at, std::string message,
          std::string hint = {}) {
    Diagnostic d;
    d.severity = Severity::note;
    d.file = file;
    d.span = {at.begin, at.begin};
    d.message = std::move(message);
    d.hint = std::move(hint);
    read.diagnostics.push_back(std::move(d));
}

std::string listed(const std::vector<std::string_view>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
        out += std::string(i == 0 ? "" : ", ") + std::string(names[i]);
    return out;
}

bool is_json_take(const SourceFile& file) {
    const std::string extension = std::filesystem::path(file.path()).extension().string();
    return is_arkit_json_take(file.text()) || extension == ".json" || extension == ".JSON";
}

}  // namespace

bool is_arkit_take(const SourceFile& file) {
    return is_live_link_table(file.text()) || is_json_take(file);
}

CaptureRead read_arkit_capture(const SourceFilePtr& file, const ShapeMapping& mapping,
                               const CaptureOptions& options) {
    CaptureRead read;
    LiveLinkRead take =
        is_json_take(*file)
            ? read_arkit_json_take(file)
            : read_live_link_csv(file,
                                 options.fps_given ? std::optional(options.fps) : std::nullopt);
    read.diagnostics = std::move(take.diagnostics);
    if (!take.table)
        return read;
    const LiveLinkTable& table = *take.table;
    const ArkitSolver solver(mapping);

    // The take's shapes that move but that no AU reads.
    std::vector<std::string_view> unread;
    for (std::size_t k = 0; k < kArkitShapeCount; ++k) {
        if (solver.read_shapes()[k] || !table.has_shape[k])
            continue;
        const bool moves = std::any_of(table.frames.begin(), table.frames.end(),
                                       [&](const ArkitFrame& f) { return f.shapes[k] > 0; });
        if (moves)
            unread.push_back(arkit_shape_names()[k]);
    }
    if (!unread.empty()) {
        note(read, file, table.header,
             "no AU of the ARKit mapping uses " + listed(unread) + ": left out",
             "docs/arkit.md lists what each ARKit shape plays as");
    }
    if (table.has_eyes)
        note(read, file, table.header,
             "the eyes' turn (AUs 61-64) is read from the eyes' Yaw and Pitch columns, not "
             "from the EyeLook shapes");

    const std::size_t n = table.times.size();
    std::map<std::pair<int, Side>, std::vector<double>> curves;
    const auto series = [&](int au, Side side) -> std::vector<double>& {
        auto& values = curves[{au, side}];
        if (values.empty())
            values.assign(n, 0.0);
        return values;
    };
    std::vector<double> warm;  // the solve's unknowns, from frame to frame
    for (std::size_t i = 0; i < n; ++i) {
        AuFrame frame = solver.solve(table.frames[i], !table.has_eyes, &warm);
        set_rotation_aus(table.frames[i].rotations, table.has_head, table.has_eyes, frame);
        for (const ActionUnit& unit : au_catalogue()) {
            const float left = frame.get(unit.number, Side::left);
            const float right = frame.get(unit.number, Side::right);
            if (left == 0 && right == 0)
                continue;
            if (left == right) {
                series(unit.number, Side::both)[i] = left;
            } else {
                series(unit.number, Side::left)[i] = left;
                series(unit.number, Side::right)[i] = right;
            }
        }
    }
    // An AU whose sides differ in some frame is played per side in every frame.
    for (auto it = curves.begin(); it != curves.end();) {
        const int au = it->first.first;
        if (it->first.second == Side::both &&
            (curves.count({au, Side::left}) || curves.count({au, Side::right}))) {
            std::vector<double>& left = series(au, Side::left);
            std::vector<double>& right = series(au, Side::right);
            for (std::size_t i = 0; i < n; ++i) {
                if (it->second[i] != 0) {
                    left[i] = it->second[i];
                    right[i] = it->second[i];
                }
            }
            it = curves.erase(it);
        } else {
            ++it;
        }
    }

    // --smooth: the same moving average over the AUs as over an AU table's.
    if (options.smoothing.count() > 0 && n > 1) {
        for (auto& [key, values] : curves)
            values = smoothed(table.times, values, options.smoothing.count());
    }

    PerformanceDraft draft;
    draft.name = std::filesystem::path(file->path()).stem().string();
    draft.file = file;
    draft.timeline.end = Seconds{table.times.back()};
    const Seconds last{table.times.back()};
    for (auto& [key, values] : curves) {
        AuCurve curve;
        curve.au = key.first;
        curve.side = key.second;
        curve.curve = KeyCurve(table.times, values, InterpolationMethod::linear);
        curve.release_start = last;
        curve.release_end = last + kKeyFrameRelease;
        curve.file = file;
        curve.source = table.header;
        draft.curves.push_back(std::move(curve));
    }
    read.draft = std::move(draft);
    sort_diagnostics(read.diagnostics);
    return read;
}

}  // namespace mien
