#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "face/ict_head.h"
#include "face/landmark_fit.h"
#include "face/model_import.h"
#include "facs/action_unit.h"

// Per-frame deformation of a head by the AU rig: the sparse precomputed path (deform_positions)
// against the seed-style evaluation of every AU at every vertex (deform_positions_naive), and the
// smooth normals recomputed after a deformation. docs/performance.md ("Deformation") records the
// figures. Heads: mien's default head, and ICT FaceKit's 26,719-vertex head with the rig carried
// to it by landmarks (skipped when ../shared is absent): the landmarks its README lists, and the
// landmarks mien's own fit finds on the same head read through Assimp (what `--face` does), whose
// vertex order and support differ. The fit itself is timed too.

namespace {

using mien::AuFrame;
using mien::FaceRig;
using mien::Pose;

const FaceRig& default_rig() {
    static const FaceRig rig = FaceRig::build(
        mien::default_head().model, mien::default_head().landmarks, mien::default_rig_data().data);
    return rig;
}

const FaceRig* ict_rig() {
    static const std::optional<FaceRig> rig = []() -> std::optional<FaceRig> {
        const auto head = mien::testing::load_ict_head(MIEN_SHARED_DIR);
        if (!head)
            return std::nullopt;
        return FaceRig::build(head->model, head->landmarks, mien::default_rig_data().data);
    }();
    return rig ? &*rig : nullptr;
}

std::string ict_path() {
    return std::string(MIEN_SHARED_DIR) + "/faces/ict-facekit/generic_neutral_mesh.obj";
}

const mien::FaceModel* ict_imported() {
    static const std::optional<mien::FaceModel> model = []() -> std::optional<mien::FaceModel> {
        mien::ModelImport import = mien::import_face_model(ict_path());
        return import.model;
    }();
    return model ? &*model : nullptr;
}

const FaceRig* ict_fitted_rig() {
    static const std::optional<FaceRig> rig = []() -> std::optional<FaceRig> {
        const mien::FaceModel* model = ict_imported();
        if (!model)
            return std::nullopt;
        const mien::LandmarkFit fit = mien::fit_landmarks(*model);
        if (!fit.ok())
            return std::nullopt;
        return FaceRig::build(*model, *fit.landmarks, mien::default_rig_data().data);
    }();
    return rig ? &*rig : nullptr;
}

// Eight AUs of an everyday expression mix: brows, cheeks, smile, lips, jaw and a blink.
AuFrame eight_aus() {
    AuFrame f;
    for (int au : {1, 4, 6, 12, 15, 25, 26, 45})
        f.set(au, mien::Side::both, 0.6f);
    return f;
}

AuFrame all_aus() {
    AuFrame f;
    for (const mien::ActionUnit& au : mien::au_catalogue())
        f.set(au.number, mien::Side::both, 0.5f);
    return f;
}

enum class Which { fast, naive, normals };

void run(benchmark::State& state, const FaceRig* rig, const AuFrame& frame, Which which) {
    if (!rig) {
        state.SkipWithError("the ICT head is unavailable: ../shared/faces/ict-facekit is absent");
        return;
    }
    Pose pose = mien::make_pose(*rig);
    mien::deform_positions(*rig, frame, pose);
    for (auto _ : state) {
        switch (which) {
            case Which::fast:
                mien::deform_positions(*rig, frame, pose);
                break;
            case Which::naive:
                mien::deform_positions_naive(*rig, frame, pose);
                break;
            case Which::normals:
                mien::update_normals(*rig, pose);
                break;
        }
        benchmark::DoNotOptimize(pose.positions.data());
        benchmark::ClobberMemory();
    }
    std::size_t vertices = 0;
    for (const auto& p : rig->rest_positions)
        vertices += p.size();
    state.counters["vertices"] = static_cast<double>(vertices);
    state.counters["terms"] = static_cast<double>(rig->terms.size());
    state.counters["entries"] = static_cast<double>(rig->entries.size());
}

void BM_DefaultHead_Positions_8AUs_Fast(benchmark::State& s) {
    run(s, &default_rig(), eight_aus(), Which::fast);
}
void BM_DefaultHead_Positions_8AUs_Naive(benchmark::State& s) {
    run(s, &default_rig(), eight_aus(), Which::naive);
}
void BM_DefaultHead_Positions_AllAUs_Fast(benchmark::State& s) {
    run(s, &default_rig(), all_aus(), Which::fast);
}
void BM_DefaultHead_Positions_AllAUs_Naive(benchmark::State& s) {
    run(s, &default_rig(), all_aus(), Which::naive);
}
void BM_DefaultHead_Normals(benchmark::State& s) {
    run(s, &default_rig(), eight_aus(), Which::normals);
}
void BM_IctHead_Positions_8AUs_Fast(benchmark::State& s) {
    run(s, ict_rig(), eight_aus(), Which::fast);
}
void BM_IctHead_Positions_8AUs_Naive(benchmark::State& s) {
    run(s, ict_rig(), eight_aus(), Which::naive);
}
void BM_IctHead_Positions_AllAUs_Fast(benchmark::State& s) {
    run(s, ict_rig(), all_aus(), Which::fast);
}
void BM_IctHead_Positions_AllAUs_Naive(benchmark::State& s) {
    run(s, ict_rig(), all_aus(), Which::naive);
}
void BM_IctHead_Normals(benchmark::State& s) {
    run(s, ict_rig(), eight_aus(), Which::normals);
}

void BM_IctHeadFitted_Positions_8AUs_Fast(benchmark::State& s) {
    run(s, ict_fitted_rig(), eight_aus(), Which::fast);
}
void BM_IctHeadFitted_Positions_8AUs_Naive(benchmark::State& s) {
    run(s, ict_fitted_rig(), eight_aus(), Which::naive);
}
void BM_IctHeadFitted_Positions_AllAUs_Fast(benchmark::State& s) {
    run(s, ict_fitted_rig(), all_aus(), Which::fast);
}
void BM_IctHeadFitted_Positions_AllAUs_Naive(benchmark::State& s) {
    run(s, ict_fitted_rig(), all_aus(), Which::naive);
}
void BM_IctHeadFitted_Normals(benchmark::State& s) {
    run(s, ict_fitted_rig(), eight_aus(), Which::normals);
}

// Once per --face: mien's head fitted to ICT's (the default head is built before timing).
void BM_IctHead_LandmarkFit(benchmark::State& state) {
    const mien::FaceModel* model = ict_imported();
    if (!model) {
        state.SkipWithError("../shared/faces/ict-facekit is absent");
        return;
    }
    (void)mien::default_head();
    for (auto _ : state) {
        const mien::LandmarkFit fit = mien::fit_landmarks(*model);
        benchmark::DoNotOptimize(fit.landmarks);
    }
}

}  // namespace

BENCHMARK(BM_DefaultHead_Positions_8AUs_Fast)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultHead_Positions_8AUs_Naive)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultHead_Positions_AllAUs_Fast)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultHead_Positions_AllAUs_Naive)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultHead_Normals)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHead_Positions_8AUs_Fast)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHead_Positions_8AUs_Naive)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHead_Positions_AllAUs_Fast)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHead_Positions_AllAUs_Naive)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHead_Normals)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHeadFitted_Positions_8AUs_Fast)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHeadFitted_Positions_8AUs_Naive)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHeadFitted_Positions_AllAUs_Fast)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHeadFitted_Positions_AllAUs_Naive)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHeadFitted_Normals)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctHead_LandmarkFit)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
