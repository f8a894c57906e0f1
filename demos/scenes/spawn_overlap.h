// Scene `spawn_overlap` (stress): a 100 x 100 particle block spawned right over a dynamic box, as a game
// that spawns fluid without looking would. The coupling must clear the box (particles deep inside are
// destroyed, the rest pushed out) without launching the box or the fluid.
#pragma once

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class SpawnOverlap : public Scene {
public:
    static constexpr float kTankWidth = 3.0f;      ///< [m]
    static constexpr float kTankHeight = 3.0f;     ///< [m]
    static constexpr float kBlockSide = 2.0f;      ///< the spawned square block, centred in x [m]
    static constexpr float kBlockBottom = 0.2f;    ///< [m]
    static constexpr float kBoxWidth = 0.6f;       ///< dynamic box inside the block [m]
    static constexpr float kBoxHeight = 0.4f;      ///< [m]
    static constexpr float kBoxY = 1.0f;           ///< its centre [m]
    static constexpr float kBoxDensityRatio = 0.5f;///< box density over the water's [-]
    static constexpr float kWallThickness = 0.2f;  ///< static Box2D floor and walls [m]
    /// The push-out of the first frames does work on fluid and box; energy is watched after it.
    static constexpr double kSettleTime = 0.25;    ///< [s]

    explicit SpawnOverlap(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "spawn_overlap"; }
    /// 100 x 100 particles.
    int defaultParticles() const override { return 10000; }
    /// Frames that reach t = 2 s.
    int defaultSteps() const override;
    double externalWorkUntil() const override { return kSettleTime; }
    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;

private:
    b2Body* box_ = nullptr;
    int spawned_ = 0;
};

}  // namespace scenes
