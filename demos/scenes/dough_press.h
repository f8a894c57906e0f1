// Scene `dough_press` (issue 4, plastic objects): a plastic dough block and an elastic control block of
// the same size and stiffness side by side on the floor, each dented by a kinematic Box2D press that
// pushes 0.08 m into its top, holds, and lifts away; the dent each block keeps after release, as a
// fraction of the dent while pressed.
#pragma once

#include <vector>

#include <fluid/object_def.h>

#include "scenes/scene.h"

class b2Body;

namespace scenes {

class DoughPress : public Scene {
public:
    static constexpr float kTankWidth = 3.0f;        ///< [m]
    static constexpr float kTankHeight = 1.5f;       ///< [m]
    static constexpr float kBlockWidth = 0.5f;       ///< [m]
    static constexpr float kBlockHeight = 0.25f;     ///< blocks rest on the floor [m]
    static constexpr float kFirstX = 1.0f;           ///< centre of the dough block [m]
    static constexpr float kPitch = 1.0f;            ///< the elastic block's centre is this far right [m]
    static constexpr float kStiffness = 60.0f;       ///< both blocks' stiffness E/rho [m^2/s^2]
    static constexpr float kYieldRatio = 0.05f;      ///< dough's yield ratio gamma [-]
    static constexpr float kPlasticity = 4.0f;       ///< dough's plasticity alpha [1/s]
    static constexpr float kPressSize = 0.2f;        ///< square press [m]
    static constexpr float kPressDensity = 20000.0f; ///< fixture density [kg/m^2] (a kinematic body ignores it)
    static constexpr float kPressGap = 0.02f;        ///< press bottom above the block's top at the start [m]
    static constexpr float kPressDepth = 0.08f;      ///< press bottom stops this far below the block's original top [m]
    static constexpr float kPressStart = 0.5f;       ///< the press starts down [s]
    static constexpr float kPressSpeed = 0.1f;       ///< downwards [m/s]
    static constexpr float kRelease = 2.0f;          ///< the press starts up [s]
    static constexpr float kLiftSpeed = 0.5f;        ///< [m/s]
    static constexpr float kLiftClearance = 0.35f;   ///< the press stops with its bottom this far above the original top [m]
    static constexpr float kProbeHalfWidth = 0.05f;  ///< the top surface is the highest block particle within this of the press's x [m]
    static constexpr float kRetainedWindow = 0.5f;   ///< the retained dent is the mean over the run's last this many seconds [s]
    static constexpr float kRetainedDelay = 2.0f;    ///< ... all of which must lie at least this long after release [s]
    static constexpr float kPressFriction = 0.4f;    ///< Box2D fixture friction [-]
    static constexpr float kWallThickness = 0.2f;    ///< static Box2D floor and walls [m]

    /// What the scene measured of one block (depths below its original top surface at the press's x) [m].
    struct BlockFigures {
        double depthBeforePress = 0.0; ///< at t = kPressStart (settling under gravity alone)
        double pressedDepth = 0.0;     ///< largest depth over the frames up to release
        double retainedDepth = 0.0;    ///< mean depth over the run's last kRetainedWindow; NaN if that window starts < kRetainedDelay after release
        double finalDepth = 0.0;       ///< depth at the last frame
        double retainedFraction = 0.0; ///< retainedDepth / pressedDepth [-]
        int retainedFrames = 0;
        int particles = 0;
        int springs = 0;
    };

    explicit DoughPress(const SceneOptions& options) : Scene(options) {}

    const char* name() const override { return "dough_press"; }
    /// Particles of both blocks together; s = sqrt(2 * 0.125 / N), rounded to fill a block's height.
    int defaultParticles() const override { return 2500; }
    /// Frames that reach t = 5 s.
    int defaultSteps() const override;

    /// Block 0 is the dough, block 1 the elastic control.
    BlockFigures blockFigures(int block) const;
    /// Depth of block k's top surface below its original top at the press's x, now [m]; NaN if no
    /// particle of the block lies within kProbeHalfWidth of the press's x.
    double dentDepth(int block) const;

    void writeMetrics(JsonWriter& json) const override;

protected:
    fluid::Status build() override;
    void beforeStep() override;
    void afterStep() override;

private:
    /// Highest particle of the object within kProbeHalfWidth of x [m]; NaN if none.
    double topSurface(fluid::ObjectId object, float x) const;
    /// Velocity that moves the press's bottom towards `target` at up to `speed`, landing on it exactly.
    float approach(const b2Body* press, float target, float speed) const;

    struct Block {
        fluid::ObjectId object = -1;
        b2Body* press = nullptr;
        double originalTop = 0.0;     // top surface at the press's x at creation [m]
        double depthBeforePress = 0.0;
        double pressedDepth = 0.0;
        double retainedSum = 0.0;
        int retainedFrames = 0;
        double lastDepth = 0.0;
        bool stepped = false;
    };
    std::vector<Block> blocks_;
};

}  // namespace scenes
