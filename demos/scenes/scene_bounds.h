// The region a scene declares as its tank: drives the `escaped` count, the walls of the interior test and the picture.
#pragma once

#include <fluid/math.h>

namespace scenes {

/// A scene's tank: an axis-aligned box whose left, right and bottom sides are walls, and whose top is a
/// wall too unless openTop is set.
struct SceneBounds {
    fluid::Aabb tank;      ///< inner faces of the tank's walls [m]
    bool openTop = false;  ///< no wall at tank.upper.y

    float width() const { return tank.upper.x - tank.lower.x; }
    float height() const { return tank.upper.y - tank.lower.y; }

    /// The box a particle must stay in not to count as escaped: the tank, and for an open top the tank
    /// extended upwards to twice its height (DESIGN.md, contract of the executables).
    fluid::Aabb escapeBox() const {
        fluid::Aabb box = tank;
        if (openTop) box.upper.y = tank.lower.y + 2.0f * height();
        return box;
    }
};

}  // namespace scenes
