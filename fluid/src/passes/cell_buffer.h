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

/// Room every buffer gets on first use, in candidates: about 4x a 3x3 block of fluid at rest (65 at
/// h = 2.5 spacings). A worker thread whose first cells are small (a splash, a thin jelly) would
/// otherwise allocate again after warm-up when it meets its first full cell.
constexpr std::size_t kMinCandidateRoom = 256;

/// Makes v at least n long (never shorter), reserving twice n (at least kMinCandidateRoom) when it
/// must grow: a later, fuller cell then finds room, the step loop stops allocating after warm-up, and
/// a cell smaller than the largest so far costs no resize (vector::resize would fill every slot it
/// adds back).
template <class T>
void ensureSize(std::vector<T>& v, std::size_t n) {
    if (v.size() >= n) return;
    if (v.capacity() < n) v.reserve(std::max(2 * n, kMinCandidateRoom));
    v.resize(n);
}

/// The candidates of one cell's 3x3 block. The columns are at least `count` (x and y: `padded`) long;
/// slots beyond are stale.
struct CellBuffer {
    int count = 0;           ///< candidates
    int padded = 0;          ///< count rounded up by padTo() (count until then)
    std::vector<int> index;  ///< sorted particle index of each candidate, increasing
    std::vector<float> x, y;

    /// Collects the candidates of a cell's 3x3 block and copies their positions; returns the
    /// candidate slot of the run's first particle (the run's particles follow it in order).
    int gather(const NeighborGrid& grid, const CellRun& run, const Vec2* positions) {
        int begin[3], end[3];
        const int ranges = grid.candidateRanges(run.cellX, run.cellY, begin, end);
        if (ranges < 0) {  // a wrapped table: filtered candidates
            wrapped_.clear();
            grid.gatherCandidates(run.cellX, run.cellY, wrapped_);
            count = static_cast<int>(wrapped_.size());
            reserveColumns();
            for (int c = 0; c < count; ++c) index[c] = wrapped_[static_cast<std::size_t>(c)];
        } else {
            count = 0;
            for (int k = 0; k < ranges; ++k) count += end[k] - begin[k];
            reserveColumns();
            int c = 0;
            for (int k = 0; k < ranges; ++k)
                for (int j = begin[k]; j < end[k]; ++j) index[c++] = j;
        }
        padded = count;
        int self0 = 0;
        for (int c = 0; c < count; ++c) {
            const Vec2 p = positions[index[c]];
            x[c] = p.x;
            y[c] = p.y;
            self0 += index[c] < run.begin ? 1 : 0;
        }
        return self0;
    }

    /// Adds dummy candidates far away (offset [m] beyond the first one in x, more than h from every
    /// candidate) until x and y hold a multiple of `multiple` slots, so that a pair loop over them has no
    /// remainder iterations; they weigh 0 in every kernel. index and count keep the real candidates only.
    /// Returns the padded count.
    int padTo(int multiple, float offset) {
        padded = count == 0 ? 0 : (count + multiple - 1) / multiple * multiple;
        const float farX = count == 0 ? 0.0f : x[0] + offset, farY = count == 0 ? 0.0f : y[0];
        for (int c = count; c < padded; ++c) {
            x[c] = farX;
            y[c] = farY;
        }
        return padded;
    }

    /// Writes the (updated) candidate positions back.
    void scatter(Vec2* positions) const {
        for (int c = 0; c < count; ++c) positions[index[c]] = Vec2{x[c], y[c]};
    }

private:
    std::vector<int> wrapped_;  // gather() on a wrapped table

    // Room for count candidates, and for padding to a whole vector.
    void reserveColumns() {
        const std::size_t n = static_cast<std::size_t>(count) + kPairLoopPadding;
        ensureSize(index, n);
        ensureSize(x, n);
        ensureSize(y, n);
    }
};

}  // namespace fluid
