// Gravity pass of Clavet et al. 2005, Algorithm 1 (first loop): v += dt g.
#pragma once
#include "pass_context.h"
namespace fluid {
void applyGravity(PassContext& ctx);
}
