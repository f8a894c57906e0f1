// Particle-range loops on the world's TaskSystem, for the passes that touch one particle at a time:
// chunks write disjoint particles, so the result is the same for any worker count. (Passes that read
// and write a cell's 3x3 block use RowPipeline instead.)
#pragma once

#include "fluid/task_system.h"

namespace fluid {

/// Smallest chunk of particles worth a task (a few microseconds of work for the cheapest pass).
constexpr int kParticleGrain = 4096;

/// Runs rangeFn(begin, end) over chunks covering particles [0, n).
template <class F>
void forEachParticleRange(TaskSystem& tasks, int n, F&& rangeFn) {
    auto task = [&](int begin, int end, int) { rangeFn(begin, end); };
    tasks.parallelFor(n, kParticleGrain, TaskFunction(task));
}

}  // namespace fluid
