#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "face/face_model.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/sculpted_shapes.h"
#include "face/shape_mapping.h"
#include "facs/action_unit.h"
#include "facs/au_frame.h"
#include "source/diagnostic.h"

// A face driven by its own sculpted shapes (its glTF morph targets, or a neutral OBJ's folder of
// shape files: face/gltf_shapes.h, face/sculpted_shapes.h) through an AU → shape mapping
// (face/shape_mapping.h), with the AU rig carried to it (face/face_rig.h) for what the mapping
// leaves out.
//
// Bound once to the imported FaceModel (bind_own_shapes): the importer joins vertices and orders
// them its own way, so each model vertex is found in the shapes' neutral by its position (within
// kBindTolerance); immutable afterwards. Per frame (deform_with_own_shapes), without allocating:
//
//   rest → the rig's linear terms for the AUs the shapes leave to it → the shapes, each by its
//   weight (shape_weights: Σ intensity × link weight) → the rig's jaw, lid, eye and head motions
//   for the AUs left to it → smooth normals.
//
// An AU is the shapes' on a part of the face when one of its shapes moves that part, and the
// rig's elsewhere: ICT's eyeLook shapes move the lids but not the eyeballs, so the gaze AUs turn
// the eyeballs by the rig's amounts while the shapes move the lids; its jawOpen moves the skin,
// the teeth and the tongue, so the rig's jaw stays shut. Head turns (AU51–58), which no face's
// shapes hold, are the rig's, after the shapes: a smile on a turned head turns with it.
namespace mien {

// Within this distance (metres, and at least a millionth of the model's size) a model vertex is
// the shapes' neutral vertex: the same file read twice, or an OBJ read by Assimp and by mien,
// differ in the last bits of a float.
inline constexpr float kBindTolerance = 1e-5f;

// Who moves an AU on a face.
enum class AuDriver { shapes, rig, none };

struct OwnShapes {
    struct Entry {  // one vertex of one shape: p += weight · delta
        std::uint32_t vertex;
        glm::vec3 delta;  // model units at weight 1
    };
    struct PartRange {
        int part = 0;
        std::uint32_t first = 0, count = 0;  // in `entries`
    };
    struct Shape {
        std::string name;
        std::vector<PartRange> parts;
    };
    struct Link {  // one line's shape of the mapping, resolved
        int slot = 0;
        RigSide side = RigSide::both;
        int shape = 0;  // in `shapes`
        float weight = 1.0f;
    };
    // The AUs (per side) the shapes take from the rig on some parts: parts with the same set
    // form one group, driven by the rig with those AUs left out.
    struct Group {
        std::array<bool, kAuCount> left{}, right{};
        PartMask parts;
    };

    std::string mapping_name;   // "arkit" (a preset) or the mapping file's path
    std::vector<Shape> shapes;  // the shapes the mapping names that the face has, in link order
    std::vector<Entry> entries;
    std::vector<Link> links;
    std::vector<Group> groups;
    // Of the model's vertices, how many were found in the shapes' neutral.
    std::size_t bound_vertices = 0, model_vertices = 0;
};

struct OwnShapesBinding {
    std::optional<OwnShapes> shapes;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return shapes.has_value(); }
};

// Binds `shapes` (positions in metres, the model's axes) to `model` through `mapping`, called
// `mapping_name` in reports. Errors: a model whose skin is mostly not in the shapes' neutral (the
// shapes belong to another mesh); with `strict_names` (a mapping the user gave), every shape the
// mapping names that the face lacks, located in the mapping with "did you mean" (a preset's
// missing names only leave their AUs to the rig).
OwnShapesBinding bind_own_shapes(const FaceModel& model, const SculptedShapes& shapes,
                                 const ShapeMapping& mapping, const std::string& mapping_name,
                                 bool strict_names);

// Who moves each AU of the catalogue on this face: the shapes (on its skin or any part), the rig
// (an AU the rig has terms or motions for), or nothing. Indexed by catalogue slot.
std::array<AuDriver, kAuCount> au_drivers(const FaceRig* rig, const OwnShapes* shapes);

// "AUs by its shapes: 1 2 4 …; by the rig: 8 11 …; by neither: none", the line verbs print.
std::string describe_au_drivers(const std::array<AuDriver, kAuCount>& drivers);

// The face showing `frame`, as described above. `out` must come from make_pose(rig); the same
// frame always gives the same pose.
void deform_with_own_shapes(const FaceRig& rig, const OwnShapes& shapes, const AuFrame& frame,
                            Pose& out);

}  // namespace mien
