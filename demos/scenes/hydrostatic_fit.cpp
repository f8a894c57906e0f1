// Hydrostatic fit of pressure against depth (see hydrostatic_fit.h).
#include "scenes/hydrostatic_fit.h"

#include <cmath>

#include "scenes/free_surface.h"

namespace scenes {

HydrostaticFit fitHydrostatic(const fluid::World& world, const SceneBounds& bounds, const InteriorSet& interior) {
    HydrostaticFit result;
    result.surfaceHeight = meanFreeSurfaceHeight(world, bounds);
    std::vector<float> pressures;
    world.computePressures(pressures);

    const float h = world.interactionRadius();
    const fluid::Vec2* x = world.positions();
    const int n = world.particleCount();
    std::vector<double> depthSum, pressureSum;
    std::vector<int> count;
    if (std::isfinite(result.surfaceHeight)) {
        for (int i = 0; i < n && i < static_cast<int>(interior.interior.size()); ++i) {
            if (!interior.interior[i] || !std::isfinite(pressures[i])) continue;
            const double depth = result.surfaceHeight - double(x[i].y);
            if (depth < 0.0) continue;
            const std::size_t bin = static_cast<std::size_t>(depth / h);
            if (bin >= count.size()) {
                depthSum.resize(bin + 1, 0.0);
                pressureSum.resize(bin + 1, 0.0);
                count.resize(bin + 1, 0);
            }
            depthSum[bin] += depth;
            pressureSum[bin] += pressures[i];
            ++count[bin];
            ++result.particles;
        }
    }
    std::vector<double> depths, means;
    for (std::size_t b = 0; b < count.size(); ++b) {
        if (count[b] == 0) continue;
        DepthBin bin;
        bin.depth = depthSum[b] / count[b];
        bin.pressure = pressureSum[b] / count[b];
        bin.particles = count[b];
        result.bins.push_back(bin);
        depths.push_back(bin.depth);
        means.push_back(bin.pressure);
    }
    result.fit = fitLine(depths, means);
    return result;
}

}  // namespace scenes
