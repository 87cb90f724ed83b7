#pragma once

#include <optional>
#include <string>

#include "face/face_rig_build.h"
#include "face/gltf_face.h"
#include "face/gltf_shapes.h"
#include "face/landmark_fit.h"
#include "face/mapping_presets.h"
#include "face/model_import.h"
#include "face/own_shapes.h"
#include "face/rig_data.h"

// ICT FaceKit as `--face ict.glb` reads it, for the own-shapes benchmarks: its GLB composed from
// ../shared at `glb` (tests/face/gltf_face.h), imported with Assimp, its targets read with
// tinygltf and bound through the ARKit preset, the carried rig built on its landmarks. None
// without ../shared.
struct IctOwnShapes {
    std::string glb;
    mien::FaceModel model;
    mien::FaceRig rig;
    mien::OwnShapes shapes;
};

inline std::optional<IctOwnShapes> load_ict_own_shapes(const std::string& glb) {
    if (!mien::testing::write_ict_glb(MIEN_SHARED_DIR, glb))
        return std::nullopt;
    mien::ModelImport import = mien::import_face_model(glb);
    const mien::SculptedShapesLoad load = mien::load_gltf_shapes(glb);
    if (!import.ok() || !load.ok())
        return std::nullopt;
    const auto found = mien::landmarks_for_face(*import.model, glb, 1.0f);
    if (!found.landmarks)
        return std::nullopt;
    mien::OwnShapesBinding bound = mien::bind_own_shapes(
        *import.model, *load.shapes, *mien::mapping_preset("arkit"), "arkit", false);
    if (!bound.ok())
        return std::nullopt;
    mien::FaceRig rig =
        mien::FaceRig::build(*import.model, *found.landmarks, mien::default_rig_data().data);
    return IctOwnShapes{glb, std::move(*import.model), std::move(rig), std::move(*bound.shapes)};
}
