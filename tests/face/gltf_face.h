#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include <tiny_gltf.h>

// glTF faces with morph targets composed at test time, written with tinygltf (not with mien's own
// GLB writer, so that a mistake in it cannot hide one in the reader): ICT FaceKit's neutral and
// its ARKit-named shapes from ../shared/faces, and small hand-made ones to damage. Test material
// only; nothing of ICT's is committed.
namespace mien::testing {

struct GltfTargetSpec {
    std::string name;
    std::vector<std::pair<std::uint32_t, glm::vec3>> deltas;  // vertex, displacement (metres)
    bool sparse = true;  // a sparse accessor; else dense, every vertex written
};

struct GltfMeshSpec {
    std::string name;                  // the mesh's and its material's
    std::vector<glm::vec3> positions;  // metres
    std::vector<std::uint32_t> indices;
    std::vector<GltfTargetSpec> targets;  // every mesh of one file has the same names, in order
};

// A scene of one root node (translated by `translation`) with a child node per mesh; the targets'
// names in each mesh's extras.targetNames.
tinygltf::Model gltf_face(const std::vector<GltfMeshSpec>& meshes,
                          glm::vec3 translation = glm::vec3(0.0f));

// The model as GLB bytes.
std::string glb_bytes(const tinygltf::Model& model);
// Writes `bytes` to `path`; false when it cannot.
bool write_bytes(const std::string& path, const std::string& bytes);

// ICT FaceKit's neutral split by its materials (M_Face, M_BackHead, M_GumsTongue, M_Teeth, the
// scleras and irises; its eye helpers left out), with its shapes (shapes/*.delta, all of them,
// sparse) as targets, in metres; nullopt when ../shared is absent.
std::optional<std::vector<GltfMeshSpec>> ict_gltf_meshes(const std::string& shared_dir);

// ICT FaceKit's GLB (ict_gltf_meshes as one file) written to `path`; false when ../shared is
// absent or the file cannot be written.
bool write_ict_glb(const std::string& shared_dir, const std::string& path);

// The ICT displacement of one shape at one neutral vertex (the OBJ's index), metres; for tests to
// compare with.
glm::vec3 ict_shape_delta(const std::string& shared_dir, const std::string& shape,
                          std::uint32_t vertex);

}  // namespace mien::testing
