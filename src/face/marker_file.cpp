#include "face/marker_file.h"

#include <cmath>
#include <iomanip>

#include "face/data_file.h"
#include "facs/action_unit.h"
#include "source/closest_names.h"
#include "source/limits.h"
#include "source/line_words.h"

namespace mien {
namespace {

// docs/limits.md says why.
constexpr InputLimit kMarkers{16 * input_limits::kMiB, "a marker file"};

}  // namespace

MarkerFileResult parse_marker_file(const SourceFilePtr& source) {
    MarkerFileResult result;
    MarkerFile& m = result.markers;
    auto error = [&](const LineWord& w, std::string message, std::string hint = {}) {
        result.diagnostics.push_back(make_error(source, Span{w.offset, w.offset + w.text.size()},
                                                std::move(message), std::move(hint)));
    };
    const std::string_view text = source->text();
    bool header = false, au_seen = false, units_seen = false;
    std::vector<std::pair<glm::vec3, glm::vec3>> raw;  // file units
    std::size_t offset = 0;
    while (offset <= text.size()) {
        std::size_t end = text.find('\n', offset);
        if (end == std::string_view::npos)
            end = text.size();
        const std::vector<LineWord> w = split_line_words(text.substr(offset, end - offset), offset);
        if (!w.empty()) {
            if (!header) {
                header = true;
                if (w[0].text != "mien-markers" || w.size() != 2 || w[1].text != "1") {
                    error(w[0], "a marker file starts with the line 'mien-markers 1'");
                    return result;
                }
            } else if (w[0].text == "au") {
                float v = 0.0f;
                if (w.size() < 2 || !finite_float(w[1].text, v) || v != std::floor(v) ||
                    !find_au(static_cast<int>(v))) {
                    error(w.size() < 2 ? w[0] : w[1], "'au' takes an action unit mien knows",
                          "'au 12 both': the AU shown and its side");
                } else {
                    m.au = static_cast<int>(v);
                    au_seen = true;
                    if (w.size() >= 3) {
                        if (w[2].text == "left")
                            m.right = false;
                        else if (w[2].text == "right")
                            m.left = false;
                        else if (w[2].text != "both")
                            error(
                                w[2], "unknown side '" + std::string(w[2].text) + "'",
                                did_you_mean(closest_names(w[2].text, {"left", "right", "both"})));
                    }
                }
            } else if (w[0].text == "units") {
                if (w.size() != 2 || (w[1].text != "m" && w[1].text != "cm" && w[1].text != "mm")) {
                    error(w.size() < 2 ? w[0] : w[1], "'units' is m, cm or mm");
                } else {
                    m.metres_per_unit = w[1].text == "m"    ? 1.0f
                                        : w[1].text == "cm" ? 0.01f
                                                            : 0.001f;
                    units_seen = true;
                }
            } else {
                if (w.size() != 7) {
                    error(w[0],
                          "a marker line is 'NAME x y z x y z' (at rest, then with the AU); "
                          "this one has " +
                              std::to_string(w.size()) + " words");
                } else {
                    float v[6];
                    bool ok = true;
                    for (int k = 0; k < 6 && ok; ++k) {
                        ok = finite_float(w[static_cast<std::size_t>(k) + 1].text, v[k]);
                        if (!ok)
                            error(w[static_cast<std::size_t>(k) + 1],
                                  "'" + std::string(w[static_cast<std::size_t>(k) + 1].text) +
                                      "' is not a number");
                    }
                    if (ok) {
                        m.names.emplace_back(w[0].text);
                        raw.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
                    }
                }
            }
        }
        if (end == text.size())
            break;
        offset = end + 1;
    }
    if (!header) {
        result.diagnostics.push_back(make_error(source, Span{0, 0}, "empty marker file",
                                                "a marker file starts with 'mien-markers 1'"));
        return result;
    }
    if (!au_seen)
        result.diagnostics.push_back(
            make_error(source, Span{0, 0}, "the file names no AU", "add a line 'au 12 both'"));
    if (!units_seen)
        result.diagnostics.push_back(make_error(source, Span{0, 0}, "the file gives no units",
                                                "add a line 'units mm' (or m, cm)"));
    if (raw.empty())
        result.diagnostics.push_back(make_error(source, Span{0, 0}, "the file has no markers"));
    for (const auto& [rest, moved] : raw) {
        m.rest.push_back(rest * m.metres_per_unit);
        m.moved.push_back(moved * m.metres_per_unit);
    }
    return result;
}

MarkerFileResult load_marker_file(const std::string& path) {
    return load_data_file<MarkerFileResult>(path, kMarkers, "marker file", parse_marker_file);
}

void write_marker_file(std::ostream& out, const MarkerFile& m, const std::string& comment) {
    out << "mien-markers 1\n";
    if (!comment.empty())
        out << "# " << comment << "\n";
    out << "au " << m.au << " " << (m.left && m.right ? "both" : m.left ? "left" : "right") << "\n";
    const float unit = m.metres_per_unit;
    out << "units " << (unit == 1.0f ? "m" : unit == 0.01f ? "cm" : "mm") << "\n";
    out << "# name  x y z at rest  x y z with the AU\n";
    const auto flags = out.flags();
    const auto precision = out.precision();
    out << std::fixed << std::setprecision(unit == 0.001f ? 4 : 7);
    for (std::size_t i = 0; i < m.rest.size(); ++i) {
        const glm::vec3 a = m.rest[i] / unit, b = m.moved[i] / unit;
        out << (i < m.names.size() ? m.names[i] : "m" + std::to_string(i + 1)) << "  " << a.x << ' '
            << a.y << ' ' << a.z << "  " << b.x << ' ' << b.y << ' ' << b.z << '\n';
    }
    out.flags(flags);
    out.precision(precision);
}

DisplacementTarget marker_target(const MarkerFile& m, const std::string& name) {
    DisplacementTarget t;
    t.au = m.au;
    t.left = m.left;
    t.right = m.right;
    t.rest = m.rest;
    for (std::size_t i = 0; i < m.rest.size(); ++i)
        t.displacement.push_back(m.moved[i] - m.rest[i]);
    t.dense = false;
    t.source = name + " (" + std::to_string(m.rest.size()) + " markers)";
    return t;
}

}  // namespace mien
