// Square-lattice particle positions filling a box, a circle or a convex polygon at a given spacing.
#pragma once

#include <vector>

#include "fluid/math.h"

namespace fluid {

/// Lattice sites at lower + (i + 1/2, j + 1/2) spacing that lie in the box (a box of W x H spacings
/// gives exactly W x H particles, touching its edges the way a wall touches the fluid).
void latticeInBox(const Aabb& box, float spacing, std::vector<Vec2>& out);
/// Lattice sites centred on the circle's centre whose distance to it is below the radius.
void latticeInCircle(Vec2 center, float radius, float spacing, std::vector<Vec2>& out);
/// Lattice sites of the polygon's bounding box that lie inside the convex polygon (either winding).
void latticeInConvexPolygon(const Vec2* vertices, int count, float spacing, std::vector<Vec2>& out);

}  // namespace fluid
