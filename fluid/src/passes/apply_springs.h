// Springs of Clavet et al. 2005 §5: viscoelastic springs form and yield (§5.2, Algorithm 4), object
// springs keep or yield their rest lengths, and all of them displace their ends (§5.1, Algorithm 3).
#pragma once
#include "cell_buffer.h"
#include "pass_context.h"
namespace fluid {

class SpringStore;

/// Scratch of the springs pass.
struct SpringScratch {
    CellBuffer cell;
};

void applySprings(PassContext& ctx, SpringStore& springs, SpringScratch& scratch);
}
