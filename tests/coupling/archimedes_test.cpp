// Archimedes with Clavet's relaxation: a wide box floats with the submerged share of its area equal to
// its density ratio, in a fluid without surface tension (MaterialDef::cohesion 0) and with a small
// near-pressure share (nearStiffnessRatio 0.05). The defaults (1 and 0.2) make the fluid a weak solid
// that holds boxes 2-5 cm high (docs/solver.md, "Cohesion and floating bodies").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "coupling_scenes.h"

namespace {

constexpr float kSpacing = 0.0213f;
constexpr float kWidth = 3.0f, kDepth = 0.8f;
constexpr float kHalfWidth = 0.2f, kHalfHeight = 0.08f;  // 0.4 m x 0.16 m: wide enough to float flat

fluid::MaterialDef buoyantWater() {
    fluid::MaterialDef m;
    m.cohesion = 0.0f;
    m.nearStiffnessRatio = 0.05f;
    return m;
}

struct Tank {
    testing::CoupledScene s;
    b2Body* box = nullptr;

    explicit Tank(float ratio) {
        fluid::ContainerDef container;
        container.enabled = true;
        container.box = fluid::Aabb{{0.0f, 0.0f}, {kWidth, 2.0f}};
        s = testing::makeCoupled(kSpacing, b2Vec2(0.0f, -9.81f), container, buoyantWater());
        REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {kWidth, kDepth}}, fluid::FillDef{}));
        for (int k = 0; k < 30; ++k) REQUIRE(s.coupled->step(1.0f / 60.0f));
        box = testing::addBox(*s.box2d, b2Vec2(0.5f * kWidth, kDepth + 0.1f + kHalfHeight), kHalfWidth, kHalfHeight,
                              ratio * 1000.0f);
    }
    // The free surface beside the box: the median of the highest particles of 16 columns 5 cm wide,
    // 0.2-0.6 m from its sides, plus half a spacing.
    float surface() const {
        const fluid::World& w = s.coupled->fluid();
        const float x = box->GetPosition().x;
        std::vector<float> tops(16, 0.0f);
        for (int i = 0; i < w.particleCount(); ++i) {
            const fluid::Vec2 p = w.positions()[i];
            const float d = std::fabs(p.x - x);
            if (d < 0.4f || d >= 0.8f) continue;
            const int column = static_cast<int>((d - 0.4f) / 0.05f) + (p.x < x ? 8 : 0);
            tops[static_cast<std::size_t>(column)] = std::max(tops[static_cast<std::size_t>(column)], p.y);
        }
        std::nth_element(tops.begin(), tops.begin() + 8, tops.end());
        return tops[8] + 0.5f * kSpacing;
    }
};

}  // namespace

TEST_CASE("Archimedes: boxes of density ratio 0.3, 0.5, 0.7 float with that share of their area submerged",
          "[coupling][archimedes]") {
    const float ratio = GENERATE(0.3f, 0.5f, 0.7f);
    Tank t(ratio);
    for (int k = 0; k < 360; ++k) REQUIRE(t.s.coupled->step(1.0f / 60.0f));  // 6 s to settle
    // Averaged over 6 s: the 1 s means of the r = 0.3 box wander between 0.30 and 0.36 with the surface
    // waves, and a 2 s window read 0.307 to 0.355 depending on the build's rounding (SSE2, AVX2, the
    // sanitizers' instrumented code).
    double sum = 0.0;
    const int frames = 360;
    for (int k = 0; k < frames; ++k) {
        REQUIRE(t.s.coupled->step(1.0f / 60.0f));
        const float bottom = t.box->GetPosition().y - kHalfHeight;
        sum += std::clamp((t.surface() - bottom) / (2.0f * kHalfHeight), 0.0f, 1.0f);
    }
    const double submerged = sum / frames;
    // Measured over 2 s: 0.341, 0.498, 0.708 (the defaults: 0.04, 0.20, 0.39 in this tank).
    INFO("density ratio " << ratio << ": submerged fraction " << submerged << ", angle " << t.box->GetAngle());
    CHECK(submerged == Approx(ratio).margin(0.05));
    CHECK(std::fabs(t.box->GetAngle()) < 0.1f);
}

TEST_CASE("Archimedes: a box twice as dense as the water sinks to the floor", "[coupling][archimedes]") {
    Tank t(2.0f);
    for (int k = 0; k < 480; ++k) REQUIRE(t.s.coupled->step(1.0f / 60.0f));
    const float bottom = t.box->GetPosition().y - kHalfHeight;
    INFO("bottom of the box " << bottom << " m above the floor (spacing " << kSpacing << " m)");
    CHECK(bottom < 3.5f * kSpacing);  // on the floor, at most the last layers of water under it
}
