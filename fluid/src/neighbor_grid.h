// Uniform neighbour grid (cell size = interaction radius h) built by one counting sort per substep.
//
// Cells are keyed row-major, key = (iy * W + ix) mod M, with (ix, iy) counted from the lowest
// occupied cell, W a power of two >= the occupied width and M a power of two >= 4N. A compact fluid
// fits the table exactly (key = row-major index, a cell's 3x3 block is three contiguous key runs),
// so sorting by key puts each cell's particles, and each row of cells, together in memory. Particles
// flung far away make the table wrap: then several cells share a key and candidates are filtered by
// their cell coordinates. Either way there is no fixed particle cap and no coordinate range limit.
#pragma once

#include <cstdint>
#include <vector>

#include "fluid/math.h"
#include "fluid/task_system.h"

namespace fluid {

/// A run of consecutive (sorted) particles that all lie in one cell.
struct CellRun {
    int begin = 0;
    int end = 0;
    std::int32_t cellX = 0;
    std::int32_t cellY = 0;
};

class NeighborGrid {
public:
    /// Sorts n positions into cells of size cellSize, with the per-particle loops on tasks (the
    /// result does not depend on them). Afterwards order()[i] is the old index of the particle that
    /// belongs at sorted index i; the caller permutes its columns with it.
    void build(const Vec2* positions, int n, float cellSize, TaskSystem& tasks);
    /// The same on the calling thread.
    void build(const Vec2* positions, int n, float cellSize) {
        SerialTaskSystem serial;
        build(positions, n, cellSize, serial);
    }

    /// Sorting permutation of the last build.
    const std::vector<int>& order() const { return order_; }
    /// Cells of the last build, in key order, each a run of sorted particle indices.
    const std::vector<CellRun>& runs() const { return runs_; }
    /// Rows of cells, for running the passes that read and write a cell's 3x3 block on several threads
    /// (RowPipeline): when exact(), runs() lists the cells row by row, bottom-up, each row left to
    /// right, and row y holds runs()[rowBegin(y) .. rowBegin(y + 1)), 0 <= y < rowCount().
    int rowCount() const { return static_cast<int>(rowStart_.size()) - 1; }
    int rowBegin(int row) const { return rowStart_[static_cast<std::size_t>(row)]; }
    /// Appends to out every sorted particle index in the 3x3 cells around (cellX, cellY), in
    /// increasing index order.
    void gatherCandidates(std::int32_t cellX, std::int32_t cellY, std::vector<int>& out) const;
    /// The same candidates as up to three ranges of sorted indices [begin[k], end[k]), increasing and
    /// disjoint, when exact() (one per row of the block; returns how many); -1 when the table wrapped.
    int candidateRanges(std::int32_t cellX, std::int32_t cellY, int begin[3], int end[3]) const;
    /// True when the table did not wrap (every key holds one cell).
    bool exact() const { return exact_; }
    /// Appends every sorted particle index whose cell overlaps the box grown by margin [m].
    void gatherInBox(const Aabb& box, float margin, std::vector<int>& out) const;

    /// Calls visit(name, value) on everything a later query reads (not build()'s scratch): for World
    /// snapshots, since a nozzle queries the last substep's grid before the next one is built.
    template <class Visitor>
    void forEachState(Visitor&& visit) { visitState(*this, visit); }
    template <class Visitor>
    void forEachState(Visitor&& visit) const { visitState(*this, visit); }
    /// True when the state is one build() could have made: array sizes agree, runs and buckets lie
    /// within the particles, the table is a power of two no wider than it (every query stays in range).
    bool consistent() const;

private:
    // Every member that is not build()'s scratch must be listed here (snapshot).
    template <class Self, class Visitor>
    static void visitState(Self& s, Visitor& visit) {
        visit("grid.order", s.order_);
        visit("grid.runs", s.runs_);
        visit("grid.rowStart", s.rowStart_);
        visit("grid.bucketStart", s.bucketStart_);
        visit("grid.sortedCellX", s.sortedCellX_);
        visit("grid.sortedCellY", s.sortedCellY_);
        visit("grid.lowX", s.lowX_);
        visit("grid.lowY", s.lowY_);
        visit("grid.inverseCell", s.inverseCell_);
        visit("grid.maxCellX", s.maxCellX_);
        visit("grid.maxCellY", s.maxCellY_);
        visit("grid.tableSize", s.tableSize_);
        visit("grid.width", s.width_);
        visit("grid.rows", s.rows_);
        visit("grid.exact", s.exact_);
    }
    void indexRows();
    std::uint64_t keyOf(std::int64_t ix, std::int64_t iy) const {
        return static_cast<std::uint64_t>(iy * width_ + ix) & (tableSize_ - 1);
    }

    std::vector<int> order_;
    std::vector<CellRun> runs_;
    std::vector<int> rowStart_;  // rows + 1 entries when exact, else {0, runs}
    std::vector<std::uint32_t> bucketStart_;  // tableSize_ + 1 entries, into sorted order
    std::vector<std::int32_t> sortedCellX_, sortedCellY_;
    std::vector<std::int32_t> cellX_, cellY_;  // unsorted, scratch of build()
    std::vector<std::uint32_t> key_;           // unsorted, scratch of build()
    std::vector<Vec2> partialLow_;             // per worker, scratch of build()
    std::vector<CellRun> partialMax_;          // per worker (cellX, cellY used), scratch of build()
    static constexpr int kGrain = 4096;        // particles per task in build()
    float lowX_ = 0.0f, lowY_ = 0.0f, inverseCell_ = 1.0f;
    std::int32_t maxCellX_ = 0, maxCellY_ = 0;
    std::uint64_t tableSize_ = 1;
    std::int64_t width_ = 1;
    std::int64_t rows_ = 1;
    bool exact_ = true;
};

}  // namespace fluid
