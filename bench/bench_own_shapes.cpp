#include <benchmark/benchmark.h>

#include "ict_own_shapes.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include "blend/arkit_shapes.h"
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
// And a GLB of the size the issue names, composed here too: 50,176 vertices (a 224 x 224 grid,
// 99,458 triangles) with ARKit's 52 shapes as dense targets (every vertex moves in every
// target, 31 MB), read and bound as --face reads it (Assimp's import of the mesh, tinygltf's of
// the targets, the preset chosen by their names, every vertex bound); the landmark fit, which a
// flat grid cannot have, is left out.
// docs/performance.md ("A face's own shapes") records the figures. The ICT ones are skipped
// without ../shared.

namespace {

const IctOwnShapes* ict() {
    static const std::optional<IctOwnShapes> face = [] {
        const std::string glb = (std::filesystem::temp_directory_path() /
                                 ("mien_bench_own_shapes_" + std::to_string(::getpid()) + ".glb"))
                                    .string();
        std::optional<IctOwnShapes> loaded = load_ict_own_shapes(glb);
        return loaded;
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
    const IctOwnShapes* face = ict();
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
    const IctOwnShapes* face = ict();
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

// CPU time of every thread of the process (Assimp's included), seconds.
double process_cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec / 1e6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// The 50k-vertex, 52-target GLB, written once.
const std::string& large_glb() {
    static const std::string path = [] {
        constexpr int kSide = 224;
        mien::testing::GltfMeshSpec mesh;
        mesh.name = "M_Face";
        for (int y = 0; y < kSide; ++y) {
            for (int x = 0; x < kSide; ++x)
                mesh.positions.emplace_back(x * 0.001f - 0.11f, y * 0.001f - 0.11f,
                                            0.02f * std::sin(x * 0.03f) * std::cos(y * 0.03f));
        }
        for (int y = 0; y + 1 < kSide; ++y) {
            for (int x = 0; x + 1 < kSide; ++x) {
                const auto at = [&](int dx, int dy) {
                    return static_cast<std::uint32_t>((y + dy) * kSide + x + dx);
                };
                mesh.indices.insert(mesh.indices.end(),
                                    {at(0, 0), at(1, 0), at(1, 1), at(0, 0), at(1, 1), at(0, 1)});
            }
        }
        std::size_t k = 0;
        for (std::string_view name : mien::arkit_shape_names()) {
            mien::testing::GltfTargetSpec target;
            target.name = std::string(name);
            target.sparse = false;
            for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
                const float phase = static_cast<float>(k) + static_cast<float>(v) * 1e-3f;
                target.deltas.emplace_back(v, glm::vec3(0.0f, 0.0f, 0.002f * std::sin(phase)));
            }
            mesh.targets.push_back(std::move(target));
            ++k;
        }
        const std::string glb = (std::filesystem::temp_directory_path() /
                                 ("mien_bench_large_glb_" + std::to_string(::getpid()) + ".glb"))
                                    .string();
        mien::testing::write_bytes(glb, mien::testing::glb_bytes(mien::testing::gltf_face({mesh})));
        return glb;
    }();
    return path;
}

void BM_Glb50kVertices52Targets_ImportReadTargetsAndBind(benchmark::State& state) {
    const std::string& glb = large_glb();
    std::size_t vertices = 0, shapes = 0;
    const double cpu_before = process_cpu_seconds();
    for (auto _ : state) {
        mien::ModelImport import = mien::import_face_model(glb);
        const mien::SculptedShapesLoad load = mien::load_gltf_shapes(glb);
        if (!import.ok() || !load.ok()) {
            state.SkipWithError("the composed GLB did not load");
            return;
        }
        const auto preset = mien::choose_mapping_preset(load.shapes->names());
        mien::OwnShapesBinding bound = mien::bind_own_shapes(
            *import.model, *load.shapes, *mien::mapping_preset(preset->name), preset->name, false);
        if (!bound.ok()) {
            state.SkipWithError("the composed GLB's shapes did not bind");
            return;
        }
        vertices = bound.shapes->model_vertices;
        shapes = load.shapes->names().size();
        benchmark::DoNotOptimize(bound.shapes->entries.data());
    }
    state.counters["cpu_ms_all_threads"] = benchmark::Counter(
        (process_cpu_seconds() - cpu_before) * 1e3 / static_cast<double>(state.iterations()));
    state.counters["vertices"] = static_cast<double>(vertices);
    state.counters["targets"] = static_cast<double>(shapes);
}

void BM_Glb50kVertices52Targets_ReadTargetsOnly(benchmark::State& state) {
    const std::string& glb = large_glb();
    for (auto _ : state) {
        const mien::SculptedShapesLoad load = mien::load_gltf_shapes(glb);
        benchmark::DoNotOptimize(load.shapes->names().data());
    }
}

}  // namespace

BENCHMARK(BM_Glb50kVertices52Targets_ImportReadTargetsAndBind)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Glb50kVertices52Targets_ReadTargetsOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IctGlb_ReadTargetsAndBind)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IctGlb_OwnShapes_EveryMappedAu)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctGlb_RigAlone_EveryMappedAu)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctGlb_OwnShapes_8AUs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IctGlb_RigAlone_8AUs)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    if (const IctOwnShapes* face = ict())
        std::filesystem::remove(face->glb);
    std::filesystem::remove(large_glb());
    return 0;
}
