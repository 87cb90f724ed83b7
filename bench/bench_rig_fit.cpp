#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "face/face_rig.h"
#include "face/ict_head.h"
#include "face/rig_fit.h"
#include "face/sculpted_shapes.h"
#include "face/shape_mapping.h"

// The rig fit (face/rig_fit.h) on ICT FaceKit's head against its own sculpted shapes through
// assets/mappings/arkit.txt: one AU (AU12, two mirrored terms) and every AU the mapping names,
// as `mien rig fit --face ICT --shapes ... --mapping arkit.txt` does. Reading the shapes is not
// timed. Figures: docs/performance.md, "Rig fit".
namespace {

struct Ict {
    mien::testing::IctHead head;
    mien::SculptedShapes shapes;
    mien::ShapeMapping mapping;
    std::optional<mien::FaceRig> rig;
};

const Ict* ict() {
    static const std::optional<Ict> loaded = []() -> std::optional<Ict> {
        auto head = mien::testing::load_ict_head(MIEN_SHARED_DIR);
        const std::string dir = std::string(MIEN_SHARED_DIR) + "/faces/ict-facekit";
        auto shapes =
            mien::load_sculpted_shapes(dir + "/generic_neutral_mesh.obj", dir + "/shapes", 0.01f);
        auto mapping =
            mien::load_shape_mapping(std::string(MIEN_SOURCE_DIR) + "/assets/mappings/arkit.txt");
        if (!head || !shapes.ok() || !mapping.ok())
            return std::nullopt;
        Ict out{std::move(*head), std::move(*shapes.shapes), std::move(mapping.mapping), {}};
        out.rig =
            mien::FaceRig::build(out.head.model, out.head.landmarks, mien::default_rig_data().data);
        return out;
    }();
    return loaded ? &*loaded : nullptr;
}

void fit(benchmark::State& state, bool all) {
    const Ict* head = ict();
    if (!head) {
        state.SkipWithError("../shared/faces/ict-facekit is absent");
        return;
    }
    const std::vector<int> aus = all ? head->mapping.aus() : std::vector<int>{12};
    std::vector<mien::DisplacementTarget> targets;
    for (int au : aus)
        targets.push_back(mien::shapes_target(head->mapping, head->shapes, au));
    int fitted = 0;
    for (auto _ : state) {
        fitted = 0;
        for (const mien::DisplacementTarget& t : targets) {
            const mien::AuFit f = mien::fit_au(*head->rig, t);
            fitted += f.report.fitted_anything ? 1 : 0;
            benchmark::DoNotOptimize(f.data.terms.data());
        }
    }
    state.counters["aus_fitted"] = fitted;
}

void BM_IctHead_RigFit_AU12(benchmark::State& state) {
    fit(state, false);
}
void BM_IctHead_RigFit_AllMappedAUs(benchmark::State& state) {
    fit(state, true);
}

}  // namespace

BENCHMARK(BM_IctHead_RigFit_AU12)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_IctHead_RigFit_AllMappedAUs)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
