// Scene `floating_crates`: wide crates of several density ratios dropped into a tank of water (issue 3,
// Archimedes): each crate's submerged area fraction, averaged over the last simulated second, against
// its density ratio r (floating crates, r < 1), or whether it rests on the floor (r >= 1).
#pragma once

#include <vector>

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class FloatingCrates : public Scene {
public:
    static constexpr float kTankHeight = 2.5f;    ///< [m]
    static constexpr float kDepth = 1.0f;         ///< initial water depth [m]
    static constexpr float kCrateWidth = 0.4f;    ///< [m]; at least twice the height, so crates float flat
    static constexpr float kCrateHeight = 0.16f;  ///< [m]
    static constexpr float kDropHeight = 0.15f;   ///< crate bottoms start this far above the water [m]
    static constexpr float kCrateFriction = 0.4f; ///< Box2D fixture friction [-]
    static constexpr float kWallThickness = 0.2f; ///< static Box2D floor and walls [m]
    static constexpr int kDefaultCrates = 6;

    /// Tank width for n crates: max(4, 0.6 n + 1) [m].
    static float tankWidth(int crates);
    /// Density ratio of crate k (to the fluid's MaterialDef::density): cycles 0.3, 0.5, 0.7, 2.0, 0.4, 0.6.
    static float densityRatio(int crate);

    /// What the scene measured of one crate.
    struct CrateFigures {
        double densityRatio = 0.0;
        double submergedFraction = 0.0;  ///< mean over the sampled frames; NaN if none [-]
        double surfaceHeight = 0.0;      ///< mean free surface beside the crate over the same frames [m]
        double error = 0.0;              ///< |submergedFraction - r| for r < 1, NaN for r >= 1
        bool onFloor = false;            ///< lowest corner within 2 spacings + 0.02 m of the floor (last frame)
        int frames = 0;                  ///< frames averaged
        double maxSpeed = 0.0;           ///< largest crate speed over the run [m/s]
        double x = 0.0, y = 0.0, angle = 0.0;  ///< final pose [m, m, rad]
    };

    explicit FloatingCrates(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "floating_crates"; }
    int defaultParticles() const override { return 10000; }
    /// Frames that reach t = 6 s (the crates settle, then the last second is measured).
    int defaultSteps() const override;

    int crateCount() const { return static_cast<int>(crates_.size()); }
    std::vector<CrateFigures> crateFigures() const;
    /// Largest error over the crates with r < 1; NaN if there are none.
    double maxArchimedesError() const;

    /// One frame's figures of crate k: the free surface beside it [m] (NaN when no water is beside it)
    /// and its area fraction below that surface [-].
    void measureCrate(int crate, double& surfaceHeight, double& submergedFraction) const;

    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
    void afterStep() override;

private:
    struct Crate {
        b2Body* body = nullptr;
        float densityRatio = 0.0f;
        double fractionSum = 0.0;
        double surfaceSum = 0.0;
        int frames = 0;
        double maxSpeed = 0.0;
    };
    std::vector<Crate> crates_;
};

}  // namespace scenes
