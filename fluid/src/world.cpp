// World: the public API, validation on entry, and step(): the substep pipeline of Clavet et al. 2005,
// Algorithm 1, run as a table of passes, each skipped when the scene lacks what it needs.
//
//   step(dt): plan substeps (speed and stiffness limits) ->
//     for each substep: emit -> gravity -> predict -> grid (sort, reorder) -> viscosity
//                       -> relaxation x R -> projection -> container -> velocity [-> xsph]
#include "fluid/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "passes/apply_gravity.h"
#include "passes/collide_container.h"
#include "passes/mix_colors.h"
#include "passes/pass_context.h"
#include "passes/predict_positions.h"
#include "passes/update_velocities.h"
#include "lattice_fill.h"
#include "particle_sources.h"
#include "world_impl.h"
#include "world_validation.h"

namespace fluid {
namespace {

// Features a scene may lack; a pass runs only when all the features it requires are present.
enum Feature : unsigned {
    kNone = 0,
    kHasSources = 1u << 0,     // nozzles, emitters or sinks
    kHasGravity = 1u << 1,
    kHasViscosity = 1u << 2,
    kHasContainer = 1u << 3,
    kHasSolids = 1u << 4,
    kHasBoundaries = 1u << 5,  // container or solids
    kHasSprings = 1u << 6,     // springs exist or a material forms them
    kHasProjection = 1u << 7,  // SolverDef::coarseProjection
    kHasXsph = 1u << 8,        // Position Based Fluids with XSPH viscosity
};

struct PassEntry {
    Pass pass;
    unsigned requires;
    void (*run)(World::Impl&, PassContext&);
};

void runEmit(World::Impl& w, PassContext& ctx) { emitAndDrain(w, ctx.dt); }
void runGravity(World::Impl&, PassContext& ctx) { applyGravity(ctx); }
void runPredict(World::Impl&, PassContext& ctx) { predictPositions(ctx); }
void runGrid(World::Impl& w, PassContext&) {
    w.grid.build(w.particles.position.data(), w.particles.size(), w.radius, *w.tasks);
    w.particles.permute(w.grid.order(), *w.tasks);
}
void runBoundaries(World::Impl& w, PassContext& ctx);
void runViscosity(World::Impl& w, PassContext& ctx) { applyViscosity(ctx, w.viscosityScratch); }
void runSprings(World::Impl& w, PassContext& ctx) { applySprings(ctx, w.springs, w.springScratch); }
void runRelaxation(World::Impl& w, PassContext& ctx) {
    if (w.def.solver.pressureMethod == PressureMethod::positionBased) {
        relaxPositionBased(ctx, w.positionBasedScratch);
        return;
    }
    for (int k = 0; k < w.def.solver.relaxationIterations; ++k) relaxDoubleDensity(ctx, w.relaxationScratch);
}
void runProjection(World::Impl& w, PassContext& ctx) {
    w.coarseProjection.apply(ctx, w.def.solver.targetDensityError, w.solids);
}
void runSolids(World::Impl& w, PassContext& ctx);
void runContainer(World::Impl&, PassContext& ctx) { collideContainer(ctx); }
void runFriction(World::Impl& w, PassContext& ctx) { w.boundaries.applyFriction(w.particles, w.materials, ctx.dt); }
void runVelocity(World::Impl& w, PassContext& ctx) {
    const int bad = updateVelocities(ctx, w.nonFinite);
    if (bad > 0) w.removeMarked(w.nonFinite, DestructionReason::nonFinite);
}
void runXsph(World::Impl& w, PassContext& ctx) {
    // The grid indexes this substep's particles; after a removal (buried in a solid, non-finite) it
    // no longer does, and this substep goes without XSPH.
    if (w.grid.order().size() != static_cast<std::size_t>(w.particles.size())) return;
    applyXsphViscosity(ctx, w.positionBasedScratch);
}

// Particles a solid collider asked to destroy (deep inside it), removed after the velocity pass.
int removeBuried(World::Impl& w) {
    if (w.buriedCount == 0) return 0;
    const int count = w.buriedCount;
    w.removeMarked(w.buried, DestructionReason::solid);
    w.buried.clear();
    w.buriedCount = 0;
    return count;
}

// Algorithm 1 of Clavet et al. 2005, in order (springs and bodies join in later modules); with
// PressureMethod::positionBased the relaxation is Macklin & Mueller's constraint solve and XSPH may follow
// the velocity update (their Algorithm 1, line 22).
constexpr PassEntry kPipeline[] = {
    {Pass::emit, kHasSources, runEmit},
    {Pass::gravity, kHasGravity, runGravity},
    {Pass::predict, kNone, runPredict},
    {Pass::grid, kNone, runGrid},
    {Pass::boundaries, kHasBoundaries, runBoundaries},
    {Pass::viscosity, kHasViscosity, runViscosity},
    {Pass::springs, kHasSprings, runSprings},
    {Pass::relaxation, kNone, runRelaxation},
    {Pass::projection, kHasProjection, runProjection},
    {Pass::friction, kHasBoundaries, runFriction},
    {Pass::solids, kHasSolids, runSolids},
    {Pass::container, kHasContainer, runContainer},
    {Pass::velocity, kNone, runVelocity},
    {Pass::xsph, kHasXsph, runXsph},
};

unsigned sceneFeatures(const World::Impl& w) {
    unsigned f = kNone;
    for (const Nozzle& n : w.nozzles)
        if (n.alive) f |= kHasSources;
    for (const Emitter& e : w.emitters)
        if (e.alive) f |= kHasSources;
    for (const World::Impl::Sink& s : w.sinks)
        if (s.alive) f |= kHasSources;
    if (w.def.gravity.x != 0.0f || w.def.gravity.y != 0.0f) f |= kHasGravity;
    if (w.materials.anyViscous()) f |= kHasViscosity;
    if (!w.springs.empty() || w.materials.anyViscoelastic()) f |= kHasSprings;
    if (w.def.container.enabled) f |= kHasContainer | kHasBoundaries;
    if (w.def.solver.coarseProjection) f |= kHasProjection;
    if (w.def.solver.pressureMethod == PressureMethod::positionBased && w.def.solver.positionBased.xsphViscosity > 0.0f)
        f |= kHasXsph;
    return f;
}

Aabb particleBounds(const ParticleStore& p) {
    if (p.position.empty()) return Aabb{};
    Aabb b{p.position[0], p.position[0]};
    for (const Vec2& x : p.position) {
        b.lower = Vec2{std::min(b.lower.x, x.x), std::min(b.lower.y, x.y)};
        b.upper = Vec2{std::max(b.upper.x, x.x), std::max(b.upper.y, x.y)};
    }
    return b;
}

double millisecondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

namespace {
// Solids pass: defined here (not in passes/) because it only hands the substep to the hooks; the
// collision itself lives with the solids (coupling/ for Box2D).
void runSolids(World::Impl& w, PassContext& ctx) {
    SubstepAccess access(*w.self, ctx.dt);
    w.hooks->collide(access);
    w.profile.destroyedBySolids += removeBuried(w);
}

// Boundaries pass: container walls, then the hooks' solids, grouped by particle for the relaxation.
void runBoundaries(World::Impl& w, PassContext& ctx) {
    w.boundaries.clear();
    w.solids.clear();
    const float reach = w.boundaryKernel.reach();
    if (w.def.container.enabled) {
        // Room for every particle that can lie within reach of a wall (twice: corners), so that the
        // sample list does not grow as the fluid spreads along the walls: the walls' band of width
        // reach holds at most perimeter * (reach + spacing) / spacing^2 particles, far fewer than the
        // fluid in a deep tank. Solids' samples grow the list to its high-water mark.
        const Aabb& box = w.def.container.box;
        const double perimeter = 2.0 * (double(box.upper.x - box.lower.x) + double(box.upper.y - box.lower.y));
        const double band = perimeter * (reach + w.spacing) / (double(w.spacing) * w.spacing);
        const std::size_t bound = static_cast<std::size_t>(std::min(2.0 * w.particles.size(), 2.0 * band + 64.0));
        w.boundaries.samples.reserve(bound);
    }
    if (w.def.container.enabled) w.boundaries.addContainerWalls(w.particles, w.materials, w.def.container, reach);
    if (w.hooks) {
        SubstepAccess access(*w.self, ctx.dt);
        w.hooks->sampleBoundaries(access);
    }
    w.boundaries.finish(w.particles.size());
}
}  // namespace

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) { impl_->self = this; }
World::~World() = default;

Result<std::unique_ptr<World>> World::create(const WorldDef& def) {
    Result<std::unique_ptr<World>> r;
    r.status = validateWorldDef(def);
    if (!r.status) return r;
    auto impl = std::make_unique<Impl>();
    impl->def = def;
    impl->spacing = def.particleSpacing;
    impl->radius = def.interactionRadius > 0.0f ? def.interactionRadius : kDefaultRadiusFactor * def.particleSpacing;
    impl->lattice = computeLatticeSums(impl->radius / impl->spacing);
    impl->compressionC = compressionConstant(impl->lattice);
    impl->springScale = 1.0f / (impl->lattice.springModulus * impl->spacing * impl->spacing);
    impl->boundaryKernel.build(impl->spacing, impl->radius);
    if (def.taskSystem) {
        impl->tasks = def.taskSystem;
    } else if (def.threads > 1) {
        impl->ownPool = std::make_unique<ThreadPool>(def.threads);
        impl->tasks = impl->ownPool.get();
    }
    if (def.maxParticles > 0 && def.limitPolicy == ParticleLimitPolicy::destroyOldest) impl->particles.enableBirth();
    const std::size_t workers = static_cast<std::size_t>(impl->tasks->workerCount());
    impl->relaxationScratch.resize(workers);
    impl->viscosityScratch.resize(workers);
    impl->positionBasedScratch.workers.resize(workers);
    r.value.reset(new World(std::move(impl)));
    return r;
}

Result<MaterialId> World::createMaterial(const MaterialDef& def) {
    Result<MaterialId> r;
    r.status = validateMaterialDef(def);
    if (!r.status) return r;
    if (impl_->materials.size() >= 65535) {
        r.status = Status::error("createMaterial: a world holds at most 65535 materials");
        return r;
    }
    const float rest = def.restDensity > 0.0f ? def.restDensity : impl_->lattice.density;
    const float rho0 = rest + nearPressureOffset(impl_->lattice, def.nearStiffnessRatio);
    r.value = static_cast<MaterialId>(impl_->materials.size());
    impl_->materials.add(def, impl_->spacing, rest, rho0);
    return r;
}

int World::materialCount() const { return impl_->materials.size(); }
const MaterialDef& World::material(MaterialId id) const { return impl_->materials.def(id); }
float World::restDensity(MaterialId id) const { return impl_->materials.restDensity[id]; }
float World::pressureRestDensity(MaterialId id) const { return impl_->materials.pressureRest[id]; }
float World::particleMass(MaterialId id) const { return impl_->materials.mass[id]; }

Result<ParticleId> World::createParticle(const ParticleDef& def) {
    Result<ParticleId> r;
    r.status = validateParticleDef(def, materialCount());
    if (!r.status) return r;
    if (makeRoomFor(*impl_, 1) < 1) {
        r.status = Status::error("createParticle: the world holds WorldDef.maxParticles = " +
                                 std::to_string(impl_->def.maxParticles) + " particles already (policy refuse)");
        return r;
    }
    const std::uint32_t color = def.color != 0 ? def.color : impl_->materials.def(def.material).color;
    r.value = impl_->particles.add(def.position, def.velocity, def.material, color, def.userData);
    setLifetimes(*impl_, particleCount() - 1, def.lifetime);
    return r;
}

namespace {

Result<int> addSites(World::Impl& w, const std::vector<Vec2>& sites, const FillDef& def, const char* call) {
    Result<int> r;
    if (sites.empty()) {
        r.status = Status::error(std::string(call) + ": the shape holds no lattice site at spacing " +
                                 std::to_string(w.spacing) + " m");
        return r;
    }
    const std::uint32_t color = def.color != 0 ? def.color : w.materials.def(def.material).color;
    // Under the particle limit a fill creates the sites that fit, in lattice order.
    const int count = makeRoomFor(w, static_cast<int>(sites.size()));
    const int first = w.particles.size();
    w.particles.reserveMore(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) w.particles.add(sites[static_cast<std::size_t>(k)], def.velocity, def.material, color, 0);
    setLifetimes(w, first, def.lifetime);
    r.value = count;
    return r;
}

}  // namespace

Result<int> World::fillBox(const Aabb& box, const FillDef& def) {
    Result<int> r;
    r.status = validateFillDef(def, materialCount());
    if (r.status) r.status = validateBoxShape(box, "fillBox");
    if (!r.status) return r;
    impl_->fillSites.clear();
    latticeInBox(box, impl_->spacing, impl_->fillSites);
    return addSites(*impl_, impl_->fillSites, def, "fillBox");
}

Result<int> World::fillCircle(Vec2 center, float radius, const FillDef& def) {
    Result<int> r;
    r.status = validateFillDef(def, materialCount());
    if (r.status) r.status = validateCircleShape(center, radius, "fillCircle");
    if (!r.status) return r;
    impl_->fillSites.clear();
    latticeInCircle(center, radius, impl_->spacing, impl_->fillSites);
    return addSites(*impl_, impl_->fillSites, def, "fillCircle");
}

Result<int> World::fillPolygon(const Vec2* vertices, int vertexCount, const FillDef& def) {
    Result<int> r;
    r.status = validateFillDef(def, materialCount());
    if (r.status) r.status = validatePolygonShape(vertices, vertexCount, "fillPolygon");
    if (!r.status) return r;
    impl_->fillSites.clear();
    latticeInConvexPolygon(vertices, vertexCount, impl_->spacing, impl_->fillSites);
    return addSites(*impl_, impl_->fillSites, def, "fillPolygon");
}

Status World::destroyParticle(ParticleId id) {
    const int index = impl_->particles.indexOf(id);
    if (index < 0) return Status::error("destroyParticle: the particle does not exist (destroyed already?)");
    std::vector<std::uint8_t> remove(static_cast<std::size_t>(particleCount()), 0);
    remove[static_cast<std::size_t>(index)] = 1;
    impl_->removeMarked(remove, DestructionReason::user);
    return Status::ok();
}

int World::destroyParticlesInBox(const Aabb& box) {
    const ParticleStore& p = impl_->particles;
    std::vector<std::uint8_t> remove(p.position.size(), 0);
    int count = 0;
    for (std::size_t i = 0; i < p.position.size(); ++i) {
        const Vec2 x = p.position[i];
        if (x.x >= box.lower.x && x.x <= box.upper.x && x.y >= box.lower.y && x.y <= box.upper.y) {
            remove[i] = 1;
            ++count;
        }
    }
    if (count > 0) impl_->removeMarked(remove);
    return count;
}

Result<NozzleId> World::createNozzle(const NozzleDef& def) {
    Result<NozzleId> r;
    r.status = validateNozzleDef(def, materialCount(), impl_->spacing);
    if (!r.status) return r;
    Nozzle n;
    n.def = def;
    impl_->nozzles.push_back(n);
    r.value = static_cast<NozzleId>(impl_->nozzles.size() - 1);
    return r;
}

Status World::destroyNozzle(NozzleId id) {
    if (id < 0 || id >= static_cast<int>(impl_->nozzles.size()) || !impl_->nozzles[id].alive)
        return Status::error("destroyNozzle: no such nozzle (" + std::to_string(id) + ")");
    impl_->nozzles[id].alive = false;
    return Status::ok();
}

namespace {
// The frame's plan, the scene's features and its stiffest spring, as step() uses them (hooks asked
// whether solids are near); forcedSubsteps > 0 replaces the planned substep count.
struct FramePlan {
    SubstepPlan plan;
    unsigned features = 0;
    float springStiffness = 0.0f;
};

FramePlan planFrame(World::Impl& w, float dt, SolidHooks* hooks, int forcedSubsteps) {
    FramePlan f;
    unsigned& features = f.features;
    features = sceneFeatures(w);
    float fastest = 0.0f, fastestSolid = 0.0f;
    for (const Vec2& v : w.particles.velocity) fastest = std::max(fastest, dot(v, v));
    fastest = std::sqrt(fastest);
    if (hooks) {
        // Solids count when they come within reach of where the fluid can get to in this frame.
        const float sweep = fastest * dt + w.radius;
        Aabb reach = particleBounds(w.particles);
        reach.lower = reach.lower - Vec2{sweep, sweep};
        reach.upper = reach.upper + Vec2{sweep, sweep};
        if (hooks->hasSolidsNear(reach)) {
            features |= kHasSolids | kHasBoundaries;
            fastestSolid = hooks->fastestSolidSpeed();
        }
    }
    float springStiffness = w.springs.maxStiffness();
    for (int m = 0; m < w.materials.size(); ++m)
        springStiffness = std::max(springStiffness, w.materials.def(m).springStiffness * w.springScale);
    SolverDef solver = w.def.solver;
    if (forcedSubsteps > 0) solver.substeps = forcedSubsteps;
    f.plan = w.planner.plan(solver, w.particles, w.materials, w.def.gravity, w.spacing, w.radius, w.compressionC,
                            dt, fastest, fastestSolid, springStiffness);
    f.springStiffness = springStiffness;
    return f;
}

bool nothingToSimulate(const World::Impl& w) {
    return w.materials.size() == 0 || (w.particles.size() == 0 && w.nozzles.empty() && w.emitters.empty());
}

// The work of a frame's start, before its substeps: events of the last frame go, lifetimes run out,
// the game's pending forces act over the frame, and render interpolation keeps the start positions.
void beginFrame(World::Impl& w, float frameDt) {
    w.destructionEvents.clear();
    expireParticles(w);
    applyPendingForces(w, frameDt);
    if (w.particles.hasStepStart()) w.particles.stepStart = w.particles.position;
}

Status stepFrame(World& self, World::Impl& w, float dt, SolidHooks* hooks, int forcedSubsteps);
}  // namespace

Status World::step(float dt, SolidHooks* hooks) {
    Status s = validateFrameDt(dt);
    if (!s) return s;
    if (impl_->paused) return Status::ok();
    beginFrame(*impl_, dt);
    return stepFrame(*this, *impl_, dt, hooks, 0);
}

int World::planSubsteps(float dt, SolidHooks* hooks) {
    if (!validateFrameDt(dt)) return 0;
    if (nothingToSimulate(*impl_)) return 0;
    return planFrame(*impl_, dt, hooks, 0).plan.substeps;
}

Status World::stepWithSubsteps(float dt, int substeps, SolidHooks* hooks) {
    if (substeps < 1 || substeps > 1000000)
        return Status::error("stepWithSubsteps: substeps must be in [1, 1000000] (got " + std::to_string(substeps) +
                             ")");
    Status s = validateFrameDt(dt);
    if (!s) return s;
    if (impl_->paused) return Status::ok();
    beginFrame(*impl_, dt);
    return stepFrame(*this, *impl_, dt, hooks, substeps);
}

Status World::beginLockstepFrame(float frameDt) {
    Status s = validateFrameDt(frameDt);
    if (!s) return s;
    if (!impl_->paused) beginFrame(*impl_, frameDt);
    return Status::ok();
}

Status World::stepLockstepSubstep(float dt, SolidHooks* hooks) {
    Status s = validateFrameDt(dt);
    if (!s) return s;
    if (impl_->paused) return Status::ok();
    return stepFrame(*this, *impl_, dt, hooks, 1);
}

namespace {
Status stepFrame(World& self, World::Impl& w, float dt, SolidHooks* hooks, int forcedSubsteps) {
    const auto stepStart = std::chrono::steady_clock::now();
    StepProfile& prof = w.profile;
    prof = StepProfile{};
    if (nothingToSimulate(w)) {
        // Nothing to simulate; solids still advance by the whole frame.
        if (hooks) {
            SubstepAccess access(self, dt);
            hooks->advance(access, dt);
        }
        w.time += dt;
        prof.totalMilliseconds = millisecondsSince(stepStart);
        return Status::ok();
    }

    const FramePlan frame = planFrame(w, dt, hooks, forcedSubsteps);
    const SubstepPlan& plan = frame.plan;
    const unsigned features = frame.features;
    const float springStiffness = frame.springStiffness;
    w.hooks = hooks;
    prof.stiffnessCapped = w.materials.setStepStiffness(plan.autoStiffness, plan.maxStiffness) ||
                           springStiffness > plan.maxSpringStiffness;
    prof.substeps = plan.substeps;
    prof.substepDt = plan.dt;
    prof.fluidDepth = plan.depth;
    for (float k : w.materials.stiffness) prof.maxStiffness = std::max(prof.maxStiffness, k);

    int dropped = 0;
    for (int sub = 0; sub < plan.substeps; ++sub) {
        w.boundaries.clear();
        w.solids.clear();
        PassContext ctx{w.particles, w.grid,    w.materials,     w.def,
                        plan.dt,     w.radius,  w.spacing,       &w.boundaries,
                        &w.boundaryKernel, w.springScale, plan.maxSpringStiffness,
                        w.lattice.nearPressureMoment / w.lattice.pressureMoment, w.tasks,
                        &w.rowPipeline};
        for (const PassEntry& e : kPipeline) {
            if ((e.requires & features) != e.requires) continue;
            const int before = w.particles.size();
            const auto t0 = std::chrono::steady_clock::now();
            e.run(w, ctx);
            PassProfile& pp = prof[e.pass];
            pp.milliseconds += millisecondsSince(t0);
            ++pp.runs;
            if (e.pass == Pass::velocity) dropped += before - w.particles.size();
        }
        if (hooks) {
            SubstepAccess access(self, plan.dt);
            hooks->advance(access, plan.dt);
        }
        w.time += plan.dt;
    }
    if (hooks && (features & kHasSolids)) {
        SubstepAccess access(self, plan.dt);
        hooks->finishStep(access);
    }
    if (w.materials.anyColorMixing()) {
        const auto t0 = std::chrono::steady_clock::now();
        mixColors(w.particles, w.grid, w.materials, w.radius, dt, w.colorCandidates);
        prof[Pass::colorMixing].milliseconds += millisecondsSince(t0);
        ++prof[Pass::colorMixing].runs;
    }
    w.hooks = nullptr;
    for (const PassProfile& pp : prof.passes) prof.passesRun += pp.runs > 0;
    prof.totalMilliseconds = millisecondsSince(stepStart);
    if (dropped > 0)
        return Status::error("step: " + std::to_string(dropped) +
                             " particles became non-finite (numerical blow-up) and were removed");
    return Status::ok();
}
}  // namespace

Status World::setGravity(Vec2 gravity) {
    if (!isFinite(gravity)) return Status::error("setGravity: gravity must be finite");
    impl_->def.gravity = gravity;
    return Status::ok();
}

int World::particleCount() const { return impl_->particles.size(); }
const Vec2* World::positions() const { return impl_->particles.position.data(); }
const Vec2* World::velocities() const { return impl_->particles.velocity.data(); }
const MaterialId* World::materials() const { return impl_->particles.material.data(); }
const std::uint32_t* World::colors() const { return impl_->particles.color.data(); }
const std::uint64_t* World::userData() const { return impl_->particles.userData.data(); }
int World::indexOf(ParticleId id) const { return impl_->particles.indexOf(id); }
ParticleId World::idAt(int index) const { return impl_->particles.idAt(index); }

Status World::setVelocity(int index, Vec2 velocity) {
    if (index < 0 || index >= particleCount())
        return Status::error("setVelocity: index " + std::to_string(index) + " out of range");
    if (!isFinite(velocity)) return Status::error("setVelocity: velocity must be finite");
    impl_->particles.velocity[static_cast<std::size_t>(index)] = velocity;
    return Status::ok();
}

void World::computeDensities(std::vector<float>& out) const {
    std::vector<float> nearDensity;
    measureDensities(positions(), particleCount(), impl_->radius, out, nearDensity);
}

void World::computePressures(std::vector<float>& out) const {
    std::vector<float> density, nearDensity;
    measureDensities(positions(), particleCount(), impl_->radius, density, nearDensity);
    const MaterialTable& mt = impl_->materials;
    out.resize(density.size());
    for (std::size_t i = 0; i < density.size(); ++i) {
        const MaterialId m = impl_->particles.material[i];
        out[i] = mt.stiffness[m] * (density[i] - mt.pressureRest[m]) + mt.nearStiffness[m] * nearDensity[i];
        if (impl_->def.solver.coarseProjection)
            out[i] += impl_->coarseProjection.pressureAt(impl_->particles.position[i], impl_->radius,
                                                         impl_->lattice.pressureMoment);
    }
}

const StepProfile& World::profile() const { return impl_->profile; }
double World::time() const { return impl_->time; }
const WorldDef& World::def() const { return impl_->def; }
float World::spacing() const { return impl_->spacing; }
float World::interactionRadius() const { return impl_->radius; }

Aabb World::bounds() const { return particleBounds(impl_->particles); }

Vec2d World::origin() const { return impl_->def.origin; }

void World::shiftOrigin(Vec2 newOrigin) {
    Impl& w = *impl_;
    for (Vec2& x : w.particles.position) x = x - newOrigin;
    for (Vec2& x : w.particles.previous) x = x - newOrigin;
    w.def.container.box.lower = w.def.container.box.lower - newOrigin;
    w.def.container.box.upper = w.def.container.box.upper - newOrigin;
    for (Nozzle& n : w.nozzles) n.def.position = n.def.position - newOrigin;
    for (Vec2& x : w.particles.stepStart) x = x - newOrigin;
    auto shiftRegion = [&](RegionDef& r) {
        r.box.lower = r.box.lower - newOrigin;
        r.box.upper = r.box.upper - newOrigin;
        r.center = r.center - newOrigin;
    };
    for (Emitter& e : w.emitters) shiftRegion(e.def.region);
    for (Impl::Sink& k : w.sinks) shiftRegion(k.def.region);
    w.def.origin.x += newOrigin.x;
    w.def.origin.y += newOrigin.y;
}

Vec2 World::toLocal(Vec2d global) const {
    return Vec2{static_cast<float>(global.x - impl_->def.origin.x), static_cast<float>(global.y - impl_->def.origin.y)};
}

Vec2d World::toGlobal(Vec2 local) const {
    return Vec2d{impl_->def.origin.x + local.x, impl_->def.origin.y + local.y};
}

}  // namespace fluid
