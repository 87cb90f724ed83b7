#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>
#include <string>

#include <unistd.h>

#include "face/gltf_face.h"
#include "face/gltf_shapes.h"
#include "face/landmark_fit.h"
#include "face/mapping_presets.h"
#include "face/model_import.h"
#include "face/own_shapes.h"
#include "face/rig_data.h"
#include "facs/action_unit.h"

// A face driven by its own shapes (face/own_shapes.h): ICT FaceKit's neutral and its 57 shapes as
// a GLB composed here (tests/face/gltf_face.h), as `--face ict.glb` reads it. Timed: reading the
// GLB's targets and binding them through the ARKit preset (what --face adds to Assimp's import and
// the landmark fit), and one frame's positions by the shapes against the rig alone, with every AU
// the preset maps active (all 49 shapes at once) and with a typical frame of 8 AUs.
// docs/performance.md ("A face's own shapes") records the figures. Skipped without ../shared.

namespace {

struct Ict {
    std::string glb;
    mien::FaceModel model;
    mien::FaceRig rig;
    mien::OwnShapes shapes;
};

const Ict* ict() {
    static const std::optional<Ict> face = []() -> std::optional<Ict> {
        const auto meshes = mien::testing::ict_gltf_meshes(MIEN_SHARED_DIR);
        if (!meshes)
            return std::nullopt;
        const std::string glb = (std::filesystem::temp_directory_path() /
                                 ("mien_bench_own_shapes_" + std::to_string(::getpid()) + ".glb"))
                                    .string();
        mien::testing::write_bytes(glb,
                                   mien::testing::glb_bytes(mien::testing::gltf_face(*meshes)));
        mien::ModelImport import = mien::import_face_model(glb);
        const mien::SculptedShapesLoad load = mien::load_gltf_shapes(glb);
        if (!import.ok() || !load.ok())
            return std::nullopt;
        const auto found = mien::landmarks_for_face(*import.model, glb, 1.0f);
        if (!found.landmarks)
            return std::nullopt;
        mien::OwnShapesBinding bound = mien::bind_own_shapes(
            *import.model, *load.shapes, *mien::mapping_preset("arkit"), "arkit", false);
        mien::FaceRig rig =
            mien::FaceRig::build(*import.model, *found.landmarks, mien::default_rig_data().data);
        return Ict{glb, std::move(*import.model), std::move(rig), std::move(*bound.shapes)};
    }();
    return face ? &*face : nullptr;
}

mien::AuFrame every_mapped_au() {
    mien::AuFrame frame;
    for (int au : mien::mapping_preset("arkit")->aus())
        frame.set(au, mien::Side::both, 0.5f);
    return frame;
}

mien::AuFrame eight_aus() {
    mien::AuFrame frame;
    for (int au : {1, 2, 6, 12, 25, 26, 45, 51})
        frame.set(au, mien::Side::both, 0.6f);
    return frame;
}

void BM_IctGlb_ReadTargetsAndBind(benchmark::State& state) {
    const Ict* face = ict();
    if (!face) {
        state.SkipWithError("../shared/faces/ict-facekit is absent");
        return;
    }
    for (auto _ : state) {
        const mien::SculptedShapesLoad load = mien::load_gltf_shapes(face->glb);
        const auto preset = mien::choose_mapping_preset(load.shapes->names());
        mien::OwnShapesBinding bound = mien::bind_own_shapes(
            face->model, *load.shapes, *mien::mapping_preset(preset->name), preset->name, false);
        benchmark::DoNotOptimize(bound.shapes->entries.data());
    }
}

template <bool own>
void deform_frame(benchmark::State& state, const mien::AuFrame& frame) {
    const Ict* face = ict();
    if (!face) {
        state.SkipWithError("../shared/faces/ict-facekit is absent");
        return;
    }
    mien::Pose pose = mien::make_pose(face->rig);
    for (auto _ : state) {
        if constexpr (own)
            mien::deform_with_own_shapes(face->rig, face->shapes, frame, pose);
        else
            mien::deform(face->rig, frame, pose);
        benchmark::DoNotOptimize(pose.positions.data());
    }
}

void BM_IctGlb_OwnShapes_EveryMappedAu(benchmark::State& state) {
    deform_frame<true>(state, every_mapped_au());
}
void BM_IctGlb_RigAlone_EveryMappedAu(benchmark::State& state) {
    deform_frame<false>(state, every_mapped_au());
}
void BM_IctGlb_OwnShapes_8AUs(benchmark::State& state) {
    deform_frame<true>(state, eight_aus());
}
void BM_IctGlb_RigAlone_8AUs(benchmark::State& state) {
    deform_frame<false>(state, eight_aus());
}

}  // namespace

BENCHMARK(BM_IctGlb_ReadTargetsAndBind)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IctGlb_OwnShapes_EveryMappedAu)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctGlb_RigAlone_EveryMappedAu)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctGlb_OwnShapes_8AUs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctGlb_RigAlone_8AUs)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    if (const Ict* face = ict())
        std::filesystem::remove(face->glb);
    return 0;
}
