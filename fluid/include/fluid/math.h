// Small value types of the public API: 2D vectors (float for simulation state, double for a world
// origin far from zero) and axis-aligned boxes. Units are whatever the caller uses; the library uses SI.
#pragma once

#include <cmath>

namespace fluid {

/// A 2D vector in float, the type of every simulated position [m] and velocity [m/s].
struct Vec2 {
    float x = 0.0f;
    float y = 0.0f;
};

/// A 2D vector in double, used only for a world origin that may lie far from zero [m].
struct Vec2d {
    double x = 0.0;
    double y = 0.0;
};

/// An axis-aligned box given by its lower-left and upper-right corners [m].
struct Aabb {
    Vec2 lower;
    Vec2 upper;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(float s, Vec2 a) { return {s * a.x, s * a.y}; }
inline Vec2 operator*(Vec2 a, float s) { return {s * a.x, s * a.y}; }
inline float dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline float cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline float length(Vec2 a) { return std::sqrt(dot(a, a)); }
inline bool isFinite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }
inline bool isFinite(Vec2d a) { return std::isfinite(a.x) && std::isfinite(a.y); }

}  // namespace fluid
