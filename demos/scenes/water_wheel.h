// Scene `water_wheel`: a dynamic paddle wheel on a revolute joint, turned by a stream from a nozzle
// that falls on its paddles right of the axle; a drain at the floor keeps the particle count bounded.
// Metric: the wheel's mean angular velocity over the last simulated second.
#pragma once

#include <vector>

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class WaterWheel : public Scene {
public:
    static constexpr float kTankWidth = 4.0f;         ///< [m]
    static constexpr float kTankHeight = 2.5f;        ///< [m]
    static constexpr float kAxleX = 2.0f;             ///< axle (revolute joint anchor) [m]
    static constexpr float kAxleY = 1.3f;             ///< [m]
    static constexpr float kHubRadius = 0.08f;        ///< [m]
    static constexpr int kPaddles = 8;
    static constexpr float kPaddleLength = 0.35f;     ///< radial length, from the hub's rim [m]
    static constexpr float kPaddleThickness = 0.03f;  ///< [m]
    static constexpr float kWheelDensity = 300.0f;    ///< Box2D fixture density [kg/m^2]
    static constexpr float kWheelFriction = 0.4f;     ///< Box2D fixture friction [-]
    static constexpr float kNozzleOffset = 0.25f;     ///< nozzle x right of the axle [m]
    static constexpr float kNozzleY = 2.2f;           ///< [m]
    static constexpr float kNozzleWidth = 0.12f;      ///< [m]
    static constexpr float kNozzleSpeed = 2.5f;       ///< downwards [m/s]
    static constexpr float kDrainHeight = 0.15f;      ///< particles below this are destroyed every frame [m]
    static constexpr float kDefaultSpacing = 0.02f;   ///< [m], at defaultParticles()
    static constexpr float kWallThickness = 0.2f;     ///< static Box2D floor and walls [m]

    explicit WaterWheel(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "water_wheel"; }
    /// Not a fill: --particles N scales the spacing to 0.02 sqrt(6000 / N) m (a cap hint).
    int defaultParticles() const override { return 6000; }
    /// Frames that reach t = 6 s.
    int defaultSteps() const override;

    /// The wheel's angular velocity after every frame [rad/s], counter-clockwise positive.
    const std::vector<double>& angularVelocitySeries() const { return omega_; }
    /// Mean angular velocity over the last simulated second [rad/s]; NaN without steps.
    double meanAngularVelocity() const;
    /// Particles the drain destroyed so far.
    long long drained() const { return drained_; }

    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
    void beforeStep() override;
    void afterStep() override;

private:
    b2Body* wheel_ = nullptr;
    std::vector<double> omega_;
    long long drained_ = 0;
};

}  // namespace scenes
