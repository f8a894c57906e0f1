// Collision with the static container: an axis-aligned box of walls (the static-wall case of
// Clavet et al. 2005 §6, for scenes without Box2D).
#pragma once
#include "pass_context.h"
namespace fluid {
void collideContainer(PassContext& ctx);
}
