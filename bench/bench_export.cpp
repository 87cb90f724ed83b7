// Export cost (docs/performance.md, "Export"): what `mien export scripts/demo.mien` spends
// beyond loading the script (BM_LoadPerformanceFile in bench_speech) and making the head.
//   BM_BuildAuMorphTargets  the default head's rig as morph targets (three deformations per AU)
//   BM_SampleWeights        the demo's AU frames at 30 fps and their target weights
//   BM_DropRedundantKeys    --tolerance 0.002 on those weights
//   BM_WriteGlb             the GLB of the demo, in memory
// BM_WriteGlb's counters: `glb_MB`, the file's size, and `keys`. BM_SampleWeights's counter
// `max_error_mm` is the largest distance, over every 5th frame of the demo, between a vertex of
// the morphed head (rest + Σ weight · target) and mien's own deformation of that frame;
// `still_head_mm` the same with the head's own motions (AU51-58) left out of the frames.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>

#include <glm/geometric.hpp>

#include "export/au_morph_targets.h"
#include "export/glb_file.h"
#include "face/default_head.h"
#include "face/face_rig.h"
#include "face/face_rig_deform.h"
#include "perform/perform.h"

namespace {

using namespace mien;

constexpr double kFps = 30;

const FaceRig& rig() {
    static const FaceRig r =
        FaceRig::build(default_head().model, default_head().landmarks, default_rig_data().data);
    return r;
}

const AuMorphTargets& targets() {
    static const AuMorphTargets t = build_au_morph_targets(rig());
    return t;
}

const PerformResult& demo() {
    static const PerformResult file =
        perform_file(std::string(MIEN_SOURCE_DIR) + "/scripts/demo.mien");
    return file;
}

std::vector<AuFrame> demo_frames() {
    return sample_frames(demo().sampler(), demo().performance.duration(), kFps);
}

void BM_BuildAuMorphTargets(benchmark::State& state) {
    rig();
    for (auto _ : state)
        benchmark::DoNotOptimize(build_au_morph_targets(rig()));
    state.counters["targets"] = static_cast<double>(targets().targets.size());
}
BENCHMARK(BM_BuildAuMorphTargets)->Unit(benchmark::kMillisecond);

float morph_error(const AuFrame& frame, Pose& pose) {
    deform_positions(rig(), frame, pose);
    std::vector<float> weights(targets().targets.size());
    au_target_weights(targets(), frame, weights);
    std::vector<std::vector<glm::vec3>> morphed = rig().rest_positions;
    for (std::size_t t = 0; t < weights.size(); ++t) {
        if (weights[t] == 0.0f)
            continue;
        for (const MorphTargetPart& p : targets().targets[t].parts) {
            for (std::size_t k = 0; k < p.vertices.size(); ++k)
                morphed[p.part][p.vertices[k]] += weights[t] * p.position_deltas[k];
        }
    }
    float worst = 0.0f;
    for (std::size_t p = 0; p < morphed.size(); ++p) {
        for (std::size_t i = 0; i < morphed[p].size(); ++i)
            worst = std::max(worst, glm::distance(morphed[p][i], pose.positions[p][i]));
    }
    return worst;
}

void BM_SampleWeights(benchmark::State& state) {
    targets();
    demo();
    for (auto _ : state) {
        const std::vector<AuFrame> frames = demo_frames();
        benchmark::DoNotOptimize(au_weight_track(targets(), frames, kFps));
    }
    const std::vector<AuFrame> frames = demo_frames();
    Pose pose = make_pose(rig());
    float worst = 0.0f, worst_still_head = 0.0f;
    for (std::size_t k = 0; k < frames.size(); k += 5) {
        worst = std::max(worst, morph_error(frames[k], pose));
        AuFrame still = frames[k];  // the head's own motions (AU51-58) left out
        for (int au = 51; au <= 58; ++au) {
            if (au_slot(au) >= 0)
                still.set(au, Side::both, 0.0f);
        }
        worst_still_head = std::max(worst_still_head, morph_error(still, pose));
    }
    state.counters["frames"] = static_cast<double>(frames.size());
    state.counters["max_error_mm"] = worst * 1e3;
    state.counters["still_head_mm"] = worst_still_head * 1e3;
}
BENCHMARK(BM_SampleWeights)->Unit(benchmark::kMillisecond);

void BM_DropRedundantKeys(benchmark::State& state) {
    const WeightTrack track = au_weight_track(targets(), demo_frames(), kFps);
    std::size_t kept = 0;
    for (auto _ : state)
        kept = drop_redundant_keys(track, 0.002f).key_count();
    state.counters["keys"] = static_cast<double>(kept);
    state.counters["of"] = static_cast<double>(track.key_count());
}
BENCHMARK(BM_DropRedundantKeys)->Unit(benchmark::kMillisecond);

void BM_WriteGlb(benchmark::State& state) {
    const WeightTrack track = au_weight_track(targets(), demo_frames(), kFps);
    GlbScene scene{default_head().model, targets().targets, &track};
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::ostringstream out;
        std::string error;
        write_glb(out, scene, error);
        bytes = out.str().size();
    }
    state.counters["glb_MB"] = static_cast<double>(bytes) / 1e6;
    state.counters["keys"] = static_cast<double>(track.key_count());
}
BENCHMARK(BM_WriteGlb)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
