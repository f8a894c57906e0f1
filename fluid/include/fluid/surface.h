// Surface extraction: the fluid's outline as line segments, by marching squares over its density field,
// for a game to draw or fill the fluid as one shape instead of as particles.
//
// The field is Clavet's density kernel summed over the particles,
//     phi(x) = sum_j (1 - |x - x_j| / h)^2   over particles within h = World::interactionRadius(),
// the quantity the solver keeps near the rest density inside the fluid. The surface is where phi crosses
// isoLevel * World::restDensity(0) (the rest density of material 0: with several materials of different
// rest densities, pick isoLevel against material 0's). phi is sampled on the nodes of a square grid
// covering World::bounds() grown by h, so every border node is dry and every contour is closed.
#pragma once

#include <vector>

#include "fluid/math.h"
#include "fluid/status.h"

namespace fluid {

class World;

/// How to extract the surface.
struct SurfaceDef {
    /// Edge of a marching-squares cell [m], >= 0; 0 = half a particle spacing. Cost and output grow as
    /// 1 / cellSize^2.
    float cellSize = 0.0f;
    /// The iso value as a fraction of material 0's rest density [-], in (0, 1.5]. 0.5 puts the line
    /// where the fluid's continuum edge is (a flat free surface has half the inner density there);
    /// smaller values draw a fatter outline.
    float isoLevel = 0.5f;
};

/// Extracts surfaces and keeps the sampled field between calls, so that extracting every frame
/// allocates nothing once its buffers (and the caller's segment vector) have grown to the scene.
class SurfaceExtractor {
public:
    /// Most grid nodes one extraction samples; a larger grid (fluid spread far, tiny cellSize) is an
    /// error instead of a giant allocation.
    static constexpr long long kMaxNodes = 4LL << 20;

    /// Replaces segments with the surface as consecutive pairs a0, b0, a1, b1, ... [m] (local
    /// coordinates), each oriented with the fluid on its left: outer outlines run counter-clockwise,
    /// holes clockwise, and joined end to start they form closed loops (the shoelace sum over the
    /// segments is the enclosed fluid area). Linear interpolation along the cell edges; a saddle cell
    /// (two opposite corners wet) joins its wet corners when the mean of its four corners is wet.
    /// An empty world gives no segments. Fails, leaving segments empty, on a bad def or an oversized grid.
    Status extract(const World& world, const SurfaceDef& def, std::vector<Vec2>& segments);

    /// Grid of the last extraction (0 x 0 after a failure or an empty world): node counts, lower-left node [m], cell edge [m], and the
    /// field at node (ix, iy), 0 <= ix < nodesX(), 0 <= iy < nodesY() [-].
    int nodesX() const { return nodesX_; }
    int nodesY() const { return nodesY_; }
    Vec2 gridOrigin() const { return origin_; }
    float cellSize() const { return cell_; }
    float field(int ix, int iy) const { return field_[static_cast<std::size_t>(iy) * nodesX_ + ix]; }

private:
    std::vector<float> field_;
    int nodesX_ = 0, nodesY_ = 0;
    Vec2 origin_;
    float cell_ = 0.0f;
};

/// One-off extraction with a temporary SurfaceExtractor (allocates its field every call).
Status extractSurface(const World& world, const SurfaceDef& def, std::vector<Vec2>& segments);

}  // namespace fluid
