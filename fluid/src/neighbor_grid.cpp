// Counting-sort neighbour grid; see neighbor_grid.h for the key scheme.
#include "neighbor_grid.h"

#include <algorithm>
#include <cmath>

namespace fluid {
namespace {

std::uint64_t nextPowerOfTwo(std::uint64_t v) {
    std::uint64_t p = 1;
    while (p < v) p <<= 1;
    return p;
}

int log2OfPowerOfTwo(std::uint64_t p) {
    int s = 0;
    while ((std::uint64_t(1) << s) < p) ++s;
    return s;
}

// Cell coordinate of a value relative to the lowest one, clamped so that far-away (or huge)
// coordinates stay representable; clamped particles share a cell, and pair loops check distances.
// Truncation after the clamp to >= 0 is floor, without a libm call.
std::int32_t cellCoordinate(float value, float lowest, float inverseCell) {
    const float c = (value - lowest) * inverseCell;
    constexpr float kMaxCell = 1073741823.0f;  // 2^30 - 1
    return static_cast<std::int32_t>(std::min(std::max(c, 0.0f), kMaxCell));
}

// Appends begin, begin + 1, ..., end - 1 (one resize instead of a push_back per index).
void appendRange(std::uint32_t begin, std::uint32_t end, std::vector<int>& out) {
    if (end <= begin) return;
    const std::size_t at = out.size();
    out.resize(at + (end - begin));
    int* o = out.data() + at;
    for (std::uint32_t j = begin; j < end; ++j) *o++ = static_cast<int>(j);
}

}  // namespace

void NeighborGrid::build(const Vec2* positions, int n, float cellSize, TaskSystem& tasks) {
    const std::size_t count = static_cast<std::size_t>(n);
    order_.resize(count);
    cellX_.resize(count);
    cellY_.resize(count);
    key_.resize(count);
    sortedCellX_.resize(count);
    sortedCellY_.resize(count);
    runs_.clear();
    if (n == 0) {
        tableSize_ = 1;
        bucketStart_.assign(2, 0);
        exact_ = true;
        maxCellX_ = maxCellY_ = 0;
        rows_ = 1;
        indexRows();
        return;
    }

    // Lowest corner and cell coordinates in particle ranges; minima and maxima are exact, so the
    // per-worker partial results combine to the same value in any order.
    const std::size_t workers = static_cast<std::size_t>(tasks.workerCount());
    partialLow_.assign(workers, positions[0]);
    auto lowest = [&](int begin, int end, int worker) {
        Vec2& low = partialLow_[static_cast<std::size_t>(worker)];
        for (int i = begin; i < end; ++i) low = Vec2{std::min(low.x, positions[i].x), std::min(low.y, positions[i].y)};
    };
    tasks.parallelFor(n, kGrain, TaskFunction(lowest));
    float lowX = partialLow_[0].x, lowY = partialLow_[0].y;
    for (const Vec2& low : partialLow_) lowX = std::min(lowX, low.x), lowY = std::min(lowY, low.y);
    const float inverseCell = 1.0f / cellSize;
    partialMax_.assign(workers, CellRun{});
    auto cellsOf = [&](int begin, int end, int worker) {
        CellRun& high = partialMax_[static_cast<std::size_t>(worker)];
        // Maxima in locals: through the reference the compiler must assume the stores to cellX_ and
        // cellY_ may change them, and keeps the loop scalar (87 -> 42 us per build, dam_break 50k).
        std::int32_t highX = high.cellX, highY = high.cellY;
        std::int32_t* __restrict outX = cellX_.data();
        std::int32_t* __restrict outY = cellY_.data();
        for (int i = begin; i < end; ++i) {
            const std::int32_t cx = cellCoordinate(positions[i].x, lowX, inverseCell);
            const std::int32_t cy = cellCoordinate(positions[i].y, lowY, inverseCell);
            outX[i] = cx;
            outY[i] = cy;
            highX = std::max(highX, cx);
            highY = std::max(highY, cy);
        }
        high.cellX = highX;
        high.cellY = highY;
    };
    tasks.parallelFor(n, kGrain, TaskFunction(cellsOf));
    std::int32_t maxX = 0, maxY = 0;
    for (const CellRun& high : partialMax_) maxX = std::max(maxX, high.cellX), maxY = std::max(maxY, high.cellY);
    lowX_ = lowX;
    lowY_ = lowY;
    inverseCell_ = inverseCell;
    maxCellX_ = maxX;
    maxCellY_ = maxY;
    // The table holds at most 4N keys. A fluid whose occupied cells fit gets a table just large enough
    // for them (exact; the prefix sum below costs only what the fluid's extent needs); a scattered
    // one wraps into 4N keys.
    const std::uint64_t budget = nextPowerOfTwo(std::max<std::uint64_t>(1024, 4 * count));
    width_ = static_cast<std::int64_t>(std::min<std::uint64_t>(nextPowerOfTwo(std::uint64_t(maxX) + 1), budget));
    rows_ = std::int64_t(maxY) + 1;
    const std::uint64_t cells = static_cast<std::uint64_t>(width_) * static_cast<std::uint64_t>(rows_);
    exact_ = width_ > maxX && cells <= budget;
    tableSize_ = exact_ ? nextPowerOfTwo(cells) : budget;
    bucketStart_.reserve(budget + 1);  // capacity for the largest table: no growth as the fluid spreads
    bucketStart_.assign(tableSize_ + 1, 0);

    // Counting sort by key; stable, so the result depends only on the input order.
    auto keys = [&](int begin, int end, int) {
        for (int i = begin; i < end; ++i) key_[i] = static_cast<std::uint32_t>(keyOf(cellX_[i], cellY_[i]));
    };
    tasks.parallelFor(n, kGrain, TaskFunction(keys));
    for (std::size_t i = 0; i < count; ++i) ++bucketStart_[key_[i] + 1];
    for (std::uint64_t k = 0; k < tableSize_; ++k) bucketStart_[k + 1] += bucketStart_[k];
    // bucketStart_ now holds starts; use a running cursor per bucket by counting from the start.
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t k = key_[i];
        const std::uint32_t at = bucketStart_[k]++;
        order_[at] = static_cast<int>(i);
    }
    // Each cursor ended at the next bucket's start: shift back to restore the starts.
    for (std::uint64_t k = tableSize_; k > 0; --k) bucketStart_[k] = bucketStart_[k - 1];
    bucketStart_[0] = 0;

    auto sortedCells = [&](int begin, int end, int) {
        for (int i = begin; i < end; ++i) {
            sortedCellX_[i] = cellX_[static_cast<std::size_t>(order_[i])];
            sortedCellY_[i] = cellY_[static_cast<std::size_t>(order_[i])];
        }
    };
    tasks.parallelFor(n, kGrain, TaskFunction(sortedCells));
    if (exact_) {
        // One run per non-empty bucket, in key order (key = row-major cell index): a pass over the
        // occupied rows' buckets instead of a branch per particle (124 -> 26 us per build, dam_break 50k).
        const int shift = log2OfPowerOfTwo(static_cast<std::uint64_t>(width_));
        const std::uint64_t cellsUsed = static_cast<std::uint64_t>(rows_) * static_cast<std::uint64_t>(width_);
        for (std::uint64_t k = 0; k < cellsUsed; ++k) {
            const std::uint32_t a = bucketStart_[k], b = bucketStart_[k + 1];
            if (b > a)
                runs_.push_back(CellRun{static_cast<int>(a), static_cast<int>(b),
                                        static_cast<std::int32_t>(k & static_cast<std::uint64_t>(width_ - 1)),
                                        static_cast<std::int32_t>(k >> shift)});
        }
    } else {
        // Runs of equal cell coordinates: a wrapped bucket may hold several cells.
        int begin = 0;
        for (int i = 1; i <= n; ++i) {
            if (i == n || sortedCellX_[i] != sortedCellX_[begin] || sortedCellY_[i] != sortedCellY_[begin]) {
                runs_.push_back(CellRun{begin, i, sortedCellX_[begin], sortedCellY_[begin]});
                begin = i;
            }
        }
    }
    indexRows();
}

void NeighborGrid::indexRows() {
    // Exact table: runs are in key order, i.e. row-major, so each row is a contiguous range. A wrapped
    // table has no such order; it is one "row" and the pipeline runs it on one thread.
    const std::size_t rows = exact_ ? static_cast<std::size_t>(rows_) : 1;
    if (rowStart_.capacity() < rows + 1) rowStart_.reserve(2 * (rows + 1));  // a rising splash: no new block each row
    rowStart_.assign(rows + 1, 0);
    for (const CellRun& r : runs_) ++rowStart_[(exact_ ? static_cast<std::size_t>(r.cellY) : 0) + 1];
    for (std::size_t y = 0; y < rows; ++y) rowStart_[y + 1] += rowStart_[y];
}

int NeighborGrid::candidateRanges(std::int32_t cellX, std::int32_t cellY, int begin[3], int end[3]) const {
    if (!exact_) return -1;
    const std::int64_t x0 = std::max<std::int64_t>(cellX - 1, 0);
    const std::int64_t x1 = std::min<std::int64_t>(cellX + 1, width_ - 1);
    int count = 0;
    for (std::int64_t y = std::int64_t(cellY) - 1; y <= std::int64_t(cellY) + 1; ++y) {
        if (y < 0 || y >= rows_) continue;
        const std::uint32_t a = bucketStart_[static_cast<std::size_t>(keyOf(x0, y))];
        const std::uint32_t b = bucketStart_[static_cast<std::size_t>(keyOf(x1, y)) + 1];
        if (b <= a) continue;
        begin[count] = static_cast<int>(a);
        end[count] = static_cast<int>(b);
        ++count;
    }
    return count;
}

void NeighborGrid::gatherCandidates(std::int32_t cellX, std::int32_t cellY, std::vector<int>& out) const {
    if (exact_) {
        // Three contiguous key runs, one per row; clipped to the table's rows and width.
        const std::int64_t x0 = std::max<std::int64_t>(cellX - 1, 0);
        const std::int64_t x1 = std::min<std::int64_t>(cellX + 1, width_ - 1);
        for (std::int64_t y = std::int64_t(cellY) - 1; y <= std::int64_t(cellY) + 1; ++y) {
            if (y < 0 || y >= rows_) continue;
            const std::uint32_t a = bucketStart_[static_cast<std::size_t>(keyOf(x0, y))];
            const std::uint32_t b = bucketStart_[static_cast<std::size_t>(keyOf(x1, y)) + 1];
            appendRange(a, b, out);
        }
        return;
    }
    // Wrapped table: visit the nine keys, keep only particles of the wanted cells, and skip a key
    // already visited (two wanted cells may share one) so no candidate appears twice.
    std::uint64_t visited[9];
    int visitedCount = 0;
    const std::size_t first = out.size();
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
            const std::int64_t x = std::int64_t(cellX) + dx, y = std::int64_t(cellY) + dy;
            if (x < 0 || y < 0) continue;
            const std::uint64_t k = keyOf(x, y);
            if (std::find(visited, visited + visitedCount, k) != visited + visitedCount) continue;
            visited[visitedCount++] = k;
            for (std::uint32_t j = bucketStart_[k]; j < bucketStart_[k + 1]; ++j) {
                if (std::abs(sortedCellX_[j] - cellX) <= 1 && std::abs(sortedCellY_[j] - cellY) <= 1)
                    out.push_back(static_cast<int>(j));
            }
        }
    }
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

void NeighborGrid::gatherInBox(const Aabb& box, float margin, std::vector<int>& out) const {
    const int n = static_cast<int>(sortedCellX_.size());
    if (n == 0) return;
    // Cell ranges, clipped to the occupied cells; a box off the grid gathers nothing.
    const float x0 = std::floor((box.lower.x - margin - lowX_) * inverseCell_);
    const float x1 = std::floor((box.upper.x + margin - lowX_) * inverseCell_);
    const float y0 = std::floor((box.lower.y - margin - lowY_) * inverseCell_);
    const float y1 = std::floor((box.upper.y + margin - lowY_) * inverseCell_);
    if (!(x1 >= 0.0f) || !(y1 >= 0.0f) || x0 > float(maxCellX_) || y0 > float(maxCellY_)) return;
    const std::int64_t ix0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(x0));
    const std::int64_t iy0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(y0));
    const std::int64_t ix1 = std::min<std::int64_t>(maxCellX_, static_cast<std::int64_t>(std::min(x1, 2e9f)));
    const std::int64_t iy1 = std::min<std::int64_t>(maxCellY_, static_cast<std::int64_t>(std::min(y1, 2e9f)));
    if (exact_) {
        for (std::int64_t y = iy0; y <= iy1; ++y) {
            const std::uint32_t a = bucketStart_[static_cast<std::size_t>(keyOf(ix0, y))];
            const std::uint32_t b = bucketStart_[static_cast<std::size_t>(keyOf(ix1, y)) + 1];
            appendRange(a, b, out);
        }
        return;
    }
    // Wrapped table: test every particle's cell (one pass, in index order, no duplicates).
    for (int j = 0; j < n; ++j)
        if (sortedCellX_[j] >= ix0 && sortedCellX_[j] <= ix1 && sortedCellY_[j] >= iy0 && sortedCellY_[j] <= iy1)
            out.push_back(j);
}

bool NeighborGrid::consistent() const {
    const std::size_t n = order_.size();
    if (n == 0) {
        // Never built, or built over no particles: queries return at once and the next build() resets
        // every field, so only the arrays must be empty (buckets and rows all zero).
        if (!runs_.empty() || !sortedCellX_.empty() || !sortedCellY_.empty()) return false;
        for (std::uint32_t b : bucketStart_)
            if (b != 0) return false;
        for (int r : rowStart_)
            if (r != 0) return false;
        return true;
    }
    if (sortedCellX_.size() != n || sortedCellY_.size() != n) return false;
    for (int o : order_)
        if (o < 0 || static_cast<std::size_t>(o) >= n) return false;
    // build() never makes a table over 2^33 keys (4N for N < 2^31); 2^32 keeps iy * width_ in range.
    if (tableSize_ == 0 || tableSize_ > (std::uint64_t(1) << 32) || (tableSize_ & (tableSize_ - 1)) != 0)
        return false;
    if (bucketStart_.size() != tableSize_ + 1 || bucketStart_[0] != 0 || bucketStart_.back() != n)
        return false;
    for (std::size_t k = 0; k + 1 < bucketStart_.size(); ++k)
        if (bucketStart_[k + 1] < bucketStart_[k]) return false;
    constexpr std::int32_t kMaxCell = 1073741823;  // cellCoordinate's clamp
    if (width_ < 1 || static_cast<std::uint64_t>(width_) > tableSize_) return false;
    if (rows_ < 1 || rows_ > std::int64_t(kMaxCell) + 1) return false;
    if (maxCellX_ < 0 || maxCellX_ > kMaxCell || maxCellY_ < 0 || maxCellY_ > kMaxCell) return false;
    if (!std::isfinite(lowX_) || !std::isfinite(lowY_)) return false;
    if (!std::isfinite(inverseCell_) || !(inverseCell_ > 0.0f)) return false;
    for (std::size_t j = 0; j < n; ++j)
        if (sortedCellX_[j] < 0 || sortedCellX_[j] > maxCellX_ || sortedCellY_[j] < 0 ||
            sortedCellY_[j] > maxCellY_)
            return false;
    for (const CellRun& r : runs_) {
        if (r.begin < 0 || r.begin > r.end || static_cast<std::size_t>(r.end) > n) return false;
        if (r.cellX < 0 || r.cellX > maxCellX_ || r.cellY < 0 || r.cellY > maxCellY_) return false;
        if (exact_ && r.cellY >= rows_) return false;
    }
    const std::size_t rows = exact_ ? static_cast<std::size_t>(rows_) : 1;
    if (rowStart_.size() != rows + 1 || rowStart_[0] != 0) return false;
    if (static_cast<std::size_t>(rowStart_.back()) != runs_.size()) return false;
    for (std::size_t y = 0; y < rows; ++y)
        if (rowStart_[y + 1] < rowStart_[y]) return false;
    return true;
}

}  // namespace fluid
