// `fluid-bench soak`: a long run of `soak_tank` (5k particles, bodies, springs, a paddle that never
// stops). Checks that the state stays finite, no particle leaves the tank or ends inside a body, the
// energy stays bounded and the heap stays flat (issue 5).
#pragma once

#include <string>
#include <vector>

#include "machine_info.h"

namespace bench {

struct SoakSample {
    int step = 0;
    double time = 0.0;          ///< simulated [s]
    double energy = 0.0;        ///< mechanical energy (scenes/energy.h) [J/m]
    double kinetic = 0.0;       ///< [J/m]
    double heapBytes = 0.0;     ///< C heap in use
    int escaped = 0;
    int insideBodies = 0;
    double msPerStep = 0.0;     ///< mean since the previous sample
};

struct SoakOptions {
    int steps = 100000;
    int every = 1000;           ///< sample interval [steps]
    int particles = 5000;
    double settleSeconds = 10.0;///< energy and heap references are taken over this first stretch
};

struct SoakResult {
    std::vector<SoakSample> samples;
    bool finite = true;
    int maxEscaped = 0;
    int maxInsideBodies = 0;
    double settledEnergyPeak = 0.0;  ///< largest energy over the first settleSeconds
    double energyPeak = 0.0;         ///< largest energy after them
    double settledHeap = 0.0;        ///< heap at the end of the first settleSeconds
    double finalHeap = 0.0;
    std::string error;

    /// Energy bounded: after the first settleSeconds it never exceeds their peak by more than 10%.
    bool energyBounded() const { return energyPeak <= 1.1 * settledEnergyPeak; }
    /// Memory flat: the heap grows by at most 1% (plus 64 KiB) after the first settleSeconds.
    bool memoryFlat() const { return finalHeap <= 1.01 * settledHeap + 65536.0; }
    bool passed() const {
        return error.empty() && finite && maxEscaped == 0 && maxInsideBodies == 0 && energyBounded() && memoryFlat();
    }
};

SoakResult runSoak(const SoakOptions& options);

/// Prints the samples and the verdict, writes <out>/soak.csv and <out>/soak.png; with check prints a
/// FAIL line per failed property. Returns true when it passed.
bool reportSoak(const SoakResult& result, const std::string& out, const MachineInfo& machine, bool check);

}  // namespace bench
