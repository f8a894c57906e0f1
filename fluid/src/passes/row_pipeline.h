// Runs a Gauss-Seidel cell pass (relaxation, viscosity: each cell reads and writes its 3x3 block) on
// several threads with exactly the result of the serial sweep in row-major order, bottom-up.
//
// Why it is exact: in the serial order, cell (x, y) comes after every cell whose 3x3 block overlaps
// its own and lies in rows y-1 and y-2 with cellX <= x+2, or in row y to its left; everything else
// that overlaps comes after it (cells whose blocks do not overlap touch disjoint particles, so their
// order does not change a bit). Any order that keeps every overlapping pair in the serial order
// therefore gives the serial result. Threads claim strips of kStripRows rows in increasing order.
// Within a strip the rows advance as a wavefront: at front t, row j of the strip runs its cells with
// cellX <= t - 3j, after rows 0 .. j-1 have run theirs at the same front, so rows j-1 and j-2 are
// then past cellX + 3. Across strips, before a cell of its first row (and the second row's, which
// also reaches back to the row below the strip) a thread waits until rows y-1 and y-2 have finished
// every cell with cellX <= x+2. Then every earlier overlapping cell is done, and every later
// overlapping cell is still waiting, so each cell sees the same positions as in the serial sweep.
// Strips only wait for lower rows, which were claimed earlier by running tasks, so the pipeline
// cannot deadlock. A wrapped grid (NeighborGrid::exact() false) has no row order: it runs serially
// in run order, as does a single worker.
//
// Why strips and not single rows: a cell writes the particles of the rows above and below it, and
// with rows dealt out one at a time every row's particles were written by both cores, so each line
// of positions moved between the cores several times per sweep. In a strip only its edge rows are
// shared. dam_break 50k, 10 substeps, 2 threads, at a 640 ns cache-line round trip: 60.3 ns
// per particle and substep with single rows, 61.8 with 2, 57.7 with 4, 58.2 with 8 (docs/solver.md).
#pragma once

#include <algorithm>
#include <atomic>
#include <climits>
#include <memory>
#include <thread>

#include "fluid/task_system.h"
#include "neighbor_grid.h"

namespace fluid {

class RowPipeline {
public:
    /// Runs cellFn(run, worker) once for every cell of the grid (see the header comment).
    template <class F>
    void run(TaskSystem& tasks, const NeighborGrid& grid, F&& cellFn);

private:
    static constexpr int kDone = INT_MAX;
    // progress_[y]: every cell of row y with cellX <= progress_[y] is finished. One cache line each,
    // so that the thread on row y does not invalidate the line the thread on row y+1 spins on.
    struct alignas(64) Progress {
        std::atomic<int> x{0};
    };
    std::unique_ptr<Progress[]> progress_;
    std::size_t capacity_ = 0;
    std::atomic<int> nextRow_{0};

    // Cells a thread finishes between two stores of its progress. Each store sends the line to the
    // thread waiting on it (a cache-line round trip between this machine's two cores took 120-650 ns
    // in a ping-pong test, against about 600 ns of work per cell), so rows report in batches, and a
    // reader keeps the last value it saw and reads again only when that is not far enough.
    static constexpr int kPublishEvery = 4;

    // Rows a thread claims at a time (see the header comment), and how many cells each row of a strip
    // trails the one below it: one more than a block reaches.
    static constexpr int kStripRows = 4;
    static constexpr int kSkew = 3;

    void reset(const NeighborGrid& grid);
    /// Waits until row's progress reaches x; returns the progress seen (>= x).
    int waitFor(int row, int x) const;
};

inline void RowPipeline::reset(const NeighborGrid& grid) {
    const std::size_t rows = static_cast<std::size_t>(grid.rowCount());
    if (rows > capacity_) {
        capacity_ = std::max(rows, 2 * capacity_);
        progress_.reset(new Progress[capacity_]);
    }
    const std::vector<CellRun>& runs = grid.runs();
    for (std::size_t y = 0; y < rows; ++y) {
        const int begin = grid.rowBegin(static_cast<int>(y)), end = grid.rowBegin(static_cast<int>(y) + 1);
        // Nothing finished yet: cells left of the row's first cell (none) are vacuously done.
        progress_[y].x.store(begin < end ? runs[static_cast<std::size_t>(begin)].cellX - 1 : kDone,
                           std::memory_order_relaxed);
    }
    nextRow_.store(0, std::memory_order_relaxed);
}

inline int RowPipeline::waitFor(int row, int x) const {
    if (row < 0) return kDone;
    int spins = 0;
    int seen;
    while ((seen = progress_[static_cast<std::size_t>(row)].x.load(std::memory_order_acquire)) < x) {
        if (++spins > 64) std::this_thread::yield();
    }
    return seen;
}

template <class F>
void RowPipeline::run(TaskSystem& tasks, const NeighborGrid& grid, F&& cellFn) {
    const std::vector<CellRun>& runs = grid.runs();
    if (!grid.exact() || tasks.workerCount() == 1) {
        for (const CellRun& r : runs) cellFn(r, 0);
        return;
    }
    reset(grid);
    const int rows = grid.rowCount();
    auto task = [&](int, int, int worker) {
        int cursor[kStripRows], end[kStripRows];  // each row of the strip: next cell, row end
        for (int y0 = nextRow_.fetch_add(kStripRows, std::memory_order_relaxed); y0 < rows;
             y0 = nextRow_.fetch_add(kStripRows, std::memory_order_relaxed)) {
            const int count = std::min(kStripRows, rows - y0);
            for (int j = 0; j < count; ++j) {
                cursor[j] = grid.rowBegin(y0 + j);
                end[j] = grid.rowBegin(y0 + j + 1);
            }
            // Progress last read of rows y0-1 and y0-2 below the strip (it only grows).
            int seenBelow = INT_MIN, seenTwoBelow = INT_MIN;
            // The wavefront; each round jumps to the front at which some row has a cell to run.
            for (;;) {
                int t = INT_MAX;
                for (int j = 0; j < count; ++j)
                    if (cursor[j] < end[j])
                        t = std::min(t, runs[static_cast<std::size_t>(cursor[j])].cellX + kSkew * j);
                if (t == INT_MAX) break;
                for (int j = 0; j < count; ++j) {
                    const int y = y0 + j;
                    for (int& k = cursor[j]; k < end[j]; ++k) {
                        const CellRun& r = runs[static_cast<std::size_t>(k)];
                        if (r.cellX > t - kSkew * j) break;
                        // Only the strip's first two rows reach rows of another strip: row 0 both
                        // y0-1 and y0-2, row 1 y0-1.
                        const int need = r.cellX + 2;
                        if (j <= 1 && seenBelow < need) seenBelow = waitFor(y0 - 1, need);
                        if (j == 0 && seenTwoBelow < need) seenTwoBelow = waitFor(y0 - 2, need);
                        cellFn(r, worker);
                        // A stale (lower) progress only makes the rows above wait longer: still exact.
                        if (k + 1 == end[j])
                            progress_[static_cast<std::size_t>(y)].x.store(kDone, std::memory_order_release);
                        else if ((k - grid.rowBegin(y)) % kPublishEvery == kPublishEvery - 1)
                            progress_[static_cast<std::size_t>(y)].x.store(
                                runs[static_cast<std::size_t>(k) + 1].cellX - 1, std::memory_order_release);
                    }
                }
            }
        }
    };
    // One task per worker; each claims strips until none are left.
    tasks.parallelFor(tasks.workerCount(), 1, TaskFunction(task));
}

}  // namespace fluid
