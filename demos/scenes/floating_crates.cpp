// Scene `floating_crates` (see floating_crates.h): a tank with a fluid container and a static Box2D
// floor and walls on the same faces, crates dropped onto the water, Archimedes measured beside each.
#include "scenes/floating_crates.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <box2d/box2d.h>

#include "scenes/body_queries.h"

namespace scenes {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Area of a convex polygon below the line y = level (Sutherland-Hodgman against one half-plane, then
// the shoelace formula) [m^2].
double areaBelow(const b2Vec2* v, int n, double level) {
    std::vector<b2Vec2> clipped;
    clipped.reserve(2 * n);
    for (int k = 0; k < n; ++k) {
        const b2Vec2 a = v[k], b = v[(k + 1) % n];
        const bool aIn = a.y <= level, bIn = b.y <= level;
        if (aIn) clipped.push_back(a);
        if (aIn != bIn) {
            const double t = (level - a.y) / (double(b.y) - a.y);
            clipped.emplace_back(float(a.x + t * (double(b.x) - a.x)), float(level));
        }
    }
    double twice = 0.0;
    for (std::size_t k = 0; k < clipped.size(); ++k) {
        const b2Vec2 a = clipped[k], b = clipped[(k + 1) % clipped.size()];
        twice += double(a.x) * b.y - double(b.x) * a.y;
    }
    return 0.5 * std::fabs(twice);
}

double polygonArea(const b2Vec2* v, int n) { return areaBelow(v, n, std::numeric_limits<double>::infinity()); }

// World corners of a crate (its one polygon fixture, a box: four corners).
struct Corners {
    b2Vec2 v[b2_maxPolygonVertices];
    int n = 0;

    explicit Corners(const b2Body* body) {
        const auto* shape = static_cast<const b2PolygonShape*>(body->GetFixtureList()->GetShape());
        for (b2Vec2& p : v) p.SetZero();
        n = shape->m_count;
        for (int k = 0; k < n; ++k) v[k] = body->GetWorldPoint(shape->m_vertices[k]);
    }
    float lowestY() const {
        float y = v[0].y;
        for (int k = 1; k < n; ++k) y = std::min(y, v[k].y);
        return y;
    }
    void horizontalExtent(float& low, float& high) const {
        low = high = v[0].x;
        for (int k = 1; k < n; ++k) low = std::min(low, v[k].x), high = std::max(high, v[k].x);
    }
};

}  // namespace

float FloatingCrates::tankWidth(int crates) { return std::max(4.0f, 0.6f * float(crates) + 1.0f); }

float FloatingCrates::densityRatio(int crate) {
    static const float ratios[] = {0.3f, 0.5f, 0.7f, 2.0f, 0.4f, 0.6f};
    return ratios[crate % 6];
}

int FloatingCrates::defaultSteps() const { return framesFor(6.0, options().dt); }

fluid::Status FloatingCrates::build() {
    const int count = options().crates >= 0 ? options().crates : kDefaultCrates;
    const float width = tankWidth(count);
    // s = sqrt(W * depth / N), rounded so that a whole number of spacings spans the depth.
    const float spacing = latticeSpacing(width * kDepth, particleTarget(), kDepth);
    const fluid::Aabb tank{{0.0f, 0.0f}, {width, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;

    // Density 1000 kg/m^2: the crates' density ratios refer to it.
    fluid::Result<fluid::MaterialId> water = fillWater({{0.0f, 0.0f}, {width, kDepth}});
    if (!water) return water.status;
    const fluid::MaterialDef& waterDef = world().material(water.value);

    // Crates spaced evenly across the tank, at rest, bottoms kDropHeight above the water.
    for (int k = 0; k < count; ++k) {
        b2BodyDef bodyDef;
        bodyDef.type = b2_dynamicBody;
        bodyDef.position.Set(width * (float(k) + 0.5f) / float(count), kDepth + kDropHeight + 0.5f * kCrateHeight);
        b2Body* body = box2d().CreateBody(&bodyDef);
        b2PolygonShape box;
        box.SetAsBox(0.5f * kCrateWidth, 0.5f * kCrateHeight);
        b2FixtureDef fixture;
        fixture.shape = &box;
        fixture.density = densityRatio(k) * waterDef.density;
        fixture.friction = kCrateFriction;
        body->CreateFixture(&fixture);
        Crate crate;
        crate.body = body;
        crate.densityRatio = densityRatio(k);
        crates_.push_back(crate);
    }

    setBounds({tank, false});
    return fluid::Status::ok();
}

void FloatingCrates::measureCrate(int crate, double& surfaceHeight, double& submergedFraction) const {
    const Corners corners(crates_[crate].body);
    float low, high;
    corners.horizontalExtent(low, high);

    // Footprints of the other crates: a particle under or on top of one is not the free surface.
    std::vector<std::pair<float, float>> others;
    for (int j = 0; j < crateCount(); ++j) {
        if (j == crate) continue;
        float a, b;
        Corners(crates_[j].body).horizontalExtent(a, b);
        others.emplace_back(a, b);
    }

    // The free surface one crate width to each side: the highest particle of every column one spacing
    // wide, and their median (splashes and a ragged top do not lift it), plus half a spacing.
    const fluid::Aabb& tank = bounds().tank;
    const float s = world().spacing();
    const float leftLow = std::max(tank.lower.x, low - kCrateWidth), leftHigh = low;
    const float rightLow = high, rightHigh = std::min(tank.upper.x, high + kCrateWidth);
    const int perSide = std::max(1, static_cast<int>(kCrateWidth / s));
    const double none = -std::numeric_limits<double>::infinity();
    std::vector<double> tops(2 * static_cast<std::size_t>(perSide), none);
    const fluid::Vec2* x = world().positions();
    for (int i = 0; i < world().particleCount(); ++i) {
        const fluid::Vec2 p = x[i];
        if (!fluid::isFinite(p) || p.y < tank.lower.y || p.y > tank.upper.y) continue;
        int column = -1;
        if (p.x >= leftLow && p.x < leftHigh)
            column = std::min(perSide - 1, static_cast<int>((p.x - leftLow) / (leftHigh - leftLow) * perSide));
        else if (p.x > rightLow && p.x <= rightHigh)
            column = perSide + std::min(perSide - 1, static_cast<int>((p.x - rightLow) / (rightHigh - rightLow) * perSide));
        if (column < 0) continue;
        bool covered = false;
        for (const auto& o : others) covered = covered || (p.x >= o.first && p.x <= o.second);
        if (covered) continue;
        tops[static_cast<std::size_t>(column)] = std::max(tops[static_cast<std::size_t>(column)], double(p.y));
    }
    tops.erase(std::remove(tops.begin(), tops.end(), none), tops.end());
    if (tops.empty()) {
        surfaceHeight = submergedFraction = kNaN;
        return;
    }
    std::nth_element(tops.begin(), tops.begin() + tops.size() / 2, tops.end());
    const double sum = tops[tops.size() / 2];
    const int columns = 1;
    surfaceHeight = sum / columns + 0.5 * world().spacing();
    submergedFraction = areaBelow(corners.v, corners.n, surfaceHeight) / polygonArea(corners.v, corners.n);
}

void FloatingCrates::afterStep() {
    const int window = std::max(1, framesFor(1.0, options().dt));
    const bool sampling = stepsTaken() >= std::max(1, plannedSteps() - window + 1);
    for (int k = 0; k < crateCount(); ++k) {
        Crate& crate = crates_[k];
        crate.maxSpeed = std::max(crate.maxSpeed, double(crate.body->GetLinearVelocity().Length()));
        if (!sampling) continue;
        double surface, fraction;
        measureCrate(k, surface, fraction);
        if (!std::isfinite(fraction)) continue;
        crate.fractionSum += fraction;
        crate.surfaceSum += surface;
        ++crate.frames;
    }
}

std::vector<FloatingCrates::CrateFigures> FloatingCrates::crateFigures() const {
    std::vector<CrateFigures> figures;
    const float floorTolerance = 2.0f * world().spacing() + 0.02f;
    for (const Crate& crate : crates_) {
        CrateFigures f;
        f.densityRatio = crate.densityRatio;
        f.frames = crate.frames;
        f.submergedFraction = crate.frames > 0 ? crate.fractionSum / crate.frames : kNaN;
        f.surfaceHeight = crate.frames > 0 ? crate.surfaceSum / crate.frames : kNaN;
        f.error = crate.densityRatio < 1.0f ? std::fabs(f.submergedFraction - crate.densityRatio) : kNaN;
        f.onFloor = Corners(crate.body).lowestY() - bounds().tank.lower.y <= floorTolerance;
        f.maxSpeed = crate.maxSpeed;
        f.x = crate.body->GetPosition().x;
        f.y = crate.body->GetPosition().y;
        f.angle = crate.body->GetAngle();
        figures.push_back(f);
    }
    return figures;
}

double FloatingCrates::maxArchimedesError() const {
    double worst = kNaN;
    for (const CrateFigures& f : crateFigures()) {
        if (!(f.densityRatio < 1.0)) continue;
        // A floater never measured (NaN error) makes the figure NaN: it cannot pass unnoticed.
        if (std::isnan(f.error)) return kNaN;
        worst = std::isnan(worst) ? f.error : std::max(worst, f.error);
    }
    return worst;
}

void FloatingCrates::writeMetrics(JsonWriter& json) const {
    const std::vector<CrateFigures> figures = crateFigures();
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("tank_width").number(bounds().width());
    json.key("crate_count").integer(crateCount());
    json.key("max_archimedes_error").number(maxArchimedesError());
    json.key("crates").beginArray();
    for (const CrateFigures& f : figures) {
        json.beginObject();
        json.key("density_ratio").number(f.densityRatio);
        json.key("submerged_fraction").number(f.submergedFraction);
        json.key("error").number(f.error);
        json.key("on_floor").boolean(f.onFloor);
        json.key("surface_height").number(f.surfaceHeight);
        json.key("frames").integer(f.frames);
        json.key("max_speed").number(f.maxSpeed);
        json.key("x").number(f.x);
        json.key("y").number(f.y);
        json.key("angle").number(f.angle);
        json.endObject();
    }
    json.endArray();
    json.endObject();
}

}  // namespace scenes
