// Scene `heavy_crate` (stress): a crate 1000 times denser than the water dropped into a pool. The fluid
// cannot hold it: it must plunge to the floor, leave no particle inside it and add no energy.
#pragma once

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class HeavyCrate : public Scene {
public:
    static constexpr float kTankWidth = 2.0f;      ///< [m]
    static constexpr float kTankHeight = 1.5f;     ///< [m]
    static constexpr float kDepth = 0.6f;          ///< water depth at the start [m]
    static constexpr float kCrateWidth = 0.3f;     ///< [m]
    static constexpr float kCrateHeight = 0.2f;    ///< [m]
    static constexpr float kDropHeight = 0.2f;     ///< crate bottom above the water at the start [m]
    static constexpr float kDensityRatio = 1000.0f;///< crate density over the water's [-]
    static constexpr float kWallThickness = 0.2f;  ///< static Box2D floor and walls [m]

    explicit HeavyCrate(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "heavy_crate"; }
    int defaultParticles() const override { return 3000; }
    /// Frames that reach t = 3 s.
    int defaultSteps() const override;
    void writeMetrics(JsonWriter& json) const override;

    /// True when the crate's lowest corner is within two spacings (plus Box2D's skin) of the floor.
    bool onFloor() const;

protected:
    fluid::Status build() override;

private:
    b2Body* crate_ = nullptr;
};

}  // namespace scenes
