// The neighbour grid finds exactly the pairs a brute-force search finds, for random clouds near the
// origin, 10 km away, with coincident points, and with far-flung points that make the table wrap.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "neighbor_grid.h"

using fluid::NeighborGrid;
using fluid::Vec2;

namespace {

using PairSet = std::set<std::pair<int, int>>;

// Pairs (i < j, original indices) closer than h, by brute force.
PairSet bruteForcePairs(const std::vector<Vec2>& p, float h) {
    PairSet s;
    for (int i = 0; i < static_cast<int>(p.size()); ++i)
        for (int j = i + 1; j < static_cast<int>(p.size()); ++j) {
            const float dx = p[j].x - p[i].x, dy = p[j].y - p[i].y;
            if (dx * dx + dy * dy < h * h) s.insert({i, j});
        }
    return s;
}

// Pairs found through the grid's candidates, mapped back to original indices; also checks that no
// candidate is listed twice for a cell.
PairSet gridPairs(const std::vector<Vec2>& p, float h, bool& duplicates) {
    NeighborGrid g;
    g.build(p.data(), static_cast<int>(p.size()), h);
    const std::vector<int>& order = g.order();
    PairSet s;
    std::vector<int> candidates;
    duplicates = false;
    for (const fluid::CellRun& run : g.runs()) {
        candidates.clear();
        g.gatherCandidates(run.cellX, run.cellY, candidates);
        duplicates |= std::adjacent_find(candidates.begin(), candidates.end()) != candidates.end();
        for (int a = run.begin; a < run.end; ++a)
            for (int b : candidates) {
                const int i = order[a], j = order[b];
                if (i >= j) continue;
                const float dx = p[j].x - p[i].x, dy = p[j].y - p[i].y;
                if (dx * dx + dy * dy < h * h) s.insert({i, j});
            }
    }
    return s;
}

std::vector<Vec2> randomCloud(int n, Vec2 offset, float size, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, size);
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) p.push_back(Vec2{offset.x + u(rng), offset.y + u(rng)});
    return p;
}

void requireSamePairs(const std::vector<Vec2>& p, float h) {
    bool duplicates = true;
    const PairSet expected = bruteForcePairs(p, h);
    const PairSet found = gridPairs(p, h, duplicates);
    CHECK_FALSE(duplicates);
    REQUIRE(expected.size() > 0);
    REQUIRE(found == expected);
}

}  // namespace

TEST_CASE("grid neighbours equal brute force on a random cloud", "[fluid][grid]") {
    requireSamePairs(randomCloud(1500, Vec2{-0.3f, 0.2f}, 1.0f, 1), 0.05f);
}

TEST_CASE("grid neighbours equal brute force 10 km from the origin", "[fluid][grid]") {
    requireSamePairs(randomCloud(1500, Vec2{10000.0f, -10000.0f}, 1.0f, 2), 0.05f);
}

TEST_CASE("grid neighbours equal brute force with coincident points", "[fluid][grid]") {
    std::vector<Vec2> p = randomCloud(600, Vec2{0.0f, 0.0f}, 0.5f, 3);
    for (int i = 0; i < 200; ++i) p.push_back(p[static_cast<std::size_t>(i)]);  // exact duplicates
    for (int i = 0; i < 20; ++i) p.push_back(Vec2{0.25f, 0.25f});             // one crowded spot
    requireSamePairs(p, 0.04f);
}

TEST_CASE("grid neighbours equal brute force when far-flung points wrap the table", "[fluid][grid]") {
    std::vector<Vec2> p = randomCloud(800, Vec2{0.0f, 0.0f}, 1.0f, 4);
    // Splashes kilometres away in both axes make the occupied box far larger than the table.
    const std::vector<Vec2> far = randomCloud(60, Vec2{2000.0f, 3000.0f}, 0.2f, 5);
    p.insert(p.end(), far.begin(), far.end());
    p.push_back(Vec2{-5000.0f, 7000.0f});
    p.push_back(Vec2{-5000.0f + 0.01f, 7000.0f});
    NeighborGrid g;
    g.build(p.data(), static_cast<int>(p.size()), 0.05f);
    REQUIRE_FALSE(g.exact());
    requireSamePairs(p, 0.05f);
}

TEST_CASE("grid sorts particles so each cell is one contiguous run, in row-major order", "[fluid][grid]") {
    const std::vector<Vec2> p = randomCloud(2000, Vec2{0.0f, 0.0f}, 1.0f, 6);
    NeighborGrid g;
    g.build(p.data(), static_cast<int>(p.size()), 0.05f);
    REQUIRE(g.exact());
    std::set<std::pair<int, int>> seen;
    int covered = 0;
    // Cell coordinates as the grid counts them: from the lowest point, in cells of h.
    float lowX = p[0].x, lowY = p[0].y;
    for (const Vec2& q : p) lowX = std::min(lowX, q.x), lowY = std::min(lowY, q.y);
    const float inverseCell = 1.0f / 0.05f;
    const fluid::CellRun* previous = nullptr;
    for (const fluid::CellRun& run : g.runs()) {
        REQUIRE(seen.insert({run.cellX, run.cellY}).second);  // each cell appears in one run only
        REQUIRE(run.begin == (previous ? previous->end : 0));  // runs tile the sorted particles
        REQUIRE(run.end > run.begin);
        if (previous)  // row-major, bottom-up, left to right (RowPipeline's order)
            REQUIRE(std::make_pair(run.cellY, run.cellX) > std::make_pair(previous->cellY, previous->cellX));
        for (int a = run.begin; a < run.end; ++a) {  // every particle of the run lies in its cell
            const Vec2 q = p[static_cast<std::size_t>(g.order()[static_cast<std::size_t>(a)])];
            REQUIRE(static_cast<int>((q.x - lowX) * inverseCell) == run.cellX);
            REQUIRE(static_cast<int>((q.y - lowY) * inverseCell) == run.cellY);
        }
        covered += run.end - run.begin;
        previous = &run;
    }
    REQUIRE(covered == 2000);
    // order() is a permutation.
    std::vector<int> sorted = g.order();
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < 2000; ++i) REQUIRE(sorted[static_cast<std::size_t>(i)] == i);
}
