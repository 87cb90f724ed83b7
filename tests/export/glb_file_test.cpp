#include "export/glb_file.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include <glm/geometric.hpp>

#include <tiny_gltf.h>

#include "export/au_morph_targets.h"
#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/model_import.h"

namespace mien {
namespace {

// Two parts: a quad with vertex colours and a triangle with a plain material; a part without
// triangles, which is left out.
FaceModel small_face() {
    FaceModel model;
    model.name = "small";
    MeshPart quad;
    quad.name = "skin";
    quad.kind = PartKind::skin;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.normals.assign(4, {0, 0, 2});  // not unit: the writer normalises
    quad.colours = {{0.8f, 0.4f, 0.2f}, {0.4f, 0.2f, 0.1f}, {0.8f, 0.4f, 0.2f}, {0.8f, 0.4f, 0.2f}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    quad.seen_from_outside = true;
    MeshPart empty;
    empty.name = "nothing";
    MeshPart tri;
    tri.name = "tooth";
    tri.positions = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
    tri.normals.assign(3, {0, 0, 1});
    tri.indices = {0, 1, 2};
    tri.material.base_colour = {0.9f, 0.85f, 0.7f};
    tri.material.roughness = 0.3f;
    model.parts = {quad, empty, tri};
    return model;
}

std::vector<MorphTarget> small_targets() {
    MorphTarget up{"AU01", {{0, {2, 3}, {{0, 0.5f, 0}, {0, 0.25f, 0}}, {{0, 0, 0}, {0, 0, 0}}}}};
    MorphTarget out{"AU27", {{2, {1}, {{0, 0, 0.1f}}, {{0.1f, 0, 0}}}}};
    return {up, out};
}

WeightTrack small_track() {
    WeightTrack track;
    track.target_count = 2;
    track.times = {Seconds(0), Seconds(0.5), Seconds(1)};
    track.weights = {0, 0, 1, 0.5f, 0, 1};
    return track;
}

tinygltf::Model read_back(const std::string& bytes) {
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    const bool ok = loader.LoadBinaryFromMemory(
        &model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
        static_cast<unsigned>(bytes.size()));
    EXPECT_TRUE(ok) << error;
    EXPECT_EQ(warning, "");
    return model;
}

std::string glb_of(const GlbScene& scene) {
    std::ostringstream out;
    std::string error;
    EXPECT_TRUE(write_glb(out, scene, error)) << error;
    return std::move(out).str();
}

// The floats an accessor holds, sparse values applied.
std::vector<float> floats(const tinygltf::Model& m, int index) {
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
    const std::size_t width = a.type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
    std::vector<float> values(a.count * width, 0.0f);
    auto data = [&](int view, std::size_t offset) {
        const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(view)];
        return m.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + offset;
    };
    if (a.bufferView >= 0)
        std::memcpy(values.data(), data(a.bufferView, a.byteOffset), values.size() * 4);
    if (a.sparse.isSparse) {
        for (int k = 0; k < a.sparse.count; ++k) {
            std::uint32_t vertex;
            std::memcpy(&vertex, data(a.sparse.indices.bufferView, 4u * k), 4);
            std::memcpy(&values[vertex * width], data(a.sparse.values.bufferView, 4u * width * k),
                        4 * width);
        }
    }
    return values;
}

TEST(GlbFile, IsAGlbWithAMeshOfOnePrimitivePerPartWithTriangles) {
    const FaceModel face = small_face();
    const std::string bytes = glb_of(GlbScene(face));
    ASSERT_GE(bytes.size(), 12u);
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_EQ(bytes.size() % 4, 0u);
    const tinygltf::Model m = read_back(bytes);
    ASSERT_EQ(m.meshes.size(), 1u);
    ASSERT_EQ(m.meshes[0].primitives.size(), 2u) << "the part without triangles is left out";
    EXPECT_EQ(m.nodes.size(), 1u);
    EXPECT_TRUE(m.animations.empty());
    EXPECT_TRUE(m.meshes[0].primitives[0].targets.empty());
    const auto normals = floats(m, m.meshes[0].primitives[0].attributes.at("NORMAL"));
    EXPECT_FLOAT_EQ(normals[2], 1.0f);
}

TEST(GlbFile, MaterialsCarryTheBaseColourAndVertexColoursMultiplyToThePartsColour) {
    const FaceModel face = small_face();
    const tinygltf::Model m = read_back(glb_of(GlbScene(face)));
    ASSERT_EQ(m.materials.size(), 2u);
    const auto& skin = m.materials[0];
    EXPECT_EQ(skin.name, "skin");
    EXPECT_FALSE(skin.doubleSided);
    EXPECT_DOUBLE_EQ(skin.pbrMetallicRoughness.metallicFactor, 0.0);
    const auto& factor = skin.pbrMetallicRoughness.baseColorFactor;  // the brightest colour
    EXPECT_NEAR(factor[0], 0.8, 1e-6);
    EXPECT_NEAR(factor[1], 0.4, 1e-6);
    const auto colours = floats(m, m.meshes[0].primitives[0].attributes.at("COLOR_0"));
    EXPECT_NEAR(colours[3] * factor[0], 0.4, 1e-6);  // vertex 1: half as bright
    const auto& tooth = m.materials[1];
    EXPECT_TRUE(tooth.doubleSided);
    EXPECT_NEAR(tooth.pbrMetallicRoughness.baseColorFactor[2], 0.7, 1e-6);
    EXPECT_NEAR(tooth.pbrMetallicRoughness.roughnessFactor, 0.3, 1e-6);
    EXPECT_EQ(m.meshes[0].primitives[1].attributes.count("COLOR_0"), 0u);
}

TEST(GlbFile, TargetsAreOnEveryPrimitiveSparseWhereThePartMovesZeroWhereItDoesNot) {
    const FaceModel face = small_face();
    const auto targets = small_targets();
    const WeightTrack track = small_track();
    GlbScene scene{face, targets, &track};
    scene.provenance = {"mien test", "demo.mien", {"smile", "wink"}, "demo.wav", 30};
    const tinygltf::Model m = read_back(glb_of(scene));
    const auto& mesh = m.meshes[0];
    for (const auto& p : mesh.primitives)
        ASSERT_EQ(p.targets.size(), 2u);
    const auto names = mesh.extras.Get("targetNames");
    ASSERT_EQ(names.ArrayLen(), 2u);
    EXPECT_EQ(names.Get(0).Get<std::string>(), "AU01");
    EXPECT_EQ(names.Get(1).Get<std::string>(), "AU27");
    EXPECT_EQ(mesh.weights, (std::vector<double>{0.0, 0.0}));

    const auto up = floats(m, mesh.primitives[0].targets[0].at("POSITION"));
    EXPECT_EQ(up, (std::vector<float>{0, 0, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0.25f, 0}));
    const auto& up_accessor =
        m.accessors[static_cast<std::size_t>(mesh.primitives[0].targets[0].at("POSITION"))];
    EXPECT_EQ(up_accessor.minValues, (std::vector<double>{0, 0, 0}));
    EXPECT_EQ(up_accessor.maxValues, (std::vector<double>{0, 0.5, 0}));
    const auto not_moved = floats(m, mesh.primitives[1].targets[0].at("POSITION"));
    EXPECT_EQ(not_moved, std::vector<float>(9, 0.0f));
    const auto out_normals = floats(m, mesh.primitives[1].targets[1].at("NORMAL"));
    EXPECT_FLOAT_EQ(out_normals[3], 0.1f);

    ASSERT_EQ(m.animations.size(), 1u);
    const auto& animation = m.animations[0];
    EXPECT_EQ(animation.name, "performance");
    ASSERT_EQ(animation.channels.size(), 1u);
    EXPECT_EQ(animation.channels[0].target_path, "weights");
    EXPECT_EQ(animation.samplers[0].interpolation, "LINEAR");
    EXPECT_EQ(floats(m, animation.samplers[0].input), (std::vector<float>{0, 0.5f, 1}));
    EXPECT_EQ(floats(m, animation.samplers[0].output), track.weights);

    const auto mien = m.asset.extras.Get("mien");
    EXPECT_EQ(m.asset.generator, "mien test");
    EXPECT_EQ(mien.Get("script").Get<std::string>(), "demo.mien");
    EXPECT_EQ(mien.Get("audio").Get<std::string>(), "demo.wav");
    EXPECT_EQ(mien.Get("entries").ArrayLen(), 2u);
    EXPECT_EQ(mien.Get("entries").Get(1).Get<std::string>(), "wink");
}

TEST(GlbFile, RefusesScenesThatDoNotAgree) {
    const FaceModel face = small_face();
    std::ostringstream out;
    std::string error;
    auto targets = small_targets();
    WeightTrack track = small_track();
    track.target_count = 3;
    EXPECT_FALSE(write_glb(out, GlbScene(face, targets, &track), error));
    EXPECT_NE(error.find("3 morph targets"), std::string::npos) << error;

    targets[1].parts[0].part = 7;
    EXPECT_FALSE(write_glb(out, GlbScene(face, targets, nullptr), error));
    EXPECT_NE(error.find("'AU27' moves part 7"), std::string::npos) << error;

    targets = small_targets();
    targets[0].parts[0].vertices[1] = 4;
    EXPECT_FALSE(write_glb(out, GlbScene(face, targets, nullptr), error));
    EXPECT_NE(error.find("vertex 4 of part 'skin', which has 4"), std::string::npos) << error;

    FaceModel nothing;
    nothing.parts.resize(1);
    EXPECT_FALSE(write_glb(out, GlbScene(nothing), error));
    EXPECT_NE(error.find("no part with vertices"), std::string::npos) << error;
}

// mien's own importer (Assimp) reads the head back: what `mien pose --face out.glb` shows.
TEST(GlbFile, AssimpReadsTheExportedHeadBack) {
    const DefaultHead& head = default_head();
    const FaceRig rig = FaceRig::build(head.model, head.landmarks, default_rig_data().data);
    const AuMorphTargets targets = build_au_morph_targets(rig);
    const std::string path =
        (std::filesystem::temp_directory_path() / "mien-glb-file-test.glb").string();
    {
        std::ofstream file(path, std::ios::binary);
        file << glb_of(GlbScene(head.model, targets.targets));
    }
    const ModelImport imported = import_face_model(path);
    std::filesystem::remove(path);
    ASSERT_TRUE(imported.ok()) << format_diagnostics(imported.diagnostics, {});
    const FaceModel& back = *imported.model;
    EXPECT_EQ(back.triangle_count(), head.model.triangle_count());
    ASSERT_EQ(back.parts.size(), head.model.parts.size());
    // Assimp names the parts after the mesh (mien default head-0, ...) and joins vertices that
    // differ only by what it does not keep, so compare the
    // parts by their distinct positions: glTF stores float32, read back bit for bit.
    auto distinct = [](const std::vector<glm::vec3>& positions) {
        std::set<std::tuple<float, float, float>> set;
        for (const glm::vec3& v : positions)
            set.emplace(v.x, v.y, v.z);
        return set;
    };
    for (std::size_t p = 0; p < back.parts.size(); ++p) {
        EXPECT_EQ(distinct(back.parts[p].positions), distinct(head.model.parts[p].positions))
            << head.model.parts[p].name;
    }
    // And its colours: the material's base colour times COLOR_0, as glTF means them (the
    // importer once took COLOR_0 alone, and a head read back looked pale). Compared by each
    // part's mean colour, as Assimp may reorder and join vertices.
    auto mean = [](const MeshPart& part) {
        glm::dvec3 sum(0.0);
        for (const glm::vec3& c : part.colours)
            sum += glm::dvec3(c);
        return part.colours.empty() ? glm::dvec3(part.material.base_colour)
                                    : sum / static_cast<double>(part.colours.size());
    };
    for (std::size_t p = 0; p < back.parts.size(); ++p) {
        const glm::dvec3 original = mean(head.model.parts[p]), read = mean(back.parts[p]);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(read[c], original[c], 0.01) << head.model.parts[p].name << " channel " << c;
    }
}

}  // namespace
}  // namespace mien
