#include "face/gltf_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

// tinygltf stays inside this file (and src/export's writer); its implementation is compiled once,
// in tinygltf_implementation.cpp.
#include <tiny_gltf.h>

#include "face/model_import.h"
#include "source/input_file.h"
#include "source/limits.h"
#include "source/path_policy.h"

namespace mien {
namespace {

// All the primitives' vertices together, and all the targets' displaced vertices: a face of a
// million vertices with 52 dense targets is 52 million; beyond that a file is refused rather
// than allowed to take gigabytes (one buffer view may be named by any number of accessors, so
// the file's size alone does not bound them).
constexpr std::size_t kMaxNeutralVertices = std::size_t{8} << 20;
constexpr std::size_t kMaxDisplacedVertices = std::size_t{64} << 20;
constexpr int kMaxNodeDepth = 256;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::uint32_t read_u32(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    return v;  // GLB is little-endian, as every machine mien builds for
}

class Reader {
  public:
    Reader(std::string path, float metres_per_unit)
        : path_(std::move(path)), metres_per_unit_(metres_per_unit) {}

    SculptedShapesLoad run() {
        std::string problem;
        const std::optional<std::string> bytes =
            read_input_file(path_, input_limits::kModel, problem);
        if (!bytes) {
            error("cannot read the face model: " + problem);
            return std::move(load_);
        }
        const bool binary = lower(std::filesystem::path(path_).extension().string()) == ".glb" ||
                            bytes->compare(0, 4, "glTF") == 0;
        source_ = make_source(path_, binary ? std::string() : *bytes);
        tinygltf::Model model;
        if (!parse(*bytes, binary, model))
            return std::move(load_);
        SculptedShapes shapes;
        shapes.neutral_path = path_;
        shapes.directory = path_;
        if (!collect(model, shapes))
            return std::move(load_);
        if (shapes.shapes.empty()) {
            error("the face model has no morph targets",
                  "mien drives such a face by the AU rig carried to it; a face with its own "
                  "shapes has them as morph targets of its meshes (named in the mesh's "
                  "extras.targetNames)");
            return std::move(load_);
        }
        load_.shapes = std::move(shapes);
        return std::move(load_);
    }

  private:
    void error(std::string message, std::string hint = {}) {
        load_.diagnostics.push_back(make_error(source_ ? source_ : make_source(path_, ""), {},
                                               std::move(message), std::move(hint)));
    }
    void warning(std::string message, std::string hint = {}) {
        load_.diagnostics.push_back(make_warning(source_, {}, std::move(message), std::move(hint)));
    }

    // The GLB's header and chunks are checked here, before tinygltf sees them.
    bool check_glb(const std::string& bytes) {
        if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) {
            error("not a binary glTF: it does not start with the 12-byte header 'glTF'",
                  "the file may be cut short, or be another kind of file named .glb");
            return false;
        }
        if (read_u32(bytes, 4) != 2) {
            error("a binary glTF of version " + std::to_string(read_u32(bytes, 4)) +
                  "; mien reads glTF 2.0");
            return false;
        }
        const std::uint64_t declared = read_u32(bytes, 8);
        if (declared > bytes.size()) {
            error("the binary glTF is cut short: its header says " + std::to_string(declared) +
                      " bytes, the file has " + std::to_string(bytes.size()),
                  "the file was not copied whole");
            return false;
        }
        const std::uint64_t json_length = read_u32(bytes, 12);
        if (read_u32(bytes, 16) != 0x4E4F534Au || 20 + json_length > declared) {
            error("the binary glTF's first chunk is not its JSON, or reaches past the file's " +
                  std::to_string(declared) + " bytes");
            return false;
        }
        const std::uint64_t bin_at = 20 + json_length;
        if (bin_at + 8 <= declared) {
            const std::uint64_t bin_length = read_u32(bytes, bin_at);
            if (bin_at + 8 + bin_length > declared) {
                error("the binary glTF's binary chunk (" + std::to_string(bin_length) +
                          " bytes at byte " + std::to_string(bin_at + 8) +
                          ") reaches past the file's " + std::to_string(declared) + " bytes",
                      "the file is cut short or damaged");
                return false;
            }
        } else if (bin_at != declared) {
            error("the binary glTF ends in the middle of a chunk header (byte " +
                  std::to_string(bin_at) + " of " + std::to_string(declared) + ")");
            return false;
        }
        if (too_deep_json(std::string_view(bytes).substr(20, json_length))) {
            error("the face model's JSON nests deeper than " + std::to_string(kMaxJsonDepth) +
                  " levels");
            return false;
        }
        return true;
    }

    bool parse(const std::string& bytes, bool binary, tinygltf::Model& model) {
        if (binary && !check_glb(bytes))
            return false;
        if (!binary && too_deep_json(bytes)) {
            error("the face model's JSON nests deeper than " + std::to_string(kMaxJsonDepth) +
                  " levels");
            return false;
        }
        tinygltf::TinyGLTF loader;
        // Images are never decoded (mien does not texture), and files the model names are read
        // as every input is: regular files, within the model's limit, in the model's own folder.
        loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int,
                                 const unsigned char*, int, void*) { return true; },
                              nullptr);
        tinygltf::FsCallbacks files{};
        files.FileExists = [](const std::string& name, void*) {
            return path_status(name).kind == PathKind::file;
        };
        files.ExpandFilePath = [](const std::string& name, void*) { return name; };
        files.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err,
                                 const std::string& name, void* folder) {
            const std::filesystem::path wanted(name);
            const std::filesystem::path& own = *static_cast<const std::filesystem::path*>(folder);
            if (wanted.parent_path().lexically_normal() != own.lexically_normal()) {
                *err = "'" + name + "' is outside the model's folder";
                return false;
            }
            std::string problem;
            const std::optional<std::string> data =
                read_input_file(name, input_limits::kModel, problem);
            if (!data) {
                *err = "cannot read '" + name + "': " + problem;
                return false;
            }
            out->assign(data->begin(), data->end());
            return true;
        };
        files.WriteWholeFile = [](std::string* err, const std::string&,
                                  const std::vector<unsigned char>&, void*) {
            *err = "mien writes nothing while reading a model";
            return false;
        };
        std::filesystem::path folder = std::filesystem::path(path_).parent_path();
        if (folder.empty())
            folder = ".";
        files.user_data = &folder;
        loader.SetFsCallbacks(files);
        std::string err, warn;
        const std::string base = folder.string();
        const bool ok =
            binary ? loader.LoadBinaryFromMemory(
                         &model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                         static_cast<unsigned>(bytes.size()), base)
                   : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                                static_cast<unsigned>(bytes.size()), base);
        if (!ok) {
            while (!err.empty() && (err.back() == '\n' || err.back() == ' '))
                err.pop_back();
            error("cannot read the glTF: " + (err.empty() ? std::string("tinygltf failed") : err));
            return false;
        }
        return true;
    }

    // An accessor of float VEC3 values, every byte it would read checked to lie in its buffer;
    // `what` names it in messages ("mesh 'Head' primitive 0 POSITION").
    bool read_vec3s(const tinygltf::Model& m, int index, const std::string& what,
                    std::vector<glm::vec3>& out) {
        if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size()) {
            error(what + " names accessor " + std::to_string(index) + ", and the file has " +
                  std::to_string(m.accessors.size()));
            return false;
        }
        const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
        const std::string name = what + " (accessor " + std::to_string(index) + ")";
        if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
            error(name + " is not of 3-vectors of 32-bit floats",
                  "mien reads positions and their targets as glTF stores them by default; a "
                  "quantised file (KHR_mesh_quantization) needs converting first");
            return false;
        }
        if (a.count > kMaxNeutralVertices) {
            error(name + " has " + std::to_string(a.count) + " values, more than the " +
                  std::to_string(kMaxNeutralVertices) + " mien reads");
            return false;
        }
        out.assign(a.count, glm::vec3(0.0f));
        if (a.bufferView >= 0) {
            const std::uint8_t* data = nullptr;
            std::size_t stride = 0;
            if (!view_bytes(m, a.bufferView, a.byteOffset, a.count, 12, name, data, stride))
                return false;
            for (std::size_t i = 0; i < a.count; ++i)
                std::memcpy(&out[i], data + i * stride, 12);
        }  // else zeros (glTF: an accessor without a buffer view), but for its sparse values
        if (a.sparse.isSparse && !read_sparse(m, a, name, out))
            return false;
        for (const glm::vec3& v : out) {
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
                error(name + " holds values that are not finite numbers (infinite or NaN)");
                return false;
            }
        }
        return true;
    }

    // The first byte of `count` elements of `element` bytes at `offset` in buffer view `view`,
    // and their stride, when all of them lie inside the view and the view inside its buffer.
    bool view_bytes(const tinygltf::Model& m, int view, std::uint64_t offset, std::uint64_t count,
                    std::uint64_t element, const std::string& name, const std::uint8_t*& data,
                    std::size_t& stride) {
        if (view < 0 || static_cast<std::size_t>(view) >= m.bufferViews.size()) {
            error(name + " names buffer view " + std::to_string(view) + ", and the file has " +
                  std::to_string(m.bufferViews.size()));
            return false;
        }
        const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(view)];
        if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= m.buffers.size()) {
            error("buffer view " + std::to_string(view) + " (of " + name + ") names buffer " +
                  std::to_string(v.buffer) + ", and the file has " +
                  std::to_string(m.buffers.size()));
            return false;
        }
        const std::vector<unsigned char>& buffer =
            m.buffers[static_cast<std::size_t>(v.buffer)].data;
        const std::uint64_t view_offset = v.byteOffset, view_length = v.byteLength;
        if (view_offset > buffer.size() || view_length > buffer.size() - view_offset) {
            error("buffer view " + std::to_string(view) + " (of " + name + ", bytes " +
                  std::to_string(view_offset) + " to " + std::to_string(view_offset + view_length) +
                  ") reaches past its buffer's " + std::to_string(buffer.size()) + " bytes");
            return false;
        }
        stride = v.byteStride == 0 ? element : v.byteStride;
        if (stride < element || stride > 252 || stride % 4 != 0) {
            error(name + ": buffer view " + std::to_string(view) + " has a stride of " +
                  std::to_string(v.byteStride) + " bytes, for elements of " +
                  std::to_string(element) + " (glTF: a multiple of 4 from 4 to 252)");
            return false;
        }
        if (count > 0 &&
            (offset > view_length || (count - 1) * stride + element > view_length - offset)) {
            error(name + ": " + std::to_string(count) + " elements of " + std::to_string(element) +
                      " bytes every " + std::to_string(stride) + " from byte " +
                      std::to_string(offset) + " reach past buffer view " + std::to_string(view) +
                      "'s " + std::to_string(view_length) + " bytes",
                  "the accessor's count or offset is wrong, or the file is cut short");
            return false;
        }
        data = buffer.data() + view_offset + offset;
        return true;
    }

    bool read_sparse(const tinygltf::Model& m, const tinygltf::Accessor& a, const std::string& name,
                     std::vector<glm::vec3>& out) {
        const auto& s = a.sparse;
        if (s.count < 0 || static_cast<std::size_t>(s.count) > a.count ||
            s.indices.byteOffset < 0 || s.values.byteOffset < 0) {
            error(name + ": its sparse part has " + std::to_string(s.count) +
                  " values (or a negative offset) for " + std::to_string(a.count) + " elements");
            return false;
        }
        std::size_t index_size = 0;
        switch (s.indices.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                index_size = 1;
                break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
                index_size = 2;
                break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
                index_size = 4;
                break;
            default:
                error(name + ": its sparse indices are not unsigned integers");
                return false;
        }
        const std::uint8_t* indices = nullptr;
        const std::uint8_t* values = nullptr;
        std::size_t index_stride = 0, value_stride = 0;
        // Sparse indices and values are tightly packed (glTF: their views have no stride).
        const auto count = static_cast<std::uint64_t>(s.count);
        if (!view_bytes(m, s.indices.bufferView, static_cast<std::uint64_t>(s.indices.byteOffset),
                        count, index_size, name + "'s sparse indices", indices, index_stride) ||
            !view_bytes(m, s.values.bufferView, static_cast<std::uint64_t>(s.values.byteOffset),
                        count, 12, name + "'s sparse values", values, value_stride))
            return false;
        for (std::size_t k = 0; k < count; ++k) {
            std::uint32_t i = 0;
            if (index_size == 1) {
                i = indices[k];
            } else if (index_size == 2) {
                std::uint16_t v = 0;
                std::memcpy(&v, indices + k * 2, 2);
                i = v;
            } else {
                std::memcpy(&i, indices + k * 4, 4);
            }
            if (i >= out.size()) {
                error(name + ": sparse index " + std::to_string(i) + " is beyond its " +
                      std::to_string(out.size()) + " elements");
                return false;
            }
            std::memcpy(&out[i], values + k * 12, 12);
        }
        return true;
    }

    static glm::dmat4 local_matrix(const tinygltf::Node& n) {
        if (n.matrix.size() == 16) {
            glm::dmat4 m(1.0);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    m[c][r] = n.matrix[static_cast<std::size_t>(c * 4 + r)];
            return m;
        }
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        if (n.translation.size() == 3)
            t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
        if (n.rotation.size() == 4)
            r = glm::mat4_cast(
                glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
        if (n.scale.size() == 3) {
            s[0][0] = n.scale[0];
            s[1][1] = n.scale[1];
            s[2][2] = n.scale[2];
        }
        return t * r * s;
    }

    // The nodes that place meshes, with their world transforms, depth first from the scene's roots.
    bool walk(const tinygltf::Model& m, int node, const glm::dmat4& parent, int depth,
              std::vector<bool>& on_path, std::vector<std::pair<int, glm::dmat4>>& placed) {
        if (node < 0 || static_cast<std::size_t>(node) >= m.nodes.size()) {
            error("the scene names node " + std::to_string(node) + ", and the file has " +
                  std::to_string(m.nodes.size()));
            return false;
        }
        if (on_path[static_cast<std::size_t>(node)] || depth > kMaxNodeDepth) {
            error("node " + std::to_string(node) +
                  " is its own ancestor (or the node tree is deeper than " +
                  std::to_string(kMaxNodeDepth) + ")");
            return false;
        }
        const tinygltf::Node& n = m.nodes[static_cast<std::size_t>(node)];
        const glm::dmat4 world = parent * local_matrix(n);
        if (n.mesh >= 0) {
            if (static_cast<std::size_t>(n.mesh) >= m.meshes.size()) {
                error("node " + std::to_string(node) + " names mesh " + std::to_string(n.mesh) +
                      ", and the file has " + std::to_string(m.meshes.size()));
                return false;
            }
            placed.emplace_back(n.mesh, world);
        }
        on_path[static_cast<std::size_t>(node)] = true;
        for (int child : n.children)
            if (!walk(m, child, world, depth + 1, on_path, placed))
                return false;
        on_path[static_cast<std::size_t>(node)] = false;
        return true;
    }

    // The names of a mesh's targets: extras.targetNames, else each target's POSITION accessor's
    // name (of the first primitive), else "target N".
    static std::vector<std::string> target_names(const tinygltf::Model& m,
                                                 const tinygltf::Mesh& mesh, std::size_t count) {
        std::vector<std::string> names(count);
        const tinygltf::Value& list = mesh.extras.IsObject() && mesh.extras.Has("targetNames")
                                          ? mesh.extras.Get("targetNames")
                                          : tinygltf::Value();
        for (std::size_t t = 0; t < count; ++t) {
            if (list.IsArray() && t < list.ArrayLen() && list.Get(static_cast<int>(t)).IsString())
                names[t] = list.Get(static_cast<int>(t)).Get<std::string>();
            if (names[t].empty() && !mesh.primitives.empty() &&
                t < mesh.primitives[0].targets.size()) {
                const auto& target = mesh.primitives[0].targets[t];
                const auto at = target.find("POSITION");
                if (at != target.end() && at->second >= 0 &&
                    static_cast<std::size_t>(at->second) < m.accessors.size())
                    names[t] = m.accessors[static_cast<std::size_t>(at->second)].name;
            }
            if (names[t].empty())
                names[t] = "target " + std::to_string(t);
        }
        return names;
    }

    bool collect(const tinygltf::Model& m, SculptedShapes& shapes) {
        std::vector<int> roots;
        if (!m.scenes.empty()) {
            const std::size_t scene =
                m.defaultScene >= 0 && static_cast<std::size_t>(m.defaultScene) < m.scenes.size()
                    ? static_cast<std::size_t>(m.defaultScene)
                    : 0;
            roots = m.scenes[scene].nodes;
        } else {
            // No scene: every node that is nobody's child is a root.
            std::vector<bool> child(m.nodes.size());
            for (const tinygltf::Node& n : m.nodes)
                for (int c : n.children)
                    if (c >= 0 && static_cast<std::size_t>(c) < child.size())
                        child[static_cast<std::size_t>(c)] = true;
            for (std::size_t i = 0; i < m.nodes.size(); ++i)
                if (!child[i])
                    roots.push_back(static_cast<int>(i));
        }
        std::vector<bool> on_path(m.nodes.size());
        std::vector<std::pair<int, glm::dmat4>> placed;
        for (int root : roots)
            if (!walk(m, root, glm::dmat4(1.0), 0, on_path, placed))
                return false;
        std::size_t displaced = 0;
        bool ok = true;
        for (const auto& [mesh_index, world] : placed) {
            const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(mesh_index)];
            const std::string mesh_name =
                "mesh '" + (mesh.name.empty() ? std::to_string(mesh_index) : mesh.name) + "'";
            std::size_t target_count = 0;
            for (const tinygltf::Primitive& p : mesh.primitives)
                target_count = std::max(target_count, p.targets.size());
            const std::vector<std::string> names = target_names(m, mesh, target_count);
            // Two targets of one mesh with one name: the first is the shape (adding both would
            // move the face twice as far).
            std::vector<bool> repeated(target_count);
            std::set<std::string> seen;
            for (std::size_t t = 0; t < target_count; ++t) {
                repeated[t] = !seen.insert(names[t]).second;
                if (repeated[t])
                    warning(mesh_name + " has two targets named '" + names[t] +
                            "'; the first is used");
            }
            const glm::mat3 linear(glm::mat3(world) * metres_per_unit_);
            for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
                const tinygltf::Primitive& p = mesh.primitives[pi];
                // Points and lines are not part of a surface; Assimp leaves them out too.
                if (p.mode == TINYGLTF_MODE_POINTS || p.mode == TINYGLTF_MODE_LINE ||
                    p.mode == TINYGLTF_MODE_LINE_LOOP || p.mode == TINYGLTF_MODE_LINE_STRIP)
                    continue;
                const std::string primitive = mesh_name + " primitive " + std::to_string(pi);
                const auto position = p.attributes.find("POSITION");
                if (position == p.attributes.end()) {
                    error(primitive + " has no POSITION");
                    ok = false;
                    continue;
                }
                std::vector<glm::vec3> rest;
                if (!read_vec3s(m, position->second, primitive + " POSITION", rest)) {
                    ok = false;
                    continue;
                }
                if (shapes.neutral.size() + rest.size() > kMaxNeutralVertices) {
                    error("the meshes have more than " + std::to_string(kMaxNeutralVertices) +
                          " vertices in all, more than mien reads");
                    return false;
                }
                const auto first = static_cast<std::uint32_t>(shapes.neutral.size());
                for (const glm::vec3& v : rest)
                    shapes.neutral.push_back(glm::vec3(world * glm::dvec4(v, 1.0)) *
                                             metres_per_unit_);
                if (!p.targets.empty() && p.targets.size() != target_count) {
                    error(primitive + " has " + std::to_string(p.targets.size()) +
                              " morph targets, its mesh's other primitives " +
                              std::to_string(target_count),
                          "glTF gives every primitive of a mesh the same targets");
                    ok = false;
                    continue;
                }
                for (std::size_t t = 0; t < p.targets.size(); ++t) {
                    const std::string target =
                        primitive + " target " + std::to_string(t) + " ('" + names[t] + "')";
                    const auto at = p.targets[t].find("POSITION");
                    if (at == p.targets[t].end() || repeated[t])
                        continue;  // it moves normals only, or is a repeated name
                    std::vector<glm::vec3> deltas;
                    if (!read_vec3s(m, at->second, target + " POSITION", deltas)) {
                        ok = false;
                        continue;
                    }
                    if (deltas.size() != rest.size()) {
                        error(target + " has " + std::to_string(deltas.size()) +
                                  " vertices, its primitive " + std::to_string(rest.size()),
                              "a morph target displaces every vertex of its primitive; this "
                              "one was made for another mesh");
                        ok = false;
                        continue;
                    }
                    std::vector<SculptedShapes::Delta>& out = shapes.shapes[names[t]];
                    for (std::size_t v = 0; v < deltas.size(); ++v) {
                        if (deltas[v] == glm::vec3(0.0f))
                            continue;
                        if (++displaced > kMaxDisplacedVertices) {
                            error("the morph targets displace more than " +
                                  std::to_string(kMaxDisplacedVertices) +
                                  " vertices in all, more than mien reads");
                            return false;
                        }
                        out.push_back({first + static_cast<std::uint32_t>(v), linear * deltas[v]});
                    }
                }
            }
        }
        if (ok && shapes.neutral.empty()) {
            error("the glTF's scene places no mesh with triangles");
            return false;
        }
        return ok;
    }

    std::string path_;
    float metres_per_unit_;
    SourceFilePtr source_;
    SculptedShapesLoad load_;
};

}  // namespace

bool is_gltf_path(const std::string& path) {
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    return ext == ".gltf" || ext == ".glb";
}

SculptedShapesLoad load_gltf_shapes(const std::string& path, float metres_per_unit) {
    return Reader(path, metres_per_unit).run();
}

}  // namespace mien
