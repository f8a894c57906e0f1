// Position Based Fluids (SolverDef::pressureMethod = positionBased): a column over 100 particles deep
// settles near its rest density, compressing more with depth; momentum is conserved in zero gravity
// (two masses, XSPH on); the energy of a settling pool never rises above its start and the pool comes
// to rest; the state after a run is bit-identical for 1, 2 and 4 threads and a game's job system; no
// particle leaves the container in a dam break; XSPH runs only when asked for; a snapshot restores the
// same future and refuses a world of other PBF settings; bad settings are refused naming the field.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fluid/snapshot.h"
#include "fluid/task_system.h"
#include "test_scenes.h"

using namespace fluid;

namespace {

constexpr float kFrame = 1.0f / 60.0f;

WorldDef positionBasedDef(float spacing, Aabb container, int substeps, int iterations) {
    WorldDef def;
    def.particleSpacing = spacing;
    def.container.enabled = true;
    def.container.box = container;
    def.solver.pressureMethod = PressureMethod::positionBased;
    def.solver.substeps = substeps;
    def.solver.positionBased.iterations = iterations;
    return def;
}

// Mean |rho_i / rho_rest - 1| and mean signed error over the particles more than h from the walls and
// more than h below the highest particle, for those below and above half the fluid's height.
struct ColumnError {
    double mean = 0.0, lowerHalf = 0.0, upperHalf = 0.0;
    int interior = 0;
};

ColumnError interiorError(const World& w, const Aabb& box) {
    std::vector<float> density;
    w.computeDensities(density);
    const float h = w.interactionRadius();
    float surface = box.lower.y;
    for (int i = 0; i < w.particleCount(); ++i) surface = std::max(surface, w.positions()[i].y);
    const float middle = 0.5f * (box.lower.y + surface);
    ColumnError e;
    int lower = 0, upper = 0;
    for (int i = 0; i < w.particleCount(); ++i) {
        const Vec2 p = w.positions()[i];
        if (p.x < box.lower.x + h || p.x > box.upper.x - h || p.y < box.lower.y + h || p.y > surface - h) continue;
        const double err = density[static_cast<std::size_t>(i)] / w.restDensity(w.materials()[i]) - 1.0;
        e.mean += std::fabs(err);
        ++e.interior;
        if (p.y < middle) e.lowerHalf += err, ++lower;
        else e.upperHalf += err, ++upper;
    }
    e.mean /= std::max(1, e.interior);
    e.lowerHalf /= std::max(1, lower);
    e.upperHalf /= std::max(1, upper);
    return e;
}

// Every particle lies inside the container's walls, inset by the particle radius.
bool contained(const World& w, const Aabb& box) {
    const float r = 0.5f * w.spacing(), slack = 1e-5f;
    const Aabb b = w.bounds();
    return b.lower.x >= box.lower.x + r - slack && b.upper.x <= box.upper.x - r + slack &&
           b.lower.y >= box.lower.y + r - slack && b.upper.y <= box.upper.y - r + slack;
}

}  // namespace

TEST_CASE("position based: a column over 100 particles deep settles within 1.5% of rest density",
          "[fluid][pbf][pool]") {
    // 0.2 m x 1 m of fluid at 1 cm spacing: 107 rows (43 interaction radii) deep, about 2,000 particles.
    const Aabb tank{{0.0f, 0.0f}, {0.2f, 2.0f}};
    auto w = testing::makeWorld(positionBasedDef(0.01f, tank, 16, 2));
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.2f, 1.0f}}, FillDef{}));
    const double rowPitch = std::sqrt(std::sqrt(3.0) / 2.0) * w->spacing();
    const int rows = static_cast<int>(std::floor(1.0 / rowPitch + 0.25));
    REQUIRE(rows >= 100);
    REQUIRE(w->particleCount() == testing::boxFillCount(0.2, 1.0, 0.01));
    // 4 s to settle, then the error averaged over the last second's frames (as fluid-demo measures it).
    ColumnError sum;
    int frames = 0;
    for (int k = 0; k < 300; ++k) {
        REQUIRE(w->step(kFrame));
        REQUIRE(contained(*w, tank));
        if (k < 240) continue;
        const ColumnError e = interiorError(*w, tank);
        REQUIRE(e.interior > 1000);
        sum.mean += e.mean, sum.lowerHalf += e.lowerHalf, sum.upperHalf += e.upperHalf;
        ++frames;
    }
    const double mean = sum.mean / frames, lower = sum.lowerHalf / frames, upper = sum.upperHalf / frames;
    // Measured (Release): mean 1.08%, lower half +1.6%, upper half +0.3%; 8 substeps x 4 iterations
    // (the same cost) give 1.9%; the Clavet default (adaptive substeps) gives 0.7% in 80% of the time.
    WARN("PBF column, 16 substeps x 2 iterations: mean interior density error " << mean << ", lower half "
                                                                              << lower << ", upper half " << upper);
    CHECK(mean < 0.015);
    // It carries its weight by compression: more of it the deeper (a column that did not settle, or
    // was pushed apart, would not show it).
    CHECK(lower > upper);
    CHECK(upper > 0.0);
}

TEST_CASE("position based: zero-gravity momentum is conserved with two masses and XSPH", "[fluid][pbf][momentum]") {
    WorldDef def = testing::weightlessDef();
    def.solver.pressureMethod = PressureMethod::positionBased;
    def.solver.substeps = 3;
    def.solver.positionBased.xsphViscosity = 0.05f;
    def.container.enabled = true;
    def.container.box = Aabb{{-2.0f, -2.0f}, {2.0f, 2.0f}};
    auto w = testing::makeWorld(def);
    MaterialDef heavy;
    heavy.density = 3000.0f;  // the pair corrections and XSPH split by mass: momentum must still hold
    REQUIRE(testing::fillTwoMassBlobs(*w, w->createMaterial(heavy).value, 11, Vec2{0.2f, 0.0f}));
    const Vec2d p0 = testing::momentum(*w);
    const double scale = testing::momentumScale(*w);
    const double energy0 = testing::kineticEnergy(*w);
    const float inner = 2.0f - w->spacing();
    for (int k = 0; k < 60; ++k) {
        REQUIRE(w->step(kFrame));
        const Aabb b = w->bounds();
        REQUIRE(b.lower.x > -inner);
        REQUIRE(b.upper.x < inner);
        REQUIRE(b.lower.y > -inner);
        REQUIRE(b.upper.y < inner);
    }
    CHECK(w->profile()[Pass::xsph].runs == w->profile().substeps);
    const Vec2d p1 = testing::momentum(*w);
    INFO("momentum before (" << p0.x << ", " << p0.y << ") after (" << p1.x << ", " << p1.y << "), scale " << scale);
    // As in the Clavet momentum test: float rounding of positions random-walks the momentum by about
    // 1e-5 of sum |m v| (measured below 1e-5 here); an unpaired correction shows as 1e-2 or more.
    CHECK(std::fabs(p1.x - p0.x) < 5e-4 * scale);
    CHECK(std::fabs(p1.y - p0.y) < 5e-4 * scale);
    CHECK(testing::kineticEnergy(*w) < energy0);
}

TEST_CASE("position based: a settling pool's energy never rises above its start, and it comes to rest",
          "[fluid][pbf][pool][energy]") {
    // 1 m x 0.5 m at 1.25 cm spacing (3,200 particles, 16 interaction radii deep), the default 4
    // iterations, XSPH on.
    const Aabb tank{{0.0f, 0.0f}, {1.0f, 1.0f}};
    WorldDef def = positionBasedDef(0.0125f, tank, 4, 4);
    def.solver.positionBased.xsphViscosity = 0.02f;
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {1.0f, 0.5f}}, FillDef{}));
    const double mass = w->particleMass(0), g = 9.81;
    auto energy = [&] {
        double potential = 0.0;
        for (int i = 0; i < w->particleCount(); ++i) potential += mass * g * w->positions()[i].y;
        return testing::kineticEnergy(*w) + potential;
    };
    const double start = energy();
    // Tolerance: 1e-5 of the start (0.012 J here); the first frame already loses 1.7 J (measured).
    const double tolerance = 1e-5 * start;
    double highest = -1e300, peakKinetic = 0.0, lastSecondKinetic = 0.0;
    int highestAt = -1;
    for (int k = 0; k < 300; ++k) {
        REQUIRE(w->step(kFrame));
        const double e = energy();
        if (e > highest) highest = e, highestAt = k;
        peakKinetic = std::max(peakKinetic, testing::kineticEnergy(*w));
        if (k >= 240) lastSecondKinetic += testing::kineticEnergy(*w) / 60.0;
        REQUIRE(contained(*w, tank));
    }
    INFO("start " << start << " J, highest " << highest << " J after frame " << highestAt << "; kinetic peak "
                  << peakKinetic << " J, last second " << lastSecondKinetic << " J");
    CHECK(highest <= start + tolerance);
    // It settles: the last second keeps under 2% of the collapse's kinetic energy (measured 0.65%:
    // 0.13 J of 20.4 J). A boundary that pumps energy in (virtual particles pushing with the particle's
    // own multiplier, an earlier version) kept 3.2% (0.60 J of 18.9 J).
    CHECK(lastSecondKinetic < 0.02 * peakKinetic);
}

namespace {

// A dam break with XSPH in a closed tank, big enough (over 4,096 particles) that the particle loops
// run in parallel too; returns the state hash after `frames`.
std::uint64_t damBreakHash(int threads, TaskSystem* tasks, int frames, int* particles = nullptr) {
    const Aabb tank{{0.0f, 0.0f}, {2.0f, 1.5f}};
    WorldDef def = positionBasedDef(0.011f, tank, 3, 3);
    def.solver.positionBased.xsphViscosity = 0.05f;
    def.threads = threads;
    def.taskSystem = tasks;
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.6f, 1.2f}}, FillDef{}));
    for (int k = 0; k < frames; ++k) REQUIRE(w->step(kFrame));
    if (particles) *particles = w->particleCount();
    return testing::stateHash(*w);
}

}  // namespace

TEST_CASE("position based: the state after a run is bit-identical for 1, 2 and 4 threads and a job system",
          "[fluid][pbf][threads]") {
    int particles = 0;
    const std::uint64_t one = damBreakHash(1, nullptr, 20, &particles);
    REQUIRE(particles > 4096);
    CHECK(damBreakHash(2, nullptr, 20) == one);
    CHECK(damBreakHash(4, nullptr, 20) == one);
    testing::ReversedJobs jobs;
    CHECK(damBreakHash(1, &jobs, 20) == one);
    CHECK(damBreakHash(1, nullptr, 21) != one);  // the hash sees the flow
}

TEST_CASE("position based: no particle leaves the container in a dam break", "[fluid][pbf][container]") {
    // A 0.5 m x 1 m column collapsing in a 1.5 m x 1.2 m tank (low lid: the splash reaches it), 4 s.
    const Aabb tank{{0.0f, 0.0f}, {1.5f, 1.2f}};
    WorldDef def = positionBasedDef(0.015f, tank, 4, 4);
    def.solver.positionBased.xsphViscosity = 0.02f;
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.5f, 1.0f}}, FillDef{}));
    const int n = w->particleCount();
    float highest = 0.0f, farthest = 0.0f;
    for (int k = 0; k < 240; ++k) {
        REQUIRE(w->step(kFrame));
        REQUIRE(w->particleCount() == n);
        REQUIRE(contained(*w, tank));
        highest = std::max(highest, w->bounds().upper.y);
        farthest = std::max(farthest, w->bounds().upper.x);
    }
    // The flow did reach the far wall (so the walls were tested).
    CHECK(farthest > tank.upper.x - w->interactionRadius());
    WARN("highest particle " << highest << " m, farthest " << farthest << " m");
}

TEST_CASE("position based: the XSPH pass runs only for PBF with c > 0", "[fluid][pbf][profile]") {
    const Aabb tank{{0.0f, 0.0f}, {0.5f, 0.5f}};
    for (int variant = 0; variant < 3; ++variant) {
        WorldDef def = positionBasedDef(0.02f, tank, 2, 2);
        if (variant == 0) def.solver.positionBased.xsphViscosity = 0.0f;
        if (variant == 1) def.solver.positionBased.xsphViscosity = 0.1f;
        if (variant == 2) {
            def.solver.pressureMethod = PressureMethod::doubleDensity;  // c is PBF's: ignored here
            def.solver.positionBased.xsphViscosity = 0.1f;
        }
        auto w = testing::makeWorld(def);
        REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.3f, 0.2f}}, FillDef{}));
        REQUIRE(w->step(kFrame));
        INFO("variant " << variant);
        CHECK(w->profile()[Pass::xsph].runs == (variant == 1 ? 2 : 0));
        CHECK(w->profile()[Pass::relaxation].runs == 2);
        if (variant < 2) CHECK_FALSE(w->profile().stiffnessCapped);  // PBF has no stiffness to cap
    }
}

TEST_CASE("position based: adaptive substeps come from motion only", "[fluid][pbf][substeps]") {
    // A resting pool deep enough that Clavet's stiffness asks for many substeps: PBF has no stiffness,
    // so the planner takes one substep, and none of its stiffness is capped.
    const Aabb tank{{0.0f, 0.0f}, {1.0f, 1.0f}};
    WorldDef def = positionBasedDef(0.0125f, tank, 0, 4);
    auto pbf = testing::makeWorld(def);
    def.solver.pressureMethod = PressureMethod::doubleDensity;
    auto clavet = testing::makeWorld(def);
    for (World* w : {pbf.get(), clavet.get()}) REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {1.0f, 0.5f}}, FillDef{}));
    CHECK(pbf->planSubsteps(kFrame) == 1);
    CHECK(clavet->planSubsteps(kFrame) > 4);
    // A fast particle still asks for substeps: at 10 m/s it would cross 5.3 h in a frame.
    REQUIRE(pbf->setVelocity(0, Vec2{10.0f, 0.0f}));
    CHECK(pbf->planSubsteps(kFrame) == static_cast<int>(std::ceil(10.0 * kFrame / (0.25 * pbf->interactionRadius()))));
}

TEST_CASE("position based: a snapshot restores the same future; other PBF settings are refused", "[fluid][pbf][snapshot]") {
    const Aabb tank{{0.0f, 0.0f}, {0.6f, 0.6f}};
    const WorldDef def = positionBasedDef(0.02f, tank, 3, 3);
    auto make = [&](const WorldDef& d) {
        auto w = testing::makeWorld(d);
        REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.25f, 0.4f}}, FillDef{}));
        return w;
    };
    auto w = make(def);
    for (int k = 0; k < 10; ++k) REQUIRE(w->step(kFrame));
    Snapshot snapshot;
    w->saveSnapshot(snapshot);
    for (int k = 0; k < 10; ++k) REQUIRE(w->step(kFrame));
    const std::uint64_t future = testing::stateHash(*w);
    auto fresh = make(def);
    REQUIRE(fresh->restoreSnapshot(snapshot));
    for (int k = 0; k < 10; ++k) REQUIRE(fresh->step(kFrame));
    CHECK(testing::stateHash(*fresh) == future);

    WorldDef softer = def;
    softer.solver.positionBased.relaxation = 3.0f;
    auto other = make(softer);
    const Status s = other->restoreSnapshot(snapshot);
    REQUIRE_FALSE(s);
    CHECK(s.message().find("positionBased.relaxation") != std::string::npos);
}

TEST_CASE("position based: bad settings are refused naming the field", "[fluid][pbf][validation]") {
    struct Case {
        const char* field;
        void (*spoil)(PositionBasedDef&);
    };
    const Case cases[] = {
        {"positionBased.iterations", [](PositionBasedDef& d) { d.iterations = 0; }},
        {"positionBased.relaxation", [](PositionBasedDef& d) { d.relaxation = 0.0f; }},
        {"positionBased.relaxation", [](PositionBasedDef& d) { d.relaxation = NAN; }},
        {"positionBased.artificialPressure", [](PositionBasedDef& d) { d.artificialPressure = -0.1f; }},
        {"positionBased.artificialPressureExponent", [](PositionBasedDef& d) { d.artificialPressureExponent = 0; }},
        {"positionBased.artificialPressureExponent", [](PositionBasedDef& d) { d.artificialPressureExponent = 17; }},
        {"positionBased.artificialPressureDistance", [](PositionBasedDef& d) { d.artificialPressureDistance = 1.0f; }},
        {"positionBased.artificialPressureDistance", [](PositionBasedDef& d) { d.artificialPressureDistance = -0.1f; }},
        {"positionBased.xsphViscosity", [](PositionBasedDef& d) { d.xsphViscosity = 1.5f; }},
        {"positionBased.xsphViscosity", [](PositionBasedDef& d) { d.xsphViscosity = INFINITY; }},
    };
    for (const Case& c : cases) {
        WorldDef def;
        c.spoil(def.solver.positionBased);
        auto r = World::create(def);
        INFO(c.field);
        REQUIRE_FALSE(r);
        CHECK(r.status.message().find(c.field) != std::string::npos);
    }
    WorldDef fine;
    fine.solver.pressureMethod = PressureMethod::positionBased;
    CHECK(World::create(fine));
}
