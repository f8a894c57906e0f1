// Velocity pass of Clavet et al. 2005, Algorithm 1 (last loop): v = (x - xPrev) / dt.
#pragma once
#include <cstdint>
#include <vector>
#include "pass_context.h"
namespace fluid {
/// Sets v from the substep's displacement, capped at twice SolverDef::maxMoveFraction interaction
/// radii per substep (beyond it the scheme has no meaning and a runaway particle could tunnel). Marks non-finite particles in
/// nonFinite (resized to the particle count) and returns how many there are.
int updateVelocities(PassContext& ctx, std::vector<std::uint8_t>& nonFinite);
}
