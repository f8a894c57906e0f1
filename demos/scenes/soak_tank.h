// Scene `soak_tank`: everything at once for long runs: a pool stirred for ever by a kinematic paddle,
// a floating crate and a sinking one, and an elastic jelly block dropped in. `fluid-bench soak` runs it
// for 100,000 steps and checks that the state stays finite, in the tank, bounded in energy and flat in
// memory.
#pragma once

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class SoakTank : public Scene {
public:
    static constexpr float kTankWidth = 3.0f;      ///< [m]
    static constexpr float kTankHeight = 1.5f;     ///< [m]
    static constexpr float kDepth = 0.5f;          ///< water depth at the start [m]
    static constexpr float kJellySize = 0.3f;      ///< square elastic block [m]
    static constexpr float kCrateWidth = 0.3f;     ///< [m]
    static constexpr float kCrateHeight = 0.12f;   ///< [m]
    static constexpr float kPaddleX = 2.3f;        ///< paddle centre [m]
    static constexpr float kPaddleSpeed = 0.8f;    ///< v_x = speed cos(2 pi t / period) [m/s]
    static constexpr float kPaddlePeriod = 3.0f;   ///< [s]
    static constexpr float kWallThickness = 0.2f;  ///< static Box2D floor and walls [m]

    explicit SoakTank(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "soak_tank"; }
    int defaultParticles() const override { return 5000; }
    /// Frames that reach t = 10 s (the soak benchmark runs far longer).
    int defaultSteps() const override;
    /// The paddle works on the fluid the whole time.
    double externalWorkUntil() const override { return 1e30; }
    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
    void beforeStep() override;

private:
    b2Body* paddle_ = nullptr;
};

}  // namespace scenes
