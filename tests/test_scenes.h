// Small worlds the tests build again and again: a settled pool, a zero-gravity cloud.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <memory>
#include <random>

#include "fluid/task_system.h"
#include "fluid/world.h"

namespace testing {

/// A world with one default material; aborts the test if creation fails.
inline std::unique_ptr<fluid::World> makeWorld(const fluid::WorldDef& def,
                                               const fluid::MaterialDef& material = fluid::MaterialDef{}) {
    auto created = fluid::World::create(def);
    if (!created) throw std::runtime_error(created.status.message());
    auto id = created.value->createMaterial(material);
    if (!id) throw std::runtime_error(id.status.message());
    return std::move(created.value);
}

/// A world def without gravity at 2 cm spacing, for tests of single particles and small clouds.
inline fluid::WorldDef weightlessDef() {
    fluid::WorldDef def;
    def.gravity = fluid::Vec2{0.0f, 0.0f};
    def.particleSpacing = 0.02f;
    return def;
}

/// Particles World::fillBox puts in a width x height box at the given spacing: the fluid's triangular
/// lattice has rows sqrt(sqrt(3)/2) s apart and sites s / sqrt(sqrt(3)/2) apart along a row; rows start
/// half a row above the bottom, sites a quarter (even rows) or three quarters (odd rows) of a site from
/// the left, and every site lies at least a quarter pitch inside the box.
inline int boxFillCount(double width, double height, double spacing) {
    const double rowPitch = std::sqrt(std::sqrt(3.0) / 2.0) * spacing, sitePitch = spacing * spacing / rowPitch;
    const int rows = static_cast<int>(std::floor(height / rowPitch + 0.25 + 1e-4));
    int count = 0;
    for (int j = 0; j < rows; ++j) {
        const double shift = j % 2 == 0 ? 0.25 : 0.75;
        for (double x = shift * sitePitch; x <= width - 0.25 * sitePitch + 1e-4 * sitePitch; x += sitePitch) ++count;
    }
    return count;
}

/// FNV-1a over the raw bytes of every particle's handle, position and velocity (in index order): equal
/// hashes mean bit-identical states.
inline std::uint64_t stateHash(const fluid::World& w) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](const void* data, std::size_t size) {
        const unsigned char* b = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < size; ++k) h = (h ^ b[k]) * 1099511628211ull;
    };
    for (int i = 0; i < w.particleCount(); ++i) {
        const fluid::ParticleId id = w.idAt(i);
        mix(&id.slot, sizeof id.slot);
        mix(&w.positions()[i], sizeof(fluid::Vec2));
        mix(&w.velocities()[i], sizeof(fluid::Vec2));
    }
    return h;
}

/// Kinetic energy of all particles [J].
inline double kineticEnergy(const fluid::World& w) {
    double e = 0.0;
    for (int i = 0; i < w.particleCount(); ++i) {
        const fluid::Vec2 v = w.velocities()[i];
        e += 0.5 * w.particleMass(w.materials()[i]) * (double(v.x) * v.x + double(v.y) * v.y);
    }
    return e;
}

/// Total linear momentum [kg m/s].
inline fluid::Vec2d momentum(const fluid::World& w) {
    fluid::Vec2d p;
    for (int i = 0; i < w.particleCount(); ++i) {
        const double m = w.particleMass(w.materials()[i]);
        p.x += m * w.velocities()[i].x;
        p.y += m * w.velocities()[i].y;
    }
    return p;
}

/// Sum of |m v| over the particles [kg m/s]: the size a momentum drift from float rounding is
/// measured against.
inline double momentumScale(const fluid::World& w) {
    double scale = 0.0;
    for (int i = 0; i < w.particleCount(); ++i)
        scale += w.particleMass(w.materials()[i]) * fluid::length(w.velocities()[i]);
    return scale;
}

/// The zero-gravity momentum tests' fluid: material 0 in a disc of radius 0.25 m at (-0.1, 0) m,
/// `heavy` in one of 0.15 m at (0.3, 0.1) m, every particle moving at drift plus a velocity drawn
/// uniformly from [-0.5, 0.5]^2 m/s (seeded). False if a fill or a velocity was refused.
inline bool fillTwoMassBlobs(fluid::World& w, fluid::MaterialId heavy, unsigned seed, fluid::Vec2 drift = {}) {
    if (!w.fillCircle(fluid::Vec2{-0.1f, 0.0f}, 0.25f, fluid::FillDef{})) return false;
    fluid::FillDef dense;
    dense.material = heavy;
    if (!w.fillCircle(fluid::Vec2{0.3f, 0.1f}, 0.15f, dense)) return false;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-0.5f, 0.5f);
    for (int i = 0; i < w.particleCount(); ++i)
        if (!w.setVelocity(i, fluid::Vec2{drift.x + u(rng), drift.y + u(rng)})) return false;
    return true;
}

/// A stand-in for a game's job system: runs the chunks on the calling thread, last chunk first, each
/// under a different worker index, to show that neither the chunking nor the order matters.
class ReversedJobs final : public fluid::TaskSystem {
public:
    int workerCount() const override { return 3; }
    void parallelFor(int count, int grain, fluid::TaskFunction task) override {
        const int chunk = std::max(1, std::max(grain, count / 5));
        const int chunks = (count + chunk - 1) / chunk;
        for (int c = chunks - 1; c >= 0; --c) task(c * chunk, std::min(count, (c + 1) * chunk), c % 3);
    }
};

}  // namespace testing
