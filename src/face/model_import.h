#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "face/face_model.h"
#include "source/diagnostic.h"

// Loading faces made elsewhere (--face FILE): any format Assimp reads (.ase, the seed's format,
// .obj, .gltf/.glb, .fbx, .dae, .ply and more) becomes a FaceModel in mien's face frame. Assimp
// stays inside model_import.cpp; nothing else in mien sees it.
namespace mien {

struct ImportOptions {
    // Length of one file unit in metres. Unset: taken from the format when it declares one, else
    // guessed (see UnitSource and docs/rendering.md).
    std::optional<float> metres_per_unit;
    // Untextured parts that mien recognises (skin, eyes, teeth, tongue, mouth) and whose file
    // colour is a neutral grey (a modelling default, not a choice) get mien's face colours.
    bool face_palette = true;
};

// How the importer decided the size of one file unit.
enum class UnitSource {
    caller,        // ImportOptions::metres_per_unit
    format,        // the format defines it (glTF: metres) or the file declares it (FBX, COLLADA)
    eye_distance,  // the power of ten that makes the distance between the eyes about 63 mm
    head_height,   // no eyes: the power of ten that makes the model about 25 cm tall
};

const char* unit_source_name(UnitSource source);

// What the importer did, for `mien pose --face` to tell and for tests to check.
struct ImportReport {
    std::string format;  // Assimp's name of the reader ("Wavefront Object Importer")
    float metres_per_unit = 1.0f;
    UnitSource unit_source = UnitSource::format;
    std::vector<std::string> skipped_parts;  // helper and overlay meshes left out (see below)
};

struct ModelImport {
    std::optional<FaceModel> model;       // set when the file loaded without errors
    std::vector<Diagnostic> diagnostics;  // errors (then no model) and warnings
    ImportReport report;
    bool ok() const { return model.has_value(); }
};

// Reads `path` into a FaceModel: one MeshPart per mesh instance of the scene (node transforms
// applied, triangles only; points and lines dropped), positions in metres, +Y up, smooth normals
// recomputed from the triangles exactly as the rig does after a deformation. Vertices are joined
// by position (normals and texture coordinates are not kept: mien does not texture), so a part
// has the vertex count the modeller made, though not necessarily in the file's order.
// Never throws; every problem is a Diagnostic that names the file.
ModelImport import_face_model(const std::string& path, const ImportOptions& options = {});

// What import does with the parts it reads (kinds from names, helpers left out, eyes, teeth,
// palette): face/import_tidy.h.

// JSON nested deeper than this is refused before a reader sees it: Assimp's JSON parser
// (RapidJSON) and tinygltf's (nlohmann) recurse once per level, and a glTF of a million '['
// overflows the stack. Real glTF files nest a dozen levels.
inline constexpr int kMaxJsonDepth = 256;

// The offset of the first bracket nested deeper than kMaxJsonDepth in `json`, if any.
std::optional<std::size_t> too_deep_json(std::string_view json);

// File extensions Assimp can read, lower case with the dot (".obj").
std::vector<std::string> importable_extensions();

}  // namespace mien
