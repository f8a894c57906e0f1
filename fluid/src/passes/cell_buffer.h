// The neighbour candidates of one grid cell copied into contiguous float columns, so that the pair
// loops of a cell run over packed arrays the compiler can vectorise (and write back once per cell).
#pragma once

#include <algorithm>
#include <vector>

#include "neighbor_grid.h"

namespace fluid {

/// Pair loops run over a multiple of this many candidates (CellBuffer::padTo): one AVX2 vector. The
/// remainder iterations of a loop over about 65 candidates and their bookkeeping cost more than the
/// dummies: dam_break 50k, one thread, 87.7 -> 83.4 ns per particle and substep.
constexpr int kPairLoopPadding = 8;
/// Dummies sit this many h beyond the first candidate in x.
constexpr float kPaddingOffset = 64.0f;

/// v.resize(n), reserving twice n when it must grow: a later, fuller cell then finds room, and the
/// step loop stops allocating soon after warm-up.
template <class T>
void resizeWithHeadroom(std::vector<T>& v, std::size_t n, const T& fill = T()) {
    if (v.capacity() < n) v.reserve(2 * n);
    v.resize(n, fill);
}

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

    /// Appends dummy candidates far away (offset [m] beyond the first one in x, more than h from every
    /// candidate) until x and y hold a multiple of `multiple` slots, so that a pair loop over them has no
    /// remainder iterations; they weigh 0 in every kernel. index keeps the real candidates only. Returns
    /// the padded count.
    int padTo(int multiple, float offset) {
        const std::size_t n = index.size();
        const std::size_t m = static_cast<std::size_t>(multiple);
        const std::size_t padded = n == 0 ? 0 : (n + m - 1) / m * m;
        const float farX = n == 0 ? 0.0f : x[0] + offset, farY = n == 0 ? 0.0f : y[0];
        resizeWithHeadroom(x, padded, farX);
        resizeWithHeadroom(y, padded, farY);
        return static_cast<int>(padded);
    }

    /// Writes the (updated) candidate positions back.
    void scatter(Vec2* positions) const {
        const std::size_t n = index.size();
        for (std::size_t c = 0; c < n; ++c) positions[index[c]] = Vec2{x[c], y[c]};
    }
};

}  // namespace fluid
