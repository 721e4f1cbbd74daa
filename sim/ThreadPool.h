#pragma once
// A small fixed pool of std::threads that runs one indexed loop at a time.
//
// Each thread owns a contiguous band of the indices and runs it in order, then helps with
// what is left of the others' bands. Simulation passes go over the tiles in the same order
// each time, so a thread mostly reads the planes it wrote itself in the pass before: they are
// still in its core's cache (handing tiles out one by one from a shared counter made the two
// cores trade them, and made a pass up to twice as slow). Each index writes only its own
// outputs, so results never depend on the thread count or on which thread ran what.
//
// A simulation step is a dozen loops back to back, each a few milliseconds or less. Waking a
// sleeping thread costs some 100 us on a virtual machine, so after a loop the workers (and the
// caller, waiting for them) spin for a short while before they sleep: the next loop of the
// same step then starts at once, and an idle pool still sleeps.
#include <atomic>
#include <condition_variable>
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
    // Runs fn(i) for i in [0, count) and returns when all are done. fn must not throw.
    void parallelFor(int count, const std::function<void(int)>& fn);

    static int defaultThreadCount();

private:
    void workerLoop(int self);
    void runItems(int self);

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_done;
    const std::function<void(int)>* m_fn = nullptr;
    struct alignas(64) Band
    {
        std::atomic<int> next{0}; // the band's next unclaimed index
        int end = 0;
    };
    std::vector<Band> m_bands;             // one per thread; [0] is the caller's
    std::atomic<int> m_pending{0};         // workers that have not finished the current loop
    std::atomic<unsigned> m_generation{0}; // bumped (under m_mutex) for each loop
    std::atomic<int> m_sleepers{0};        // workers waiting on m_wake
    std::atomic<bool> m_stop{false};
    bool m_spin = true; // no more threads than the hardware runs at once
};

} // namespace ug::sim
