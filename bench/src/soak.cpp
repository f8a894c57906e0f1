// `fluid-bench soak` (see soak.h).
#include "soak.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "csv_table.h"
#include "heap_usage.h"
#include "plot.h"
#include "scenes/energy.h"
#include "scenes/scene_registry.h"

namespace bench {

SoakResult runSoak(const SoakOptions& o) {
    SoakResult result;
    scenes::SceneOptions options;
    options.particles = o.particles;
    auto created = scenes::createScene("soak_tank", options);
    if (!created) {
        result.error = created.status.message();
        return result;
    }
    scenes::Scene& scene = *created.value;
    scene.planSteps(o.steps);
    const int settleSteps = scenes::framesFor(o.settleSeconds, options.dt);
    const double g = std::fabs(scenes::Scene::kGravity);
    double msSince = 0.0;
    for (int step = 1; step <= o.steps; ++step) {
        const fluid::Status status = scene.step();
        if (!status) {
            result.error = status.message();
            break;
        }
        msSince += scene.lastStepMilliseconds();
        const bool sample = step % o.every == 0 || step == settleSteps || step == o.steps;
        // The energy is cheap enough to watch every frame during the settle stretch (its peak matters).
        if (step > settleSteps && !sample) continue;
        const scenes::Energy e = scenes::measureEnergy(scene.world(), scene.box2dWorld(), g, scene.energyReference());
        if (!std::isfinite(e.total())) result.finite = false;
        if (step <= settleSteps) result.settledEnergyPeak = std::max(result.settledEnergyPeak, e.total());
        else result.energyPeak = std::max(result.energyPeak, e.total());
        if (step == settleSteps) result.settledHeap = heapBytesInUse();
        if (!sample) continue;
        SoakSample s;
        s.step = step;
        s.time = scene.world().time();
        s.energy = e.total();
        s.kinetic = e.kinetic();
        s.heapBytes = heapBytesInUse();
        s.escaped = scene.measures().lastEscaped();
        s.insideBodies = scene.lastInsideBodies();
        const int since = result.samples.empty() ? step : step - result.samples.back().step;
        s.msPerStep = msSince / since;
        msSince = 0.0;
        result.samples.push_back(s);
        std::fprintf(stderr, "  step %d/%d  t %.0f s  energy %.1f J/m  heap %.1f MB  %.2f ms/step\n", step, o.steps,
                     s.time, s.energy, s.heapBytes / 1e6, s.msPerStep);
        if (!result.finite) break;
    }
    result.finalHeap = heapBytesInUse();
    result.finite = result.finite && scene.measures().finite();
    result.maxEscaped = scene.measures().maxEscaped();
    result.maxInsideBodies = scene.maxInsideBodies();
    if (result.settledHeap == 0.0) result.settledHeap = result.finalHeap;
    return result;
}

bool reportSoak(const SoakResult& r, const std::string& out, const MachineInfo& machine, bool check) {
    CsvTable table({"step", "time_s", "energy", "kinetic", "heap_bytes", "escaped", "inside_bodies", "ms_per_step"});
    for (const SoakSample& s : r.samples)
        table.row().cell(s.step).cell(s.time, 6).cell(s.energy, 6).cell(s.kinetic, 6).cell(s.heapBytes, 10)
            .cell(s.escaped).cell(s.insideBodies).cell(s.msPerStep, 4);
    std::cout << table.format();
    std::printf("soak: %s; finite %s, escaped %d, inside bodies %d, energy peak %.1f after settling vs %.1f in "
                "it (bounded %s), heap %.2f MB -> %.2f MB (flat %s)\n",
                r.passed() ? "passed" : "FAILED", r.finite ? "yes" : "no", r.maxEscaped, r.maxInsideBodies,
                r.energyPeak, r.settledEnergyPeak, r.energyBounded() ? "yes" : "no", r.settledHeap / 1e6,
                r.finalHeap / 1e6, r.memoryFlat() ? "yes" : "no");
    if (check) {
        if (!r.error.empty()) std::printf("FAIL soak: step failed: %s\n", r.error.c_str());
        if (!r.finite) std::printf("FAIL soak: non-finite state\n");
        if (r.maxEscaped) std::printf("FAIL soak: %d particles escaped\n", r.maxEscaped);
        if (r.maxInsideBodies) std::printf("FAIL soak: %d particles inside bodies\n", r.maxInsideBodies);
        if (!r.energyBounded()) std::printf("FAIL soak: energy grew past its settled peak by more than 10%%\n");
        if (!r.memoryFlat()) std::printf("FAIL soak: heap grew by more than 1%%\n");
    }
    if (makeFolder(out)) {
        const std::string csv = out + "/soak.csv";
        if (table.writeCsv(csv, "fluid-bench soak: soak_tank long run (issue 5)", machine)) {
            std::ostringstream s;
            s << "set terminal pngcairo size 1200,450 font ',10' noenhanced\nset output '" << out << "/soak.png'\n"
              << "set datafile separator ','\nset multiplot layout 1,2 title 'fluid-bench soak: soak_tank'\n"
              << "set grid\nset xlabel 'simulated time [s]'\nset ylabel 'J per metre of depth'\n"
              << "plot '" << csv << "' using 2:3 with lines title 'mechanical energy', '' using 2:4 with lines title 'kinetic'\n"
              << "set ylabel 'MB'\nplot '" << csv << "' using 2:($5/1e6) with lines title 'heap in use'\n"
              << "unset multiplot\n";
            runGnuplot(s.str(), out + "/soak.gnuplot");
        }
    }
    return r.passed();
}

}  // namespace bench
