#include "ThreadPool.h"

#include <algorithm>
#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace ug::sim {

namespace {

// How long a thread keeps looking for the next loop (or for the workers) before it sleeps.
constexpr auto kSpin = std::chrono::microseconds(50);

void pause()
{
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#else
    std::this_thread::yield();
#endif
}

// Spins until pred() or kSpin has passed; returns pred(). A few pauses, then yields: where
// other threads wait for a core (another process, more pools than cores), a spinning thread
// must not hold one.
template <class Pred> bool spinFor(Pred pred)
{
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (int i = 0;; ++i) {
        if (pred())
            return true;
        if ((i & 63) == 63 && std::chrono::steady_clock::now() >= until)
            return pred();
        if (i < 256)
            pause();
        else
            std::this_thread::yield();
    }
}

constexpr std::uint32_t inside(std::uint64_t loop)
{
    return std::uint32_t(loop);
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

namespace {
thread_local int tlThreadIndex = 0;

// Sets this thread's index for one loop and restores the one before (a loop of one pool run
// from inside another's).
struct ThreadIndexScope
{
    int saved;
    explicit ThreadIndexScope(int self) : saved(tlThreadIndex) { tlThreadIndex = self; }
    ~ThreadIndexScope() { tlThreadIndex = saved; }
    ThreadIndexScope(const ThreadIndexScope&) = delete;
    ThreadIndexScope& operator=(const ThreadIndexScope&) = delete;
};
} // namespace

int ThreadPool::threadIndex()
{
    return tlThreadIndex;
}

void ThreadPool::runItems(int self)
{
    const ThreadIndexScope scope(self);
    // Its own band first, then what is left of the others'.
    const int T = int(m_bands.size());
    for (int k = 0; k < T; ++k) {
        Band& b = m_bands[std::size_t((self + k) % T)];
        while (b.next.load(std::memory_order_relaxed) < b.end) {
            const std::int64_t i = b.next.fetch_add(1, std::memory_order_relaxed);
            if (i >= b.end)
                break;
            (*m_fn)(int(i));
        }
    }
}

void ThreadPool::workerLoop(int self)
{
    std::uint64_t seen = m_loop.load(std::memory_order_acquire) >> kNumberShift;
    for (;;) {
        auto changed = [&] {
            return m_stop.load(std::memory_order_acquire) ||
                   (m_loop.load(std::memory_order_acquire) >> kNumberShift) != seen;
        };
        if (!spinFor(changed)) {
            std::unique_lock lock(m_mutex);
            m_sleepers.fetch_add(1, std::memory_order_relaxed);
            m_wake.wait(lock, changed);
            m_sleepers.fetch_sub(1, std::memory_order_relaxed);
        }
        if (m_stop.load(std::memory_order_acquire))
            return;
        // Join the loop unless the caller has closed it already (then sit it out).
        std::uint64_t loop = m_loop.load(std::memory_order_acquire);
        bool joined = false;
        for (;;) {
            seen = loop >> kNumberShift;
            if (loop & kClosed)
                break;
            if (m_loop.compare_exchange_weak(loop, loop + 1, std::memory_order_acquire,
                                             std::memory_order_acquire)) {
                joined = true;
                break;
            }
        }
        if (!joined)
            continue;
        runItems(self);
        const std::uint64_t before = m_loop.fetch_sub(1, std::memory_order_acq_rel);
        if ((before & kClosed) && inside(before) == 1) {
            // The last worker out of a closed loop: wake the caller if it went to sleep.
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
        const ThreadIndexScope scope(0);
        for (int i = 0; i < count; ++i)
            fn(i);
        return;
    }
    // The previous loop is closed and empty, so no worker reads m_fn or a band now.
    m_fn = &fn;
    const int T = int(m_bands.size());
    for (int k = 0; k < T; ++k) {
        Band& b = m_bands[std::size_t(k)];
        b.begin = std::int64_t(count) * k / T;
        b.end = std::int64_t(count) * (k + 1) / T;
        b.next.store(b.begin, std::memory_order_relaxed);
    }
    {
        // A new loop number, open, nobody inside; under the mutex so that a worker about to
        // sleep either sees it or is counted in m_sleepers.
        std::lock_guard lock(m_mutex);
        const std::uint64_t number = (m_loop.load(std::memory_order_relaxed) >> kNumberShift) + 1;
        m_loop.store(number << kNumberShift, std::memory_order_release);
    }
    if (m_sleepers.load(std::memory_order_relaxed) > 0)
        m_wake.notify_all();
    runItems(0);
    // Every index is claimed: close the loop and wait for the workers inside to finish theirs.
    const std::uint64_t at = m_loop.fetch_or(kClosed, std::memory_order_acq_rel);
    if (inside(at) != 0) {
        auto finished = [&] { return inside(m_loop.load(std::memory_order_acquire)) == 0; };
        if (!spinFor(finished)) {
            std::unique_lock lock(m_mutex);
            m_done.wait(lock, finished);
        }
    }
    m_fn = nullptr;
}

} // namespace ug::sim
