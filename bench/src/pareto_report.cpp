// Tables, CSV, plot and preset choice of `fluid-bench pareto` (see pareto_report.h).
#include "pareto_report.h"

#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>

#include "csv_table.h"
#include "plot.h"

#include <fluid/presets.h>

namespace bench {
namespace {

std::string plotScript(const std::string& csv, const std::string& png) {
    // Columns: 1 label, 2 e, 3 R, 4 cap, 5 particle scale, 6 pool substeps, 7 pool mean, 8 pool max,
    // 9 pool cost, 10 front vs experiment, 11 front vs reference, 12 dam cost, 13 archimedes,
    // 14 crates cost, 15 jelly, 16 jelly cost, 17 drift, 18 zero-g cost, 19 stable, 20 on front.
    std::ostringstream s;
    s << "set terminal pngcairo size 1500,900 font ',10' noenhanced\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\n"
      << "set multiplot layout 2,3 title 'fluid-bench pareto: error against cost (ms of wall time per simulated second, one thread)'\n"
      << "set logscale xy\nset grid\nset key top right\nset xlabel 'ms per simulated second'\n"
      << "set title 'compressibility: pool_at_rest, 20k'\nset ylabel 'mean density error'\n"
      << "plot '" << csv << "' using 9:7 with points pt 7 title 'sweep point', "
      << "'' using ($20 == 1 ? $9 : 1/0):7 with points pt 6 ps 2 lc rgb 'red' title 'Pareto front', "
      << "'' using 9:7:1 with labels offset 0,1 font ',7' notitle\n"
      << "set title 'dam-break front, 10k, T <= 3'\nset ylabel 'max relative deviation'\n"
      << "plot '" << csv << "' using 12:10 with points pt 7 title 'vs Koshizuka & Oka 1996', "
      << "'' using 12:11 with points pt 5 title 'vs converged reference run'\n"
      << "set title 'buoyancy: floating_crates, 10k'\nset ylabel 'max Archimedes error'\n"
      << "plot '" << csv << "' using 14:13 with points pt 7 notitle\n"
      << "set title 'elasticity: jelly_drop, 3k'\nset ylabel 'max shape recovery error'\n"
      << "plot '" << csv << "' using 16:15 with points pt 7 notitle\n"
      << "set title 'momentum: zero_gravity, 3k'\nset ylabel 'max momentum drift'\n"
      << "plot '" << csv << "' using 18:17 with points pt 7 notitle\n"
      << "unset multiplot\n";
    return s.str();
}

}  // namespace

double sweepsPerFrame(const ParetoPoint& p) { return p.poolSubsteps * p.solver.relaxationIterations; }

int cheapestStable(const std::vector<ParetoPoint>& points, double maxPoolError) {
    int best = -1;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const ParetoPoint& p = points[k];
        if (p.particleScale != 1.0 || !p.stable || !(p.poolMeanError <= maxPoolError)) continue;
        if (best < 0 || sweepsPerFrame(p) < sweepsPerFrame(points[static_cast<std::size_t>(best)]))
            best = static_cast<int>(k);
    }
    return best;
}

void reportPareto(const std::vector<ParetoPoint>& points, const std::string& out, const MachineInfo& machine) {
    CsvTable table({"label", "target_density_error", "relaxation_iterations", "max_substeps", "particle_scale", "pool_substeps",
                    "pool_mean_error", "pool_max_error", "pool_ms_per_s", "front_vs_experiment",
                    "front_vs_reference", "dam_ms_per_s", "archimedes_error", "crates_ms_per_s", "jelly_error",
                    "jelly_ms_per_s", "momentum_drift", "zero_gravity_ms_per_s", "stable", "on_pool_front",
                    "problems"});
    for (const ParetoPoint& p : points) {
        table.row().cell(p.label).cell(double(p.solver.targetDensityError)).cell(p.solver.relaxationIterations)
            .cell(p.solver.maxSubsteps).cell(p.particleScale, 3).cell(p.poolSubsteps, 3).cell(p.poolMeanError, 4).cell(p.poolMaxError, 4)
            .cell(p.poolCost, 4).cell(p.frontVsExperiment, 3).cell(p.frontVsReference, 3).cell(p.damCost, 4)
            .cell(p.archimedesError, 3).cell(p.cratesCost, 4).cell(p.jellyError, 3).cell(p.jellyCost, 4)
            .cell(p.momentumDrift, 3).cell(p.zeroGravityCost, 4).cell(p.stable ? 1 : 0).cell(p.onPoolFront ? 1 : 0)
            .cell(p.problems);
    }
    std::cout << table.format();
    const char* names[3] = {"fast", "balanced", "accurate"};
    const double limits[3] = {std::numeric_limits<double>::infinity(), 0.02, 0.005};
    for (int k = 0; k < 3; ++k) {
        const int i = cheapestStable(points, limits[k]);
        if (i < 0) {
            std::printf("preset %s: no stable point qualifies\n", names[k]);
            continue;
        }
        const ParetoPoint& p = points[static_cast<std::size_t>(i)];
        fluid::SolverPreset preset = fluid::SolverPreset::fast;
        fluid::presetFromName(names[k], preset);
        const fluid::SolverDef library = fluid::solverPreset(preset);
        const bool same = library.targetDensityError == p.solver.targetDensityError &&
                          library.relaxationIterations == p.solver.relaxationIterations &&
                          library.maxSubsteps == p.solver.maxSubsteps;
        std::printf("preset %s: %s (pool 20k: mean density error %.2f%%, %.0f ms per simulated second, %.1f "
                    "substeps per frame, %.1f relaxation sweeps; dam front %.3f vs experiment); fluid::solverPreset %s\n",
                    names[k], p.label.c_str(), 100.0 * p.poolMeanError, p.poolCost, p.poolSubsteps,
                    sweepsPerFrame(p), p.frontVsExperiment, same ? "matches" : "DIFFERS: update fluid/src/presets.cpp");
    }
    if (!makeFolder(out)) return;
    const std::string csv = out + "/pareto.csv";
    if (!table.writeCsv(csv, "fluid-bench pareto: run time against error, one thread (issue 5)", machine)) {
        std::cerr << "fluid-bench: cannot write " << csv << "\n";
        return;
    }
    runGnuplot(plotScript(csv, out + "/pareto.png"), out + "/pareto.gnuplot");
}

}  // namespace bench
