// Scene `jelly_squeeze` (stress): an elastic jelly block on a static pedestal, squashed by a heavy
// dynamic lid dropped onto it (on a vertical slider): a spring object pressed between two bodies. No particle may be pushed
// into either body, and the springs must not pump energy into the system.
#pragma once

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class JellySqueeze : public Scene {
public:
    static constexpr float kTankWidth = 2.0f;      ///< [m]
    static constexpr float kTankHeight = 1.5f;     ///< [m]
    static constexpr float kPedestalWidth = 0.8f;  ///< static box on the floor, centred [m]
    static constexpr float kPedestalHeight = 0.1f; ///< [m]
    static constexpr float kJellyWidth = 0.4f;     ///< elastic block on the pedestal [m]
    static constexpr float kJellyHeight = 0.3f;    ///< [m]
    static constexpr float kLidWidth = 0.6f;       ///< dynamic lid dropped on the jelly [m]
    static constexpr float kLidHeight = 0.1f;      ///< [m]
    static constexpr float kLidGap = 0.1f;         ///< lid bottom above the jelly at the start [m]
    static constexpr float kLidDensityRatio = 20.0f;///< lid density over the jelly's: it outweighs the block 10 to 1 [-]
    static constexpr float kWallThickness = 0.2f;  ///< static Box2D floor and walls [m]

    explicit JellySqueeze(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "jelly_squeeze"; }
    int defaultParticles() const override { return 1200; }
    /// Frames that reach t = 3 s.
    int defaultSteps() const override;
    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;

private:
    b2Body* lid_ = nullptr;
};

}  // namespace scenes
