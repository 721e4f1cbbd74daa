#include "ThreadPool.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace ug::sim {

namespace {

// How long a thread keeps checking for the next loop (or for the workers) before it sleeps;
// not at all when there are more threads than the hardware runs at once (a spinning thread
// would then keep the one it waits for off the CPU).
constexpr auto kSpin = std::chrono::microseconds(50);

void relax()
{
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#else
    std::this_thread::yield();
#endif
}

// Spins until pred() or kSpin has passed; returns pred().
template <class Pred> bool spinFor(bool spin, Pred pred)
{
    if (!spin)
        return pred();
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (int i = 0;; ++i) {
        if (pred())
            return true;
        if ((i & 63) == 63 && std::chrono::steady_clock::now() >= until)
            return pred();
        relax();
    }
}

} // namespace

int ThreadPool::defaultThreadCount()
{
    return std::max(1, int(std::thread::hardware_concurrency()));
}

ThreadPool::ThreadPool(int threads)
{
    const int n = threads <= 0 ? defaultThreadCount() : std::min(threads, 256);
    m_bands = std::vector<Band>(std::size_t(n));
    m_spin = n <= int(std::thread::hardware_concurrency());
    for (int i = 1; i < n; ++i)
        m_workers.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop.store(true);
    }
    m_wake.notify_all();
    for (auto& t : m_workers)
        t.join();
}

void ThreadPool::runItems(int self)
{
    // Its own band first, then what is left of the others'.
    const int T = int(m_bands.size());
    for (int k = 0; k < T; ++k) {
        Band& b = m_bands[std::size_t((self + k) % T)];
        for (;;) {
            const int i = b.next.fetch_add(1, std::memory_order_relaxed);
            if (i >= b.end)
                break;
            (*m_fn)(i);
        }
    }
}

void ThreadPool::workerLoop(int self)
{
    unsigned seen = 0;
    for (;;) {
        auto changed = [&] {
            return m_stop.load(std::memory_order_acquire) ||
                   m_generation.load(std::memory_order_acquire) != seen;
        };
        if (!spinFor(m_spin, changed)) {
            std::unique_lock lock(m_mutex);
            m_sleepers.fetch_add(1, std::memory_order_relaxed);
            m_wake.wait(lock, changed);
            m_sleepers.fetch_sub(1, std::memory_order_relaxed);
        }
        if (m_stop.load(std::memory_order_acquire))
            return;
        seen = m_generation.load(std::memory_order_acquire);
        runItems(self);
        if (m_pending.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            // The last worker out: wake the caller if it went to sleep waiting.
            {
                std::lock_guard lock(m_mutex);
            }
            m_done.notify_one();
        }
    }
}

void ThreadPool::parallelFor(int count, const std::function<void(int)>& fn)
{
    if (count <= 0)
        return;
    if (m_workers.empty() || count == 1) {
        for (int i = 0; i < count; ++i)
            fn(i);
        return;
    }
    // Every worker takes part in every loop (if only to find no item left), so none can
    // still be reading m_fn or a band when they change for the next one.
    m_fn = &fn;
    const int T = int(m_bands.size());
    for (int k = 0; k < T; ++k) {
        m_bands[std::size_t(k)].next.store(int(std::int64_t(count) * k / T), std::memory_order_relaxed);
        m_bands[std::size_t(k)].end = int(std::int64_t(count) * (k + 1) / T);
    }
    m_pending.store(int(m_workers.size()), std::memory_order_relaxed);
    {
        std::lock_guard lock(m_mutex);
        m_generation.fetch_add(1, std::memory_order_release);
    }
    if (m_sleepers.load(std::memory_order_relaxed) > 0)
        m_wake.notify_all();
    runItems(0);
    auto finished = [&] { return m_pending.load(std::memory_order_acquire) == 0; };
    if (!spinFor(m_spin, finished)) {
        std::unique_lock lock(m_mutex);
        m_done.wait(lock, finished);
    }
    m_fn = nullptr;
}

} // namespace ug::sim
