// Scene `stirred_pool`: a pool over a bumpy b2ChainShape floor, stirred by a kinematic paddle that
// swings back and forth and rocks; a stress test of the coupling: no particle may end up inside the
// paddle or below the chain (issue 3: inside_bodies and escaped must stay 0).
#pragma once

#include <vector>

#include <fluid/math.h>

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class StirredPool : public Scene {
public:
    static constexpr float kTankWidth = 3.0f;       ///< [m]
    static constexpr float kTankHeight = 2.0f;      ///< [m]
    static constexpr float kDepth = 0.8f;           ///< water surface at the start [m]
    static constexpr float kFillBottom = 0.16f;     ///< the fill starts above the chain's highest point [m]
    static constexpr float kFloorBase = 0.1f;       ///< chain floor y = base + amplitude sin(2 pi x / wavelength) [m]
    static constexpr float kFloorAmplitude = 0.05f; ///< [m]
    static constexpr float kFloorWavelength = 0.75f;///< [m]
    static constexpr float kFloorVertexStep = 0.05f;///< chain vertices every this far in x [m]
    static constexpr float kPaddleWidth = 0.08f;    ///< [m]
    static constexpr float kPaddleHeight = 0.5f;    ///< [m]
    static constexpr float kPaddleX = 1.5f;         ///< paddle centre at the start [m]
    static constexpr float kPaddleY = 0.55f;        ///< [m]
    static constexpr float kPaddleSpeed = 1.2f;     ///< v_x = speed cos(2 pi t / period) [m/s]
    static constexpr float kPaddleSpin = 1.5f;      ///< omega = spin sin(2 pi t / period) [rad/s]
    static constexpr float kPaddlePeriod = 2.0f;    ///< [s]

    explicit StirredPool(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "stirred_pool"; }
    int defaultParticles() const override { return 10000; }
    /// Frames that reach t = 6 s (three paddle periods).
    int defaultSteps() const override;

    /// The chain floor's height at x: linear between its vertices (the shape Box2D sees) [m].
    float floorHeight(float x) const;
    /// The most particles behind the chain (centre more than 0.1 spacing below floorHeight) after any
    /// step; part of inside_bodies.
    int maxBehindChain() const { return maxBehindChain_; }

    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
    void beforeStep() override;
    void afterStep() override;
    int countBehindSolidWalls() const override;

private:
    static float floorCurve(float x);
    b2Body* paddle_ = nullptr;
    std::vector<fluid::Vec2> floor_;  // chain vertices, increasing x (the chain itself runs right to left)
    int maxBehindChain_ = 0;
};

}  // namespace scenes
