// Density error over interior particles and its last-second average (see density_error.h).
#include "scenes/density_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scenes {

DensityErrorSample measureDensityError(const InteriorSet& set) {
    DensityErrorSample sample;
    double sum = 0.0;
    double max = 0.0;
    const int n = static_cast<int>(set.interior.size());
    for (int i = 0; i < n; ++i) {
        if (!set.interior[i]) continue;
        const double error = std::fabs(double(set.densities[i]) / double(set.restDensities[i]) - 1.0);
        sum += error;
        max = std::max(max, error);
        ++sample.interiorCount;
    }
    if (sample.interiorCount == 0) {
        sample.mean = sample.max = std::numeric_limits<double>::quiet_NaN();
    } else {
        sample.mean = sum / sample.interiorCount;
        sample.max = max;
    }
    return sample;
}

void DensityErrorWindow::add(const DensityErrorSample& sample) {
    samples_.push_back(sample);
    // Keep the vector bounded when a run goes on long past its window.
    const std::size_t limit = static_cast<std::size_t>(std::max(1, windowFrames_));
    if (samples_.size() > 4 * limit) samples_.erase(samples_.begin(), samples_.end() - limit);
}

int DensityErrorWindow::frames() const {
    const std::size_t window = static_cast<std::size_t>(std::max(1, windowFrames_));
    const std::size_t first = samples_.size() > window ? samples_.size() - window : 0;
    int frames = 0;
    for (std::size_t i = first; i < samples_.size(); ++i) {
        if (samples_[i].interiorCount > 0) ++frames;
    }
    return frames;
}

DensityErrorSample DensityErrorWindow::average() const {
    DensityErrorSample result;
    result.mean = result.max = std::numeric_limits<double>::quiet_NaN();
    if (samples_.empty()) return result;
    const std::size_t window = static_cast<std::size_t>(std::max(1, windowFrames_));
    const std::size_t first = samples_.size() > window ? samples_.size() - window : 0;
    double sumMean = 0.0;
    double sumMax = 0.0;
    int frames = 0;
    for (std::size_t i = first; i < samples_.size(); ++i) {
        if (samples_[i].interiorCount == 0) continue;
        sumMean += samples_[i].mean;
        sumMax += samples_[i].max;
        ++frames;
    }
    result.interiorCount = samples_.back().interiorCount;
    if (frames > 0) {
        result.mean = sumMean / frames;
        result.max = sumMax / frames;
    }
    return result;
}

}  // namespace scenes
