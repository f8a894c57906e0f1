// Emitters and sinks: a shape that spawns particles at a rate, and a shape that destroys every
// particle entering it. (A NozzleDef, in world.h, spawns a steady jet instead.)
#pragma once

#include <cstdint>

#include "fluid/material_def.h"
#include "fluid/math.h"

namespace fluid {

/// The region of an emitter or a sink: a box, or a circle.
struct RegionDef {
    enum class Kind : std::uint8_t { box, circle };
    Kind kind = Kind::box;
    Aabb box;            ///< the box, when kind == box [m]
    Vec2 center;         ///< the circle's centre, when kind == circle [m]
    float radius = 0.0f; ///< the circle's radius, when kind == circle [m]

    /// A box region [m].
    static RegionDef makeBox(const Aabb& b) {
        RegionDef r;
        r.box = b;
        return r;
    }
    /// A circle region of centre c and radius rad [m].
    static RegionDef makeCircle(Vec2 c, float rad) {
        RegionDef r;
        r.kind = Kind::circle;
        r.center = c;
        r.radius = rad;
        return r;
    }
    /// Whether a point lies inside (boundary included).
    bool contains(Vec2 p) const {
        if (kind == Kind::box)
            return p.x >= box.lower.x && p.x <= box.upper.x && p.y >= box.lower.y && p.y <= box.upper.y;
        const Vec2 d{p.x - center.x, p.y - center.y};
        return d.x * d.x + d.y * d.y <= radius * radius;
    }
};

/// Spawns `rate` particles per second at points spread evenly over a region (a deterministic
/// low-discrepancy sequence, so a run repeats exactly). A point closer than half a spacing to an
/// existing particle is skipped (spawning on top of a particle would kick both apart), so an emitter
/// inside fluid only fills the gaps.
struct EmitterDef {
    RegionDef region;
    float rate = 100.0f;       ///< particles per second [1/s], > 0
    Vec2 velocity;             ///< initial velocity [m/s]
    MaterialId material = 0;
    std::uint32_t color = 0;   ///< 0 = the material's colour
    float lifetime = 0.0f;     ///< seconds each particle lives [s]; 0 = forever
    int maxParticles = 0;      ///< stop after spawning this many; 0 = never stop
    float startTime = 0.0f;    ///< world time it starts [s]
    float stopTime = 1e30f;    ///< world time it stops [s]
};

/// Destroys every particle whose centre is inside the region, after each substep's emission (so a
/// fast particle cannot skip a sink that is at least as thick as it moves in one substep). The
/// destroyed particles are reported as DestructionReason::sink.
struct SinkDef {
    RegionDef region;
};

/// Handles of emitters and sinks.
using EmitterId = int;
using SinkId = int;

}  // namespace fluid
