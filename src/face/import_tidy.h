#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <limits>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "face/face_model.h"

// The passes that tidy the parts an import brings in, whatever read them (model_import.cpp is
// the Assimp adapter that makes the RawParts): helpers and overlays left out, each part's kind
// from its names, the skin chosen, corneas opened, mien's palette and materials for untextured
// parts, eyes painted, a teeth mesh of both rows split, parts that belong together merged. None
// sees Assimp; all work in the file's units until finish_parts scales them to metres.
namespace mien {

// The kind of part a mesh is, from its mesh/material/node names ("M_ScleraLeft", "helper-tongue",
// "teeth_lower"), or nullopt when the names say nothing. Eyes come back as eye_left and the
// importer decides the side from the position (the subject's left is +X), because files name
// sides from the viewer's as often as from the subject's.
std::optional<PartKind> guess_part_kind(std::string_view names);

// True for helper and overlay meshes that only make sense with a special shader or are not part
// of a face at all (MakeHuman's proxy helpers and joint cubes; ICT's eye occlusion, eye blend and
// lacrimal fluid; corneas; eyelash strips, which need alpha textures): drawn opaque they would
// hide the eyes, draw black rings round them or clothe the head.
bool is_helper_part(std::string_view names);

namespace import_tidy {

// One mesh instance as the adapter read it: positions in the file's units along mien's axes.
struct RawPart {
    MeshPart part;
    std::string names;            // mesh, material and node names, for guessing the kind
    glm::vec3 file_colour{0.6f};  // linear
    bool has_texture = false;
    bool kind_from_names = false;
};

// Lower case (ASCII), and whether `needle` occurs in `haystack`: for matching names.
std::string lower(std::string_view text);
bool contains(std::string_view haystack, std::string_view needle);

// A display (sRGB) colour as linear RGB, clamped to 0..1.
float srgb_to_linear(float c);
glm::vec3 srgb_to_linear(glm::vec3 c);

struct Box {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{std::numeric_limits<float>::lowest()};
    void add(glm::vec3 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    bool empty() const { return min.x > max.x; }
    glm::vec3 centre() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return max - min; }
};

// The parts that are not helpers or overlays (the names of those left out added to
// `skipped_parts`, once each), each with its kind from its names (PartKind::other when they say
// nothing) and an eye's side from its position.
std::vector<RawPart> kinds_from_names(std::vector<RawPart>& raw,
                                      std::vector<std::string>& skipped_parts);

// Eyes modelled as a sclera ball around a separate iris ball (ICT's) have the sclera's front cap,
// the cornea, bulging in front of the iris; it needs a transparent shader, so mien opens it: the
// sclera triangles that stand out of the ball go (their vertices stay, so vertex counts are the
// modeller's).
void open_corneas(std::vector<RawPart>& parts);

// A face is mostly skin: with no part named as skin, the biggest unnamed part is.
void choose_skin(std::vector<RawPart>& kept);

// The parts scaled to metres, with their materials (mien's palette for recognised untextured or
// neutral grey parts when `face_palette`), eyes painted, a teeth mesh of both rows split, parts
// that share a name, kind and colour merged, and smooth normals.
std::vector<MeshPart> finish_parts(std::vector<RawPart>& kept, float metres_per_unit,
                                   bool face_palette);

}  // namespace import_tidy
}  // namespace mien
