// Coarse-grid density projection: the long-range part of the pressure, solved instead of relaxed.
//
// Clavet's relaxation (and any local scheme) moves pressure about one interaction radius per sweep, so
// a pool many radii deep must compress until its local pressure gradient carries its weight: the
// compression grows with depth (docs/solver.md, the compression law). This pass removes the coarse
// part of that compression once per substep, after the relaxation, on a grid of cells 2 h wide. The
// compression a cell would end the substep with has two parts: what it held at the start (particles
// counted at their start positions, cloud-in-cell weights, beyond the slack) and what this substep's
// moves bring in (the moves x - xPrev carried to the cell faces and averaged there, as a
// particle-in-cell fluid carries velocity; their divergence). The displacement d = -grad(phi) with
// -laplacian(phi) = that compression removes both (Poisson, phi = 0 in empty cells, no flux through
// the container; conjugate gradients warm-started from the last substep); every particle moves by d
// interpolated at its position, plus the cancel of the faces' mean moves at the container's walls.
// The velocity pass then turns the move into velocity, as it does the relaxation's: the projection
// acts as the long-range part of the pressure. The relaxation keeps the fine scale (a few h). Same
// idea as the pressure projection of particle-in-cell fluids and the density projections of grid
// fluids (Kugelstadt et al. 2019, "Implicit density projection for volume conserving liquids").
//
// Why the moves' divergence and not the particles counted at their end positions (which hold the
// same compression): a lattice counted on a grid it is not aligned with gives each cell a count that
// changes as the lattice slides by a fraction of a spacing, so a resting pool falling g dt^2 each
// substep read noise as compression, and the projection turned it into velocity: 0.3-0.45 J of jitter
// in a 500 kg pool. From the moves, a uniform fall has no divergence inside the fluid, and the pool
// keeps 0.12-0.15 J at its one adaptive substep (docs/solver.md).
//
// (Applying phi instead as a pressure through Clavet's pair displacements, which would conserve
// momentum pair by pair, blew up: phi does not vanish at the surface particles, a cell inside the
// discrete free surface, and the pairs turn that into an outward push.)
#pragma once

#include <vector>

#include "fluid/math.h"
#include "fluid/solid_hooks.h"
#include "pass_context.h"

namespace fluid {

/// The solids one substep's projection takes into account (from SolidHooks::sampleBoundaries).
struct ProjectionSolids {
    std::vector<SolidArea> areas;        ///< every solid's area: space the fluid cannot fill
    std::vector<MovableBody> bodies;     ///< bodies that yield to the pressure
    std::vector<SolidOutline> outlines;  ///< their outlines: where the pressure acts on them
    void clear() {
        areas.clear();
        bodies.clear();
        outlines.clear();
    }
};

class CoarseProjection {
public:
    /// Moves ctx.particles' positions by the coarse displacement that removes every cell's compression
    /// beyond `slack` (a fraction of the rest count: what is left to the relaxation). Solid areas take
    /// their share of each cell out of the space the fluid may fill; cells almost all solid carry no
    /// pressure and nothing flows through them. Each outline piece receives the impulse of the
    /// pressure at it (buoyancy, and the push of fluid a body displaces).
    void apply(PassContext& ctx, float slack, ProjectionSolids& solids);

    /// The projection's share of the pressure at a position, as the Clavet pressure [m/s^2] that would
    /// displace a particle as far (for World::computePressures); 0 before the first substep.
    float pressureAt(Vec2 pos, float radius, float pressureMoment) const;

    /// Calls visit(name, value) on what a later step reads (the grid and phi, its warm start): snapshots.
    template <class Visitor>
    void forEachState(Visitor&& visit) { visitState(*this, visit); }
    template <class Visitor>
    void forEachState(Visitor&& visit) const { visitState(*this, visit); }
    /// True when the state is one apply() could have left (sizes agree, values finite).
    bool consistent() const;

private:
    template <class Self, class Visitor>
    static void visitState(Self& s, Visitor& visit) {
        visit("projection.nx", s.nx_);
        visit("projection.ny", s.ny_);
        visit("projection.cellX", s.cellX_);
        visit("projection.cellY", s.cellY_);
        visit("projection.origin", s.origin_);
        visit("projection.closed", s.closed_);
        visit("projection.dt", s.dt_);
        visit("projection.phi", s.phi_);
    }
    /// Places the grid over the container or the particles; false when it would be too large.
    bool layout(const PassContext& ctx);
    void countParticles(const PassContext& ctx, float slack, const std::vector<SolidArea>& solids);
    /// Adds w to field's four cells around x (cloud-in-cell; weights beyond an edge fold back).
    void deposit(std::vector<float>& field, Vec2 x, float w) const;
    /// count_ = the particles per cell, in units of the rest count.
    void depositCounts(const PassContext& ctx);
    /// rhs_ = each fluid cell's compression beyond the slack (and expansion, inside the fluid).
    void excessRhs(float slack);
    /// rhs_ += the compression this substep's moves (position - previous) and the bodies' motion bring
    /// into each fluid cell; also the cancel of the faces' moves at the container's walls (wallX_, wallY_).
    void addMoveCompression(const PassContext& ctx, const std::vector<MovableBody>& bodies);
    /// The outline pieces' stencils and the bodies' inverse masses, for the coupled solve.
    void prepareBodies(const ProjectionSolids& solids, float density);
    /// Renormalised bilinear weights at p over the cells that are not solid (air keeps its share with
    /// phi = 0; only fluid cells are written); all weights 0 when every cell of the stencil is solid or
    /// p lies outside the grid.
    void sampleWeights(Vec2 p, int cells[4], float weights[4]) const;
    /// out += the compression the bodies remove when the pressure v pushes them (rho A J M^-1 J^T v).
    void addBodyTerm(const std::vector<float>& v, std::vector<float>& out) const;
    /// Solves A phi_ = rhs_ (A = -laplacian, with the bodies' yielding), warm-started from the last phi_.
    void solve();
    /// Moves the particles; fluidMass [kg] and density [kg/m^2] are the fluid's total and mean per area.
    void displace(PassContext& ctx, ProjectionSolids& solids, double fluidMass, float density);
    /// Gives the faces between two air cells the mean gradient of their neighbours, two layers deep.
    void extendIntoAir();
    /// Open share of the face between cells a and b (1 without solids) [-].
    float openFace(int a, int b) const;
    /// True when p lies in one of the grid's cells.
    bool insideGrid(Vec2 p) const;
    int cellOf(int x, int y) const { return y * nx_ + x; }

    // Grid: nx_ x ny_ cells of cellX_ x cellY_ from origin_; closed_ = the edges are the container's walls
    // (no flux), else they lie in empty space (phi = 0 beyond).
    int nx_ = 0, ny_ = 0;
    float cellX_ = 0.0f, cellY_ = 0.0f;
    Vec2 origin_;
    bool closed_ = false;
    float dt_ = 0.0f;  ///< substep of the last solve [s]
    std::vector<float> count_;     ///< particles per cell (cloud-in-cell), in units of the rest count
    std::vector<float> solid_;          ///< share of each cell a solid covers (cloud-in-cell) [-]
    std::vector<unsigned char> kind_;   ///< kAir (phi = 0), kFluid (unknown) or kSolid (no flux)
    bool anySolid_ = false;             ///< some solid area lies in the grid this substep
    bool anchored_ = false;             ///< some of it does not yield (static, kinematic): takes up momentum
    bool wallContact_ = false;          ///< fluid lies in an edge cell of a closed grid (the walls take momentum)
    std::vector<float> phi_, rhs_, r_, p_, ap_;
    std::vector<float> flowX_, flowY_, weightX_, weightY_;  ///< addMoveCompression: moves carried to the faces
    std::vector<unsigned char> knownX_, knownY_, extended_;  ///< extendIntoAir's bookkeeping
    std::vector<float> wallX_, wallY_;  ///< the cancel of each wall face's mean move [m] (0 elsewhere)
    std::vector<float> gradX_, gradY_;  ///< d on the x and y faces [m]
    std::vector<float> scaleX_, scaleY_;  ///< gradient scale of each face (0 = no flux, 1/theta at the surface)
    std::vector<Vec2> step_;            ///< each particle's displacement [m]
    // Coupled bodies: each outline piece's bilinear stencil over the cells that are not solid
    // (renormalised; air cells keep their share, with phi = 0), and its flux per unit body motion.
    struct PieceStencil {
        static constexpr int kSize = 4;  ///< one bilinear sample
        int cell[kSize];
        float weight[kSize];
        Vec2 linear;    ///< n l / A_cell [1/m]
        float angular;  ///< (r x n) l / A_cell [-]
        int body;
    };
    std::vector<PieceStencil> pieces_;
    struct BodyTerm {
        float inverseMass, inverseInertia;  ///< times rho A_cell
    };
    std::vector<BodyTerm> bodyTerms_;
    mutable std::vector<float> bodyScratch_;  ///< addBodyTerm: J^T v per body (3 each)
};

}  // namespace fluid
