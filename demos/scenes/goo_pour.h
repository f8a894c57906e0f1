// Scene `goo_pour` (issue 4, viscoelastic fluids): a viscoelastic stream (Clavet §5.2 springs that form
// between neighbours, yield plastically and vanish past the interaction radius) poured from a nozzle onto
// a static Box2D slope of 30 degrees; the number of springs over time.
#pragma once

#include <vector>

#include "scenes/scene.h"

namespace scenes {

class GooPour : public Scene {
public:
    static constexpr float kTankWidth = 3.0f;          ///< [m]
    static constexpr float kTankHeight = 2.0f;         ///< [m]
    static constexpr float kNozzleX = 1.0f;            ///< centre of the nozzle's mouth [m]
    static constexpr float kNozzleY = 1.6f;            ///< [m]
    static constexpr float kNozzleWidth = 0.1f;        ///< [m]
    static constexpr float kNozzleSpeed = 1.5f;        ///< downwards [m/s]
    static constexpr float kSlopeDegrees = 30.0f;      ///< the slope falls to the right [deg]
    static constexpr float kSlopeLeft = 0.2f;          ///< the slope is a triangle from x = kSlopeLeft on the floor [m]
    static constexpr float kSlopeHeightAtNozzle = 0.5f;///< height of the slope's surface under the nozzle [m]
    static constexpr float kSlopeFriction = 0.4f;      ///< Box2D fixture friction [-]
    static constexpr float kSpringStiffness = 1.0f;  ///< MaterialDef::springStiffness E/rho [m^2/s^2]
    static constexpr float kYieldRatio = 0.2f;         ///< gamma [-]
    static constexpr float kPlasticity = 0.5f;         ///< alpha [1/s]
    static constexpr float kViscositySigma = 1.0f;     ///< [1/s]
    static constexpr float kViscosityBeta = 0.5f;      ///< [1/m]
    static constexpr float kDefaultSpacing = 0.015f;   ///< [m], at defaultParticles()
    static constexpr int kSampleEvery = 10;            ///< frames between spring counts
    static constexpr float kWallThickness = 0.2f;      ///< static Box2D floor and walls [m]

    explicit GooPour(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "goo_pour"; }
    /// Not a fill: --particles N scales the spacing to 0.015 sqrt(3000 / N) m (a cap hint; at the default
    /// spacing the nozzle spawns 6 particles per row, 100 rows a second, about 3000 in 5 s).
    int defaultParticles() const override { return 3000; }
    /// Frames that reach t = 5 s.
    int defaultSteps() const override;

    /// World::springCount() after every kSampleEvery-th frame (frames 10, 20, ...).
    const std::vector<long long>& springCounts() const { return springCounts_; }

    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
    void afterStep() override;

private:
    std::vector<long long> springCounts_;
    long long maxSprings_ = 0;
};

}  // namespace scenes
