#include "face/gltf_shapes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include "face/gltf_face.h"

namespace mien {
namespace {

using testing::GltfMeshSpec;
using testing::GltfTargetSpec;

// A quad with two targets: jawOpen sparse, mouthSmile_L dense.
std::vector<GltfMeshSpec> quad_meshes() {
    GltfMeshSpec quad;
    quad.name = "M_Face";
    quad.positions = {{0, 0, 0}, {0.1f, 0, 0}, {0.1f, 0.1f, 0}, {0, 0.1f, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    quad.targets.push_back({"jawOpen", {{0, {0, -0.01f, 0}}, {1, {0, -0.02f, 0}}}, true});
    quad.targets.push_back({"mouthSmile_L", {{2, {0.003f, 0.004f, 0}}}, false});
    return {quad};
}

class GltfShapes : public ::testing::Test {
  protected:
    void TearDown() override {
        std::filesystem::remove_all(std::filesystem::path(path("x")).parent_path());
    }
    std::string path(const std::string& name) {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                          ("mien_gltf_shapes_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return (dir / name).string();
    }
    SculptedShapesLoad load_bytes(const std::string& bytes, const std::string& name = "f.glb") {
        const std::string file = path(name);
        EXPECT_TRUE(testing::write_bytes(file, bytes));
        return load_gltf_shapes(file);
    }
    static std::string message(const SculptedShapesLoad& load) {
        std::string all;
        for (const Diagnostic& d : load.diagnostics)
            all += d.message + " | " + d.hint + "\n";
        return all;
    }
};

TEST_F(GltfShapes, ReadsSparseAndDenseTargetsWithTheirNamesAndTheNodesTransforms) {
    const SculptedShapesLoad load =
        load_bytes(testing::glb_bytes(testing::gltf_face(quad_meshes(), {0, 1, 0})));
    ASSERT_TRUE(load.ok()) << message(load);
    ASSERT_EQ(load.shapes->neutral.size(), 4u);
    EXPECT_NEAR(load.shapes->neutral[2].x, 0.1f, 1e-6f);
    EXPECT_NEAR(load.shapes->neutral[2].y, 1.1f, 1e-6f);  // translated by its root node
    EXPECT_EQ(load.shapes->names(), (std::vector<std::string>{"jawOpen", "mouthSmile_L"}));
    const auto& jaw = load.shapes->shapes.at("jawOpen");
    ASSERT_EQ(jaw.size(), 2u);
    EXPECT_EQ(jaw[1].vertex, 1u);
    EXPECT_NEAR(jaw[1].displacement.y, -0.02f, 1e-7f);
    const auto& smile = load.shapes->shapes.at("mouthSmile_L");
    ASSERT_EQ(smile.size(), 1u);  // the dense target's zeros are left out
    EXPECT_EQ(smile[0].vertex, 2u);
    EXPECT_NEAR(smile[0].displacement.x, 0.003f, 1e-7f);
}

TEST_F(GltfShapes, NamesTargetsByTheirAccessorsWithoutTargetNames) {
    tinygltf::Model m = testing::gltf_face(quad_meshes());
    m.meshes[0].extras = tinygltf::Value();
    m.accessors[static_cast<std::size_t>(m.meshes[0].primitives[0].targets[0].at("POSITION"))]
        .name = "jawOpen";
    const SculptedShapesLoad load = load_bytes(testing::glb_bytes(m));
    ASSERT_TRUE(load.ok()) << message(load);
    EXPECT_EQ(load.shapes->names(), (std::vector<std::string>{"jawOpen", "target 1"}));
}

TEST_F(GltfShapes, AFileWithoutTargetsSaysSo) {
    std::vector<GltfMeshSpec> meshes = quad_meshes();
    meshes[0].targets.clear();
    const SculptedShapesLoad load = load_bytes(testing::glb_bytes(testing::gltf_face(meshes)));
    ASSERT_FALSE(load.ok());
    ASSERT_EQ(load.diagnostics.size(), 1u);
    EXPECT_EQ(load.diagnostics[0].message, "the face model has no morph targets");
    EXPECT_NE(load.diagnostics[0].hint.find("targetNames"), std::string::npos);
    EXPECT_NE(load.diagnostics[0].file->path().find("f.glb"), std::string::npos);
}

TEST_F(GltfShapes, ATargetOfAnotherVertexCountIsRefusedByName) {
    tinygltf::Model m = testing::gltf_face(quad_meshes());
    const int dense = m.meshes[0].primitives[0].targets[1].at("POSITION");
    m.accessors[static_cast<std::size_t>(dense)].count = 3;
    const SculptedShapesLoad load = load_bytes(testing::glb_bytes(m));
    ASSERT_FALSE(load.ok());
    EXPECT_NE(message(load).find("mesh 'M_Face' primitive 0 target 1 ('mouthSmile_L') has 3 "
                                 "vertices, its primitive 4"),
              std::string::npos)
        << message(load);
}

TEST_F(GltfShapes, AnAccessorPastItsBufferViewIsRefusedBeforeAByteIsRead) {
    tinygltf::Model m = testing::gltf_face(quad_meshes());
    const int dense = m.meshes[0].primitives[0].targets[1].at("POSITION");
    m.accessors[static_cast<std::size_t>(dense)].count = 4;
    m.accessors[static_cast<std::size_t>(dense)].byteOffset = 40;
    SculptedShapesLoad load = load_bytes(testing::glb_bytes(m));
    ASSERT_FALSE(load.ok());
    EXPECT_NE(message(load).find("reach past buffer view"), std::string::npos) << message(load);

    m = testing::gltf_face(quad_meshes());
    m.accessors[static_cast<std::size_t>(dense)].bufferView = 99;
    load = load_bytes(testing::glb_bytes(m));
    EXPECT_NE(message(load).find("names buffer view 99"), std::string::npos) << message(load);

    m = testing::gltf_face(quad_meshes());
    m.meshes[0].primitives[0].targets[1]["POSITION"] = 1234;
    load = load_bytes(testing::glb_bytes(m));
    EXPECT_NE(message(load).find("names accessor 1234"), std::string::npos) << message(load);

    m = testing::gltf_face(quad_meshes());
    const int view = m.accessors[static_cast<std::size_t>(dense)].bufferView;
    m.bufferViews[static_cast<std::size_t>(view)].byteLength = 1u << 30;
    load = load_bytes(testing::glb_bytes(m));
    EXPECT_NE(message(load).find("reaches past its buffer"), std::string::npos) << message(load);

    m = testing::gltf_face(quad_meshes());
    m.bufferViews[static_cast<std::size_t>(view)].byteStride = 8;  // less than a VEC3
    load = load_bytes(testing::glb_bytes(m));
    EXPECT_NE(message(load).find("stride"), std::string::npos) << message(load);
}

TEST_F(GltfShapes, ASparseIndexPastTheVerticesIsRefused) {
    tinygltf::Model m = testing::gltf_face(quad_meshes());
    const int sparse = m.meshes[0].primitives[0].targets[0].at("POSITION");
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(sparse)];
    const tinygltf::BufferView& v =
        m.bufferViews[static_cast<std::size_t>(a.sparse.indices.bufferView)];
    const std::uint32_t far = 4000;
    std::memcpy(m.buffers[0].data.data() + v.byteOffset + 4, &far, 4);
    const SculptedShapesLoad load = load_bytes(testing::glb_bytes(m));
    ASSERT_FALSE(load.ok());
    EXPECT_NE(message(load).find("sparse index 4000 is beyond its 4 elements"), std::string::npos)
        << message(load);
}

TEST_F(GltfShapes, ATruncatedOrDamagedGlbIsRefusedWithItsSizes) {
    const std::string whole = testing::glb_bytes(testing::gltf_face(quad_meshes()));
    SculptedShapesLoad load = load_bytes(whole.substr(0, whole.size() / 2));
    ASSERT_FALSE(load.ok());
    EXPECT_NE(message(load).find("cut short"), std::string::npos) << message(load);
    load = load_bytes(whole.substr(0, 10));
    EXPECT_NE(message(load).find("not a binary glTF"), std::string::npos) << message(load);
    std::string bad_version = whole;
    bad_version[4] = 1;
    load = load_bytes(bad_version);
    EXPECT_NE(message(load).find("version 1"), std::string::npos) << message(load);
    // The binary chunk's length says more than the file holds.
    std::string long_bin = whole;
    std::uint32_t json_length = 0;
    std::memcpy(&json_length, long_bin.data() + 12, 4);
    const std::uint32_t huge = 1u << 30;
    std::memcpy(long_bin.data() + 20 + json_length, &huge, 4);
    load = load_bytes(long_bin);
    EXPECT_NE(message(load).find("binary chunk"), std::string::npos) << message(load);
}

TEST_F(GltfShapes, ANodeTreeWithACycleIsRefused) {
    tinygltf::Model m = testing::gltf_face(quad_meshes());
    m.nodes[0].children.push_back(static_cast<int>(m.nodes.size()) - 1);  // the root's child
    const SculptedShapesLoad load = load_bytes(testing::glb_bytes(m));
    ASSERT_FALSE(load.ok());
    EXPECT_NE(message(load).find("its own ancestor"), std::string::npos) << message(load);
}

TEST_F(GltfShapes, ATextGltfReadsItsBufferOnlyFromItsOwnFolder) {
    // The buffer exists, beside the folder: it must not be read.
    const std::filesystem::path folder = std::filesystem::path(path("sub"));
    std::filesystem::create_directories(folder);
    std::vector<glm::vec3> quad = quad_meshes()[0].positions;
    std::string bin(reinterpret_cast<const char*>(quad.data()), 48);
    ASSERT_TRUE(testing::write_bytes(path("elsewhere.bin"), bin));
    ASSERT_TRUE(testing::write_bytes((folder / "inside.bin").string(), bin));
    auto gltf = [](const std::string& uri) {
        return R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" + uri +
               R"(","byteLength":48}],"bufferViews":[{"buffer":0,"byteLength":48}],)"
               R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"}],)"
               R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
               R"("nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
    };
    ASSERT_TRUE(testing::write_bytes((folder / "out.gltf").string(), gltf("../elsewhere.bin")));
    SculptedShapesLoad load = load_gltf_shapes((folder / "out.gltf").string());
    ASSERT_FALSE(load.ok());
    EXPECT_NE(message(load).find("cannot read the glTF"), std::string::npos) << message(load);
    // The same file with its buffer inside its folder is read (and has no targets).
    ASSERT_TRUE(testing::write_bytes((folder / "in.gltf").string(), gltf("inside.bin")));
    load = load_gltf_shapes((folder / "in.gltf").string());
    EXPECT_EQ(message(load).find("cannot read"), std::string::npos) << message(load);
    EXPECT_NE(message(load).find("no morph targets"), std::string::npos) << message(load);
}

}  // namespace
}  // namespace mien
