// A face with its own shapes exported with them, and the GLB read back as a face: the same frame.
#include "export/own_shape_targets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <unistd.h>

#include "export/glb_file.h"
#include "face/face_rig_deform.h"
#include "face/gltf_face.h"
#include "face/gltf_shapes.h"
#include "face/landmark_fit.h"
#include "face/mapping_presets.h"
#include "face/model_import.h"
#include "face/point_grid.h"
#include "face/rig_data.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

const std::string kShared = MIEN_SHARED_DIR;

struct ShapedFace {
    FaceModel model;
    FaceRig rig;
    OwnShapes shapes;
};

std::optional<ShapedFace> shaped_face(const std::string& path) {
    ModelImport import = import_face_model(path);
    const SculptedShapesLoad load = load_gltf_shapes(path);
    if (!import.ok() || !load.ok())
        return std::nullopt;
    const FaceLandmarkSource found = landmarks_for_face(*import.model, path, 1.0f);
    const auto preset = choose_mapping_preset(load.shapes->names());
    if (!found.landmarks || !preset)
        return std::nullopt;
    OwnShapesBinding bound = bind_own_shapes(*import.model, *load.shapes,
                                             *mapping_preset(preset->name), preset->name, false);
    if (!bound.ok())
        return std::nullopt;
    FaceRig rig = FaceRig::build(*import.model, *found.landmarks, default_rig_data().data);
    return ShapedFace{std::move(*import.model), std::move(rig), std::move(*bound.shapes)};
}

TEST(OwnShapeTargets, AnExportedFaceReadBackShowsTheSameFrame) {
    if (!fs::exists(kShared + "/faces/ict-facekit/generic_neutral_mesh.obj"))
        GTEST_SKIP() << "../shared/faces/ict-facekit is absent (a clone without ../shared)";
    const fs::path dir =
        fs::temp_directory_path() / ("mien_own_shape_targets_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string first = (dir / "ict.glb").string(), second = (dir / "exported.glb").string();
    ASSERT_TRUE(testing::write_bytes(
        first, testing::glb_bytes(testing::gltf_face(*testing::ict_gltf_meshes(kShared)))));
    const std::optional<ShapedFace> face = shaped_face(first);
    ASSERT_TRUE(face);

    const OwnShapeMorphTargets targets = build_own_shape_targets(face->rig, face->shapes);
    EXPECT_EQ(targets.shape_count, 49u);  // the preset's shapes that ICT has, each once
    EXPECT_EQ(targets.targets[0].name, "browInnerUp_L");
    // The rig's targets for what the shapes leave it: AU11 whole, AU61's eyeball turn alone.
    bool au11 = false;
    for (std::size_t t = targets.shape_count; t < targets.targets.size(); ++t) {
        au11 = au11 || targets.targets[t].name.rfind("AU11", 0) == 0;
        if (targets.targets[t].name == "AU61") {
            for (const MorphTargetPart& p : targets.targets[t].parts)
                EXPECT_NE(face->model.parts[static_cast<std::size_t>(p.part)].kind, PartKind::skin);
        }
    }
    EXPECT_TRUE(au11);
    {
        std::ostringstream out;
        std::string error;
        ASSERT_TRUE(write_glb(out, GlbScene(face->model, targets.targets), error)) << error;
        ASSERT_TRUE(testing::write_bytes(second, out.str()));
    }
    const std::optional<ShapedFace> back = shaped_face(second);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->shapes.shapes.size(), face->shapes.shapes.size());

    AuFrame frame;  // AUs of the shapes only: the re-imported face's rig is carried afresh
    frame.set(1, Side::both, 0.6f);
    frame.set(6, Side::both, 0.8f);
    frame.set(12, Side::left, 1.0f);
    frame.set(12, Side::right, 0.7f);
    frame.set(26, Side::both, 0.5f);
    frame.set(45, Side::left, 0.9f);
    Pose a = make_pose(face->rig), b = make_pose(back->rig);
    deform_with_own_shapes(face->rig, face->shapes, frame, a);
    deform_with_own_shapes(back->rig, back->shapes, frame, b);
    std::vector<glm::vec3> rest, posed;
    for (std::size_t p = 0; p < face->model.parts.size(); ++p) {
        rest.insert(rest.end(), face->model.parts[p].positions.begin(),
                    face->model.parts[p].positions.end());
        posed.insert(posed.end(), a.positions[p].begin(), a.positions[p].end());
    }
    const PointGrid grid(rest);
    float largest = 0.0f, moved = 0.0f;
    std::size_t compared = 0;
    for (std::size_t p = 0; p < back->model.parts.size(); ++p) {
        for (std::size_t v = 0; v < back->model.parts[p].positions.size(); ++v) {
            const std::int64_t at = grid.nearest(back->model.parts[p].positions[v], 1e-5f);
            ASSERT_GE(at, 0);
            const auto i = static_cast<std::size_t>(at);
            largest = std::max(largest, glm::distance(posed[i], b.positions[p][v]));
            moved = std::max(moved, glm::distance(posed[i], rest[i]));
            ++compared;
        }
    }
    // The import leaves out vertices no triangle uses (the scleras' opened corneas: docs/face.md),
    // so the second import has a few hundred fewer; every one it has is compared.
    EXPECT_GT(compared, rest.size() * 95 / 100);
    EXPECT_GT(moved, 0.005f);   // the frame moves the face by millimetres
    EXPECT_LT(largest, 1e-5f);  // and the exported face the same, to a hundredth of a mm
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mien
