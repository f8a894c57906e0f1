// Prediction pass of Clavet et al. 2005, Algorithm 1: xPrev = x; x += dt v.
#pragma once
#include "pass_context.h"
namespace fluid {
void predictPositions(PassContext& ctx);
}
