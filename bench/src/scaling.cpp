// `fluid-bench scaling` (see scaling.h).
#include "scaling.h"

#include <algorithm>
#include <cstdio>

#include "heap_usage.h"
#include "scenes/scene_registry.h"

namespace bench {
namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

ScalingPoint measure(const std::string& name, int particles, int fixedSubsteps, int threads,
                     const ScalingOptions& o) {
    ScalingPoint point;
    point.scene = name;
    point.requestedParticles = particles;
    point.fixedSubsteps = fixedSubsteps;
    point.threads = threads;
    const double heapBefore = heapBytesInUse();
    scenes::SceneOptions options;
    options.particles = particles;
    options.substeps = fixedSubsteps;
    options.threads = threads;
    options.crates = o.crates;
    auto created = scenes::createScene(name, options);
    if (!created) {
        point.error = created.status.message();
        return point;
    }
    scenes::Scene& scene = *created.value;
    for (int k = 0; k < o.warmupFrames; ++k) {
        const fluid::Status status = scene.step();
        if (!status) {
            point.error = status.message();
            return point;
        }
    }
    point.particles = scene.world().particleCount();
    point.bytesPerParticle = (heapBytesInUse() - heapBefore) / std::max(1, point.particles);
    std::vector<double> ms;
    double substeps = 0.0, passMs[fluid::kPassCount] = {};
    for (int k = 0; k < o.timedFrames; ++k) {
        const fluid::Status status = scene.step();
        if (!status) {
            point.error = status.message();
            return point;
        }
        const fluid::StepProfile& profile = scene.world().profile();
        ms.push_back(scene.lastStepMilliseconds());
        substeps += profile.substeps;
        for (int p = 0; p < fluid::kPassCount; ++p) passMs[p] += profile.passes[p].milliseconds;
    }
    point.msPerStep = median(ms);
    point.substepsPerStep = substeps / o.timedFrames;
    point.msPerSubstep = point.msPerStep / point.substepsPerStep;
    point.nsPerParticleSubstep = 1e6 * point.msPerSubstep / point.particles;
    for (int p = 0; p < fluid::kPassCount; ++p) point.passNs[p] = 1e6 * passMs[p] / (substeps * point.particles);
    return point;
}

}  // namespace

std::vector<ScalingPoint> runScaling(const ScalingOptions& o) {
    std::vector<ScalingPoint> points;
    for (const std::string& name : o.scenes) {
        for (int threads : o.threads) {
            for (int fixed : {0, o.fixedSubsteps}) {
                for (int n : o.sizes) {
                    std::fprintf(stderr, "  %s, %d particles, %d thread(s), %s ...", name.c_str(), n, threads,
                                 fixed ? (std::to_string(fixed) + " substeps").c_str() : "adaptive substeps");
                    points.push_back(measure(name, n, fixed, threads, o));
                    const ScalingPoint& p = points.back();
                    if (p.error.empty())
                        std::fprintf(stderr, " %.2f ms/step, %.1f substeps\n", p.msPerStep, p.substepsPerStep);
                    else
                        std::fprintf(stderr, " failed: %s\n", p.error.c_str());
                }
            }
        }
    }
    return points;
}

}  // namespace bench
