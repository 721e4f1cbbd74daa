#include "ThreadPool.h"

#include <algorithm>

namespace ug::sim {

int ThreadPool::defaultThreadCount()
{
    return std::max(1, int(std::thread::hardware_concurrency()));
}

ThreadPool::ThreadPool(int threads)
{
    const int n = threads <= 0 ? defaultThreadCount() : std::min(threads, 256);
    for (int i = 1; i < n; ++i)
        m_workers.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (auto& t : m_workers)
        t.join();
}

void ThreadPool::runItems()
{
    for (;;) {
        int i;
        {
            std::lock_guard lock(m_mutex);
            if (m_next >= m_count)
                return;
            i = m_next++;
        }
        (*m_fn)(i);
    }
}

void ThreadPool::workerLoop()
{
    unsigned seen = 0;
    for (;;) {
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
            if (m_stop)
                return;
            seen = m_generation;
            ++m_busy;
        }
        runItems();
        {
            std::lock_guard lock(m_mutex);
            --m_busy;
        }
        m_done.notify_all();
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
    {
        std::lock_guard lock(m_mutex);
        m_fn = &fn;
        m_count = count;
        m_next = 0;
        ++m_generation;
    }
    m_wake.notify_all();
    runItems();
    std::unique_lock lock(m_mutex);
    m_done.wait(lock, [&] { return m_next >= m_count && m_busy == 0; });
    m_fn = nullptr;
}

} // namespace ug::sim
