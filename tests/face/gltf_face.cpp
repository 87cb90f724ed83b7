#include "face/gltf_face.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/common.hpp>

namespace mien::testing {
namespace {

// Appends `bytes` to buffer 0 at a 4-byte boundary as a new view; its index.
int add_view(tinygltf::Model& m, const void* data, std::size_t bytes) {
    std::vector<unsigned char>& bin = m.buffers[0].data;
    bin.resize((bin.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bin.size();
    view.byteLength = bytes;
    const auto* first = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), first, first + bytes);
    m.bufferViews.push_back(view);
    return static_cast<int>(m.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& m, tinygltf::Accessor a) {
    m.accessors.push_back(std::move(a));
    return static_cast<int>(m.accessors.size()) - 1;
}

int vec3_accessor(tinygltf::Model& m, const std::vector<glm::vec3>& values) {
    tinygltf::Accessor a;
    a.bufferView = add_view(m, values.data(), values.size() * sizeof(glm::vec3));
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = values.size();
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& v : values) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    if (!values.empty()) {
        a.minValues = {lo.x, lo.y, lo.z};
        a.maxValues = {hi.x, hi.y, hi.z};
    }
    return add_accessor(m, std::move(a));
}

std::vector<glm::vec3> read_obj_positions(
    const std::string& path,
    std::vector<std::pair<std::string, std::vector<std::uint32_t>>>& groups) {
    std::ifstream in(path);
    std::vector<glm::vec3> all;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) == 0) {
            std::istringstream s(line.substr(2));
            glm::vec3 p;
            s >> p.x >> p.y >> p.z;
            all.push_back(p * 0.01f);
        } else if (line.rfind("usemtl ", 0) == 0) {
            groups.emplace_back(line.substr(7), std::vector<std::uint32_t>{});
        } else if (line.rfind("f ", 0) == 0 && !groups.empty()) {
            std::istringstream s(line.substr(2));
            std::string word;
            std::vector<std::uint32_t> f;
            while (s >> word)
                f.push_back(static_cast<std::uint32_t>(std::stoul(word.substr(0, word.find('/')))) -
                            1);
            for (std::size_t k = 1; k + 1 < f.size(); ++k) {
                groups.back().second.push_back(f[0]);
                groups.back().second.push_back(f[k]);
                groups.back().second.push_back(f[k + 1]);
            }
        }
    }
    return all;
}

std::map<std::uint32_t, glm::vec3> read_delta(const std::string& path) {
    std::map<std::uint32_t, glm::vec3> out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream s(line);
        std::uint32_t v = 0;
        glm::vec3 d;
        if (s >> v >> d.x >> d.y >> d.z)
            out[v] = d * 0.01f;
    }
    return out;
}

}  // namespace

tinygltf::Model gltf_face(const std::vector<GltfMeshSpec>& meshes, glm::vec3 translation) {
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.asset.generator = "mien tests";
    m.buffers.resize(1);
    tinygltf::Node root;
    root.name = "face";
    root.translation = {translation.x, translation.y, translation.z};
    for (const GltfMeshSpec& spec : meshes) {
        tinygltf::Material material;
        material.name = spec.name;
        m.materials.push_back(material);
        tinygltf::Primitive p;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        p.material = static_cast<int>(m.materials.size()) - 1;
        p.attributes["POSITION"] = vec3_accessor(m, spec.positions);
        tinygltf::Accessor indices;
        indices.bufferView =
            add_view(m, spec.indices.data(), spec.indices.size() * sizeof(std::uint32_t));
        indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        indices.type = TINYGLTF_TYPE_SCALAR;
        indices.count = spec.indices.size();
        p.indices = add_accessor(m, std::move(indices));
        tinygltf::Mesh mesh;
        mesh.name = spec.name;
        std::vector<tinygltf::Value> names;
        for (const GltfTargetSpec& t : spec.targets) {
            names.emplace_back(t.name);
            int accessor = -1;
            if (t.sparse && !t.deltas.empty()) {
                std::vector<std::uint32_t> at;
                std::vector<glm::vec3> values;
                for (const auto& [v, d] : t.deltas) {
                    at.push_back(v);
                    values.push_back(d);
                }
                tinygltf::Accessor a;
                a.bufferView = -1;
                a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
                a.type = TINYGLTF_TYPE_VEC3;
                a.count = spec.positions.size();
                a.sparse.isSparse = true;
                a.sparse.count = static_cast<int>(at.size());
                a.sparse.indices.bufferView = add_view(m, at.data(), at.size() * 4);
                a.sparse.indices.byteOffset = 0;
                a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
                a.sparse.values.bufferView = add_view(m, values.data(), values.size() * 12);
                a.sparse.values.byteOffset = 0;
                // Assimp wants bounds on a sparse accessor without a view.
                glm::vec3 lo(0.0f), hi(0.0f);
                for (const glm::vec3& d : values) {
                    lo = glm::min(lo, d);
                    hi = glm::max(hi, d);
                }
                a.minValues = {lo.x, lo.y, lo.z};
                a.maxValues = {hi.x, hi.y, hi.z};
                accessor = add_accessor(m, std::move(a));
            } else {
                // Dense (Assimp 5.2 reads no accessor without data, so zeros are written out).
                std::vector<glm::vec3> dense(spec.positions.size(), glm::vec3(0.0f));
                for (const auto& [v, d] : t.deltas)
                    if (v < dense.size())
                        dense[v] = d;
                accessor = vec3_accessor(m, dense);
            }
            p.targets.push_back({{"POSITION", accessor}});
        }
        mesh.primitives.push_back(std::move(p));
        if (!names.empty()) {
            tinygltf::Value::Object extras;
            extras["targetNames"] = tinygltf::Value(names);
            mesh.extras = tinygltf::Value(extras);
        }
        m.meshes.push_back(std::move(mesh));
        tinygltf::Node node;
        node.name = spec.name;
        node.mesh = static_cast<int>(m.meshes.size()) - 1;
        m.nodes.push_back(node);
        root.children.push_back(static_cast<int>(m.nodes.size()) - 1);
    }
    m.nodes.push_back(root);
    tinygltf::Scene scene;
    scene.nodes = {static_cast<int>(m.nodes.size()) - 1};
    m.scenes.push_back(scene);
    m.defaultScene = 0;
    return m;
}

std::string glb_bytes(const tinygltf::Model& model) {
    tinygltf::TinyGLTF writer;
    std::ostringstream out;
    writer.WriteGltfSceneToStream(&model, out, false, true);
    return std::move(out).str();
}

bool write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(out);
}

std::optional<std::vector<GltfMeshSpec>> ict_gltf_meshes(const std::string& shared_dir) {
    const std::string folder = shared_dir + "/faces/ict-facekit";
    if (!std::filesystem::exists(folder + "/generic_neutral_mesh.obj"))
        return std::nullopt;
    std::vector<std::pair<std::string, std::vector<std::uint32_t>>> groups;
    const std::vector<glm::vec3> all =
        read_obj_positions(folder + "/generic_neutral_mesh.obj", groups);
    std::vector<std::filesystem::path> shape_files;
    for (const auto& entry : std::filesystem::directory_iterator(folder + "/shapes"))
        if (entry.path().extension() == ".delta")
            shape_files.push_back(entry.path());
    std::sort(shape_files.begin(), shape_files.end());
    std::vector<std::pair<std::string, std::map<std::uint32_t, glm::vec3>>> shapes;
    for (const auto& path : shape_files)
        shapes.emplace_back(path.stem().string(), read_delta(path.string()));
    const std::vector<std::string> kept = {"M_Face",        "M_BackHead",   "M_GumsTongue",
                                           "M_Teeth",       "M_ScleraLeft", "M_IrisLeft",
                                           "M_ScleraRight", "M_IrisRight"};
    std::vector<GltfMeshSpec> meshes;
    for (const auto& [material, indices] : groups) {
        if (std::find(kept.begin(), kept.end(), material) == kept.end())
            continue;
        GltfMeshSpec mesh;
        mesh.name = material;
        std::map<std::uint32_t, std::uint32_t> local;  // OBJ index → this mesh's
        for (std::uint32_t v : indices) {
            auto [it, inserted] = local.emplace(v, static_cast<std::uint32_t>(local.size()));
            if (inserted)
                mesh.positions.push_back(all[v]);
            mesh.indices.push_back(it->second);
        }
        for (const auto& [name, deltas] : shapes) {
            GltfTargetSpec target;
            target.name = name;
            for (const auto& [v, d] : deltas) {
                const auto it = local.find(v);
                if (it != local.end())
                    target.deltas.emplace_back(it->second, d);
            }
            std::sort(target.deltas.begin(), target.deltas.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
            target.sparse = !target.deltas.empty();
            mesh.targets.push_back(std::move(target));
        }
        meshes.push_back(std::move(mesh));
    }
    return meshes;
}

bool write_ict_glb(const std::string& shared_dir, const std::string& path) {
    const std::optional<std::vector<GltfMeshSpec>> meshes = ict_gltf_meshes(shared_dir);
    return meshes && write_bytes(path, glb_bytes(gltf_face(*meshes)));
}

glm::vec3 ict_shape_delta(const std::string& shared_dir, const std::string& shape,
                          std::uint32_t vertex) {
    const auto deltas = read_delta(shared_dir + "/faces/ict-facekit/shapes/" + shape + ".delta");
    const auto it = deltas.find(vertex);
    return it == deltas.end() ? glm::vec3(0.0f) : it->second;
}

}  // namespace mien::testing
