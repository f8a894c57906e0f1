// `fluid-bench scaling`: cost per frame and per substep against particle count, per-pass breakdown and
// heap bytes per particle, for dam_break and floating_crates with 20 crates (issue 5), at 1 and 2
// threads (issue 6).
#pragma once

#include <string>
#include <vector>

#include <fluid/profile.h>

namespace bench {

/// One scene at one size, in one substep mode.
struct ScalingPoint {
    std::string scene;
    int requestedParticles = 0;
    int particles = 0;
    int fixedSubsteps = 0;          ///< 0 = the solver's adaptive choice
    int threads = 1;                ///< WorldDef::threads
    double msPerStep = 0.0;         ///< median over the timed frames [ms]
    double substepsPerStep = 0.0;   ///< mean over the timed frames
    double msPerSubstep = 0.0;      ///< msPerStep / substepsPerStep [ms]
    double nsPerParticleSubstep = 0.0;
    double passNs[fluid::kPassCount] = {};  ///< each pass's ns per particle per substep (0 = skipped)
    double bytesPerParticle = 0.0;  ///< heap held by the scene (fluid, bodies, scene) after warm-up / particles
    std::string error;
};

struct ScalingOptions {
    std::vector<int> sizes{5000, 10000, 20000, 50000, 100000};
    std::vector<std::string> scenes{"dam_break", "floating_crates"};
    int crates = 20;          ///< floating_crates' crates
    int warmupFrames = 10;    ///< frames run before timing (the first frames settle the fill)
    int timedFrames = 9;      ///< frames timed; the median is reported
    int fixedSubsteps = 10;   ///< the fixed-substep run that shows the cost per substep
    std::vector<int> threads{1, 2};  ///< thread counts, each a full run
};

/// Runs every scene at every size and thread count, adaptive and at fixed substeps; progress on stderr.
std::vector<ScalingPoint> runScaling(const ScalingOptions& options);

}  // namespace bench
