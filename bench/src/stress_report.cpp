// Tables, CSV and plot of the stress matrix (see stress_report.h).
#include "stress_report.h"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "csv_table.h"
#include "plot.h"

namespace bench {
namespace {

std::string plotScript(const std::string& csv, const std::string& png, const std::vector<StressCell>& cells) {
    std::vector<std::string> columns;
    for (const StressCell& c : cells) {
        bool known = false;
        for (const std::string& name : columns) known = known || name == c.column;
        if (!known) columns.push_back(c.column);
    }
    std::ostringstream s;
    s << "set terminal pngcairo size 1500,800 font ',10' noenhanced\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\n"
      << "set multiplot layout 2," << (columns.size() + 1) / 2
      << " title 'fluid-bench stress: energy growth above its value once nothing does work (fail above 1%)'\n"
      << "set logscale x 2\nset xrange [20:360]\nset xtics (30, 60, 120, 240)\n"
      << "set xlabel 'frames per second (1/dt)'\nset ylabel 'energy growth [%]'\nset yrange [0:*]\n"
      << "set key top left\nset grid\n";
    for (const std::string& name : columns) {
        s << "set title '" << name << "'\n"
          << "plot 1 with lines dt 2 lc rgb 'red' title '1% limit'";
        for (const char* k : {"0.5", "1", "4"}) {
            s << ", '" << csv << "' using (strcol(1) eq '" << name << "' && $3 == " << k
              << " ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x" << k << "'";
        }
        s << "\n";
    }
    s << "unset multiplot\n";
    return s.str();
}

}  // namespace

int reportStress(const std::vector<StressCell>& cells, const std::string& out, const MachineInfo& machine,
                 bool check) {
    CsvTable table({"column", "frames_per_second", "stiffness_scale", "particles", "frames", "max_substeps",
                    "stiffness_capped", "finite", "escaped", "inside_bodies", "peak_kinetic_over_initial",
                    "energy_growth", "energy_rebound", "wall_s", "result"});
    int failures = 0;
    for (const StressCell& c : cells) {
        table.row()
            .cell(c.column)
            .cell(1.0 / c.dt, 4)
            .cell(double(c.stiffnessScale), 3)
            .cell(c.particles)
            .cell(c.frames)
            .cell(c.maxSubsteps)
            .cell(c.stiffnessCapped)
            .cell(c.finite)
            .cell(c.escaped)
            .cell(c.insideBodies)
            .cell(c.peakKineticRatio, 3)
            .cell(c.energyGrowth, 3)
            .cell(c.rebound, 3)
            .cell(c.wallSeconds, 3)
            .cell(std::string(c.passed() ? "ok" : "FAIL"));
        failures += c.passed() ? 0 : 1;
    }
    std::cout << table.format();
    std::printf("%d of %zu cells pass\n", int(cells.size()) - failures, cells.size());
    if (check) {
        for (const StressCell& c : cells) {
            if (c.passed()) continue;
            std::printf("FAIL %s dt 1/%.0f s stiffness x%g: %s\n", c.column.c_str(), 1.0 / c.dt,
                        double(c.stiffnessScale), c.failure().c_str());
        }
    }
    if (makeFolder(out)) {
        const std::string csv = out + "/stress.csv";
        if (!table.writeCsv(csv, "fluid-bench stress: stability matrix (issue 5)", machine))
            std::cerr << "fluid-bench: cannot write " << csv << "\n";
        else
            runGnuplot(plotScript(csv, out + "/stress.png", cells), out + "/stress.gnuplot");
    }
    return failures;
}

}  // namespace bench
