// Box2D's collision filtering rule (b2ContactFilter::ShouldCollide) between a particle material and a
// fixture, so b2Filter decides which fixtures a material collides with.
#pragma once

#include <box2d/box2d.h>

#include "fluid/material_def.h"

namespace coupling {

inline bool shouldCollide(const fluid::MaterialDef& m, const b2Filter& f) {
    if (m.groupIndex == f.groupIndex && m.groupIndex != 0) return m.groupIndex > 0;
    return (m.maskBits & f.categoryBits) != 0 && (m.categoryBits & f.maskBits) != 0;
}

}  // namespace coupling
