// How a World runs its passes in parallel: a TaskSystem splits a range of work items into chunks and
// runs them, possibly concurrently. The library has two: SerialTaskSystem (everything on the calling
// thread) and ThreadPool (fluid/thread_pool.h). A game engine with its own job system implements
// TaskSystem in a few lines (see below) and hands it to the world in WorldDef::taskSystem.
//
// Determinism: the solver only ever runs chunks whose writes are disjoint and whose results do not
// depend on which chunk ran first, so the state after a step is bit-identical for every TaskSystem
// and every worker count.
//
// Implementing TaskSystem for an engine's job system:
//   class EngineTasks final : public fluid::TaskSystem {
//   public:
//       int workerCount() const override { return engine.threadCount(); }
//       void parallelFor(int count, int grain, fluid::TaskFunction task) override {
//           // split [0, count) into chunks of >= grain items, submit one job per chunk calling
//           // task(begin, end, engine.currentThreadIndex()), wait for all of them
//       }
//   };
// The worker index passed to a task must be below workerCount() and must differ between chunks that
// run at the same time (the world keeps one scratch buffer per worker index).
#pragma once

namespace fluid {

/// A non-owning reference to a callable task(begin, end, worker); cheap to copy, never allocates.
/// The callable must outlive every call (parallelFor returns only after all chunks ran).
class TaskFunction {
public:
    template <class F>
    explicit TaskFunction(F& f)
        : object_(&f), invoke_([](void* o, int begin, int end, int worker) {
              (*static_cast<F*>(o))(begin, end, worker);
          }) {}

    /// Runs the task on items [begin, end) as worker `worker`.
    void operator()(int begin, int end, int worker) const { invoke_(object_, begin, end, worker); }

private:
    void* object_;
    void (*invoke_)(void*, int, int, int);
};

/// Runs range tasks; the world calls parallelFor from inside step() only, from one thread at a time.
class TaskSystem {
public:
    virtual ~TaskSystem() = default;
    /// Largest number of chunks that may run at once; worker indices passed to tasks are below it.
    /// Must not change while a World uses this system.
    virtual int workerCount() const = 0;
    /// Runs task(begin, end, worker) over chunks that together cover [0, count) exactly once, each of
    /// at least `grain` items (except possibly the last), and returns when every chunk has finished.
    /// Tasks never throw.
    virtual void parallelFor(int count, int grain, TaskFunction task) = 0;
};

/// Runs every task on the calling thread as one chunk (worker 0).
class SerialTaskSystem final : public TaskSystem {
public:
    int workerCount() const override { return 1; }
    void parallelFor(int count, int, TaskFunction task) override {
        if (count > 0) task(0, count, 0);
    }
};

}  // namespace fluid
