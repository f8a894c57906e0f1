// A fluid world stepped together with a user-owned b2World. One call to CoupledWorld::step(dt):
//
//   clear the step's records (contacts, per-body forces)
//   one fluid world running (the usual case):
//   gravity <- b2World::GetGravity()
//   fluid::World::step(dt, hooks):  plan substeps (fluid speed, stiffness, fastest body near fluid)
//   for each substep of length h = dt / n:
//     fluid: emit -> gravity -> predict -> grid
//     hooks.sampleBoundaries: surfaces within reach of particles (boundary samples); with
//                      SolverDef::coarseProjection also each fixture's area and each dynamic body's
//                      outline, mass and inertia (solid_pieces.h) for the projection's solve
//     fluid: viscosity -> relaxation [-> projection]
//     hooks.collide:   the relaxation's and the projection's pressure on each body, equal and opposite;
//                      for each fixture child near the fluid (AABB test, then grid cells):
//                        swept particle-vs-shape test in the body's frame (pose now -> pose + v h),
//                        project the particle onto the surface, remove the normal relative velocity,
//                        Coulomb friction, restitution, stickiness (Clavet §6, §6.2);
//                        the particle's momentum change goes to the body, at the contact point;
//                        contacts of reportContacts materials (or all, setRecordContacts) are recorded
//     fluid: container -> velocity (v = (x - xPrev) / h)
//     hooks.advance:   each dynamic body gets its summed impulse once (energy-limited; the totals
//                      go to the per-body force log), then b2World::Step(h): bodies and particles
//                      advance by the same substeps
//   hooks.finishStep:  particles left overlapping a body (it moved further than predicted) are
//                      moved out, position only
//   several running: n = max over them of World::planSubsteps(dt); each World::beginLockstepFrame(dt)
//   (lifetimes, pending forces, events of the frame); for each substep of h = dt / n:
//     every running world: World::stepLockstepSubstep(h, its hooks) (as above; advance and finishStep
//     do nothing), then the impulses of all of them applied once and b2World::Step(h); after the
//     last substep every running world's finishStep clean-up
//   none running (all paused): b2World::Step(dt)
//   contact records -> one per (particle, fixture) pair -> begin/end events against the last step
//
// No pointer to a body or fixture is dereferenced after the step it was found in: every substep walks
// the world's body list; the contact and force records of the last step only compare addresses.
#include "coupling/coupled_world.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "body_forces.h"
#include "body_impulses.h"
#include "collision_filter.h"
#include "contact_log.h"
#include "fixture_contact.h"
#include "solid_pieces.h"

namespace coupling {
namespace {

fluid::Vec2 toFluid(const b2Vec2& v) { return fluid::Vec2{v.x, v.y}; }
b2Vec2 toBox2d(const fluid::Vec2& v) { return b2Vec2(v.x, v.y); }

bool overlaps(const b2AABB& a, const fluid::Aabb& b) {
    return a.lowerBound.x <= b.upper.x && a.upperBound.x >= b.lower.x && a.lowerBound.y <= b.upper.y &&
           a.upperBound.y >= b.lower.y;
}

fluid::Aabb grown(const fluid::Aabb& b, float margin) {
    return fluid::Aabb{{b.lower.x - margin, b.lower.y - margin}, {b.upper.x + margin, b.upper.y + margin}};
}

// The body's transform after moving for dt at its current velocities.
b2Transform predictedTransform(const b2Body* body, float dt) {
    const float angle = body->GetAngle() + dt * body->GetAngularVelocity();
    const b2Vec2 center = body->GetWorldCenter() + dt * body->GetLinearVelocity();
    b2Transform xf;
    xf.q.Set(angle);
    xf.p = center - b2Mul(xf.q, body->GetLocalCenter());
    return xf;
}

// How far a body's surface can move in one second, for a bound on a frame's sweep [m/s].
float surfaceSpeed(const b2Body* body, const b2Fixture* f) {
    const b2AABB box = f->GetAABB(0);
    const float reach = (box.GetCenter() - body->GetWorldCenter()).Length() + box.GetExtents().Length();
    return body->GetLinearVelocity().Length() + std::fabs(body->GetAngularVelocity()) * reach;
}

// Colour of a contact in debugDraw (0xAARRGGBB).
constexpr std::uint32_t kContactColor = 0xffff4040u;

}  // namespace

// What every fluid world's hooks share: the bodies' impulses of the substep (several fluid worlds
// push the same bodies), and the step's records.
struct CoupledWorld::Shared {
    BodyImpulses impulses;
    BodyForceLog forces;
    ContactLog contacts;
    bool recordAll = false;  // setRecordContacts
    bool lockstep = false;   // several fluid worlds: CoupledWorld::stepLockstep applies and steps
};

class CoupledWorld::Hooks final : public fluid::SolidHooks {
public:
    Hooks(CoupledWorld& owner, Shared& shared, fluid::World& fluid, int index)
        : owner_(owner), shared_(shared), fluid_(fluid), index_(index) {}

    bool hasSolidsNear(const fluid::Aabb& fluidBounds) override {
        // A body may reach the fluid within the frame: grow the fluid's reach by what a body covers
        // in a tenth of a second (frames are shorter than that).
        fastest_ = 0.0f;
        bool any = false;
        for (b2Body* b = owner_.world_->GetBodyList(); b; b = b->GetNext()) {
            for (b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
                if (f->IsSensor()) continue;
                const float speed = surfaceSpeed(b, f);
                const fluid::Aabb reach = grown(fluidBounds, 0.1f * speed);
                for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) {
                    if (!overlaps(f->GetAABB(c), reach)) continue;
                    any = true;
                    fastest_ = std::max(fastest_, speed);
                }
            }
        }
        return any;
    }

    float fastestSolidSpeed() override { return fastest_; }

    void sampleBoundaries(fluid::SubstepAccess& access) override {
        // The fixture children near the fluid this substep, with the body's pose now and predicted at
        // the substep's end; the surfaces within reach of a particle become boundary samples.
        const float dt = access.dt();
        const float r = 0.5f * access.spacing();
        const float reach = access.boundaryReach();
        const fluid::Aabb fluidBox = grown(access.bounds(), access.interactionRadius());
        const fluid::Vec2* x = access.positions();
        const fluid::MaterialId* material = access.materials();
        candidates_.clear();
        slotOfProjectionBody_.clear();
        for (b2Body* body = owner_.world_->GetBodyList(); body; body = body->GetNext()) {
            const b2Transform now = body->GetTransform();
            const b2Transform next = predictedTransform(body, dt);
            const float w = body->GetAngularVelocity();
            for (b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) {
                if (f->IsSensor()) continue;
                for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) {
                    // Swept box of the child over the substep.
                    b2AABB box = f->GetAABB(c);
                    const b2Vec2 sweep = b2Mul(next, b2MulT(now, box.GetCenter())) - box.GetCenter();
                    const float turn = std::fabs(w) * dt * box.GetExtents().Length();
                    const float margin = turn + std::max(r, reach);
                    box.lowerBound = b2Min(box.lowerBound, box.lowerBound + sweep) - b2Vec2(margin, margin);
                    box.upperBound = b2Max(box.upperBound, box.upperBound + sweep) + b2Vec2(margin, margin);
                    if (!overlaps(box, fluidBox)) continue;
                    Candidate cand;
                    cand.fixture = f;
                    cand.child = c;
                    cand.body = body;
                    cand.now = now;
                    cand.next = next;
                    cand.box = box;
                    cand.slot = body->GetType() == b2_dynamicBody ? shared_.impulses.slotOf(body) : -1;
                    candidates_.push_back(std::move(cand));
                }
            }
        }
        // Geometry is set in place, once the list no longer grows: a chain child's b2DistanceProxy
        // points into its own buffer, so a copied proxy would point at the old one.
        for (Candidate& cand : candidates_) cand.geometry.set(cand.fixture, cand.child, r);
        if (access.wantsSolidAreas()) addSolidPieces(access);
        for (std::size_t k = 0; k < candidates_.size(); ++k) {
            const Candidate& cand = candidates_[k];
            const b2Filter filter = cand.geometry.fixture->GetFilterData();
            const float fixtureFriction = cand.geometry.fixture->GetFriction();
            near_.clear();
            access.particlesNear(fluid::Aabb{toFluid(cand.box.lowerBound), toFluid(cand.box.upperBound)}, near_);
            for (int i : near_) {
                const fluid::MaterialDef& m = access.material(material[i]);
                if (!shouldCollide(m, filter)) continue;
                const b2Vec2 local = b2MulT(cand.next, toBox2d(x[i]));
                float d;
                b2Vec2 closest;
                if (!distanceToShape(cand.geometry, local, d, closest) || d >= reach) continue;
                b2Vec2 n = local - closest;
                n.Normalize();
                const b2Vec2 worldNormal = b2Mul(cand.next.q, n);
                access.addBoundarySample(i, toFluid(worldNormal), d, static_cast<int>(k),
                                         toFluid(surfaceVelocityAt(cand, toBox2d(x[i]))),
                                         std::sqrt(fixtureFriction * m.friction));
            }
        }
    }

    void collide(fluid::SubstepAccess& access) override {
        const float dt = access.dt();
        const float r = 0.5f * access.spacing();
        fluid::Vec2* x = access.positions();
        const fluid::Vec2* x0 = access.previous();
        const fluid::MaterialId* material = access.materials();
        // Contacts are recorded only when this world's materials ask (or the debug drawing does).
        bool record = shared_.recordAll;
        for (int m = 0; m < fluid_.materialCount() && !record; ++m)
            record = fluid_.material(static_cast<fluid::MaterialId>(m)).reportContacts;
        // The pressure the relaxation applied through each body's surface, equal and opposite.
        for (const fluid::BoundarySample& sample : access.boundarySamples()) {
            if (sample.solid < 0) continue;
            const Candidate& cand = candidates_[static_cast<std::size_t>(sample.solid)];
            if (cand.slot < 0) continue;
            shared_.impulses.addPressure(cand.slot, -toBox2d(sample.impulse), toBox2d(x[sample.particle]));
        }
        // The coarse projection's pressure on the bodies' outlines (solved together with their motion).
        for (const fluid::SolidOutline& piece : access.solidOutlines()) {
            const int slot = slotOfProjectionBody(piece.body);
            if (slot < 0) continue;
            shared_.impulses.addPressure(slot, toBox2d(piece.impulse), toBox2d(piece.position));
        }
        for (const Candidate& cand : candidates_) {
            b2Body* body = cand.body;
            const b2Transform& now = cand.now;
            const b2Transform& next = cand.next;
            const bool dynamic = cand.slot >= 0;
            b2Fixture* f = cand.geometry.fixture;
            near_.clear();
            access.particlesNear(fluid::Aabb{toFluid(cand.box.lowerBound), toFluid(cand.box.upperBound)}, near_);
            const b2Filter filter = f->GetFilterData();
            const float fixtureFriction = f->GetFriction();
            for (int i : near_) {
                const fluid::MaterialDef& m = access.material(material[i]);
                if (!shouldCollide(m, filter)) continue;
                const b2Vec2 start = b2MulT(now, toBox2d(x0[i]));
                const b2Vec2 end = b2MulT(next, toBox2d(x[i]));
                const ParticleContact contact = findContact(cand.geometry, start, end, r);
                b2Vec2 endLocal = end;
                b2Vec2 normal;
                if (contact.kind == ParticleContact::kNone) {
                    if (record && m.reportContacts) recordNear(cand, i, end, r, access.spacing());
                    if (m.stickiness <= 0.0f) continue;
                    // Stickiness (Clavet §6.2): drawn towards a surface within d_stick.
                    float d;
                    b2Vec2 closest;
                    const float dStick = m.stickDistance > 0.0f ? m.stickDistance : access.spacing();
                    if (!distanceToShape(cand.geometry, end, d, closest)) continue;
                    d -= r;
                    if (d <= 0.0f || d >= dStick) continue;
                    normal = end - closest;
                    normal.Normalize();
                    endLocal = end - (dt * dt * m.stickiness * d * (1.0f - d / dStick)) * normal;
                } else {
                    normal = contact.normal;
                    // Project the end onto the contact plane: the normal motion into the surface is
                    // removed, the tangential motion kept.
                    const float into = b2Dot(contact.center - end, normal);
                    if (into > 0.0f) endLocal = end + into * normal;
                }
                const b2Vec2 world0 = toBox2d(x0[i]);
                const b2Vec2 worldOld = toBox2d(x[i]);
                b2Vec2 worldNew = b2Mul(next, endLocal);
                const b2Vec2 n = b2Mul(next.q, normal);
                if (contact.kind == ParticleContact::kInside) {
                    // Found inside (spawned there, or a body moved onto it): move it out without an
                    // impulse, so overlaps cannot launch bodies. More than h deep, there is no room
                    // for it at the surface (fluid spawned over a body would pile up there and
                    // explode): it is destroyed instead.
                    const b2Vec2 out = b2Mul(next, contact.center) - worldOld;
                    if (out.Length() > access.interactionRadius()) {
                        access.destroyLater(i);
                        ++owner_.stats_.destroyedInside;
                        continue;
                    }
                    x[i] = toFluid(worldOld + out);
                    access.previous()[i] = toFluid(world0 + out);
                    ++owner_.stats_.pushedOut;
                    if (record && (m.reportContacts || shared_.recordAll))
                        shared_.contacts.record(fluid_.idAt(i), index_, f, body, b2Mul(next, contact.center) - r * n,
                                                n, m.reportContacts, true);
                    continue;
                }
                // Velocities relative to the surface at the contact (moving, rotating bodies).
                const b2Vec2 vOld = (1.0f / dt) * (worldOld - world0);
                b2Vec2 vNew = (1.0f / dt) * (worldNew - world0);
                const b2Vec2 vSurface = dynamic ? shared_.impulses.velocityAt(cand.slot, worldNew) : surfaceVelocityAt(cand, worldNew);
                if (contact.kind == ParticleContact::kSurface) {
                    b2Vec2 rel = vNew - vSurface;
                    const float vn = b2Dot(rel, n);
                    if (vn < 0.0f) rel -= vn * n;  // still approaching (rotation): stop it
                    const float normalChange = std::max(b2Dot(rel + vSurface - vOld, n), 0.0f);
                    // Coulomb friction: the tangential change is at most mu times the normal one.
                    const float mu = std::sqrt(fixtureFriction * m.friction);
                    b2Vec2 tangent = rel - b2Dot(rel, n) * n;
                    const float vt = tangent.Length();
                    if (vt > 0.0f) tangent *= std::max(vt - mu * normalChange, 0.0f) / vt;
                    const float incoming = std::max(-b2Dot(vOld - vSurface, n), 0.0f);
                    rel = b2Dot(rel, n) * n + tangent + (m.restitution * incoming) * n;
                    vNew = vSurface + rel;
                }
                worldNew = world0 + dt * vNew;
                x[i] = toFluid(worldNew);
                ++owner_.stats_.contacts;
                if (record && (m.reportContacts || shared_.recordAll) && contact.kind != ParticleContact::kNone)
                    shared_.contacts.record(fluid_.idAt(i), index_, f, body, b2Mul(next, contact.center) - r * n, n,
                                            m.reportContacts, true);
                if (!dynamic) continue;
                const float mass = access.mass(material[i]);
                const float given = 0.5f * mass * (vOld.LengthSquared() - vNew.LengthSquared());
                shared_.impulses.add(cand.slot, -mass * (vNew - vOld), worldNew, given);
            }
        }
    }

    void advance(fluid::SubstepAccess&, float dt) override {
        if (shared_.lockstep) return;  // stepLockstep steps the bodies once every fluid world is done
        owner_.advanceBodies(dt);
    }

    void finishStep(fluid::SubstepAccess& access) override {
        if (shared_.lockstep) return;  // stepLockstep cleans up after its last b2World::Step
        pushOutOverlaps(access);
    }

    void pushOutOverlaps(fluid::SubstepAccess& access) {
        // Bodies have moved by Box2D's own integration, slightly off the predicted poses: move any
        // particle still overlapping a solid shape out to its surface (position and previous position
        // alike, so no velocity changes).
        const float r = 0.5f * access.spacing();
        fluid::Vec2* x = access.positions();
        fluid::Vec2* x0 = access.previous();
        const fluid::Aabb fluidBox = grown(access.bounds(), r);
        for (b2Body* body = owner_.world_->GetBodyList(); body; body = body->GetNext()) {
            const b2Transform now = body->GetTransform();
            for (b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) {
                if (f->IsSensor()) continue;
                for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) {
                    b2AABB box = f->GetAABB(c);
                    if (!overlaps(box, fluidBox)) continue;
                    geometry_.set(f, c, r);
                    // The last substep's grid (particles have moved less than h since; the query
                    // grows the box by h), not a scan of every particle per fixture.
                    near_.clear();
                    access.particlesNear(fluid::Aabb{toFluid(box.lowerBound), toFluid(box.upperBound)}, near_);
                    const b2Filter filter = f->GetFilterData();
                    for (int i : near_) {
                        if (!shouldCollide(access.material(access.materials()[i]), filter)) continue;
                        const b2Vec2 local = b2MulT(now, toBox2d(x[i]));
                        const ParticleContact contact = findContact(geometry_, local, local, r);
                        if (contact.kind != ParticleContact::kInside) continue;
                        const b2Vec2 out = b2Mul(now, contact.center) - toBox2d(x[i]);
                        x[i] = toFluid(toBox2d(x[i]) + out);
                        x0[i] = toFluid(toBox2d(x0[i]) + out);
                        ++owner_.stats_.pushedOut;
                    }
                }
            }
        }
    }

private:
    // A fixture child near the fluid in this substep.
    struct Candidate {
        b2Fixture* fixture = nullptr;
        int child = 0;
        FixtureGeometry geometry;
        b2Body* body = nullptr;
        b2Transform now, next;  // body pose at the substep's start and predicted end
        b2AABB box;             // swept, grown box of the child
        int slot = -1;          // impulse slot (dynamic bodies only)
    };

    // The areas of the candidates the fluid collides with, and the outlines of the dynamic ones, as
    // pieces for the coarse projection, at the substep's predicted pose (where the particles'
    // predicted positions meet them).
    void addSolidPieces(fluid::SubstepAccess& access) {
        const float step = 0.5f * access.spacing();
        for (std::size_t k = 0; k < candidates_.size(); ++k) {
            const Candidate& cand = candidates_[k];
            if (!collidesWithAnyMaterial(cand.fixture->GetFilterData())) continue;
            const b2Shape& shape = *cand.fixture->GetShape();
            const int body = cand.slot >= 0 ? projectionBodyOf(access, cand) : -1;
            areaPieces_.clear();
            const float area = appendSolidPieces(shape, cand.next, step, areaPieces_);
            for (const b2Vec2& p : areaPieces_) access.addSolidArea(toFluid(p), area, body);
            if (body < 0) continue;
            outlinePieces_.clear();
            appendOutlinePieces(shape, cand.next, step, outlinePieces_);
            for (const OutlinePiece& o : outlinePieces_)
                access.addSolidOutline(toFluid(o.position), toFluid(o.normal), o.length, body);
        }
    }

    int slotOfProjectionBody(int body) const {
        return body >= 0 && body < static_cast<int>(slotOfProjectionBody_.size())
                   ? slotOfProjectionBody_[static_cast<std::size_t>(body)]
                   : -1;
    }

    // The projection's index of a candidate's body, registering it on first use this substep.
    int projectionBodyOf(fluid::SubstepAccess& access, const Candidate& cand) {
        for (std::size_t k = 0; k < slotOfProjectionBody_.size(); ++k)
            if (slotOfProjectionBody_[k] == cand.slot) return static_cast<int>(k);
        const b2Body* b = cand.body;
        const float mass = b->GetMass();
        const float inertia = b->GetInertia() - mass * b->GetLocalCenter().LengthSquared();
        const b2Vec2 centre = b2Mul(cand.next, b->GetLocalCenter());
        const int index = access.addMovableBody(toFluid(centre), mass, inertia, toFluid(b->GetLinearVelocity()),
                                                b->GetAngularVelocity());
        if (index >= 0) {
            if (index >= static_cast<int>(slotOfProjectionBody_.size()))
                slotOfProjectionBody_.resize(static_cast<std::size_t>(index) + 1, -1);
            slotOfProjectionBody_[static_cast<std::size_t>(index)] = cand.slot;
        }
        return index;
    }

    bool collidesWithAnyMaterial(const b2Filter& filter) const {
        for (int m = 0; m < fluid_.materialCount(); ++m)
            if (shouldCollide(fluid_.material(static_cast<fluid::MaterialId>(m)), filter)) return true;
        return false;
    }

    // A reporting particle that does not touch the child this substep but lies within half a spacing of
    // its surface (local end position `end`): keeps a contact of the previous step alive.
    void recordNear(const Candidate& cand, int i, const b2Vec2& end, float r, float spacing) {
        float d;
        b2Vec2 closest;
        if (!distanceToShape(cand.geometry, end, d, closest) || d - r >= 0.5f * spacing) return;
        b2Vec2 normal = end - closest;
        normal.Normalize();
        const b2Vec2 n = b2Mul(cand.next.q, normal);
        const b2Vec2 point = b2Mul(cand.next, closest) + cand.geometry.proxy.m_radius * n;
        shared_.contacts.record(fluid_.idAt(i), index_, cand.geometry.fixture, cand.body, point, n, true, false);
    }

    // Velocity of the body's surface at a world point at the substep's end [m/s]; 0 for static bodies.
    static b2Vec2 surfaceVelocityAt(const Candidate& c, const b2Vec2& point) {
        if (c.body->GetType() == b2_staticBody) return b2Vec2(0.0f, 0.0f);
        const b2Vec2 center = b2Mul(c.next, c.body->GetLocalCenter());
        return c.body->GetLinearVelocity() + b2Cross(c.body->GetAngularVelocity(), point - center);
    }

    CoupledWorld& owner_;
    Shared& shared_;
    fluid::World& fluid_;
    int index_;                 // of fluid_ in the CoupledWorld
    float fastest_ = 0.0f;
    FixtureGeometry geometry_;  // pushOutOverlaps' scratch
    std::vector<Candidate> candidates_;
    std::vector<int> near_;
    std::vector<b2Vec2> areaPieces_;           // addSolidPieces' scratch
    std::vector<OutlinePiece> outlinePieces_;  // addSolidPieces' scratch
    std::vector<int> slotOfProjectionBody_;  // this substep: the projection's body index -> impulse slot
};

struct CoupledWorld::State {
    struct Fluid {
        std::unique_ptr<fluid::World> world;
        std::unique_ptr<Hooks> hooks;
    };
    std::vector<Fluid> fluids;
    Shared shared;
    float lastDt = 0.0f;  // of the last step [s]
};

namespace {
// A fluid world for a b2World: the def with the b2World's gravity.
fluid::Result<std::unique_ptr<fluid::World>> createFluidFor(const b2World& world, const fluid::WorldDef& def) {
    fluid::WorldDef d = def;
    d.gravity = toFluid(world.GetGravity());
    return fluid::World::create(d);
}
}  // namespace

CoupledWorld::CoupledWorld(b2World* world, std::unique_ptr<fluid::World> fluid, const CouplingDef& def)
    : world_(world), def_(def), state_(std::make_unique<State>()) {
    attach(std::move(fluid));
}

int CoupledWorld::attach(std::unique_ptr<fluid::World> fluid) {
    const int index = fluidWorldCount();
    State::Fluid f;
    f.hooks = std::make_unique<Hooks>(*this, state_->shared, *fluid, index);
    f.world = std::move(fluid);
    state_->fluids.push_back(std::move(f));
    return index;
}

CoupledWorld::~CoupledWorld() = default;

fluid::Result<std::unique_ptr<CoupledWorld>> CoupledWorld::create(b2World* world, const fluid::WorldDef& fluidDef,
                                                                  const CouplingDef& def) {
    fluid::Result<std::unique_ptr<CoupledWorld>> r;
    if (world == nullptr) {
        r.status = fluid::Status::error("CoupledWorld::create: world must not be null");
        return r;
    }
    if (def.velocityIterations < 1 || def.positionIterations < 0) {
        r.status = fluid::Status::error("CouplingDef.velocityIterations must be >= 1 and positionIterations >= 0");
        return r;
    }
    auto created = createFluidFor(*world, fluidDef);
    if (!created) {
        r.status = created.status;
        return r;
    }
    r.value.reset(new CoupledWorld(world, std::move(created.value), def));
    return r;
}

fluid::Result<int> CoupledWorld::addFluidWorld(const fluid::WorldDef& def) {
    fluid::Result<int> r;
    auto created = createFluidFor(*world_, def);
    if (!created) {
        r.status = created.status;
        return r;
    }
    r.value = attach(std::move(created.value));
    return r;
}

int CoupledWorld::fluidWorldCount() const { return static_cast<int>(state_->fluids.size()); }

fluid::World& CoupledWorld::fluid(int index) {
    if (index < 0 || index >= fluidWorldCount()) index = 0;
    return *state_->fluids[static_cast<std::size_t>(index)].world;
}

const fluid::World& CoupledWorld::fluid(int index) const {
    if (index < 0 || index >= fluidWorldCount()) index = 0;
    return *state_->fluids[static_cast<std::size_t>(index)].world;
}

fluid::Status CoupledWorld::setPaused(int index, bool paused) {
    if (index < 0 || index >= fluidWorldCount())
        return fluid::Status::error("setPaused: no fluid world " + std::to_string(index) + " (there are " +
                                    std::to_string(fluidWorldCount()) + ")");
    state_->fluids[static_cast<std::size_t>(index)].world->setPaused(paused);
    return fluid::Status::ok();
}

bool CoupledWorld::paused(int index) const {
    if (index < 0 || index >= fluidWorldCount()) return false;
    return state_->fluids[static_cast<std::size_t>(index)].world->paused();
}

void CoupledWorld::advanceBodies(float dt) {
    Shared& shared = state_->shared;
    shared.impulses.apply(stats_, shared.forces);
    shared.impulses.clear();
    world_->Step(dt, def_.velocityIterations, def_.positionIterations);
}

fluid::Status CoupledWorld::step(float dt) {
    if (!std::isfinite(dt) || dt <= 0.0f)
        return fluid::Status::error("CoupledWorld::step: dt must be finite and > 0 (got " + std::to_string(dt) + ")");
    State& st = *state_;
    stats_ = CouplingStats{};
    st.shared.impulses.clear();
    st.shared.forces.clear();
    st.shared.contacts.beginStep();
    st.lastDt = dt;
    int running = 0;
    State::Fluid* only = nullptr;
    for (State::Fluid& f : st.fluids) {
        if (f.world->paused()) continue;
        ++running;
        only = &f;
    }
    fluid::Status s = fluid::Status::ok();
    if (running == 0) {
        world_->Step(dt, def_.velocityIterations, def_.positionIterations);
    } else if (running == 1) {
        s = only->world->setGravity(toFluid(world_->GetGravity()));
        if (s) s = only->world->step(dt, only->hooks.get());
    } else {
        s = stepLockstep(dt);
    }
    st.shared.contacts.finishStep();
    return s;
}

fluid::Status CoupledWorld::stepLockstep(float dt) {
    State& st = *state_;
    const fluid::Vec2 gravity = toFluid(world_->GetGravity());
    int substeps = 1;
    for (State::Fluid& f : st.fluids) {
        if (f.world->paused()) continue;
        fluid::Status s = f.world->setGravity(gravity);
        if (!s) return s;
        substeps = std::max(substeps, f.world->planSubsteps(dt, f.hooks.get()));
    }
    for (State::Fluid& f : st.fluids) {
        fluid::Status s = f.world->beginLockstepFrame(dt);
        if (!s) return s;
    }
    const float h = dt / static_cast<float>(substeps);
    fluid::Status result = fluid::Status::ok();
    st.shared.lockstep = true;
    for (int k = 0; k < substeps; ++k) {
        for (State::Fluid& f : st.fluids) {
            if (f.world->paused()) continue;
            const fluid::Status s = f.world->stepWithSubsteps(h, 1, f.hooks.get());
            if (!s && result) result = s;
        }
        advanceBodies(h);
    }
    st.shared.lockstep = false;
    for (State::Fluid& f : st.fluids) {
        if (f.world->paused()) continue;
        fluid::SubstepAccess access(*f.world, h);
        f.hooks->pushOutOverlaps(access);
    }
    return result;
}

void CoupledWorld::shiftOrigin(const b2Vec2& newOrigin) {
    world_->ShiftOrigin(newOrigin);
    for (State::Fluid& f : state_->fluids) f.world->shiftOrigin(toFluid(newOrigin));
}

const std::vector<ContactEvent>& CoupledWorld::contactBeginEvents() const { return state_->shared.contacts.begins(); }
const std::vector<ContactEvent>& CoupledWorld::contactEndEvents() const { return state_->shared.contacts.ends(); }

void CoupledWorld::onFixtureDestroyed(b2Fixture* fixture) { state_->shared.contacts.fixtureDestroyed(fixture); }

void CoupledWorld::onBodyDestroyed(b2Body* body) {
    state_->shared.contacts.bodyDestroyed(body);
    state_->shared.forces.forget(body);
}

BodyFluidForce CoupledWorld::fluidForce(const b2Body* body) const {
    BodyFluidForce out;
    const BodyForceLog::Entry* e = state_->shared.forces.find(body);
    if (e == nullptr || body == nullptr || state_->lastDt <= 0.0f) return out;
    out.force = (1.0f / state_->lastDt) * e->impulse;
    out.torque = e->angularImpulse / state_->lastDt;
    out.contacts = e->contacts;
    return out;
}

void CoupledWorld::setRecordContacts(bool record) { state_->shared.recordAll = record; }

void CoupledWorld::debugDraw(fluid::DebugDraw& draw, std::uint32_t flags) const {
    for (const State::Fluid& f : state_->fluids) f.world->debugDraw(draw, flags);
    if (!(flags & fluid::kDrawContacts)) return;
    for (const ContactLog::Record& c : state_->shared.contacts.contacts())
        draw.drawContact(toFluid(c.point), toFluid(c.normal), kContactColor);
}

int CoupledWorld::countParticlesInside(float depth) const {
    int count = 0;
    for (const State::Fluid& fw : state_->fluids) count += countInside(*fw.world, depth);
    return count;
}

int CoupledWorld::countInside(const fluid::World& fluid, float depth) const {
    int count = 0;
    const fluid::Vec2* x = fluid.positions();
    const int n = fluid.particleCount();
    for (b2Body* body = world_->GetBodyList(); body; body = body->GetNext()) {
        for (b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) {
            if (f->IsSensor()) continue;
            const b2AABB box = f->GetAABB(0);
            for (int i = 0; i < n; ++i) {
                if (x[i].x < box.lowerBound.x || x[i].x > box.upperBound.x || x[i].y < box.lowerBound.y ||
                    x[i].y > box.upperBound.y)
                    continue;
                if (!shouldCollide(fluid.material(fluid.materials()[i]), f->GetFilterData())) continue;
                count += insideByMore(f, toBox2d(x[i]), depth);
            }
        }
    }
    return count;
}

}  // namespace coupling
