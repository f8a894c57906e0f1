// Density error (DESIGN.md "Measures"): |rho_i / rho0 - 1| over interior particles, one frame at a time,
// and its average over the frames of the last simulated second.
#pragma once

#include <vector>

#include "scenes/interior_particles.h"

namespace scenes {

/// Density error of one state. NaN means and maxima when no particle is interior.
struct DensityErrorSample {
    double mean = 0.0;     ///< mean of |rho_i / rho0 - 1| over interior particles [-]
    double max = 0.0;      ///< max of |rho_i / rho0 - 1| over interior particles [-]
    int interiorCount = 0; ///< particles the figures are taken over
};

/// The density error over the interior particles of a classified state.
DensityErrorSample measureDensityError(const InteriorSet& set);

/// Averages per-frame samples over the last `windowFrames` frames added (the last simulated second when
/// windowFrames = frames per second). Frames without interior particles are left out.
class DensityErrorWindow {
public:
    explicit DensityErrorWindow(int windowFrames = 60) : windowFrames_(windowFrames) {}
    void add(const DensityErrorSample& sample);
    void clear() { samples_.clear(); }

    /// Mean over the window of the per-frame mean and of the per-frame max; NaN if no frame had interior
    /// particles. interiorCount is that of the last frame added.
    DensityErrorSample average() const;
    /// Frames in the window that had interior particles.
    int frames() const;
    int windowFrames() const { return windowFrames_; }

private:
    int windowFrames_;
    std::vector<DensityErrorSample> samples_;
};

}  // namespace scenes
