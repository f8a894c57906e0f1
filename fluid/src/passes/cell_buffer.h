// The neighbour candidates of one grid cell copied into contiguous float columns, so that the pair
// loops of a cell run over packed arrays the compiler can vectorise (and write back once per cell).
#pragma once

#include <algorithm>
#include <vector>

#include "neighbor_grid.h"

namespace fluid {

struct CellBuffer {
    std::vector<int> index;  ///< sorted particle index of each candidate, increasing
    std::vector<float> x, y;

    /// Collects the candidates of a cell's 3x3 block and copies their positions; returns the
    /// candidate slot of the run's first particle (the run's particles follow it in order).
    int gather(const NeighborGrid& grid, const CellRun& run, const Vec2* positions) {
        index.clear();
        grid.gatherCandidates(run.cellX, run.cellY, index);
        const std::size_t n = index.size();
        x.resize(n);
        y.resize(n);
        for (std::size_t c = 0; c < n; ++c) {
            const Vec2 p = positions[index[c]];
            x[c] = p.x;
            y[c] = p.y;
        }
        return static_cast<int>(std::lower_bound(index.begin(), index.end(), run.begin) - index.begin());
    }

    /// Writes the (updated) candidate positions back.
    void scatter(Vec2* positions) const {
        const std::size_t n = index.size();
        for (std::size_t c = 0; c < n; ++c) positions[index[c]] = Vec2{x[c], y[c]};
    }
};

}  // namespace fluid
