// Scene `pool_at_rest`: a closed tank 2 m wide and 2 m high filled 1 m deep, left to settle; measures the
// interior density error over the last second and the hydrostatic pressure fit at the last frame.
#pragma once

#include "scenes/hydrostatic_fit.h"
#include "scenes/scene.h"

namespace scenes {

class PoolAtRest : public Scene {
public:
    static constexpr float kTankWidth = 2.0f;  ///< [m]
    static constexpr float kDepth = 1.0f;      ///< initial fill depth [m]

    explicit PoolAtRest(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "pool_at_rest"; }
    int defaultParticles() const override { return 10000; }
    /// Frames that reach t = 6 s (at least 5 s so the pool settles, then the last second is measured).
    int defaultSteps() const override;

    /// The hydrostatic fit of the current state (the last frame once the run is over).
    HydrostaticFit hydrostaticFit() const;

    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
};

}  // namespace scenes
