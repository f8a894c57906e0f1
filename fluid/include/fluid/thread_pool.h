// The built-in TaskSystem: a fixed pool of worker threads plus the calling thread. A World creates
// one for itself when WorldDef::threads > 1; a game may also create one and share it between worlds
// (WorldDef::taskSystem), stepping those worlds one after another.
#pragma once

#include <memory>

#include "fluid/task_system.h"

namespace fluid {

class ThreadPool final : public TaskSystem {
public:
    /// A pool of `threads` workers in all: the caller of parallelFor plus threads - 1 new threads
    /// (threads is clamped to [1, 256]). Idle workers spin briefly, then sleep on a condition variable.
    explicit ThreadPool(int threads);
    ~ThreadPool() override;
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int workerCount() const override;
    /// Splits [0, count) into one chunk per worker (at least grain items each); worker w runs chunk
    /// w, so the same items stay on the same core from call to call, and takes over the chunk of a
    /// worker that has not woken yet. The calling thread is worker 0. Runs inline when count <= grain
    /// or with one worker.
    /// Not reentrant: call it from one thread at a time, never from inside a task.
    void parallelFor(int count, int grain, TaskFunction task) override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace fluid
