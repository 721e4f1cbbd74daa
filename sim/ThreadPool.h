#pragma once
// A small fixed pool of std::threads that runs one indexed loop at a time.
//
// Each thread owns a contiguous band of the indices and runs it in order, then helps with
// what is left of the others' bands. Simulation passes go over the tiles in the same order
// each time, so a thread mostly reads the planes it wrote itself in the pass before: they are
// still in its core's cache. (Handing tiles out one by one from a shared counter made the two
// cores trade them and made a wet step up to 40% slower; docs/physics.md has the figures.)
// Each index writes only its own outputs, so results never depend on the thread count or on
// which thread ran what.
//
// A simulation step is a dozen loops back to back, each a few milliseconds or less. So that a
// loop does not wait for a sleeping thread to wake, the workers look for the next loop for
// 50 us (pausing, then yielding the core to anything else that wants it) before they sleep,
// and a loop never waits for a worker that has not joined it: the caller runs whatever nobody
// else took, and a worker that wakes too late sits that loop out.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ug::sim {

class ThreadPool
{
public:
    // threads <= 0: one per hardware thread. 1: everything runs on the caller.
    explicit ThreadPool(int threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int threadCount() const { return int(m_workers.size()) + 1; }
    // Runs fn(i) for i in [0, count) and returns when all are done. fn must not throw. One
    // caller at a time.
    void parallelFor(int count, const std::function<void(int)>& fn);

    static int defaultThreadCount();
    // Inside fn of parallelFor: which of the loop's threads runs this index, in
    // [0, threadCount()) (0 is the caller). Which thread runs which index depends on timing.
    // Outside a loop it is 0, or the enclosing loop's index when a loop of one pool runs inside
    // another's: per-thread data indexed by it belongs to one pool's loop only.
    static int threadIndex();

private:
    void workerLoop(int self);
    void runItems(int self);

    // m_loop: bits 0-31 the workers inside the current loop, bit 32 set once the caller has
    // closed it (no worker may join any more), bits 33-63 the loop's number.
    static constexpr std::uint64_t kClosed = std::uint64_t(1) << 32;
    static constexpr int kNumberShift = 33;

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake; // a new loop (or stop) for sleeping workers
    std::condition_variable m_done; // the last worker left a closed loop
    const std::function<void(int)>* m_fn = nullptr;
    struct alignas(64) Band
    {
        std::atomic<std::int64_t> next{0}; // the band's next unclaimed index
        std::int64_t begin = 0, end = 0;
    };
    std::vector<Band> m_bands; // one per thread; [0] is the caller's
    std::atomic<std::uint64_t> m_loop{kClosed};
    std::atomic<int> m_sleepers{0}; // workers waiting on m_wake
    std::atomic<bool> m_stop{false};
};

} // namespace ug::sim
