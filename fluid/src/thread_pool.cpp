// Built-in thread pool. One job at a time: parallelFor publishes the job and bumps a generation
// counter; every worker thread that sees the new generation runs its own chunk, claims any chunk
// still unclaimed, then checks out. parallelFor returns only after every worker has
// checked out, so the next job's fields are never written while a worker still reads the last one.
// Waiting spins first (a substep issues a dozen jobs a few hundred microseconds apart, and waking a
// sleeping thread costs tens of microseconds), then sleeps on a condition variable.
#include "fluid/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace fluid {
namespace {

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#else
    std::this_thread::yield();
#endif
}

// Spins of a waiting worker before it sleeps (~50-100 us), and of the caller before it yields.
constexpr int kWorkerSpins = 20000;
constexpr int kCallerSpins = 2000;

}  // namespace

struct ThreadPool::Impl {
    int workers = 1;
    std::vector<std::thread> threads;
    std::mutex mutex;
    std::condition_variable wake;
    std::atomic<std::uint64_t> generation{0};
    std::atomic<bool> stopping{false};
    // The current job; written only while no worker is inside it.
    TaskFunction* task = nullptr;
    int count = 0, chunkSize = 1, chunks = 0;
    std::atomic<bool> claimed[256];
    std::atomic<int> checkedOut{0};  // worker threads done with the current generation

    void runChunk(int c, int worker) {
        const int begin = c * chunkSize;
        const int end = std::min(count, begin + chunkSize);
        (*task)(begin, end, worker);
    }

    // Worker w first runs chunk w (the same range in every pass, so a particle's data stays in one
    // core's cache from pass to pass), then takes any chunk a late worker has not claimed yet.
    void runChunks(int worker) {
        if (worker < chunks && !claimed[worker].exchange(true, std::memory_order_acq_rel)) runChunk(worker, worker);
        for (int c = 0; c < chunks; ++c)
            if (!claimed[c].load(std::memory_order_relaxed) && !claimed[c].exchange(true, std::memory_order_acq_rel))
                runChunk(c, worker);
    }

    void workerLoop(int worker) {
        std::uint64_t seen = 0;
        for (;;) {
            int spins = 0;
            while (generation.load(std::memory_order_acquire) == seen) {
                if (++spins < kWorkerSpins) {
                    cpuRelax();
                    continue;
                }
                std::unique_lock<std::mutex> lock(mutex);
                wake.wait(lock, [&] { return generation.load(std::memory_order_acquire) != seen; });
            }
            seen = generation.load(std::memory_order_acquire);
            if (stopping.load(std::memory_order_acquire)) return;
            runChunks(worker);
            checkedOut.fetch_add(1, std::memory_order_acq_rel);
        }
    }

    void publish() {
        {
            std::lock_guard<std::mutex> lock(mutex);
            generation.fetch_add(1, std::memory_order_acq_rel);
        }
        wake.notify_all();
    }
};

ThreadPool::ThreadPool(int threads) : impl_(new Impl) {
    impl_->workers = std::min(std::max(threads, 1), 256);
    for (int w = 1; w < impl_->workers; ++w) impl_->threads.emplace_back([this, w] { impl_->workerLoop(w); });
}

ThreadPool::~ThreadPool() {
    impl_->stopping.store(true, std::memory_order_release);
    impl_->publish();
    for (std::thread& t : impl_->threads) t.join();
}

int ThreadPool::workerCount() const { return impl_->workers; }

void ThreadPool::parallelFor(int count, int grain, TaskFunction task) {
    if (count <= 0) return;
    Impl& p = *impl_;
    grain = std::max(grain, 1);
    if (p.workers == 1 || count <= grain) {
        task(0, count, 0);
        return;
    }
    // One chunk per worker (fewer when the grain asks for it).
    p.chunkSize = std::max(grain, (count + p.workers - 1) / p.workers);
    p.chunks = (count + p.chunkSize - 1) / p.chunkSize;
    p.count = count;
    p.task = &task;
    for (int c = 0; c < p.chunks; ++c) p.claimed[c].store(false, std::memory_order_relaxed);
    p.checkedOut.store(0, std::memory_order_relaxed);
    p.publish();
    p.runChunks(0);
    const int others = p.workers - 1;
    int spins = 0;
    while (p.checkedOut.load(std::memory_order_acquire) != others) {
        if (++spins < kCallerSpins) cpuRelax();
        else std::this_thread::yield();
    }
}

}  // namespace fluid
