#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "face/displacement_target.h"
#include "face/shape_mapping.h"
#include "source/diagnostic.h"

// A head's own sculpted expression shapes, as sparse per-vertex displacements from its neutral
// mesh: ICT FaceKit's `shapes/NAME.delta` and MakeHuman's `NAME.target` files, both lines of
// `vertex_index dx dy dz` (0-based indices into the neutral OBJ's vertex list, in file order, the
// mesh's units; '#' starts a comment).
namespace mien {

struct SculptedShapes {
    std::string neutral_path, directory;
    std::vector<glm::vec3> neutral;  // metres, in the OBJ's vertex order
    struct Delta {
        std::uint32_t vertex;
        glm::vec3 displacement;  // metres
    };
    std::map<std::string, std::vector<Delta>> shapes;  // by file name without extension

    std::vector<std::string> names() const;
};

struct SculptedShapesLoad {
    std::optional<SculptedShapes> shapes;
    std::vector<Diagnostic> diagnostics;  // located at the bad line of a shape file
    bool ok() const { return shapes.has_value(); }
};

// Reads the neutral mesh's vertices (only its `v` lines) and every *.delta and *.target file of
// `directory`. `metres_per_unit` converts the mesh's units (ICT: 0.01, centimetres).
SculptedShapesLoad load_sculpted_shapes(const std::string& neutral_obj,
                                        const std::string& directory, float metres_per_unit);

// AU `au` as the weighted sum of the shapes the mapping gives it (the mapping's names must have
// been checked with check_shape_names). Its sides: L links apply it on the left, R on the right,
// side-less links on both; AU30, whose side is its direction, takes its L links only.
DisplacementTarget shapes_target(const ShapeMapping& mapping, const SculptedShapes& shapes, int au);

}  // namespace mien
