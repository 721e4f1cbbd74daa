#pragma once
// A small fixed pool of std::threads that runs one indexed loop at a time.
//
// Work items are handed out dynamically, but each index writes only its own outputs, so
// results never depend on the thread count or on which thread ran what.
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
    void workerLoop();
    void runItems();

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_done;
    const std::function<void(int)>* m_fn = nullptr;
    int m_count = 0;
    int m_next = 0;
    int m_busy = 0;
    unsigned m_generation = 0;
    bool m_stop = false;
};

} // namespace ug::sim
