// Runs a Gauss-Seidel cell pass (relaxation, viscosity: each cell reads and writes its 3x3 block) on
// several threads with exactly the result of the serial sweep in row-major order, bottom-up.
//
// Why it is exact: in the serial order, cell (x, y) comes after every cell whose 3x3 block overlaps
// its own and lies in rows y-1 and y-2 with cellX <= x+2, or in row y to its left; everything else
// that overlaps comes after it. Threads claim whole rows in increasing order and sweep them left to
// right; before cell (x, y) a thread waits until rows y-1 and y-2 have finished every cell with
// cellX <= x+2. Then every earlier overlapping cell is done, and every later overlapping cell is
// still waiting (row y+1 waits for this row to pass x'+2 > x, so it is at x' <= x-3, disjoint), so
// each cell sees the same positions as in the serial sweep. Rows only wait for lower rows, which
// were claimed earlier by running tasks, so the pipeline cannot deadlock, and one thread simply
// sweeps the rows in order. A wrapped grid (NeighborGrid::exact() false) has no row order: it runs
// serially in run order.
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
    // thread waiting on it (a cache-line round trip between this machine's two cores took 120-510 ns
    // in a ping-pong test, against about 600 ns of work per cell), so rows report in batches, and a
    // reader keeps the last value it saw and reads again only when that is not far enough.
    static constexpr int kPublishEvery = 4;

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
        for (int y = nextRow_.fetch_add(1, std::memory_order_relaxed); y < rows;
             y = nextRow_.fetch_add(1, std::memory_order_relaxed)) {
            const int begin = grid.rowBegin(y), end = grid.rowBegin(y + 1);
            int seenBelow = INT_MIN, seenTwoBelow = INT_MIN;  // progress last read (it only grows)
            for (int k = begin; k < end; ++k) {
                const CellRun& r = runs[static_cast<std::size_t>(k)];
                const int need = r.cellX + 2;
                if (seenBelow < need) seenBelow = waitFor(y - 1, need);
                if (seenTwoBelow < need) seenTwoBelow = waitFor(y - 2, need);
                cellFn(r, worker);
                // A stale (lower) progress only makes the row above wait longer: still exact.
                if (k + 1 == end)
                    progress_[static_cast<std::size_t>(y)].x.store(kDone, std::memory_order_release);
                else if ((k - begin) % kPublishEvery == kPublishEvery - 1)
                    progress_[static_cast<std::size_t>(y)].x.store(runs[static_cast<std::size_t>(k) + 1].cellX - 1,
                                                                   std::memory_order_release);
            }
        }
    };
    // One task per worker; each claims rows until none are left.
    tasks.parallelFor(tasks.workerCount(), 1, TaskFunction(task));
}

}  // namespace fluid
