// Surface extraction (marching squares over Clavet's density field): closed, consistently oriented
// outlines whose length and enclosed area match the shape the field describes, holes wound the other
// way, reuse of the extractor, and bad defs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "fluid/surface.h"
#include "test_scenes.h"

using namespace fluid;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kSpacing = 0.02f;

std::unique_ptr<World> emptyWorld() {
    WorldDef def;
    def.particleSpacing = kSpacing;
    return testing::makeWorld(def);
}

// The field of fluid/surface.h by brute force over every particle.
double field(const World& w, Vec2 x) {
    const double h = w.interactionRadius();
    double phi = 0.0;
    for (int i = 0; i < w.particleCount(); ++i) {
        const double r = std::hypot(double(x.x) - w.positions()[i].x, double(x.y) - w.positions()[i].y);
        if (r < h) phi += (1.0 - r / h) * (1.0 - r / h);
    }
    return phi;
}

// Distance from c along the direction `angle` at which the field crosses the iso value: marching from
// `dry` towards `wet` (where the field is above iso) to the first wet point, then bisecting.
double crossingRadius(const World& w, Vec2 c, double angle, double dry, double wet, double iso) {
    const double ux = std::cos(angle), uy = std::sin(angle);
    auto isWet = [&](double r) { return field(w, Vec2{float(c.x + r * ux), float(c.y + r * uy)}) >= iso; };
    const double step = (wet > dry ? 0.05 : -0.05) * w.spacing();
    double in = dry;
    while (!isWet(in) && (wet - in) * step > 0) in += step;
    double out = in - step;
    for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (in + out);
        (isWet(mid) ? in : out) = mid;
    }
    return 0.5 * (in + out);
}

// Mean crossing radius over 64 evenly spaced directions.
double meanCrossingRadius(const World& w, Vec2 c, double dry, double wet, double iso) {
    constexpr int kDirections = 64;
    double sum = 0.0;
    for (int k = 0; k < kDirections; ++k) sum += crossingRadius(w, c, 2.0 * kPi * (k + 0.37) / kDirections, dry, wet, iso);
    return sum / kDirections;
}

struct Outline {
    double length = 0.0;
    double area = 0.0;  // shoelace over the oriented segments: positive when the fluid is on the left
    bool closed = true;  // every end meets a start and every start an end
};

Outline measure(const std::vector<Vec2>& s) {
    Outline o;
    REQUIRE(s.size() % 2 == 0);
    const std::size_t count = s.size() / 2;
    for (std::size_t k = 0; k < count; ++k) {
        const Vec2 a = s[2 * k], b = s[2 * k + 1];
        o.length += std::hypot(double(b.x) - a.x, double(b.y) - a.y);
        o.area += 0.5 * (double(a.x) * b.y - double(b.x) * a.y);
    }
    auto near = [](Vec2 p, Vec2 q) { return std::hypot(double(p.x) - q.x, double(p.y) - q.y) < 1e-5; };
    for (std::size_t k = 0; k < count && o.closed; ++k) {
        bool endMeetsStart = false, startMeetsEnd = false;
        for (std::size_t m = 0; m < count; ++m) {
            if (m == k) continue;
            endMeetsStart = endMeetsStart || near(s[2 * k + 1], s[2 * m]);
            startMeetsEnd = startMeetsEnd || near(s[2 * k], s[2 * m + 1]);
        }
        o.closed = endMeetsStart && startMeetsEnd;
    }
    return o;
}

// Number of closed loops the segments form (each end followed to the segment starting there); -1 when
// some end leads nowhere.
int loopCount(const std::vector<Vec2>& s) {
    const std::size_t count = s.size() / 2;
    std::vector<bool> used(count, false);
    int loops = 0;
    for (std::size_t first = 0; first < count; ++first) {
        if (used[first]) continue;
        ++loops;
        std::size_t k = first;
        while (!used[k]) {
            used[k] = true;
            std::size_t next = count;
            for (std::size_t m = 0; m < count; ++m)
                if (s[2 * m].x == s[2 * k + 1].x && s[2 * m].y == s[2 * k + 1].y) next = m;
            if (next == count) return -1;
            k = next;
        }
        if (k != first) return -1;
    }
    return loops;
}

// The offset of the iso line beyond the fluid's own area: a filled circle's N particles own N s^2, a
// disc of radius sqrt(N s^2 / pi); the iso line lies `offset` further out (measured 0.0045 m = 0.23 s
// at the default restDensity and isoLevel 0.5). The same offset predicts other shapes: area N s^2 +
// perimeter * offset (+ corners).
struct CircleScene {
    std::unique_ptr<World> world;
    Vec2 center{0.1f, -0.2f};
    float radius = 0.3f;
    double rEff = 0.0;    // where the field crosses the iso value, by brute force along 64 directions
    double offset = 0.0;  // rEff - sqrt(N s^2 / pi)
};

CircleScene circleScene() {
    CircleScene c;
    c.world = emptyWorld();
    REQUIRE(c.world->fillCircle(c.center, c.radius, FillDef{}));
    const World& w = *c.world;
    const double iso = 0.5 * w.restDensity(0);
    c.rEff = meanCrossingRadius(w, c.center, c.radius + w.interactionRadius(), c.radius - 3 * kSpacing, iso);
    c.offset = c.rEff - std::sqrt(w.particleCount() * double(kSpacing) * kSpacing / kPi);
    return c;
}

}  // namespace

TEST_CASE("a filled circle's surface is a closed counter-clockwise loop at the iso radius", "[fluid][surface]") {
    const CircleScene c = circleScene();
    std::vector<Vec2> segments;
    REQUIRE(extractSurface(*c.world, SurfaceDef{}, segments));
    const Outline o = measure(segments);
    // Measured: rEff = R + 0.18 s (the outermost sites lie just inside R, the fluid's edge half a site
    // beyond them); length 1.6% over 2 pi rEff (the outline follows the lattice's bumps), area 0.08% off.
    CHECK(o.closed);
    CHECK(c.rEff > c.radius);
    CHECK(c.rEff < c.radius + 0.5 * kSpacing);
    CHECK(std::fabs(o.length / (2 * kPi * c.rEff) - 1.0) < 0.05);
    CHECK(std::fabs(o.area / (kPi * c.rEff * c.rEff) - 1.0) < 0.02);  // positive: the fluid is on the left
}

TEST_CASE("a filled box's surface encloses the box's area", "[fluid][surface]") {
    const double offset = circleScene().offset;
    auto w = emptyWorld();
    const float W = 0.6f, H = 0.4f;
    REQUIRE(w->fillBox(Aabb{{0, 0}, {W, H}}, FillDef{}));
    std::vector<Vec2> segments;
    REQUIRE(extractSurface(*w, SurfaceDef{}, segments));
    const Outline o = measure(segments);
    // The box's sites stay a quarter pitch inside it, so its N s^2 is 3.7% below W H, and the circle's
    // offset brings it back: predicted 0.24029 m^2, extracted 0.23997 (-0.13%), W H = 0.24 (-0.01%).
    const double predicted = w->particleCount() * double(kSpacing) * kSpacing + 2.0 * (W + H) * offset +
                             4.0 * offset * offset;
    CHECK(o.closed);
    CHECK(std::fabs(o.area / predicted - 1.0) < 0.02);
    CHECK(std::fabs(o.area / (double(W) * H) - 1.0) < 0.05);
    CHECK(std::fabs(o.length / (2.0 * (W + H)) - 1.0) < 0.05);
}

TEST_CASE("a hole is wound clockwise and subtracts its area", "[fluid][surface]") {
    CircleScene c = circleScene();
    World& w = *c.world;
    const float hole = 0.12f;
    REQUIRE(w.destroyParticlesInCircle(c.center, hole) > 100);
    const double iso = 0.5 * w.restDensity(0);
    const double inner = meanCrossingRadius(w, c.center, 0.0, hole + 3 * kSpacing, iso);
    const double outer = meanCrossingRadius(w, c.center, c.radius + w.interactionRadius(), c.radius - 3 * kSpacing, iso);
    std::vector<Vec2> segments;
    REQUIRE(extractSurface(w, SurfaceDef{}, segments));
    const Outline all = measure(segments);
    std::vector<Vec2> innerLoop;
    for (std::size_t k = 0; k < segments.size(); k += 2)
        if (std::hypot(segments[k].x - c.center.x, segments[k].y - c.center.y) < 0.5 * (hole + c.radius))
            innerLoop.insert(innerLoop.end(), {segments[k], segments[k + 1]});
    const Outline in = measure(innerLoop);
    CHECK(all.closed);
    CHECK(in.closed);  // the hole's outline is a loop of its own
    CHECK(in.area < 0.0);
    CHECK(std::fabs(-in.area / (kPi * inner * inner) - 1.0) < 0.05);
    CHECK(std::fabs(all.area / (kPi * (outer * outer - inner * inner)) - 1.0) < 0.02);
}

TEST_CASE("saddle cells join or split by the mean of their corners, keeping loops closed and oriented",
          "[fluid][surface]") {
    // Two particles on the diagonal of one cell of edge h: the grid starts h below the lowest particle,
    // so they sit exactly on the cell's lower-left and upper-right nodes (field 1 each) and the other
    // two nodes are h from both (field 0). The corners' mean is 0.5.
    auto w = emptyWorld();
    const float h = w->interactionRadius();
    ParticleDef a, b;
    b.position = Vec2{h, h};
    REQUIRE(w->createParticle(a));
    REQUIRE(w->createParticle(b));
    SurfaceDef sd;
    sd.cellSize = h;
    std::vector<Vec2> segments;
    sd.isoLevel = 0.3f / w->restDensity(0);  // centre wet: one loop around both
    REQUIRE(extractSurface(*w, sd, segments));
    CHECK(loopCount(segments) == 1);
    CHECK(measure(segments).area > 0.0);
    sd.isoLevel = 0.7f / w->restDensity(0);  // centre dry: a loop around each
    REQUIRE(extractSurface(*w, sd, segments));
    CHECK(loopCount(segments) == 2);
    CHECK(measure(segments).area > 0.0);
}

TEST_CASE("a splashing dam break gives closed loops; the extractor samples the field and reuses its buffers",
          "[fluid][surface]") {
    WorldDef def;
    def.particleSpacing = kSpacing;
    def.container.enabled = true;
    def.container.box = Aabb{{0, 0}, {1.5f, 1.0f}};
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0, 0}, {0.5f, 0.6f}}, FillDef{}));
    for (int k = 0; k < 40; ++k) REQUIRE(w->step(1.0f / 60.0f));
    SurfaceExtractor extractor;
    for (float cell : {0.0f, kSpacing, 0.3f * kSpacing}) {  // coarse cells make saddles more likely
        SurfaceDef sd;
        sd.cellSize = cell;
        std::vector<Vec2> segments;
        REQUIRE(extractor.extract(*w, sd, segments));
        const Outline o = measure(segments);
        CHECK(o.closed);
        CHECK(o.area > 0.0);
        // About the fluid's own area plus a perimeter strip (splashes have a long perimeter).
        const double own = w->particleCount() * double(kSpacing) * kSpacing;
        CHECK(o.area > 0.9 * own);
        CHECK(o.area < own + o.length * kSpacing);
    }
    // The sampled field at a few nodes equals the brute-force field there.
    for (int k = 0; k < 50; ++k) {
        const int ix = (k * 37) % extractor.nodesX(), iy = (k * 53) % extractor.nodesY();
        const Vec2 x{extractor.gridOrigin().x + float(ix) * extractor.cellSize(),
                     extractor.gridOrigin().y + float(iy) * extractor.cellSize()};
        CHECK(extractor.field(ix, iy) == Approx(field(*w, x)).margin(1e-5).epsilon(1e-5));
    }
    // Every frame the same: identical output in the caller's vector, no reallocation.
    std::vector<Vec2> first, again;
    REQUIRE(extractor.extract(*w, SurfaceDef{}, first));
    REQUIRE(extractor.extract(*w, SurfaceDef{}, again));
    const Vec2* storage = again.data();
    REQUIRE(extractor.extract(*w, SurfaceDef{}, again));
    CHECK(again.data() == storage);
    REQUIRE(again.size() == first.size());
    for (std::size_t k = 0; k < first.size(); ++k) {
        CHECK(again[k].x == first[k].x);
        CHECK(again[k].y == first[k].y);
    }
}

TEST_CASE("bad surface defs and oversized grids are errors", "[fluid][surface]") {
    auto w = emptyWorld();
    std::vector<Vec2> segments{Vec2{1, 1}, Vec2{2, 2}};
    REQUIRE(extractSurface(*w, SurfaceDef{}, segments));  // no particles: no surface
    CHECK(segments.empty());
    REQUIRE(w->fillBox(Aabb{{0, 0}, {0.6f, 0.4f}}, FillDef{}));
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    auto rejects = [&](float cell, float level, const char* field) {
        SurfaceDef sd;
        sd.cellSize = cell;
        sd.isoLevel = level;
        segments.assign(4, Vec2{1, 1});
        const Status s = extractSurface(*w, sd, segments);
        CHECK_FALSE(s);
        CHECK(s.message().find(field) != std::string::npos);
        CHECK(segments.empty());
    };
    rejects(-0.01f, 0.5f, "cellSize");
    rejects(nan, 0.5f, "cellSize");
    rejects(inf, 0.5f, "cellSize");
    rejects(0.0f, 0.0f, "isoLevel");
    rejects(0.0f, -0.5f, "isoLevel");
    rejects(0.0f, 1.6f, "isoLevel");
    rejects(0.0f, nan, "isoLevel");
    rejects(1e-5f, 0.5f, "cellSize");  // 7e4 x 5e4 nodes: over the cap
    SurfaceDef edge;
    edge.isoLevel = 1.5f;  // the largest allowed
    CHECK(extractSurface(*w, edge, segments));
}
