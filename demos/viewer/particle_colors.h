// What the particles' colours show (key `c` cycles): speed, density or the particles' own colours.
#pragma once

#include <cstdint>
#include <vector>

#include <fluid/world.h>

namespace viewer {

enum class ColorMode { speed, density, material };

/// "speed", "density" or "material".
const char* colorModeName(ColorMode mode);
/// The mode of that name; false for an unknown name.
bool colorModeFromName(const char* name, ColorMode& mode);
/// The mode after `mode` in the cycle speed -> density -> material -> speed.
ColorMode nextColorMode(ColorMode mode);

/// Speed [m/s] at which the speed colour turns fully red (white at half of it), as in fluid-demo's frames.
inline constexpr float kSpeedFullScale = 5.0f;

/// 0xAARRGGBB of a speed [m/s]: blue at rest, white at kSpeedFullScale / 2, red at kSpeedFullScale and above.
std::uint32_t speedColor(float speed);
/// 0xAARRGGBB of a density relative to the material's rest density [-]: dark blue at 0.5 and below,
/// cyan at 0.8, green at 1, red at 1.1 and above.
std::uint32_t densityColor(float relativeDensity);

/// Fills out with one colour per particle (in the world's column order) for the speed or density mode.
/// The density mode calls World::computeDensities, which allocates: call it outside World::step. For
/// the material mode it leaves out empty (the debug draw then uses the particles' own colours).
void computeParticleColors(const fluid::World& world, ColorMode mode, std::vector<float>& densities,
                           std::vector<std::uint32_t>& out);

}  // namespace viewer
