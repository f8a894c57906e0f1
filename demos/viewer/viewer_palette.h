// The few fixed colours of the viewer's picture that its screenshot test looks for.
#pragma once

#include <cstdint>

namespace viewer {

/// An 8-bit RGB colour.
struct Rgb8 {
    std::uint8_t r, g, b;
};

/// Window background.
inline constexpr Rgb8 kBackgroundColor{16, 18, 26};
/// The tank's walls, drawn just outside its inner faces; nothing else is drawn in exactly this colour,
/// so a screenshot check finds the tank by it.
inline constexpr Rgb8 kTankWallColor{200, 200, 210};

/// Whether a pixel has the colour of slow water: the speed colour below about 1.5 m/s (blue towards
/// white, see speedColor) or the default water material's 0xff3080ff. Background, walls, text and the
/// Box2D fixtures' colours fail it, except the outline of a kinematic body (Box2D's 0.5, 0.5, 0.9).
inline bool looksLikeWater(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    return b >= 200 && int(b) - int(r) >= 60 && int(b) - int(g) >= 30;
}

}  // namespace viewer
