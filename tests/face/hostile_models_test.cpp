// Models made to hurt the importer, generated at test time: files a model refers to outside its
// folder or that are FIFOs, JSON nested a million deep, a PLY header that claims ten million
// vertices, and an importer that crashes or never returns. Each ends in an error naming the
// file (located at the reference where there is one), and the test process lives on.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <thread>

#include "face/isolated_import.h"
#include "face/model_import.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

// One triangle, as OBJ.
const std::string kTriangle = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\n";

// One triangle as glTF 2.0 whose buffer is `uri` (36 bytes: three float positions).
std::string triangle_gltf(const std::string& uri) {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
           R"("nodes":[{"mesh":0}],"meshes":[{"name":"skin","primitives":[{"attributes":)"
           R"({"POSITION":0}}]}],"buffers":[{"uri":")" +
           uri +
           R"(","byteLength":36}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
           R"("min":[0,0,0],"max":[0.1,0.1,0]}]})";
}

std::string triangle_buffer() {
    const float positions[9] = {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};
    return std::string(reinterpret_cast<const char*>(positions), sizeof positions);
}

std::string first_error(const ModelImport& r) {
    for (const Diagnostic& d : r.diagnostics) {
        if (d.severity == Severity::error)
            return format_diagnostic(d, {false, true});
    }
    return "(no error)";
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(HostileModels, ReferencedFilesInsideTheFolderAreRead) {
    const test::ScratchFolder scratch;
    scratch.write("m/skin.mtl", "newmtl skin\nKd 0.8 0.2 0.2\n");
    const ModelImport obj = import_face_model(
        scratch.write("m/head.obj", "mtllib skin.mtl\nusemtl skin\n" + kTriangle));
    ASSERT_TRUE(obj.ok()) << first_error(obj);
    scratch.write("g/triangle.bin", triangle_buffer());
    const ModelImport gltf =
        import_face_model(scratch.write("g/head.gltf", triangle_gltf("triangle.bin")));
    ASSERT_TRUE(gltf.ok()) << first_error(gltf);
    EXPECT_EQ(gltf.model->triangle_count(), 1u);
}

TEST(HostileModels, MtllibOutsideTheModelFolderIsRefusedWhereItIsNamed) {
    const test::ScratchFolder scratch;
    const std::string climb = "../../../../../../../../../../etc/passwd";
    const std::string model = scratch.write("m/head.obj", "mtllib " + climb + "\n" + kTriangle);
    const ModelImport r = import_face_model(model);
    EXPECT_FALSE(r.ok());
    const std::string error = first_error(r);
    EXPECT_TRUE(has(error, model + ":1:8: error: the face model refers to '")) << error;
    EXPECT_TRUE(has(error,
                    "which mien does not read: it is outside the model's folder "
                    "('/etc/passwd')"))
        << error;
    EXPECT_TRUE(has(error, " 1 | mtllib " + climb)) << error;
    EXPECT_FALSE(has(error, "root:")) << error;

    // Through a symbolic link inside the folder, the same.
    scratch.write("secret.mtl", "newmtl skin\n");
    scratch.link("l/skin.mtl", "../secret.mtl");
    const ModelImport linked =
        import_face_model(scratch.write("l/head.obj", "mtllib skin.mtl\n" + kTriangle));
    EXPECT_FALSE(linked.ok());
    EXPECT_TRUE(has(first_error(linked), "it is outside the model's folder"))
        << first_error(linked);
}

TEST(HostileModels, AFifoAsMtllibIsRefusedAtOnce) {
    const test::ScratchFolder scratch;
    scratch.fifo("m/head.mtl");
    const std::string model = scratch.write("m/head.obj", "mtllib head.mtl\n" + kTriangle);
    const ModelImport r = import_face_model(model);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r), model + ":1:8: error: the face model refers to '"))
        << first_error(r);
    EXPECT_TRUE(has(first_error(r), "not a regular file (a FIFO, a device or a socket)"))
        << first_error(r);
}

TEST(HostileModels, AGltfBufferOutsideTheFolderOrAFifoIsRefused) {
    const test::ScratchFolder scratch;
    scratch.write("outside.bin", triangle_buffer());
    const std::string model = scratch.write("g/head.gltf", triangle_gltf("../outside.bin"));
    ModelImport r = import_face_model(model);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r), model + ":1:")) << first_error(r);
    EXPECT_TRUE(has(first_error(r), "it is outside the model's folder")) << first_error(r);

    // Assimp puts an absolute URI under the model's folder, where there is no such file.
    const std::string absolute =
        scratch.write("a/head.gltf", triangle_gltf(scratch / "outside.bin"));
    r = import_face_model(absolute);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r), "could not open referenced file")) << first_error(r);

    scratch.fifo("f/buffer.bin");
    const std::string fifo = scratch.write("f/head.gltf", triangle_gltf("buffer.bin"));
    r = import_face_model(fifo);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r), fifo + ":1:")) << first_error(r);
    EXPECT_TRUE(has(first_error(r), "not a regular file")) << first_error(r);
}

TEST(HostileModels, TheModelItselfMustBeARegularFile) {
    const test::ScratchFolder scratch;
    const std::string fifo = scratch.fifo("head.obj");
    ModelImport r = import_face_model(fifo);
    EXPECT_EQ(first_error(r),
              fifo +
                  ":1:1: error: cannot read the face model: not a regular file (a FIFO, a "
                  "device or a socket)\n 1 | \n   | ^\n");
    const std::string loop = scratch.link("loop.obj", "loop.obj");
    r = import_face_model(loop);
    EXPECT_TRUE(has(first_error(r), "cannot read the face model: a symbolic link loop"))
        << first_error(r);
    r = import_face_model(scratch / (std::string(256, 'h') + ".obj"));
    EXPECT_TRUE(has(first_error(r), "longer than the file system allows")) << first_error(r);
}

TEST(HostileModels, AMillionNestedBracketsAreRefusedBeforeAssimp) {
    const test::ScratchFolder scratch;
    const std::string model = scratch.write("deep.gltf", std::string(1'000'000, '['));
    const ModelImport r = import_face_model(model);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r),
                    model + ":1:257: error: the face model's JSON nests deeper than 256 levels"))
        << first_error(r).substr(0, 300);
}

TEST(HostileModels, AModelThatCrashesAssimpIsAnErrorNotTheEndOfMien) {
    // Without an extension the JSON check does not see it, and Assimp 5.2's reader, recursing
    // once per bracket, overflows its stack: the child that imports it dies of SIGSEGV.
    const test::ScratchFolder scratch;
    const std::string model = scratch.write("deep", std::string(1'000'000, '['));
    const ModelImport r = import_face_model(model);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r), model + ":1:1: error: the model importer crashed on this file"))
        << first_error(r);
}

TEST(HostileModels, APlyClaimingTenMillionVerticesIsDamage) {
    const test::ScratchFolder scratch;
    // Ten megabytes of data: more than the file's length in vertices would pass a check by
    // bytes alone, but three values a vertex need at least 60 MB.
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 10000000\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const std::string model = scratch.write("claim.ply", header + std::string(10'000'000, '0'));
    ModelImport r = import_face_model(model);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r),
                    "the face model is damaged: the header declares 10000000 "
                    "vertex elements, more than the file's 10000000 bytes of "
                    "data could hold"))
        << first_error(r);
    // Named otherwise, it is still a PLY by its first line.
    r = import_face_model(scratch.write("claim", header + std::string(1000, '0')));
    EXPECT_TRUE(has(first_error(r), "declares 10000000 vertex elements")) << first_error(r);
    // The binary form: 12 bytes a vertex.
    r = import_face_model(
        scratch.write("binary.ply",
                      "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float "
                      "x\nproperty float y\nproperty float z\nend_header\n" +
                          std::string(11'999, '\0')));
    EXPECT_TRUE(has(first_error(r), "declares 1000 vertex elements")) << first_error(r);
}

TEST(HostileModels, AnImporterThatCrashesIsAnErrorNotTheEndOfMien) {
    const ModelImport r = import_in_child("crash.gltf", "", [] {
        std::raise(SIGSEGV);
        return ModelImport{};
    });
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r),
                    "crash.gltf:1:1: error: the model importer crashed on this "
                    "file (signal 11"))
        << first_error(r);
}

TEST(HostileModels, AnImporterThatNeverReturnsIsStopped) {
    IsolationLimits limits;
    limits.timeout = std::chrono::milliseconds(300);
    const ModelImport r = import_in_child(
        "slow.ply", "",
        [] {
            std::this_thread::sleep_for(std::chrono::seconds(30));
            return ModelImport{};
        },
        limits);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has(first_error(r),
                    "slow.ply:1:1: error: the face model's import did not finish "
                    "within 300 ms and was stopped"))
        << first_error(r);
}

TEST(HostileModels, AnImportCrossesFromTheChildWhole) {
    ModelImport sent;
    FaceModel model;
    model.name = "head";
    MeshPart part;
    part.name = "skin";
    part.kind = PartKind::skin;
    part.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    part.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    part.indices = {0, 1, 2};
    part.material.roughness = 0.25f;
    model.parts.push_back(part);
    sent.model = model;
    sent.report.format = "Wavefront Object Importer";
    sent.report.metres_per_unit = 0.01f;
    sent.report.unit_source = UnitSource::eye_distance;
    sent.report.skipped_parts = {"joint-cube"};
    sent.diagnostics.push_back(make_warning(nullptr, {7, 10}, "a warning", "a hint"));
    const std::string text = "mtllib x.mtl\n";
    const ModelImport got = import_in_child("head.obj", text, [&] { return sent; });
    ASSERT_TRUE(got.ok()) << first_error(got);
    EXPECT_EQ(got.model->name, "head");
    ASSERT_EQ(got.model->parts.size(), 1u);
    EXPECT_EQ(got.model->parts[0].positions, part.positions);
    EXPECT_EQ(got.model->parts[0].indices, part.indices);
    EXPECT_EQ(got.model->parts[0].kind, PartKind::skin);
    EXPECT_EQ(got.model->parts[0].material.roughness, 0.25f);
    EXPECT_EQ(got.report.skipped_parts, sent.report.skipped_parts);
    EXPECT_EQ(got.report.unit_source, UnitSource::eye_distance);
    ASSERT_EQ(got.diagnostics.size(), 1u);
    EXPECT_EQ(format_diagnostic(got.diagnostics[0], {false, true}),
              "head.obj:1:8: warning: a warning\n 1 | mtllib x.mtl\n   |        ^~~\n"
              "  hint: a hint\n");
    // Cut short, the bytes are no ModelImport.
    const std::string bytes = serialise_import(sent);
    ModelImport ignored;
    EXPECT_TRUE(deserialise_import(bytes, "head.obj", text, ignored));
    for (std::size_t cut : {std::size_t(0), std::size_t(1), bytes.size() / 2, bytes.size() - 1}) {
        EXPECT_FALSE(deserialise_import(bytes.substr(0, cut), "head.obj", text, ignored)) << cut;
    }
}

}  // namespace
}  // namespace mien
