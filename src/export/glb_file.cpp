#include "export/glb_file.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <ostream>

#include <glm/geometric.hpp>

// tinygltf stays inside this file; its implementation is compiled once, in
// src/face/tinygltf_implementation.cpp. Images are never written.
#include <tiny_gltf.h>

#include "face/painted_brows.h"

namespace mien {
namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kUint32 = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

// The one binary buffer and its views, built as the accessors are added.
class BinaryChunk {
  public:
    explicit BinaryChunk(tinygltf::Model& model) : model_(model) {}

    // A view of `bytes` appended at a 4-byte boundary; `target` 0 for none (animation data and
    // sparse accessors' parts, which glTF wants without one).
    int add_view(const void* data, std::size_t bytes, int target) {
        std::vector<unsigned char>& bin = model_.buffers[0].data;
        bin.resize((bin.size() + 3) / 4 * 4, 0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = bin.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* first = static_cast<const unsigned char*>(data);
        bin.insert(bin.end(), first, first + bytes);
        model_.bufferViews.push_back(view);
        return static_cast<int>(model_.bufferViews.size()) - 1;
    }

    int add_accessor(tinygltf::Accessor accessor) {
        model_.accessors.push_back(std::move(accessor));
        return static_cast<int>(model_.accessors.size()) - 1;
    }

  private:
    tinygltf::Model& model_;
};

void bounds(std::span<const glm::vec3> values, std::vector<double>& min, std::vector<double>& max) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& v : values) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    min = {lo.x, lo.y, lo.z};
    max = {hi.x, hi.y, hi.z};
}

int vec3_accessor(BinaryChunk& chunk, std::span<const glm::vec3> values, bool with_bounds) {
    tinygltf::Accessor a;
    a.bufferView = chunk.add_view(values.data(), values.size_bytes(), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = kFloat;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = values.size();
    if (with_bounds)
        bounds(values, a.minValues, a.maxValues);
    return chunk.add_accessor(std::move(a));
}

// Unit normals: glTF requires them, and a degenerate vertex may have none.
std::vector<glm::vec3> unit_normals(const MeshPart& part) {
    std::vector<glm::vec3> normals = part.normals;
    if (normals.size() != part.positions.size())
        compute_normals(part.positions, part.indices, normals);
    for (glm::vec3& n : normals) {
        const float length = glm::length(n);
        n = length > 1e-12f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return normals;
}

// One morph target attribute of one part: zeros with the target's deltas at its vertices.
int sparse_delta_accessor(BinaryChunk& chunk, std::size_t vertex_count,
                          const std::vector<std::uint32_t>& vertices,
                          const std::vector<glm::vec3>& deltas, bool with_bounds) {
    tinygltf::Accessor a;
    a.bufferView = -1;  // all zeros but for the sparse values
    a.componentType = kFloat;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = vertex_count;
    a.sparse.isSparse = true;
    a.sparse.count = static_cast<int>(vertices.size());
    a.sparse.indices.bufferView =
        chunk.add_view(vertices.data(), vertices.size() * sizeof(std::uint32_t), 0);
    a.sparse.indices.byteOffset = 0;
    a.sparse.indices.componentType = kUint32;
    a.sparse.values.bufferView =
        chunk.add_view(deltas.data(), deltas.size() * sizeof(glm::vec3), 0);
    a.sparse.values.byteOffset = 0;
    if (with_bounds) {
        bounds(deltas, a.minValues, a.maxValues);
        if (vertices.size() < vertex_count) {  // the zeros count too
            for (int c = 0; c < 3; ++c) {
                a.minValues[c] = std::min(a.minValues[c], 0.0);
                a.maxValues[c] = std::max(a.maxValues[c], 0.0);
            }
        }
    }
    return chunk.add_accessor(std::move(a));
}

// A target's attribute on a part it does not move. glTF allows an accessor without data for that
// (zeros), but Assimp (5.2) cannot read one, so the zeros are written once, as long as the largest
// part, and every such accessor reads its first `vertex_count` from there.
int zero_accessor(BinaryChunk& chunk, int zero_view, std::size_t vertex_count, bool with_bounds) {
    tinygltf::Accessor a;
    a.bufferView = zero_view;
    a.componentType = kFloat;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = vertex_count;
    if (with_bounds) {
        a.minValues = {0.0, 0.0, 0.0};
        a.maxValues = {0.0, 0.0, 0.0};
    }
    return chunk.add_accessor(std::move(a));
}

tinygltf::Material material_of(const MeshPart& part, std::vector<glm::vec3>& vertex_colours) {
    tinygltf::Material m;
    m.name = part.name;
    glm::vec3 factor = part.material.base_colour;
    vertex_colours.clear();
    if (!part.colours.empty() && part.colours.size() == part.positions.size()) {
        factor = glm::vec3(0.0f);
        for (const glm::vec3& c : part.colours)
            factor = glm::max(factor, glm::clamp(c, 0.0f, 1.0f));
        for (int c = 0; c < 3; ++c) {
            if (factor[c] <= 0.0f)
                factor[c] = 1.0f;  // a channel that is black everywhere: COLOR_0 says so alone
        }
        vertex_colours.reserve(part.colours.size());
        for (const glm::vec3& c : part.colours)
            vertex_colours.push_back(glm::clamp(c / factor, 0.0f, 1.0f));
    }
    m.pbrMetallicRoughness.baseColorFactor = {factor.r, factor.g, factor.b, 1.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = std::clamp(part.material.roughness, 0.0f, 1.0f);
    // A part that is only ever seen from outside may cull its back faces; an imported part may be
    // open or wound either way.
    m.doubleSided = !part.seen_from_outside;
    return m;
}

tinygltf::Value string_array(const std::vector<std::string>& strings) {
    tinygltf::Value::Array array;
    for (const std::string& s : strings)
        array.emplace_back(s);
    return tinygltf::Value(std::move(array));
}

tinygltf::Value provenance_extras(const GlbProvenance& p) {
    tinygltf::Value::Object mien;
    if (!p.script.empty())
        mien["script"] = tinygltf::Value(p.script);
    mien["entries"] = string_array(p.entries);
    if (!p.audio.empty())
        mien["audio"] = tinygltf::Value(p.audio);
    if (p.frame_rate > 0)
        mien["frameRate"] = tinygltf::Value(p.frame_rate);
    tinygltf::Value::Object extras;
    extras["mien"] = tinygltf::Value(std::move(mien));
    return tinygltf::Value(std::move(extras));
}

}  // namespace

bool write_glb(std::ostream& out, const GlbScene& scene, std::string& error) {
    const std::size_t target_count = scene.targets.size();
    if (scene.weights && scene.weights->target_count != target_count) {
        error = "the animation has weights for " + std::to_string(scene.weights->target_count) +
                " morph targets, the mesh has " + std::to_string(target_count);
        return false;
    }
    if (scene.weights && scene.weights->times.empty()) {
        error = "the animation has no keys";
        return false;
    }
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = scene.provenance.generator;
    model.asset.extras = provenance_extras(scene.provenance);
    model.buffers.emplace_back();
    BinaryChunk chunk(model);

    tinygltf::Mesh mesh;
    mesh.name = scene.model.name.empty() ? "face" : scene.model.name;
    // For every target, its part of each part (null where it does not move the part).
    std::vector<std::vector<const MorphTargetPart*>> moved(
        target_count, std::vector<const MorphTargetPart*>(scene.model.parts.size(), nullptr));
    for (std::size_t t = 0; t < target_count; ++t) {
        for (const MorphTargetPart& p : scene.targets[t].parts) {
            if (p.part < 0 || static_cast<std::size_t>(p.part) >= scene.model.parts.size()) {
                error = "morph target '" + scene.targets[t].name + "' moves part " +
                        std::to_string(p.part) + ", which the face does not have";
                return false;
            }
            moved[t][static_cast<std::size_t>(p.part)] = &p;
        }
    }
    int zero_view = -1;  // made when a target first leaves a part alone
    auto zeros = [&] {
        if (zero_view < 0) {
            std::size_t largest = 0;
            for (const MeshPart& part : scene.model.parts)
                largest = std::max(largest, part.positions.size());
            const std::vector<glm::vec3> none(largest, glm::vec3(0.0f));
            zero_view = chunk.add_view(none.data(), none.size() * sizeof(glm::vec3),
                                       TINYGLTF_TARGET_ARRAY_BUFFER);
            // Several accessors read it, so glTF wants the stride said.
            model.bufferViews[static_cast<std::size_t>(zero_view)].byteStride = sizeof(glm::vec3);
        }
        return zero_view;
    };
    for (std::size_t p = 0; p < scene.model.parts.size(); ++p) {
        const MeshPart& part = scene.model.parts[p];
        const std::size_t n = part.positions.size();
        if (n == 0 || part.indices.size() < 3)
            continue;
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.attributes["POSITION"] = vec3_accessor(chunk, part.positions, true);
        primitive.attributes["NORMAL"] = vec3_accessor(chunk, unit_normals(part), false);
        std::vector<glm::vec3> colours;
        if (part.kind == PartKind::skin && !scene.model.brows.empty()) {
            // mien's renderer paints the brows per pixel; a GLB carries them in the colours.
            MeshPart painted = part;
            painted.colours = colours_with_brows(part, scene.model.brows);
            model.materials.push_back(material_of(painted, colours));
        } else {
            model.materials.push_back(material_of(part, colours));
        }
        primitive.material = static_cast<int>(model.materials.size()) - 1;
        if (!colours.empty())
            primitive.attributes["COLOR_0"] = vec3_accessor(chunk, colours, false);

        tinygltf::Accessor indices;
        const std::size_t index_count = part.indices.size() / 3 * 3;
        indices.bufferView =
            chunk.add_view(part.indices.data(), index_count * sizeof(std::uint32_t),
                           TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        indices.componentType = kUint32;
        indices.type = TINYGLTF_TYPE_SCALAR;
        indices.count = index_count;
        primitive.indices = chunk.add_accessor(std::move(indices));

        std::optional<int> zero_positions, zero_normals;  // shared by the targets that keep it
        for (std::size_t t = 0; t < target_count; ++t) {
            std::map<std::string, int> attributes;
            if (const MorphTargetPart* d = moved[t][p]) {
                for (std::uint32_t v : d->vertices) {
                    if (v >= n) {
                        error = "morph target '" + scene.targets[t].name + "' moves vertex " +
                                std::to_string(v) + " of part '" + part.name + "', which has " +
                                std::to_string(n);
                        return false;
                    }
                }
                attributes["POSITION"] =
                    sparse_delta_accessor(chunk, n, d->vertices, d->position_deltas, true);
                attributes["NORMAL"] =
                    sparse_delta_accessor(chunk, n, d->vertices, d->normal_deltas, false);
            } else {
                if (!zero_positions) {
                    zero_positions = zero_accessor(chunk, zeros(), n, true);
                    zero_normals = zero_accessor(chunk, zeros(), n, false);
                }
                attributes["POSITION"] = *zero_positions;
                attributes["NORMAL"] = *zero_normals;
            }
            primitive.targets.push_back(std::move(attributes));
        }
        mesh.primitives.push_back(std::move(primitive));
    }
    if (mesh.primitives.empty()) {
        error = "the face has no part with vertices and triangles";
        return false;
    }
    if (target_count > 0) {
        mesh.weights.assign(target_count, 0.0);
        std::vector<std::string> names;
        for (const MorphTarget& t : scene.targets)
            names.push_back(t.name);
        tinygltf::Value::Object extras;
        extras["targetNames"] = string_array(names);
        mesh.extras = tinygltf::Value(std::move(extras));
    }
    model.meshes.push_back(std::move(mesh));

    tinygltf::Node node;
    node.name = model.meshes[0].name;
    node.mesh = 0;
    model.nodes.push_back(std::move(node));
    tinygltf::Scene gltf_scene;
    gltf_scene.nodes = {0};
    model.scenes.push_back(std::move(gltf_scene));
    model.defaultScene = 0;

    if (scene.weights && target_count > 0) {
        const WeightTrack& track = *scene.weights;
        std::vector<float> times;
        times.reserve(track.times.size());
        for (Seconds t : track.times)
            times.push_back(static_cast<float>(t.count()));
        tinygltf::Accessor input;
        input.bufferView = chunk.add_view(times.data(), times.size() * sizeof(float), 0);
        input.componentType = kFloat;
        input.type = TINYGLTF_TYPE_SCALAR;
        input.count = times.size();
        input.minValues = {times.front()};
        input.maxValues = {times.back()};
        tinygltf::Accessor output;
        output.bufferView =
            chunk.add_view(track.weights.data(), track.weights.size() * sizeof(float), 0);
        output.componentType = kFloat;
        output.type = TINYGLTF_TYPE_SCALAR;
        output.count = track.weights.size();

        tinygltf::AnimationSampler sampler;
        sampler.input = chunk.add_accessor(std::move(input));
        sampler.output = chunk.add_accessor(std::move(output));
        sampler.interpolation = "LINEAR";
        tinygltf::AnimationChannel channel;
        channel.sampler = 0;
        channel.target_node = 0;
        channel.target_path = "weights";
        tinygltf::Animation animation;
        animation.name = scene.animation_name;
        animation.samplers.push_back(sampler);
        animation.channels.push_back(channel);
        model.animations.push_back(std::move(animation));
    }
    model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);

    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, false, true) || !out) {
        error = "the GLB could not be written";
        return false;
    }
    return true;
}

}  // namespace mien
