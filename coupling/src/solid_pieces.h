// A fixture's area and outline as small pieces, for the fluid's coarse projection (fluid::SolidArea,
// fluid::SolidOutline): the projection keeps its fluid out of the area and hands back the impulse its
// pressure gives each outline piece, which the coupling applies to the body.
#pragma once

#include <vector>

#include <box2d/box2d.h>

namespace coupling {

/// Pieces of one fixture's area at a pose: the centres of a square lattice of pitch `step` [m] in the
/// shape's own frame (so the pieces move with the body and the count stays smooth) that lie inside
/// the shape, in world coordinates, appended to `centres`; returns the area of each [m^2], which
/// together make the shape's exact area. Circles and polygons only (edges and chains have no area:
/// returns 0 and appends nothing). A shape smaller than one piece gets one piece at its centroid.
float appendSolidPieces(const b2Shape& shape, const b2Transform& pose, float step, std::vector<b2Vec2>& centres);

/// A piece of a fixture's outline in world coordinates.
struct OutlinePiece {
    b2Vec2 position;  ///< on the surface [m]
    b2Vec2 normal;    ///< unit, out of the shape [-]
    float length;     ///< surface length it stands for [m]
};

/// Pieces of one fixture's outline at a pose, each at most `step` [m] long (edge midpoints of a
/// polygon's sides cut into equal parts, arcs of a circle), appended to `pieces`. Circles and polygons
/// only, like appendSolidPieces.
void appendOutlinePieces(const b2Shape& shape, const b2Transform& pose, float step, std::vector<OutlinePiece>& pieces);

}  // namespace coupling
