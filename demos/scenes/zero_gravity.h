// Scene `zero_gravity`: two water discs colliding head-on and off-centre in open space, no gravity, no
// walls, no bodies. Every force is internal, so the total momentum must stay what it was: the metric is
// its drift, relative to the momentum the discs carry.
#pragma once

#include <fluid/math.h>

#include "scenes/scene.h"

namespace scenes {

class ZeroGravity : public Scene {
public:
    static constexpr float kRadius = 0.25f;      ///< each disc [m]
    static constexpr float kSpeed = 1.5f;        ///< each disc's speed towards the other [m/s]
    static constexpr float kOffset = 0.15f;      ///< vertical offset between the discs' paths [m]
    static constexpr float kRegion = 4.0f;       ///< escape box half-width around the origin [m]

    explicit ZeroGravity(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "zero_gravity"; }
    int defaultParticles() const override { return 3000; }
    /// Frames that reach t = 2 s.
    int defaultSteps() const override;
    void writeMetrics(JsonWriter& json) const override;

    /// |P - P0| / (sum m |v0|) now, P the total momentum.
    double momentumDrift() const;
    /// Largest momentumDrift() after any step.
    double maxMomentumDrift() const { return maxDrift_; }

protected:
    fluid::Status build() override;
    void afterStep() override;

private:
    fluid::Vec2d totalMomentum() const;
    fluid::Vec2d initial_{0.0, 0.0};
    double scale_ = 1.0;
    double maxDrift_ = 0.0;
};

}  // namespace scenes
