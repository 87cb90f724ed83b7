#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace mien {

// What a mesh part is, so the rig knows what to move and the renderer how to shade it.
enum class PartKind {
    skin,      // face, head, neck, ears (one surface, lips and lids included)
    eye_left,  // the subject's left eyeball: sclera, iris and pupil
    eye_right,
    teeth_upper,
    teeth_lower,
    tongue,
    mouth_cavity,  // the dark inside of the mouth
    other,         // anything an imported model brings that mien does not drive
};

// "skin", "eye_left", ..., as docs/face.md and `mien face info` name the kinds.
const char* part_kind_name(PartKind kind);

struct Material {
    glm::vec3 base_colour{0.8f, 0.65f, 0.55f};  // linear RGB 0..1
    float roughness = 0.6f;
    float specular = 0.3f;
};

// One drawable piece of a face. Positions are in the face frame: metres, +Y up, +X towards the
// subject's left, +Z out of the face (the face looks down +Z). Triangles index `positions`.
struct MeshPart {
    std::string name;
    PartKind kind = PartKind::other;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;      // same size as positions
    std::vector<glm::vec3> colours;      // per-vertex linear RGB; empty means material colour
    std::vector<glm::vec2> uvs;          // optional
    std::vector<std::uint32_t> indices;  // three per triangle
    Material material;
    // Only its outside is ever seen (its triangles face outwards), so a renderer may skip back
    // faces. Set by the model's maker; imported parts leave it off unless their winding proves it.
    bool seen_from_outside = false;
};

// One brow: a stroke through three rest-pose points from the inner end to the tail, thick at
// the inner end and thinning towards the tail. Model units.
struct PaintedBrow {
    glm::vec3 inner{0.0f};
    glm::vec3 middle{0.0f};
    glm::vec3 outer{0.0f};
    float inner_half_width = 0.0f;           // half the brow's height at its inner end
    float outer_half_width = 0.0f;           // and at its tail
    glm::vec3 colour{0.12f, 0.075f, 0.05f};  // linear RGB
    float opacity = 0.88f;                   // how much of the skin's colour it covers
};

// A face at rest: its parts. Landmarks and the rig live beside it (face/landmarks.h,
// face/face_rig.h).
struct FaceModel {
    std::string name;
    std::vector<MeshPart> parts;
    // The brows mien paints on the skin part (face/painted_brows.h): on its own head, and on
    // imported heads, whose brows (if any) are in textures mien does not read; without them
    // AU1, AU2 and AU4 hardly show on a browless head. The renderer paints them per pixel from
    // the skin's rest positions, so they move with the skin and keep smooth edges close up
    // (brows in the vertex colours were stair-stepped at 1024 px). Empty: none.
    std::vector<PaintedBrow> brows;

    std::size_t vertex_count() const;
    std::size_t triangle_count() const;
};

// One wrinkle patch as the renderer draws it for one frame (face/wrinkles.h makes them from the
// AUs): relief on the skin at rest, in the model's units and axes. A rest point r has the patch
// coordinates q = (dot(r - centre, across), dot(r - centre, along), dot(r - centre, out)), each
// axis already divided by the patch's half-extent, so the patch is where |q| < 1 and fades
// smoothly to its edge.
struct WrinkleShape {
    glm::vec3 centre{0.0f};
    glm::vec3 across{0.0f};    // unit direction across the creases / half-width
    glm::vec3 along{0.0f};     // unit direction along the creases / half-length
    glm::vec3 out{0.0f};       // the patch's plane normal / its reach
    float creases_across = 0;  // creases per unit of q.x (half-width / spacing)
    float creases_along = 0;   // 0 for lines; pits per unit of q.y for dimples
    float depth = 0;           // model units into the skin at a crease floor (negative: ridge)
    float depth_mm = 0;        // the same on a 63 mm face, for how dark the floor is
};

// The deformed state of a FaceModel: positions and normals of every part, same layout as the
// model's parts, and the wrinkles the AUs make on the skin (only those with depth; empty at
// rest). Produced by the rig from an AuFrame; consumed by the renderer and exporters.
struct Pose {
    std::vector<std::vector<glm::vec3>> positions;
    std::vector<std::vector<glm::vec3>> normals;
    std::vector<WrinkleShape> wrinkles;
};

// The rest pose of a model (every part as modelled).
Pose rest_pose(const FaceModel& model);

// Area-weighted smooth vertex normals of one part's triangles, written into `normals`
// (resized to positions.size()).
void compute_normals(const std::vector<glm::vec3>& positions,
                     const std::vector<std::uint32_t>& indices, std::vector<glm::vec3>& normals);

}  // namespace mien
