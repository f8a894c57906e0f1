// Scene `projectile` (stress): a small dense ball fired at 40 m/s, 30 degrees below the horizontal, into
// a pool. The coupling must stop every particle from tunnelling through it at that speed, keep the
// fluid from launching it, and add no energy.
#pragma once

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class Projectile : public Scene {
public:
    static constexpr float kTankWidth = 3.0f;      ///< [m]
    static constexpr float kTankHeight = 1.5f;     ///< [m]
    static constexpr float kDepth = 0.6f;          ///< water depth at the start [m]
    static constexpr float kRadius = 0.05f;        ///< ball radius [m]
    static constexpr float kDensityRatio = 3.0f;   ///< ball density over the water's [-]
    static constexpr float kSpeed = 40.0f;         ///< launch speed [m/s]
    static constexpr float kStartX = 0.3f;         ///< launch point [m]
    static constexpr float kStartY = 1.2f;         ///< [m]
    static constexpr float kWallThickness = 0.2f;  ///< static Box2D floor and walls [m]

    explicit Projectile(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "projectile"; }
    int defaultParticles() const override { return 4000; }
    /// Frames that reach t = 2 s.
    int defaultSteps() const override;
    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;

private:
    b2Body* ball_ = nullptr;
};

}  // namespace scenes
