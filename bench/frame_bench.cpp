// Wall time of one 1/60 s frame (all its substeps) of the shared scenes at several particle counts,
// after the scene has run one second. Run: <build>/bin/fluid-microbench (Release build).
#include <benchmark/benchmark.h>

#include <string>

#include "scenes/scene_registry.h"

namespace {

void frame(benchmark::State& state, const std::string& sceneName) {
    scenes::SceneOptions options;
    options.particles = static_cast<int>(state.range(0));
    auto created = scenes::createScene(sceneName, options);
    if (!created) {
        state.SkipWithError(created.status.message().c_str());
        return;
    }
    scenes::Scene& scene = *created.value;
    for (int k = 0; k < 60; ++k) scene.step();  // warm up: one simulated second
    int substeps = 0;
    for (auto _ : state) {
        scene.step();
        substeps += scene.world().profile().substeps;
    }
    state.counters["particles"] = scene.world().particleCount();
    state.counters["substeps"] = benchmark::Counter(substeps, benchmark::Counter::kAvgIterations);
}

}  // namespace

BENCHMARK_CAPTURE(frame, dam_break, std::string("dam_break"))->Arg(5000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(frame, pool_at_rest, std::string("pool_at_rest"))->Arg(5000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(frame, floating_crates, std::string("floating_crates"))->Arg(5000)->Arg(20000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
