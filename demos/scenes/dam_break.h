// Scene `dam_break`: a water column of width L = 1 m and height 2L released against the left wall of a
// closed 4L x 4L tank; records the surge front every frame and compares it with Koshizuka & Oka 1996.
#pragma once

#include <vector>

#include "scenes/scene.h"
#include "scenes/surge_front.h"

namespace scenes {

class DamBreak : public Scene {
public:
    static constexpr float kColumnWidth = 1.0f;  ///< L [m]
    static constexpr double kCompareUpToT = 3.0; ///< tabulated points with T <= 3 are compared

    explicit DamBreak(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "dam_break"; }
    int defaultParticles() const override { return 10000; }
    /// Frames that reach t = 1 s (T = 4.4, past the last compared T = 3).
    int defaultSteps() const override;

    /// Front history, one entry per frame from t = 0: T = t sqrt(2g/L), Z = front / L.
    const std::vector<double>& frontT() const { return frontT_; }
    const std::vector<double>& frontZ() const { return frontZ_; }
    /// The front history against the experiment at every tabulated 0 < T <= 3.
    FrontComparison comparison() const;

    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
    void afterStep() override;

private:
    void sampleFront();
    double timeScale_ = 0.0;  // sqrt(2 g / L) [1/s]
    std::vector<double> frontT_;
    std::vector<double> frontZ_;
};

}  // namespace scenes
