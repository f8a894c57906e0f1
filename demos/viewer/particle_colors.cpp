// Particle colours (see particle_colors.h).
#include "particle_colors.h"

#include <algorithm>
#include <cstring>

namespace viewer {
namespace {

struct Rgb {
    float r, g, b;
};

std::uint32_t pack(Rgb c) {
    const auto channel = [](float v) { return std::uint32_t(std::clamp(v, 0.0f, 255.0f) + 0.5f); };
    return 0xff000000u | (channel(c.r) << 16) | (channel(c.g) << 8) | channel(c.b);
}

Rgb mix(Rgb a, Rgb b, float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

}  // namespace

const char* colorModeName(ColorMode mode) {
    switch (mode) {
        case ColorMode::speed: return "speed";
        case ColorMode::density: return "density";
        case ColorMode::material: return "material";
    }
    return "?";
}

bool colorModeFromName(const char* name, ColorMode& mode) {
    for (ColorMode m : {ColorMode::speed, ColorMode::density, ColorMode::material}) {
        if (std::strcmp(name, colorModeName(m)) == 0) {
            mode = m;
            return true;
        }
    }
    return false;
}

ColorMode nextColorMode(ColorMode mode) {
    switch (mode) {
        case ColorMode::speed: return ColorMode::density;
        case ColorMode::density: return ColorMode::material;
        case ColorMode::material: return ColorMode::speed;
    }
    return ColorMode::speed;
}

std::uint32_t speedColor(float speed) {
    const Rgb rest{40, 110, 255}, white{255, 255, 255}, red{255, 40, 30};
    const float t = speed / kSpeedFullScale;
    return pack(t < 0.5f ? mix(rest, white, 2.0f * t) : mix(white, red, 2.0f * t - 1.0f));
}

std::uint32_t densityColor(float relativeDensity) {
    const Rgb low{20, 30, 120}, surface{40, 200, 230}, rest{60, 210, 80}, high{240, 50, 40};
    const float r = relativeDensity;
    if (r < 0.8f) return pack(mix(low, surface, (r - 0.5f) / 0.3f));
    if (r < 1.0f) return pack(mix(surface, rest, (r - 0.8f) / 0.2f));
    return pack(mix(rest, high, (r - 1.0f) / 0.1f));
}

void computeParticleColors(const fluid::World& world, ColorMode mode, std::vector<float>& densities,
                           std::vector<std::uint32_t>& out) {
    out.clear();
    const int count = world.particleCount();
    if (mode == ColorMode::material || count == 0) return;
    out.resize(static_cast<std::size_t>(count));
    if (mode == ColorMode::speed) {
        const fluid::Vec2* v = world.velocities();
        for (int i = 0; i < count; ++i) out[i] = speedColor(fluid::length(v[i]));
        return;
    }
    world.computeDensities(densities);
    const fluid::MaterialId* materials = world.materials();
    for (int i = 0; i < count; ++i) {
        if (static_cast<std::size_t>(i) >= densities.size()) {
            out[i] = densityColor(1.0f);
            continue;
        }
        const float rest = world.restDensity(materials[i]);
        out[i] = densityColor(rest > 0.0f ? densities[i] / rest : 1.0f);
    }
}

}  // namespace viewer
