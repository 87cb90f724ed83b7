#pragma once

#include <string>

#include "face/sculpted_shapes.h"

// A glTF 2.0 face's own morph targets (.gltf or .glb), read with tinygltf, as SculptedShapes: the
// neutral is every triangle primitive's POSITION of every mesh the default scene places (each
// node's transform applied, in the order the scene's nodes are walked, depth first), so that the
// vertices Assimp imported for --face can be found in it by position (face/own_shapes.h); each
// target is one shape, named by the mesh's `extras.targetNames` (the convention three.js, Blender
// and Babylon write and read) or else by its POSITION accessor's name, its displacement carried by
// the same transforms. Targets of one name in several meshes (a head and its teeth, both with
// jawOpen) are one shape.
//
// Every size, index, offset and stride in the file is untrusted: the GLB's chunks, each accessor's
// buffer view and buffer, its count against the bytes that hold it, its stride, a sparse
// accessor's indices and values, and the nodes' tree (no cycles) are checked before a byte is read,
// and each problem is an error naming the mesh, the target and the accessor. A file without morph
// targets is one error that says so.
namespace mien {

// `metres_per_unit`: glTF is in metres, so 1 unless the caller scaled the model on import.
SculptedShapesLoad load_gltf_shapes(const std::string& path, float metres_per_unit = 1.0f);

// Whether `path` names a glTF file (.gltf or .glb, any case).
bool is_gltf_path(const std::string& path);

}  // namespace mien
