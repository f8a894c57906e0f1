// Coarse-grid density projection (see coarse_projection.h).
//
// Discretisation: phi at cell centres with the 5-point laplacian, interpolated bilinearly to the
// particles. A cell is unknown when it holds at least half its rest count of particles; emptier cells
// are free surface (phi = 0). The container's walls are the grid's edges: no flux through them.
// Without a container the grid spans the particles plus a margin of empty cells.
#include "coarse_projection.h"

#include <algorithm>
#include <cmath>

#include "material_table.h"
#include "parallel_loops.h"
#include "particle_store.h"

namespace fluid {
namespace {

// A cell with less than this share of its open part's rest count is empty: phi = 0 there (free
// surface). A cell less open than kMinOpen (mostly solid) carries no pressure and passes no flux.
constexpr float kFilled = 0.5f;
constexpr float kMinOpen = 0.5f;
// The free surface between a fluid and an air cell lies where the cloud-in-cell count crosses
// kFilled (a flat surface through a cell centre gives it exactly half its count); phi = 0 there
// (ghost fluid, Gibou et al. 2002; Enright et al. 2003), at least kMinTheta of the way to the air
// cell's centre so that a surface just above a centre does not make the solve stiff.
constexpr float kMinTheta = 0.25f;
// Cell kinds.
constexpr unsigned char kAir = 0, kFluid = 1, kSolid = 2;
// Empty cells around the particles when there is no container, so that the free surface surrounds them.
constexpr int kMargin = 2;
// Cell size in interaction radii. Measured on pool_at_rest at 50k particles, 4 substeps: 1 h left 2.5%
// mean density error, 1.5 h 0.8%, 2 h 1.0%, 3 h 1.3%, 4 h 0.9% (docs/solver.md); 2 h also costs
// fewer iterations than the finer grids.
constexpr float kCellFactor = 2.0f;
// Conjugate gradients stop at this residual relative to the right-hand side, or after kMaxIterations.
// Loose on purpose: what one substep leaves is solved in the next (1e-3 and 5e-2 gave the same pool
// density error; warm-started, 5e-2 takes 3-10 iterations per substep on a settled pool).
constexpr double kTolerance = 5e-2;
constexpr int kMaxIterations = 200;
// Share of the compression the cells already hold at the start of a substep (beyond the slack) that
// one substep removes; this substep's moves are removed whole. All of it overshot, with the
// relaxation pushing too: `fluid-bench stress` with the projection on passed 51 of 72 cells (energy
// grew by up to 76%), 60 at 0.7, 67 at 0.5, 69 at 0.3 (the 3 failing spawn_overlap cells, as the
// projection of the counts alone did).
constexpr float kExcessShare = 0.3f;
// The largest step of one particle, in h.
constexpr float kMaxStep = 0.25f;
// Largest grid, in cells: a few per particle (a pool needs about one per 12), at least this many. A
// fluid spread wider (a particle flung far away, a huge container) skips the projection that substep
// rather than allocate a huge grid.
constexpr double kMinCellLimit = 65536.0;
constexpr double kCellsPerParticle = 4.0;

// The two grid lines around coordinate t (in index units, index i at t = i) of an axis of n lines,
// clamped at the ends, and the weight of the upper one. (Truncation instead of std::floor, which is a
// library call on baseline x86-64: the projection's particle loops ran 2x faster without it.)
struct Stencil {
    int lo, hi;
    float w;
};
inline Stencil stencil(float t, int n) {
    t = t > -1.0f ? t : -1.0f;  // also maps NaN into range
    t = t < static_cast<float>(n) ? t : static_cast<float>(n);
    int i = static_cast<int>(t);
    if (static_cast<float>(i) > t) --i;
    return Stencil{std::clamp(i, 0, n - 1), std::clamp(i + 1, 0, n - 1), t - static_cast<float>(i)};
}

// Bilinear interpolation of a width x height row-major array at (u, v) in its index units.
inline float bilinear(const std::vector<float>& f, int width, int height, float u, float v) {
    const Stencil a = stencil(u, width), b = stencil(v, height);
    const float* row0 = f.data() + static_cast<std::size_t>(b.lo) * static_cast<std::size_t>(width);
    const float* row1 = f.data() + static_cast<std::size_t>(b.hi) * static_cast<std::size_t>(width);
    return (1.0f - b.w) * ((1.0f - a.w) * row0[a.lo] + a.w * row0[a.hi]) +
           b.w * ((1.0f - a.w) * row1[a.lo] + a.w * row1[a.hi]);
}

}  // namespace

bool CoarseProjection::layout(const PassContext& ctx) {
    const float cell = kCellFactor * ctx.radius;
    const double limit = std::max(kMinCellLimit, kCellsPerParticle * ctx.particles.size());
    auto fits = [limit](double cellsX, double cellsY) {
        return std::isfinite(cellsX) && std::isfinite(cellsY) && cellsX >= 0.0 && cellsY >= 0.0 &&
               (cellsX + 1.0) * (cellsY + 1.0) <= limit;
    };
    int nx, ny;
    float cx, cy;
    Vec2 origin;
    bool closed;
    if (ctx.def.container.enabled) {
        const Aabb& box = ctx.def.container.box;
        const Vec2 size = box.upper - box.lower;
        if (!fits(double(size.x) / cell, double(size.y) / cell)) return false;
        nx = std::max(1, static_cast<int>(std::lround(size.x / cell)));
        ny = std::max(1, static_cast<int>(std::lround(size.y / cell)));
        cx = size.x / static_cast<float>(nx);
        cy = size.y / static_cast<float>(ny);
        origin = box.lower;
        closed = true;
    } else {
        const ParticleStore& p = ctx.particles;
        Vec2 lo = p.position[0], hi = p.position[0];
        for (const Vec2& x : p.position) {
            lo = Vec2{std::min(lo.x, x.x), std::min(lo.y, x.y)};
            hi = Vec2{std::max(hi.x, x.x), std::max(hi.y, x.y)};
        }
        if (!fits((double(hi.x) - lo.x) / cell + 2 * kMargin + 2, (double(hi.y) - lo.y) / cell + 2 * kMargin + 2))
            return false;
        // Origin snapped to whole cells, so that a slowly moving fluid keeps its grid (and warm start).
        const float x0 = (std::floor(lo.x / cell) - kMargin) * cell, y0 = (std::floor(lo.y / cell) - kMargin) * cell;
        nx = static_cast<int>(std::ceil((hi.x - x0) / cell)) + kMargin;
        ny = static_cast<int>(std::ceil((hi.y - y0) / cell)) + kMargin;
        cx = cy = cell;
        origin = Vec2{x0, y0};
        closed = false;
    }
    const bool same = nx == nx_ && ny == ny_ && cx == cellX_ && cy == cellY_ && origin.x == origin_.x &&
                      origin.y == origin_.y && closed == closed_;
    nx_ = nx;
    ny_ = ny;
    cellX_ = cx;
    cellY_ = cy;
    origin_ = origin;
    closed_ = closed;
    const std::size_t cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    count_.assign(cells, 0.0f);
    solid_.assign(cells, 0.0f);
    kind_.assign(cells, kAir);
    if (!same) phi_.assign(cells, 0.0f);
    gradX_.resize(static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny));
    gradY_.resize(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny + 1));
    scaleX_.resize(gradX_.size());
    scaleY_.resize(gradY_.size());
    flowX_.resize(gradX_.size());
    flowY_.resize(gradY_.size());
    weightX_.resize(gradX_.size());
    weightY_.resize(gradY_.size());
    wallX_.resize(gradX_.size());
    wallY_.resize(gradY_.size());
    rhs_.resize(cells);
    r_.resize(cells);
    p_.resize(cells);
    ap_.resize(cells);
    return true;
}

bool CoarseProjection::insideGrid(Vec2 p) const {
    const float u = (p.x - origin_.x) / cellX_, v = (p.y - origin_.y) / cellY_;
    return u >= 0.0f && u <= static_cast<float>(nx_) && v >= 0.0f && v <= static_cast<float>(ny_);
}

void CoarseProjection::deposit(std::vector<float>& field, Vec2 x, float w) const {
    // Cell centres sit at i + 1/2; weights beyond an edge fold back into the edge cell (a wall
    // reflects the count).
    const Stencil a = stencil((x.x - origin_.x) / cellX_ - 0.5f, nx_), b = stencil((x.y - origin_.y) / cellY_ - 0.5f, ny_);
    float* row0 = field.data() + static_cast<std::size_t>(b.lo) * static_cast<std::size_t>(nx_);
    float* row1 = field.data() + static_cast<std::size_t>(b.hi) * static_cast<std::size_t>(nx_);
    const float w0 = w * (1.0f - b.w), w1 = w * b.w;
    row0[a.lo] += w0 * (1.0f - a.w);
    row0[a.hi] += w0 * a.w;
    row1[a.lo] += w1 * (1.0f - a.w);
    row1[a.hi] += w1 * a.w;
}

void CoarseProjection::depositCounts(const PassContext& ctx) {
    const float weight = ctx.spacing * ctx.spacing / (cellX_ * cellY_);  // one particle per rest count
    std::fill(count_.begin(), count_.end(), 0.0f);
    for (const Vec2& x : ctx.particles.previous) deposit(count_, x, weight);
}

void CoarseProjection::countParticles(const PassContext& ctx, float slack, const std::vector<SolidArea>& solids) {
    depositCounts(ctx);
    // Solids: the share of each cell they cover is space the fluid cannot fill (pieces outside the
    // grid, a wall beyond the container, are not folded back in).
    anySolid_ = anchored_ = false;
    const float perArea = 1.0f / (cellX_ * cellY_);
    for (const SolidArea& a : solids)
        if (insideGrid(a.position)) {
            deposit(solid_, a.position, a.area * perArea);
            anySolid_ = true;
            anchored_ = anchored_ || a.body < 0;
        }
    // A cell is fluid when particles fill at least half of its open part, solid when almost nothing
    // of it is open (no pressure, no flux), air otherwise (phi = 0: the free surface).
    for (std::size_t c = 0; c < count_.size(); ++c) {
        const float open = 1.0f - solid_[c];
        if (open < kMinOpen) kind_[c] = kSolid;
        else kind_[c] = count_[c] >= kFilled * open ? kFluid : kAir;
        if (kind_[c] != kFluid) phi_[c] = 0.0f;
    }
    // Fluid in an edge cell of a closed grid can push on the container's walls.
    wallContact_ = false;
    if (closed_)
        for (int y = 0; y < ny_ && !wallContact_; ++y)
            for (int x = 0; x < nx_; ++x)
                if ((x == 0 || y == 0 || x == nx_ - 1 || y == ny_ - 1) && kind_[cellOf(x, y)] == kFluid) {
                    wallContact_ = true;
                    break;
                }
    excessRhs(slack);
    // Gradient scale of every face: 0 into a solid cell or through a closed edge, 1 between fluid
    // cells, 1/theta between a fluid and an air cell (phi = 0 at the surface, theta of the way across).
    auto scale = [&](int a, int b) {
        const unsigned char ka = kind_[a], kb = kind_[b];
        if (ka == kSolid || kb == kSolid) return 0.0f;
        if (ka == kb) return ka == kFluid ? 1.0f : 0.0f;
        const int f = ka == kFluid ? a : b, e = ka == kFluid ? b : a;
        const float cf = count_[f] + solid_[f], ce = count_[e] + solid_[e];
        const float theta = cf > ce ? (cf - kFilled) / (cf - ce) : 1.0f;
        return 1.0f / std::clamp(theta, kMinTheta, 1.0f);
    };
    for (int y = 0; y < ny_; ++y)
        for (int x = 0; x <= nx_; ++x) {
            float g;
            if (x > 0 && x < nx_) g = scale(cellOf(x - 1, y), cellOf(x, y));
            else g = closed_ ? 0.0f : 1.0f;
            scaleX_[static_cast<std::size_t>(y) * (nx_ + 1) + x] = g;
        }
    for (int y = 0; y <= ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
            float g;
            if (y > 0 && y < ny_) g = scale(cellOf(x, y - 1), cellOf(x, y));
            else g = closed_ ? 0.0f : 1.0f;
            scaleY_[static_cast<std::size_t>(y) * nx_ + x] = g;
        }
}

void CoarseProjection::excessRhs(float slack) {
    // Compression beyond the slack is pushed out everywhere; expansion beyond it is drawn in only in
    // cells clear of solids whose four neighbours hold fluid too (a cell at the surface is short of
    // particles because it is partly empty; next to a body, because the fluid keeps its distance, and
    // drawing it in there sucked a floating crate down at 700 times its weight). One-sided
    // everywhere, the counts' noise would only ever push: a settling pool's centre of mass rose 5 mm
    // (3% of its potential energy) in its first 20 frames.
    for (int y = 0; y < ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
            const int c = cellOf(x, y);
            const float excess = count_[c] + solid_[c] - 1.0f;
            float r = std::max(excess - slack, 0.0f);
            if (kind_[c] == kFluid && excess < -slack && solid_[c] == 0.0f) {
                auto full = [&](int i, int j) {
                    if (i < 0 || i >= nx_ || j < 0 || j >= ny_) return closed_;
                    return kind_[cellOf(i, j)] == kFluid && solid_[cellOf(i, j)] == 0.0f;
                };
                if (full(x - 1, y) && full(x + 1, y) && full(x, y - 1) && full(x, y + 1)) r = excess + slack;
            }
            rhs_[c] = kind_[c] == kFluid ? kExcessShare * r : 0.0f;
        }
}

void CoarseProjection::addMoveCompression(const PassContext& ctx, const std::vector<MovableBody>& bodies) {
    // This substep's move of every particle (prediction, relaxation), carried to the cell faces with
    // cloud-in-cell weights and averaged there (a particle-in-cell transfer): x faces sit at (i, j + 1/2)
    // in cell units, y faces at (i + 1/2, j).
    std::fill(flowX_.begin(), flowX_.end(), 0.0f);
    std::fill(flowY_.begin(), flowY_.end(), 0.0f);
    std::fill(weightX_.begin(), weightX_.end(), 0.0f);
    std::fill(weightY_.begin(), weightY_.end(), 0.0f);
    auto splat = [](std::vector<float>& flow, std::vector<float>& weight, int width, int height, float u, float v,
                    float value) {
        const Stencil a = stencil(u, width), b = stencil(v, height);
        const std::size_t r0 = static_cast<std::size_t>(b.lo) * static_cast<std::size_t>(width);
        const std::size_t r1 = static_cast<std::size_t>(b.hi) * static_cast<std::size_t>(width);
        const float w[4] = {(1.0f - a.w) * (1.0f - b.w), a.w * (1.0f - b.w), (1.0f - a.w) * b.w, a.w * b.w};
        const std::size_t at[4] = {r0 + a.lo, r0 + a.hi, r1 + a.lo, r1 + a.hi};
        for (int k = 0; k < 4; ++k) {
            flow[at[k]] += w[k] * value;
            weight[at[k]] += w[k];
        }
    };
    const ParticleStore& p = ctx.particles;
    for (std::size_t i = 0; i < p.position.size(); ++i) {
        const Vec2 x = p.position[i], move = x - p.previous[i];
        const float u = (x.x - origin_.x) / cellX_, v = (x.y - origin_.y) / cellY_;
        splat(flowX_, weightX_, nx_ + 1, ny_, u, v - 0.5f, move.x);
        splat(flowY_, weightY_, nx_, ny_ + 1, u - 0.5f, v, move.y);
    }
    // Each face's mean move.
    for (std::size_t f = 0; f < flowX_.size(); ++f) flowX_[f] = weightX_[f] > 0.0f ? flowX_[f] / weightX_[f] : 0.0f;
    for (std::size_t f = 0; f < flowY_.size(); ++f) flowY_[f] = weightY_[f] > 0.0f ? flowY_[f] / weightY_[f] : 0.0f;
    // The container's walls pass nothing: the move of a face on a wall becomes 0, and that change is
    // part of the pressure's move, so that the particles next to a wall are carried as the ones further
    // in (a particle-in-cell velocity change, as in FLIP). Both ways: stopping only what moves into a
    // wall rectified the moves' noise into a push off the floor (dam_break, stress matrix at 1/120 s:
    // the energy grew by 93%); particles still leave a wall on their own moves, which the face's mean
    // only smooths.
    std::fill(wallX_.begin(), wallX_.end(), 0.0f);
    std::fill(wallY_.begin(), wallY_.end(), 0.0f);
    if (closed_) {
        for (int y = 0; y < ny_; ++y) {
            const std::size_t w = static_cast<std::size_t>(y) * (nx_ + 1), e = w + nx_;
            wallX_[w] = -flowX_[w];
            wallX_[e] = -flowX_[e];
        }
        for (int x = 0; x < nx_; ++x) {
            const std::size_t s = static_cast<std::size_t>(x), n = static_cast<std::size_t>(ny_) * nx_ + x;
            wallY_[s] = -flowY_[s];
            wallY_[n] = -flowY_[n];
        }
    }
    // Flux through each face: the mean move times the face's open share; none where the solve passes
    // none (into a solid, through a closed edge).
    auto flux = [&](const std::vector<float>& flow, const std::vector<float>& scale, std::size_t f, int a, int b) {
        if (scale[f] == 0.0f) return 0.0f;
        const float open = a < 0 || b < 0 ? (anySolid_ ? 1.0f - solid_[a < 0 ? b : a] : 1.0f) : openFace(a, b);
        return open * flow[f];
    };
    for (int y = 0; y < ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
            const int c = cellOf(x, y);
            if (kind_[c] != kFluid) {
                rhs_[c] = 0.0f;
                continue;
            }
            const std::size_t fx = static_cast<std::size_t>(y) * (nx_ + 1) + x;
            const std::size_t fy = static_cast<std::size_t>(y) * nx_ + x;
            const float west = flux(flowX_, scaleX_, fx, x > 0 ? c - 1 : -1, c);
            const float east = flux(flowX_, scaleX_, fx + 1, c, x + 1 < nx_ ? c + 1 : -1);
            const float south = flux(flowY_, scaleY_, fy, y > 0 ? c - nx_ : -1, c);
            const float north = flux(flowY_, scaleY_, fy + nx_, c, y + 1 < ny_ ? c + nx_ : -1);
            // -divergence: a converging move compresses the cell (positive, as the count's excess).
            rhs_[c] -= (east - west) / cellX_ + (north - south) / cellY_;
        }
    // A body moving into the fluid compresses the cells along its outline by the area it sweeps.
    for (const PieceStencil& ps : pieces_) {
        const MovableBody& b = bodies[static_cast<std::size_t>(ps.body)];
        const float swept = ctx.dt * (dot(ps.linear, b.velocity) + ps.angular * b.angularVelocity);
        for (int k = 0; k < PieceStencil::kSize; ++k)
            if (ps.cell[k] >= 0) rhs_[static_cast<std::size_t>(ps.cell[k])] += ps.weight[k] * swept;
    }
}

float CoarseProjection::openFace(int a, int b) const {
    if (!anySolid_) return 1.0f;
    return std::clamp(1.0f - 0.5f * (solid_[a] + solid_[b]), 0.0f, 1.0f);
}

void CoarseProjection::solve() {
    const float wx = 1.0f / (cellX_ * cellX_), wy = 1.0f / (cellY_ * cellY_);
    // A = -laplacian over the fluid cells, each face weighted by its open share (Batty et al. 2007's
    // fractions, so a body's partial cells pass less): phi = 0 in air cells and (open grid) beyond
    // the edges; no flux into solid cells or through the edges of a closed grid. A tiny diagonal keeps
    // a pocket without free surface solvable (its uniform compression then moves nothing).
    const float regular = 1e-6f * (wx + wy);
    auto multiply = [&](const std::vector<float>& v, std::vector<float>& out) {
        for (int y = 0; y < ny_; ++y) {
            for (int x = 0; x < nx_; ++x) {
                const int c = cellOf(x, y);
                if (kind_[c] != kFluid) {
                    out[c] = 0.0f;
                    continue;
                }
                const float vc = v[c];
                float sum = regular * vc;
                // A face's flux: its gradient scale (ghost-fluid surface, no flux into solids) times
                // its open share; phi = 0 in air cells and beyond the edges of an open grid.
                auto side = [&](int n, float w, float scale) {
                    if (scale == 0.0f) return;
                    const float open = n < 0 ? (anySolid_ ? 1.0f - solid_[c] : 1.0f) : openFace(c, n);
                    sum += w * (scale * open) * (vc - (n >= 0 && kind_[n] == kFluid ? v[n] : 0.0f));
                };
                const std::size_t fx = static_cast<std::size_t>(y) * (nx_ + 1) + x;
                const std::size_t fy = static_cast<std::size_t>(y) * nx_ + x;
                side(x > 0 ? c - 1 : -1, wx, scaleX_[fx]);
                side(x + 1 < nx_ ? c + 1 : -1, wx, scaleX_[fx + 1]);
                side(y > 0 ? c - nx_ : -1, wy, scaleY_[fy]);
                side(y + 1 < ny_ ? c + nx_ : -1, wy, scaleY_[fy + nx_]);
                out[c] = sum;
            }
        }
        if (!pieces_.empty()) addBodyTerm(v, out);
    };
    auto dotOf = [&](const std::vector<float>& a, const std::vector<float>& b) {
        double s = 0.0;
        for (std::size_t c = 0; c < a.size(); ++c) s += double(a[c]) * b[c];
        return s;
    };
    multiply(phi_, ap_);
    for (std::size_t c = 0; c < r_.size(); ++c) {
        r_[c] = kind_[c] == kFluid ? rhs_[c] - ap_[c] : 0.0f;
        p_[c] = r_[c];
    }
    const double bNorm = std::sqrt(dotOf(rhs_, rhs_));
    double rr = dotOf(r_, r_);
    if (bNorm == 0.0) {
        std::fill(phi_.begin(), phi_.end(), 0.0f);
        return;
    }
    for (int iteration = 0; iteration < kMaxIterations && std::sqrt(rr) > kTolerance * bNorm; ++iteration) {
        multiply(p_, ap_);
        const double pap = dotOf(p_, ap_);
        if (!(pap > 0.0)) break;
        const float alpha = static_cast<float>(rr / pap);
        for (std::size_t c = 0; c < phi_.size(); ++c) {
            phi_[c] += alpha * p_[c];
            r_[c] -= alpha * ap_[c];
        }
        const double next = dotOf(r_, r_);
        const float beta = static_cast<float>(next / rr);
        rr = next;
        for (std::size_t c = 0; c < p_.size(); ++c) p_[c] = r_[c] + beta * p_[c];
    }
}

void CoarseProjection::sampleWeights(Vec2 p, int cells[4], float weights[4]) const {
    for (int k = 0; k < 4; ++k) {
        cells[k] = -1;
        weights[k] = 0.0f;
    }
    if (!insideGrid(p)) return;
    const Stencil a = stencil((p.x - origin_.x) / cellX_ - 0.5f, nx_);
    const Stencil b = stencil((p.y - origin_.y) / cellY_ - 0.5f, ny_);
    const int xs[4] = {a.lo, a.hi, a.lo, a.hi}, ys[4] = {b.lo, b.lo, b.hi, b.hi};
    const float ws[4] = {(1.0f - a.w) * (1.0f - b.w), a.w * (1.0f - b.w), (1.0f - a.w) * b.w, a.w * b.w};
    float total = 0.0f;
    for (int k = 0; k < 4; ++k) {
        const int c = cellOf(xs[k], ys[k]);
        if (kind_[c] == kSolid || ws[k] == 0.0f) continue;
        total += ws[k];
        if (kind_[c] == kFluid) {
            cells[k] = c;
            weights[k] = ws[k];
        }
    }
    if (!(total > 0.0f)) return;
    for (int k = 0; k < 4; ++k) weights[k] /= total;
}

void CoarseProjection::prepareBodies(const ProjectionSolids& solids, float density) {
    pieces_.clear();
    bodyTerms_.clear();
    if (solids.bodies.empty() || solids.outlines.empty()) return;
    const float cellArea = cellX_ * cellY_;
    for (const MovableBody& b : solids.bodies)
        bodyTerms_.push_back(BodyTerm{density * cellArea / b.mass, density * cellArea / b.inertia});
    for (const SolidOutline& o : solids.outlines) {
        // phi at the surface point, bilinear over the cells that are not solid. (Extrapolating along
        // the normal from samples further out, or sampling half a cell out, floated the crates of
        // floating_crates worse: measured in docs/solver.md.)
        PieceStencil ps{};
        sampleWeights(o.position, ps.cell, ps.weight);
        const MovableBody& body = solids.bodies[static_cast<std::size_t>(o.body)];
        const Vec2 r = o.position - body.centre;
        ps.linear = (o.length / cellArea) * o.normal;
        ps.angular = (r.x * o.normal.y - r.y * o.normal.x) * o.length / cellArea;
        ps.body = o.body;
        pieces_.push_back(ps);
    }
}

void CoarseProjection::addBodyTerm(const std::vector<float>& v, std::vector<float>& out) const {
    // J^T v: the force-like moment of v on each body; M^-1 of it (times rho A_cell) is how far v's
    // pressure moves the body; J of that is the solid share it moves out of each cell.
    bodyScratch_.assign(3 * bodyTerms_.size(), 0.0f);
    for (const PieceStencil& ps : pieces_) {
        float g = 0.0f;
        for (int k = 0; k < PieceStencil::kSize; ++k)
            if (ps.cell[k] >= 0) g += ps.weight[k] * v[static_cast<std::size_t>(ps.cell[k])];
        float* y = &bodyScratch_[3 * static_cast<std::size_t>(ps.body)];
        y[0] += g * ps.linear.x;
        y[1] += g * ps.linear.y;
        y[2] += g * ps.angular;
    }
    for (std::size_t b = 0; b < bodyTerms_.size(); ++b) {
        bodyScratch_[3 * b] *= bodyTerms_[b].inverseMass;
        bodyScratch_[3 * b + 1] *= bodyTerms_[b].inverseMass;
        bodyScratch_[3 * b + 2] *= bodyTerms_[b].inverseInertia;
    }
    for (const PieceStencil& ps : pieces_) {
        const float* z = &bodyScratch_[3 * static_cast<std::size_t>(ps.body)];
        const float flux = ps.linear.x * z[0] + ps.linear.y * z[1] + ps.angular * z[2];
        for (int k = 0; k < PieceStencil::kSize; ++k)
            if (ps.cell[k] >= 0) out[static_cast<std::size_t>(ps.cell[k])] += ps.weight[k] * flux;
    }
}

void CoarseProjection::extendIntoAir() {
    // A face between two air cells has no gradient of its own; a particle in a partly filled cell at
    // the surface reads it and would get less than the fluid under it. Such faces take the mean of
    // their neighbours (along both axes) that have one, two layers deep (the velocity extrapolation
    // of particle-in-cell fluids).
    auto airFace = [&](int a, int b) {
        return (a < 0 || kind_[a] == kAir) && (b < 0 || kind_[b] == kAir);
    };
    auto extend = [&](std::vector<float>& grad, std::vector<unsigned char>& known, int width, int height,
                      auto&& sides) {
        known.assign(grad.size(), 1);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                int a, b;
                sides(x, y, a, b);
                if (airFace(a, b)) known[static_cast<std::size_t>(y) * width + x] = 0;
            }
        for (int layer = 0; layer < 2; ++layer) {
            extended_.assign(grad.size(), 0);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    const std::size_t f = static_cast<std::size_t>(y) * width + x;
                    if (known[f]) continue;
                    float sum = 0.0f;
                    int n = 0;
                    auto take = [&](int i, int j) {
                        if (i < 0 || j < 0 || i >= width || j >= height) return;
                        const std::size_t g = static_cast<std::size_t>(j) * width + i;
                        if (known[g] == 1) {
                            sum += grad[g];
                            ++n;
                        }
                    };
                    take(x - 1, y);
                    take(x + 1, y);
                    take(x, y - 1);
                    take(x, y + 1);
                    if (n > 0) {
                        grad[f] = sum / static_cast<float>(n);
                        extended_[f] = 1;
                    }
                }
            for (std::size_t f = 0; f < grad.size(); ++f)
                if (extended_[f]) known[f] = 1;
        }
    };
    extend(gradX_, knownX_, nx_ + 1, ny_, [&](int x, int y, int& a, int& b) {
        a = x > 0 ? cellOf(x - 1, y) : -1;
        b = x < nx_ ? cellOf(x, y) : -1;
    });
    extend(gradY_, knownY_, nx_, ny_ + 1, [&](int x, int y, int& a, int& b) {
        a = y > 0 ? cellOf(x, y - 1) : -1;
        b = y < ny_ ? cellOf(x, y) : -1;
    });
}

void CoarseProjection::displace(PassContext& ctx, ProjectionSolids& solids, double fluidMass, float density) {
    auto phiAt = [&](int x, int y) { return kind_[cellOf(x, y)] == kFluid ? phi_[cellOf(x, y)] : 0.0f; };
    // Face displacements d = -grad phi (x faces: nx+1 per row; y faces: ny+1 per column), with each
    // face's gradient scale (none through a closed edge or into a solid cell; the ghost-fluid surface).
    for (int y = 0; y < ny_; ++y)
        for (int x = 0; x <= nx_; ++x) {
            const std::size_t f = static_cast<std::size_t>(y) * (nx_ + 1) + x;
            float d;
            if (x > 0 && x < nx_) d = -(phiAt(x, y) - phiAt(x - 1, y)) / cellX_;
            else d = x == 0 ? -phiAt(0, y) / cellX_ : phiAt(nx_ - 1, y) / cellX_;
            gradX_[f] = scaleX_[f] * d;
        }
    for (int y = 0; y <= ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
            const std::size_t f = static_cast<std::size_t>(y) * nx_ + x;
            float d;
            if (y > 0 && y < ny_) d = -(phiAt(x, y) - phiAt(x, y - 1)) / cellY_;
            else d = y == 0 ? -phiAt(x, 0) / cellY_ : phiAt(x, ny_ - 1) / cellY_;
            gradY_[f] = scaleY_[f] * d;
        }
    for (std::size_t f = 0; f < gradX_.size(); ++f) gradX_[f] += wallX_[f];
    for (std::size_t f = 0; f < gradY_.size(); ++f) gradY_[f] += wallY_[f];
    extendIntoAir();
    const int n = ctx.particles.size();
    const float sx = 1.0f / cellX_, sy = 1.0f / cellY_;
    const float maxStep = kMaxStep * ctx.radius;
    auto displacement = [&](Vec2 x) {
        // x faces sit at (i, j + 1/2) in cell units, y faces at (i + 1/2, j).
        const float u = (x.x - origin_.x) * sx, v = (x.y - origin_.y) * sy;
        Vec2 d = Vec2{bilinear(gradX_, nx_ + 1, ny_, u, v - 0.5f), bilinear(gradY_, nx_, ny_ + 1, u - 0.5f, v)};
        const float len2 = d.x * d.x + d.y * d.y;
        if (len2 > maxStep * maxStep) d = (maxStep / std::sqrt(len2)) * d;
        return d;
    };
    // The pressure on a body's outline, P = rho phi / dt^2 (the pressure whose gradient
    // gives fluid of density rho the projection's displacement over dt), read with the stencils the
    // coupled solve used.
    Vec2 bodies{};
    for (std::size_t k = 0; k < pieces_.size(); ++k) {
        const PieceStencil& ps = pieces_[k];
        // A free-surface fluid pushes and does not pull: where the two-sided solve drew fluid into
        // an under-full region (phi < 0), a body gets nothing (it then yields less than the solve
        // allowed for, which only leaves some of the expansion to the next substep).
        float onOutline = 0.0f;
        for (int j = 0; j < PieceStencil::kSize; ++j)
            if (ps.cell[j] >= 0) onOutline += ps.weight[j] * std::max(phi_[static_cast<std::size_t>(ps.cell[j])], 0.0f);
        SolidOutline& o = solids.outlines[k];
        o.impulse = (-density * onOutline * o.length / ctx.dt) * o.normal;
        bodies = bodies + o.impulse;
    }
    Vec2* positions = ctx.particles.position.data();
    if (wallContact_ || anchored_) {
        forEachParticleRange(*ctx.tasks, n, [&](int begin, int end) {
            for (int i = begin; i < end; ++i) positions[i] = positions[i] + displacement(positions[i]);
        });
        return;
    }
    // Without walls or solids that do not yield within reach, nothing can take up momentum: remove the
    // mass-weighted mean of the fluid's moves and the bodies' impulses, which the discrete free surface
    // (phi = 0 at the centres of the empty cells, not at the particles) leaves.
    step_.resize(static_cast<std::size_t>(n));
    Vec2* step = step_.data();
    forEachParticleRange(*ctx.tasks, n, [&](int begin, int end) {
        for (int i = begin; i < end; ++i) step[i] = displacement(positions[i]);
    });
    double mx = double(bodies.x) * ctx.dt, my = double(bodies.y) * ctx.dt;
    for (int i = 0; i < n; ++i) {
        const double m = ctx.materials.mass[ctx.particles.material[static_cast<std::size_t>(i)]];
        mx += m * step[i].x;
        my += m * step[i].y;
    }
    const Vec2 mean{static_cast<float>(mx / fluidMass), static_cast<float>(my / fluidMass)};
    forEachParticleRange(*ctx.tasks, n, [&](int begin, int end) {
        for (int i = begin; i < end; ++i) positions[i] = positions[i] + (step[i] - mean);
    });
}

void CoarseProjection::apply(PassContext& ctx, float slack, ProjectionSolids& solids) {
    for (SolidOutline& o : solids.outlines) o.impulse = Vec2{};
    if (ctx.particles.size() == 0) return;
    if (!layout(ctx)) {
        nx_ = ny_ = 0;
        phi_.clear();
        return;
    }
    countParticles(ctx, slack, solids.areas);
    // The fluid's mean mass per area, for the pressure on bodies and the momentum balance.
    double fluidMass = 0.0;
    if (!solids.outlines.empty() || !(wallContact_ || anchored_))
        for (int i = 0; i < ctx.particles.size(); ++i)
            fluidMass += ctx.materials.mass[ctx.particles.material[static_cast<std::size_t>(i)]];
    const float density = static_cast<float>(fluidMass / (double(ctx.particles.size()) * ctx.spacing * ctx.spacing));
    prepareBodies(solids, density);
    addMoveCompression(ctx, solids.bodies);
    solve();
    displace(ctx, solids, fluidMass, density);
    dt_ = ctx.dt;
}

float CoarseProjection::pressureAt(Vec2 pos, float radius, float pressureMoment) const {
    if (nx_ == 0 || dt_ <= 0.0f) return 0.0f;
    // phi at cell centres, bilinear. One Gauss-Seidel sweep of Clavet's relaxation moves a particle by
    // (1/4) dt^2 h A dP/dy under a pressure gradient (docs/solver.md), the projection by dphi/dy: the
    // pressure that would move it as far is 4 phi / (dt^2 h A).
    const float phi = bilinear(phi_, nx_, ny_, (pos.x - origin_.x) / cellX_ - 0.5f, (pos.y - origin_.y) / cellY_ - 0.5f);
    return 4.0f * phi / (dt_ * dt_ * radius * pressureMoment);
}

bool CoarseProjection::consistent() const {
    if (nx_ < 0 || ny_ < 0 || (nx_ == 0) != (ny_ == 0)) return false;
    if (phi_.size() != static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_)) return false;
    if (nx_ > 0 && !(cellX_ > 0.0f && cellY_ > 0.0f && std::isfinite(cellX_) && std::isfinite(cellY_))) return false;
    if (!(dt_ >= 0.0f) || !isFinite(origin_)) return false;
    for (float f : phi_)
        if (!std::isfinite(f)) return false;
    return true;
}

}  // namespace fluid
