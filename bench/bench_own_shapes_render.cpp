#include <benchmark/benchmark.h>

#include "ict_own_shapes.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include "face/gltf_face.h"
#include "face/gltf_shapes.h"
#include "face/landmark_fit.h"
#include "face/mapping_presets.h"
#include "face/model_import.h"
#include "face/own_shapes.h"
#include "face/rig_data.h"
#include "render/camera.h"
#include "render/headless_renderer.h"
#include "render/lights.h"

// A frame of the player with ICT FaceKit driven by its own shapes (a GLB composed here from
// ../shared, as `--face ict.glb` reads it): the face deformed by its shapes for a frame that
// changes every time (a smile, a blink and the jaw going up and down, as speech moves them), then
// drawn offscreen at 1280x720 with llvmpipe, one sample per pixel and the player's quality while
// the face moves (RenderQuality::interactive: a 512² shadow map drawn every other frame), pipelined
// as `render` and the player pipeline their frames (render_next), read back. Against the same
// with the carried rig alone. Wall time is the figure on an idle machine (llvmpipe rasterises on
// its own threads; 16.7 ms a frame is 60 fps); cpu_ms_all_threads, the CPU of every thread per
// frame, on a loaded one. docs/performance.md ("A face's own shapes") records the figures.
// Skipped without ../shared or without an offscreen OpenGL context.

namespace {

// CPU time of every thread of the process (llvmpipe's rasterisers included), seconds.
double process_cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec / 1e6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

const IctOwnShapes* ict() {
    static const std::optional<IctOwnShapes> face = [] {
        const std::string glb =
            (std::filesystem::temp_directory_path() /
             ("mien_bench_own_shapes_render_" + std::to_string(::getpid()) + ".glb"))
                .string();
        std::optional<IctOwnShapes> loaded = load_ict_own_shapes(glb);
        std::filesystem::remove(glb);
        return loaded;
    }();
    return face ? &*face : nullptr;
}

// Frame `i` of a moving face: every frame differs, as in a performance.
mien::AuFrame moving_frame(int i) {
    const float t = static_cast<float>(i) / 60.0f;
    mien::AuFrame frame;
    frame.set(12, mien::Side::both, 0.5f + 0.4f * std::sin(t));
    frame.set(6, mien::Side::both, 0.4f + 0.3f * std::sin(t));
    frame.set(1, mien::Side::both, 0.3f + 0.3f * std::sin(2 * t));
    frame.set(25, mien::Side::both, 0.5f + 0.5f * std::sin(9 * t));
    frame.set(26, mien::Side::both, 0.4f + 0.4f * std::sin(9 * t));
    frame.set(45, mien::Side::both, i % 90 < 6 ? 1.0f : 0.0f);
    frame.set(51, mien::Side::both, 0.2f * std::sin(t));
    return frame;
}

template <bool own>
void BM_IctFrame1280x720(benchmark::State& state) {
    const IctOwnShapes* face = ict();
    if (!face) {
        state.SkipWithError("../shared/faces/ict-facekit is absent");
        return;
    }
    std::vector<mien::Diagnostic> diagnostics;
    const std::unique_ptr<mien::HeadlessRenderer> renderer =
        mien::HeadlessRenderer::create(diagnostics);
    if (!renderer) {
        state.SkipWithError("no offscreen OpenGL context");
        return;
    }
    renderer->set_model(face->model);
    // The player's quality while the face moves (src/app/player.cpp).
    renderer->renderer().set_quality(mien::RenderQuality::interactive());
    mien::StillOptions options;
    options.width = 1280;
    options.height = 720;
    options.samples = 1;
    options.supersample = 1;
    mien::Pose pose = mien::make_pose(face->rig);
    const mien::Camera camera = mien::frame_view(mien::head_bounds(face->model, pose),
                                                 mien::ViewPreset::front, 1280.0f / 720.0f);
    const mien::Lights lights = mien::studio_lights(camera);
    int i = 0;
    // llvmpipe compiles its shaders at their first draws, and the first frames make the shadow
    // maps and the background: a second's work that a player pays once, not per frame.
    for (; i < 20; ++i) {
        mien::deform(face->rig, moving_frame(i), pose);
        renderer->set_pose(pose);
        benchmark::DoNotOptimize(renderer->render_next(options, camera, lights));
    }
    const double cpu_before = process_cpu_seconds();
    for (auto _ : state) {
        const mien::AuFrame frame = moving_frame(i++);
        if constexpr (own)
            mien::deform_with_own_shapes(face->rig, face->shapes, frame, pose);
        else
            mien::deform(face->rig, frame, pose);
        renderer->set_pose(pose);
        const std::optional<mien::Image> drawn = renderer->render_next(options, camera, lights);
        benchmark::DoNotOptimize(drawn);
    }
    renderer->finish_sequence();
    // What a frame costs the machine, all threads together: on a loaded machine the wall time
    // says more about the other tenants than about mien.
    state.counters["cpu_ms_all_threads"] = benchmark::Counter(
        (process_cpu_seconds() - cpu_before) * 1e3 / static_cast<double>(state.iterations()));
}

}  // namespace

BENCHMARK_TEMPLATE(BM_IctFrame1280x720, true)
    ->Name("BM_IctFrame1280x720_OwnShapes")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK_TEMPLATE(BM_IctFrame1280x720, false)
    ->Name("BM_IctFrame1280x720_RigAlone")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

BENCHMARK_MAIN();
