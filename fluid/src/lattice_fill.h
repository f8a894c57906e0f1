// Triangular-lattice particle positions (hex_lattice.h) filling a box, a circle or a convex polygon.
#pragma once

#include <vector>

#include "fluid/math.h"

namespace fluid {

/// Rows of sites at heights lower.y + (j + 1/2) rowPitch s; in each row, sites at lower.x +
/// (i + 1/4) sitePitch s (even rows) or (i + 3/4) sitePitch s (odd rows); every site lies at least a
/// quarter pitch inside the box, so the block meets its edges the way the fluid meets a wall.
void latticeInBox(const Aabb& box, float spacing, std::vector<Vec2>& out);
/// Lattice sites (a row through the centre) whose distance to the centre is below the radius.
void latticeInCircle(Vec2 center, float radius, float spacing, std::vector<Vec2>& out);
/// Lattice sites of the polygon's bounding box that lie inside the convex polygon (either winding).
void latticeInConvexPolygon(const Vec2* vertices, int count, float spacing, std::vector<Vec2>& out);

}  // namespace fluid
