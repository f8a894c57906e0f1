// Scene `jelly_drop` (issue 4, elastic objects): three square jelly blocks of stiffness 1000, 3000 and
// 10000 1/s^2 dropped onto static Box2D obstacles (a wedge, a circle, a flat box); each block's shape
// recovery error (Procrustes RMS distance from its rest shape over its size) at the last frame and its
// largest value over the last simulated second.
#pragma once

#include <vector>

#include <fluid/object_def.h>

#include "scenes/scene.h"
#include "scenes/shape_recovery.h"

namespace scenes {

class JellyDrop : public Scene {
public:
    static constexpr float kTankWidth = 4.0f;       ///< [m]
    static constexpr float kTankHeight = 2.0f;      ///< [m]
    static constexpr int kBlocks = 3;
    static constexpr float kBlockSize = 0.3f;       ///< side of each square block [m]
    static constexpr float kFirstX = 0.8f;          ///< centre of block and obstacle 0 [m]
    static constexpr float kPitch = 1.2f;           ///< between block centres [m]
    static constexpr float kDropHeight = 0.5f;      ///< block bottoms start this far above their obstacle's top [m]
    static constexpr float kWedgeWidth = 0.5f;      ///< base of the wedge (a triangle on the floor) [m]
    static constexpr float kWedgeHeight = 0.2f;     ///< [m]
    static constexpr float kWedgeApexOffset = 0.05f;///< apex right of the block's centre, so it slides one way [m]
    static constexpr float kCircleRadius = 0.15f;   ///< circle resting on the floor [m]
    static constexpr float kSlabWidth = 0.6f;       ///< flat box on the floor [m]
    static constexpr float kSlabHeight = 0.1f;      ///< [m]
    static constexpr float kObstacleFriction = 0.4f;///< Box2D fixture friction [-]
    static constexpr float kWallThickness = 0.2f;   ///< static Box2D floor and walls [m]

    /// Stiffness E/rho of block k [m^2/s^2]: 40, 120, 400 (soft, medium, firm jelly; the soft one
    /// sags by a strain of about g 0.3 m / 80 = 4% under its own weight).
    static float stiffness(int block);
    /// Name of the obstacle under block k: "wedge", "circle", "box".
    static const char* obstacleName(int block);

    /// What the scene measured of one block.
    struct BlockFigures {
        double stiffness = 0.0;        ///< E/rho [m^2/s^2]
        double recoveryError = 0.0;    ///< Procrustes RMS distance / block size, last frame [-]; NaN before a step
        double maxRecoveryError = 0.0; ///< largest recoveryError over the frames of the last second [-]
        int frames = 0;                ///< frames in that maximum
        int particles = 0;
        int springs = 0;
        double x = 0.0, y = 0.0;       ///< centre of mass, last frame [m]
    };

    explicit JellyDrop(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "jelly_drop"; }
    /// Particles of the three blocks together; s = sqrt(3 * 0.09 / N), rounded to fill a block side.
    int defaultParticles() const override { return 3000; }
    /// Frames that reach t = 5 s.
    int defaultSteps() const override;

    std::vector<BlockFigures> blockFigures() const;
    /// Largest per-block maximum over the last second; NaN if a block was never sampled.
    double maxRecoveryError() const;

    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
    void afterStep() override;

private:
    struct Block {
        fluid::ObjectId object = -1;
        float stiffness = 0.0f;
        double lastError = 0.0;
        double maxError = 0.0;
        int frames = 0;
        bool measured = false;
    };
    std::vector<Block> blocks_;
    ShapeRecovery recovery_;
};

}  // namespace scenes
