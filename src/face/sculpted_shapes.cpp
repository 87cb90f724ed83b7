#include "face/sculpted_shapes.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "face/data_file.h"
#include "source/limits.h"
#include "source/line_words.h"
#include "source/source_file.h"

namespace mien {
namespace {

// docs/limits.md says why.
constexpr InputLimit kSculptedShape{64 * input_limits::kMiB, "a sculpted shape"};

// One shape file; problems are located at the bad word.
bool read_shape(const std::string& path, std::size_t vertex_count, float metres_per_unit,
                std::vector<SculptedShapes::Delta>& out, std::vector<Diagnostic>& diagnostics) {
    const SourceFilePtr source = read_data_file(path, kSculptedShape, "shape", diagnostics);
    if (!source)
        return false;
    const std::string_view text = source->text();
    std::size_t offset = 0;
    std::size_t errors = 0;
    while (offset < text.size() && errors < 5) {
        std::size_t end = text.find('\n', offset);
        if (end == std::string_view::npos)
            end = text.size();
        const std::vector<LineWord> words =
            split_line_words(text.substr(offset, end - offset), offset);
        if (!words.empty()) {
            auto fail = [&](const LineWord& w, std::string message) {
                diagnostics.push_back(make_error(source, Span{w.offset, w.offset + w.text.size()},
                                                 std::move(message),
                                                 "a shape line is 'vertex_index dx dy dz'"));
                ++errors;
            };
            std::uint32_t index = 0;
            const auto [ptr, ec] = std::from_chars(
                words[0].text.data(), words[0].text.data() + words[0].text.size(), index);
            glm::vec3 d(0.0f);
            if (words.size() != 4) {
                fail(words[0],
                     "expected 4 numbers, the line has " + std::to_string(words.size()) + " words");
            } else if (ec != std::errc() || ptr != words[0].text.data() + words[0].text.size()) {
                fail(words[0], "'" + std::string(words[0].text) + "' is not a vertex index");
            } else if (index >= vertex_count) {
                fail(words[0], "vertex " + std::to_string(index) +
                                   " is beyond the neutral mesh's " + std::to_string(vertex_count) +
                                   " vertices");
            } else if (!finite_float(words[1].text, d.x)) {
                fail(words[1], "'" + std::string(words[1].text) + "' is not a number");
            } else if (!finite_float(words[2].text, d.y)) {
                fail(words[2], "'" + std::string(words[2].text) + "' is not a number");
            } else if (!finite_float(words[3].text, d.z)) {
                fail(words[3], "'" + std::string(words[3].text) + "' is not a number");
            } else {
                out.push_back({index, d * metres_per_unit});
            }
        }
        offset = end + 1;
    }
    return errors == 0;
}

}  // namespace

std::vector<std::string> SculptedShapes::names() const {
    std::vector<std::string> out;
    for (const auto& [name, deltas] : shapes)
        out.push_back(name);
    return out;
}

SculptedShapesLoad load_sculpted_shapes(const std::string& neutral_obj,
                                        const std::string& directory, float metres_per_unit) {
    SculptedShapesLoad load;
    auto fail = [&](std::string message) {
        Diagnostic d;
        d.message = std::move(message);
        load.diagnostics.push_back(d);
        return load;
    };
    const SourceFilePtr obj =
        read_data_file(neutral_obj, input_limits::kModel, "the neutral mesh", load.diagnostics);
    if (!obj)
        return load;
    SculptedShapes shapes;
    shapes.neutral_path = neutral_obj;
    shapes.directory = directory;
    // Only the `v x y z [w]` lines, read as the shapes are (from_chars: no locale, finite only).
    for (int line = 1; line <= obj->line_count(); ++line) {
        const std::size_t start = obj->line_start(line);
        const std::vector<LineWord> words = split_line_words(obj->line(line), start);
        if (words.empty() || words[0].text != "v")
            continue;
        glm::vec3 p(0.0f);
        for (int k = 0; k < 3; ++k) {
            const auto w = static_cast<std::size_t>(k) + 1;
            if (w >= words.size() || !finite_float(words[w].text, p[k])) {
                const LineWord& at = w < words.size() ? words[w] : words[0];
                load.diagnostics.push_back(
                    make_error(obj, Span{at.offset, at.offset + at.text.size()},
                               "a vertex line is 'v x y z' with three numbers"));
                return load;
            }
        }
        shapes.neutral.push_back(p * metres_per_unit);
    }
    if (shapes.neutral.empty())
        return fail("'" + neutral_obj + "' has no vertices (an OBJ file's 'v' lines)");
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
        const std::string ext = entry.path().extension().string();
        std::error_code entry_error;  // the overload without one throws
        if (entry.is_regular_file(entry_error) && (ext == ".delta" || ext == ".target"))
            files.push_back(entry.path());
    }
    if (ec)
        return fail("cannot read the shape folder '" + directory + "': " + ec.message());
    if (files.empty())
        return fail("'" + directory + "' has no shape files (*.delta or *.target)");
    std::sort(files.begin(), files.end());  // a fixed order, whatever the file system's
    bool all_read = true;
    for (const auto& path : files) {
        std::vector<SculptedShapes::Delta> deltas;
        if (read_shape(path.string(), shapes.neutral.size(), metres_per_unit, deltas,
                       load.diagnostics))
            shapes.shapes[path.stem().string()] = std::move(deltas);
        else
            all_read = false;
    }
    if (all_read)
        load.shapes = std::move(shapes);
    return load;
}

DisplacementTarget shapes_target(const ShapeMapping& mapping, const SculptedShapes& shapes,
                                 int au) {
    DisplacementTarget target;
    target.au = au;
    target.left = target.right = false;
    target.rest = shapes.neutral;
    target.displacement.assign(shapes.neutral.size(), glm::vec3(0.0f));
    // AU30's side is its direction (face_rig.cpp, frame_motions): jawLeft and jawRight together
    // cancel, so its target is the left one alone, as rig_target's is.
    const bool side_is_direction = au == 30;
    for (const ShapeLink* link : mapping.links_of(au)) {
        if (side_is_direction && link->side == MappingSide::right)
            continue;
        target.left = target.left || link->side != MappingSide::right;
        target.right = target.right || link->side != MappingSide::left;
        const auto it = shapes.shapes.find(link->shape);
        if (it == shapes.shapes.end())
            continue;
        for (const SculptedShapes::Delta& d : it->second)
            target.displacement[d.vertex] += link->weight * d.displacement;
        char weight[16];
        std::snprintf(weight, sizeof weight, "%g", static_cast<double>(link->weight));
        target.source += (target.source.empty() ? "" : " + ") + link->shape +
                         (link->weight == 1.0f ? std::string() : " × " + std::string(weight));
    }
    return target;
}

}  // namespace mien
