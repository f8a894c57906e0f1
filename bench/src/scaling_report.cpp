// Tables, CSV and plot of `fluid-bench scaling` (see scaling_report.h).
#include "scaling_report.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>

#include "csv_table.h"
#include "plot.h"

namespace bench {
namespace {

std::string plotScript(const std::string& csv, const std::string& png) {
    std::ostringstream s;
    s << "set terminal pngcairo size 1200,500 font ',10' noenhanced\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\n"
      << "set multiplot layout 1,2 title 'fluid-bench scaling (filled: 1 thread, open: 2 threads)'\n"
      << "set logscale xy\nset grid\nset key top left\nset xlabel 'particles'\n"
      << "set title 'adaptive substeps: cost of a 1/60 s frame'\nset ylabel 'ms per step'\n"
      << "plot '" << csv << "' using (strcol(1) eq 'dam_break' && $3 == 0 && $4 == 1 ? $5 : 1/0):6 with linespoints pt 7 lc 1 title 'dam_break', \\\n"
      << "     '' using (strcol(1) eq 'floating_crates' && $3 == 0 && $4 == 1 ? $5 : 1/0):6 with linespoints pt 5 lc 2 title 'floating_crates, 20 crates', \\\n"
      << "     '' using (strcol(1) eq 'dam_break' && $3 == 0 && $4 == 2 ? $5 : 1/0):6 with linespoints pt 6 lc 1 notitle, \\\n"
      << "     '' using (strcol(1) eq 'floating_crates' && $3 == 0 && $4 == 2 ? $5 : 1/0):6 with linespoints pt 4 lc 2 notitle\n"
      << "set title 'fixed substeps: cost of one substep'\nset ylabel 'ms per substep'\n"
      << "plot '" << csv << "' using (strcol(1) eq 'dam_break' && $3 > 0 && $4 == 1 ? $5 : 1/0):8 with linespoints pt 7 lc 1 title 'dam_break', \\\n"
      << "     '' using (strcol(1) eq 'floating_crates' && $3 > 0 && $4 == 1 ? $5 : 1/0):8 with linespoints pt 5 lc 2 title 'floating_crates, 20 crates', \\\n"
      << "     '' using (strcol(1) eq 'dam_break' && $3 > 0 && $4 == 2 ? $5 : 1/0):8 with linespoints pt 6 lc 1 notitle, \\\n"
      << "     '' using (strcol(1) eq 'floating_crates' && $3 > 0 && $4 == 2 ? $5 : 1/0):8 with linespoints pt 4 lc 2 notitle, \\\n"
      << "     [5000:100000] x * 1e-4 with lines dt 2 lc rgb 'gray' title 'linear (slope 1)'\n"
      << "unset multiplot\n";
    return s.str();
}

}  // namespace

double substepCostRatio(const std::vector<ScalingPoint>& points, const std::string& scene, int fixedSubsteps,
                        int large, int small, int threads) {
    double big = std::numeric_limits<double>::quiet_NaN(), little = big;
    for (const ScalingPoint& p : points) {
        if (p.scene != scene || p.fixedSubsteps != fixedSubsteps || p.threads != threads || !p.error.empty()) continue;
        if (p.requestedParticles == large) big = p.msPerSubstep;
        if (p.requestedParticles == small) little = p.msPerSubstep;
    }
    return big / little;
}

void reportScaling(const std::vector<ScalingPoint>& points, const std::string& out, const MachineInfo& machine) {
    std::vector<std::string> columns{"scene", "requested", "fixed_substeps", "threads", "particles", "ms_per_step",
                                     "substeps_per_step", "ms_per_substep", "ns_per_particle_substep",
                                     "bytes_per_particle"};
    for (int p = 0; p < fluid::kPassCount; ++p)
        columns.push_back(std::string("ns_") + fluid::passName(static_cast<fluid::Pass>(p)));
    columns.push_back("error");
    CsvTable table(columns);
    for (const ScalingPoint& p : points) {
        table.row().cell(p.scene).cell(p.requestedParticles).cell(p.fixedSubsteps).cell(p.threads).cell(p.particles)
            .cell(p.msPerStep, 4).cell(p.substepsPerStep, 3).cell(p.msPerSubstep, 4)
            .cell(p.nsPerParticleSubstep, 4).cell(p.bytesPerParticle, 4);
        for (int k = 0; k < fluid::kPassCount; ++k) table.cell(p.passNs[k], 3);
        table.cell(p.error);
    }
    std::cout << table.format();
    std::vector<std::string> scenesSeen;
    for (const ScalingPoint& p : points) {
        bool seen = false;
        for (const std::string& s : scenesSeen) seen = seen || s == p.scene;
        if (!seen) scenesSeen.push_back(p.scene);
    }
    for (const std::string& scene : scenesSeen) {
        for (const ScalingPoint& p : points) {
            if (p.scene != scene || p.fixedSubsteps == 0 || p.threads != 1) continue;
            std::printf("%s: 100k/10k cost per substep %.2f at %d fixed substeps, %.2f adaptive (1 thread)\n",
                        scene.c_str(), substepCostRatio(points, scene, p.fixedSubsteps, 100000, 10000, 1),
                        p.fixedSubsteps, substepCostRatio(points, scene, 0, 100000, 10000, 1));
            break;
        }
    }
    // Speed-up of each fixed-substep point over the same point on one thread.
    for (const ScalingPoint& p : points) {
        if (p.fixedSubsteps == 0 || p.threads == 1 || !p.error.empty()) continue;
        for (const ScalingPoint& q : points) {
            if (q.scene == p.scene && q.fixedSubsteps == p.fixedSubsteps && q.threads == 1 &&
                q.requestedParticles == p.requestedParticles && q.error.empty())
                std::printf("%s %d particles: %.1f ns/particle/substep on %d threads, %.2fx over 1 thread\n",
                            p.scene.c_str(), p.particles, p.nsPerParticleSubstep, p.threads,
                            q.nsPerParticleSubstep / p.nsPerParticleSubstep);
        }
    }
    if (!makeFolder(out)) return;
    const std::string csv = out + "/scaling.csv";
    if (!table.writeCsv(csv, "fluid-bench scaling: cost against particle count, 1 and 2 threads (issues 5, 6)", machine)) {
        std::cerr << "fluid-bench: cannot write " << csv << "\n";
        return;
    }
    runGnuplot(plotScript(csv, out + "/scaling.png"), out + "/scaling.gnuplot");
}

}  // namespace bench
