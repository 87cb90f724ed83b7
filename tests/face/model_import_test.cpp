#include "face/model_import.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

namespace mien {
namespace {

namespace fs = std::filesystem;

// Debian's assimp-testmodels (scripts/setup.sh installs it).
const fs::path kModels = "/usr/share/assimp/models";

bool has_models() {
    return fs::is_directory(kModels / "ASE");
}

#define REQUIRE_MODELS() \
    if (!has_models())   \
    GTEST_SKIP() << "assimp-testmodels is not installed (" << kModels << ")"

std::vector<fs::path> files_under(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(folder)) {
        if (e.is_regular_file())
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string lower(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The ASE models of the package (its ASE/ folder holds one extension-less one, and a text file).
std::vector<fs::path> ase_models() {
    std::vector<fs::path> out;
    for (const fs::path& p : files_under(kModels / "ASE")) {
        const std::string ext = lower(p.extension().string());
        if (ext == ".ase" || p.filename() == "TestFormatDetection")
            out.push_back(p);
    }
    return out;
}

void expect_sane(const FaceModel& model, const std::string& what) {
    ASSERT_FALSE(model.parts.empty()) << what;
    EXPECT_GT(model.triangle_count(), 0u) << what;
    for (const MeshPart& part : model.parts) {
        ASSERT_EQ(part.normals.size(), part.positions.size()) << what << " " << part.name;
        if (!part.colours.empty()) {
            EXPECT_EQ(part.colours.size(), part.positions.size());
        }
        ASSERT_EQ(part.indices.size() % 3, 0u);
        for (std::uint32_t i : part.indices)
            ASSERT_LT(i, part.positions.size()) << what;
        for (const glm::vec3& p : part.positions) {
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << what;
        }
        for (const glm::vec3& n : part.normals)
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-3f) << what;
    }
}

struct Box {
    glm::vec3 min{1e30f}, max{-1e30f};
};

Box box_of(const FaceModel& model, std::optional<PartKind> kind = std::nullopt) {
    Box b;
    for (const MeshPart& part : model.parts) {
        if (kind && part.kind != *kind)
            continue;
        for (const glm::vec3& p : part.positions) {
            b.min = glm::min(b.min, p);
            b.max = glm::max(b.max, p);
        }
    }
    return b;
}

int count_kind(const FaceModel& model, PartKind kind) {
    return static_cast<int>(std::count_if(model.parts.begin(), model.parts.end(),
                                          [&](const MeshPart& p) { return p.kind == kind; }));
}

TEST(ModelImport, EveryAseOfTheTestModelsLoads) {
    REQUIRE_MODELS();
    const std::vector<fs::path> files = ase_models();
    ASSERT_GE(files.size(), 14u);
    for (const fs::path& file : files) {
        const ModelImport r = import_face_model(file.string());
        ASSERT_TRUE(r.ok()) << file << "\n" << format_diagnostics(r.diagnostics);
        EXPECT_FALSE(has_errors(r.diagnostics));
        EXPECT_EQ(r.report.format, "ASE Importer") << file;
        expect_sane(*r.model, file.string());
    }
}

TEST(ModelImport, Utf16AseGivesTheSameModelAsUtf8) {
    REQUIRE_MODELS();
    // Assimp 5.2 reads these two as an empty skeleton; mien converts them first.
    const ModelImport utf8 = import_face_model((kModels / "ASE/ThreeCubesGreen.ASE").string());
    ASSERT_TRUE(utf8.ok());
    for (const char* name : {"ThreeCubesGreen_UTF16LE.ASE", "ThreeCubesGreen_UTF16BE.ASE"}) {
        const ModelImport utf16 = import_face_model((kModels / "ASE" / name).string());
        ASSERT_TRUE(utf16.ok()) << name << format_diagnostics(utf16.diagnostics);
        ASSERT_EQ(utf16.model->parts.size(), utf8.model->parts.size()) << name;
        for (std::size_t i = 0; i < utf8.model->parts.size(); ++i) {
            EXPECT_EQ(utf16.model->parts[i].positions, utf8.model->parts[i].positions) << name;
            EXPECT_EQ(utf16.model->parts[i].indices, utf8.model->parts[i].indices) << name;
            EXPECT_EQ(utf16.model->parts[i].material.base_colour,
                      utf8.model->parts[i].material.base_colour);
        }
    }
}

TEST(ModelImport, AseKeepsNamesColoursAndTurnsZUpToYUp) {
    REQUIRE_MODELS();
    const ModelImport r = import_face_model((kModels / "ASE/ThreeCubesGreen.ASE").string());
    ASSERT_TRUE(r.ok());
    std::vector<std::string> names;
    for (const MeshPart& p : r.model->parts)
        names.push_back(p.name);
    EXPECT_EQ(names, (std::vector<std::string>{"Quader01", "Quader02", "Quader03"}));
    // 3ds Max writes Z up: Quader01's vertex (0, -52.49, -13.43) becomes (0, -13.43, 52.49),
    // here in metres (the cubes are 100 units: "about a head" makes a unit a millimetre).
    EXPECT_EQ(r.report.unit_source, UnitSource::head_height);
    EXPECT_FLOAT_EQ(r.report.metres_per_unit, 0.001f);
    const Box b = box_of(*r.model);
    EXPECT_NEAR(b.min.x, -0.3f, 1e-4f);
    EXPECT_NEAR(b.max.y, 0.3267f, 1e-3f);
    // The cubes' own colours (orange, yellow-green, green) are kept: they are not neutral grey.
    const glm::vec3 orange = r.model->parts[0].material.base_colour;
    EXPECT_GT(orange.r, orange.g);
    EXPECT_LT(orange.b, 0.01f);
}

TEST(ModelImport, EveryModelOfTheInvalidFolderIsAnErrorNamingTheFile) {
    REQUIRE_MODELS();
    const std::vector<fs::path> files = files_under(kModels / "invalid");
    ASSERT_GE(files.size(), 15u);
    for (const fs::path& file : files) {
        const ModelImport r = import_face_model(file.string());
        EXPECT_FALSE(r.ok()) << file;
        ASSERT_TRUE(has_errors(r.diagnostics)) << file;
        const Diagnostic& error =
            *std::find_if(r.diagnostics.begin(), r.diagnostics.end(),
                          [](const Diagnostic& d) { return d.severity == Severity::error; });
        ASSERT_TRUE(error.file) << file;
        EXPECT_EQ(error.file->path(), file.string());
        EXPECT_GT(error.message.size(), 25u) << file << ": " << error.message;
        const std::string text = format_diagnostic(error, {false, false});
        EXPECT_EQ(text.rfind(file.string() + ":1:1: error: ", 0), 0u) << text;
    }
}

TEST(ModelImport, InvalidFilesSayWhy) {
    REQUIRE_MODELS();
    auto message = [](const char* name) {
        const ModelImport r = import_face_model((kModels / "invalid" / name).string());
        return r.diagnostics.empty() ? std::string() : r.diagnostics.back().message;
    };
    EXPECT_NE(message("empty.ase").find("File is empty"), std::string::npos);
    EXPECT_NE(message("malformed.obj").find("Invalid face index"), std::string::npos);
    // Assimp repairs this one and carries on; mien reports the damage instead.
    EXPECT_NE(message("malformed2.obj").find("damaged: Obj: Ignoring empty face"),
              std::string::npos);
    // It declares 353,535,235,358 vertices in 309 bytes; Assimp would reserve memory for them.
    EXPECT_NE(message("OutOfMemory.off").find("declares 353535235358 vertices"), std::string::npos);
    EXPECT_NE(message("readme.txt").find("No suitable reader"), std::string::npos);
}

TEST(ModelImport, MissingFileAndFolderAreErrors) {
    ModelImport r = import_face_model("/nonexistent/face.obj");
    ASSERT_FALSE(r.ok());
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(format_diagnostic(r.diagnostics[0], {false, false}),
              "/nonexistent/face.obj:1:1: error: cannot read the face model: no such file\n");
    r = import_face_model(MIEN_TEST_DIR);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.diagnostics[0].message.find("folder"), std::string::npos);
}

TEST(ModelImport, NonFiniteAndPointOnlyModelsAreErrors) {
    REQUIRE_MODELS();
    ModelImport r = import_face_model(
        (kModels / "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb").string());
    EXPECT_FALSE(r.ok());
    r = import_face_model((kModels / "PLY/points.ply").string());
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has_errors(r.diagnostics));
}

TEST(ModelImport, OtherFormatsLoad) {
    REQUIRE_MODELS();
    struct Case {
        const char* path;
        const char* format;
    };
    const Case cases[] = {
        {"OBJ/box.obj", "Wavefront Object Importer"},
        {"OBJ/box_UTF16BE.obj", "Wavefront Object Importer"},
        {"glTF2/BoxTextured-glTF/BoxTextured.gltf", "glTF2 Importer"},
        {"glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", "glTF2 Importer"},
        {"FBX/box.fbx", "Autodesk FBX Importer"},
        {"Collada/duck.dae", "Collada Importer"},
        {"PLY/cube.ply", "Stanford Polygon Library (PLY) Importer"},
        {"PLY/cube_binary.ply", "Stanford Polygon Library (PLY) Importer"},
    };
    for (const Case& c : cases) {
        const ModelImport r = import_face_model((kModels / c.path).string());
        ASSERT_TRUE(r.ok()) << c.path << "\n" << format_diagnostics(r.diagnostics);
        EXPECT_EQ(r.report.format, c.format) << c.path;
        expect_sane(*r.model, c.path);
    }
}

TEST(ModelImport, FormatsThatDeclareUnitsAreBelieved) {
    REQUIRE_MODELS();
    // glTF is in metres; FBX says how many centimetres a unit is (box.fbx: 100, a metre);
    // COLLADA's <unit> is applied by Assimp (the duck is in centimetres: about 1.6 m long
    // becomes about 1.6 m, not 160).
    ModelImport r =
        import_face_model((kModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf").string());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.report.unit_source, UnitSource::format);
    EXPECT_FLOAT_EQ(r.report.metres_per_unit, 1.0f);
    r = import_face_model((kModels / "FBX/box.fbx").string());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.report.unit_source, UnitSource::format);
    EXPECT_FLOAT_EQ(r.report.metres_per_unit, 1.0f);
    r = import_face_model((kModels / "FBX/global_settings.fbx").string());
    ASSERT_TRUE(r.ok());
    EXPECT_FLOAT_EQ(r.report.metres_per_unit, 5.0f);
    r = import_face_model((kModels / "Collada/duck.dae").string());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.report.unit_source, UnitSource::format);
    const Box duck = box_of(*r.model);
    EXPECT_LT(duck.max.x - duck.min.x, 3.0f);
    EXPECT_GT(duck.max.x - duck.min.x, 0.5f);
}

TEST(ModelImport, CallerUnitsWin) {
    REQUIRE_MODELS();
    ImportOptions options;
    options.metres_per_unit = 0.5f;
    const ModelImport r = import_face_model((kModels / "PLY/cube.ply").string(), options);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.report.unit_source, UnitSource::caller);
    const Box b = box_of(*r.model);
    EXPECT_FLOAT_EQ(b.max.x - b.min.x, 0.5f);  // a unit cube
}

TEST(ModelImport, VertexColoursAreKept) {
    REQUIRE_MODELS();
    const ModelImport r = import_face_model((kModels / "OBJ/cube_with_vertexcolors.obj").string());
    ASSERT_TRUE(r.ok()) << format_diagnostics(r.diagnostics);
    bool any = false;
    for (const MeshPart& p : r.model->parts)
        any = any || !p.colours.empty();
    EXPECT_TRUE(any);
}

TEST(ModelImport, ListsItsExtensions) {
    const std::vector<std::string> e = importable_extensions();
    for (const char* want : {".ase", ".obj", ".gltf", ".glb", ".fbx", ".dae", ".ply"}) {
        EXPECT_NE(std::find(e.begin(), e.end(), want), e.end()) << want;
    }
}

// ---- the real heads in ../shared (skipped without it)

std::string shared(const std::string& path) {
    return std::string(MIEN_SHARED_DIR) + "/" + path;
}

#define REQUIRE_SHARED(path)       \
    if (!fs::exists(shared(path))) \
    GTEST_SKIP() << shared(path) << " is absent (no ../shared)"

const MeshPart* find_part(const FaceModel& m, const std::string& name) {
    for (const MeshPart& p : m.parts) {
        if (p.name == name)
            return &p;
    }
    return nullptr;
}

glm::vec3 centre_of(const MeshPart& p) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& v : p.positions) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    return (lo + hi) * 0.5f;
}

TEST(ModelImportShared, IctHeadBecomesPartsInMetres) {
    REQUIRE_SHARED("faces/ict-facekit/generic_neutral_mesh.obj");
    const ModelImport r = import_face_model(shared("faces/ict-facekit/generic_neutral_mesh.obj"));
    ASSERT_TRUE(r.ok()) << format_diagnostics(r.diagnostics);
    EXPECT_FALSE(has_errors(r.diagnostics));
    const FaceModel& m = *r.model;
    expect_sane(m, "ict");
    EXPECT_EQ(r.report.unit_source, UnitSource::eye_distance);
    EXPECT_FLOAT_EQ(r.report.metres_per_unit, 0.01f);
    // Joined by position, the parts keep the modeller's vertex counts (ICT's README).
    const MeshPart* face = find_part(m, "M_Face");
    ASSERT_TRUE(face);
    EXPECT_EQ(face->kind, PartKind::skin);
    EXPECT_EQ(face->positions.size(), 9409u);
    EXPECT_EQ(find_part(m, "M_GumsTongue")->positions.size(), 2977u);
    EXPECT_EQ(find_part(m, "M_GumsTongue")->kind, PartKind::tongue);
    // Teeth come in one mesh; they are split into the rows, 16 teeth each.
    const MeshPart* upper = find_part(m, "M_Teeth (upper)");
    const MeshPart* lower = find_part(m, "M_Teeth (lower)");
    ASSERT_TRUE(upper && lower);
    EXPECT_EQ(upper->kind, PartKind::teeth_upper);
    EXPECT_EQ(lower->kind, PartKind::teeth_lower);
    EXPECT_EQ(upper->positions.size() + lower->positions.size(), 4412u);
    EXPECT_GT(centre_of(*upper).y, centre_of(*lower).y);
    // Eyes: sides from positions (the subject's left is +X), sclera and iris on each side.
    const MeshPart* sclera_left = find_part(m, "M_ScleraLeft");
    ASSERT_TRUE(sclera_left);
    EXPECT_EQ(sclera_left->kind, PartKind::eye_left);
    EXPECT_GT(centre_of(*sclera_left).x, 0.0f);
    EXPECT_EQ(find_part(m, "M_IrisRight")->kind, PartKind::eye_right);
    EXPECT_EQ(count_kind(m, PartKind::eye_left), 2);
    EXPECT_EQ(count_kind(m, PartKind::eye_right), 2);
    // The cornea cap of the sclera is opened so that the iris shows; the rest stays.
    EXPECT_LT(sclera_left->indices.size() / 3, 1536u);
    EXPECT_GT(sclera_left->indices.size() / 3, 700u);
    // Overlays that need special shaders are left out, and said so.
    for (const char* skipped : {"M_LacrimalFluid", "M_EyeBlend", "M_EyeOcclusion", "M_EyeLashes"}) {
        EXPECT_FALSE(find_part(m, skipped)) << skipped;
        EXPECT_NE(std::find(r.report.skipped_parts.begin(), r.report.skipped_parts.end(), skipped),
                  r.report.skipped_parts.end())
            << skipped;
    }
    // A human head: the eyes about 6 cm apart, the model a third of a metre tall (with neck).
    const float eye_distance =
        glm::length(centre_of(*sclera_left) - centre_of(*find_part(m, "M_ScleraRight")));
    EXPECT_NEAR(eye_distance, 0.062f, 0.006f);
    const Box b = box_of(m);
    EXPECT_NEAR(b.max.y - b.min.y, 0.338f, 0.01f);
    // Grey materials of recognised parts get mien's face colours: the skin is warm.
    EXPECT_GT(face->material.base_colour.r, face->material.base_colour.b * 1.5f);
    // The iris mesh is painted: a dark pupil and the sclera colour behind.
    const MeshPart* iris = find_part(m, "M_IrisLeft");
    ASSERT_EQ(iris->colours.size(), iris->positions.size());
    const auto [darkest, lightest] =
        std::minmax_element(iris->colours.begin(), iris->colours.end(),
                            [](const glm::vec3& a, const glm::vec3& c) { return a.g < c.g; });
    EXPECT_LT(darkest->g, 0.02f);
    EXPECT_GT(lightest->g, 0.6f);
}

TEST(ModelImportShared, MakeHumanLeavesItsHelpersOut) {
    REQUIRE_SHARED("faces/makehuman/base.obj");
    const ModelImport r = import_face_model(shared("faces/makehuman/base.obj"));
    ASSERT_TRUE(r.ok()) << format_diagnostics(r.diagnostics);
    const FaceModel& m = *r.model;
    expect_sane(m, "makehuman");
    for (const MeshPart& p : m.parts) {
        EXPECT_EQ(p.name.find("joint-"), std::string::npos) << p.name;
        EXPECT_EQ(p.name.find("tights"), std::string::npos) << p.name;
    }
    EXPECT_EQ(find_part(m, "body")->kind, PartKind::skin);
    EXPECT_EQ(find_part(m, "helper-l-eye")->kind, PartKind::eye_left);
    EXPECT_EQ(find_part(m, "helper-r-eye")->kind, PartKind::eye_right);
    EXPECT_EQ(find_part(m, "helper-lower-teeth")->kind, PartKind::teeth_lower);
    EXPECT_EQ(find_part(m, "helper-tongue")->kind, PartKind::tongue);
    // Decimetres, told by the eyes: a 1.7 m body.
    EXPECT_EQ(r.report.unit_source, UnitSource::eye_distance);
    EXPECT_FLOAT_EQ(r.report.metres_per_unit, 0.1f);
    const Box b = box_of(m);
    EXPECT_NEAR(b.max.y - b.min.y, 1.67f, 0.05f);
}

TEST(ModelImportShared, MediapipeMaskIsOneSkinPart) {
    REQUIRE_SHARED("faces/mediapipe-canonical/canonical_face_model.obj");
    const ModelImport r =
        import_face_model(shared("faces/mediapipe-canonical/canonical_face_model.obj"));
    ASSERT_TRUE(r.ok()) << format_diagnostics(r.diagnostics);
    ASSERT_EQ(r.model->parts.size(), 1u);
    EXPECT_EQ(r.model->parts[0].kind, PartKind::skin);
    EXPECT_EQ(r.model->parts[0].positions.size(), 468u);
    EXPECT_EQ(r.report.unit_source, UnitSource::head_height);
    EXPECT_FLOAT_EQ(r.report.metres_per_unit, 0.01f);
}

}  // namespace
}  // namespace mien
