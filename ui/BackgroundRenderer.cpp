#include "BackgroundRenderer.h"

#include "FrameRenderer.h"

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace ug::ui {

BackgroundRenderer::BackgroundRenderer(int threads) : m_thread([this, threads] { run(threads); }) {}

BackgroundRenderer::~BackgroundRenderer()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
        m_jobs.clear();
    }
    m_wake.notify_all();
    if (m_thread.joinable())
        m_thread.join();
}

void BackgroundRenderer::post(Job job)
{
    {
        std::lock_guard lock(m_mutex);
        m_jobs.push_back(std::move(job));
    }
    m_wake.notify_all();
}

void BackgroundRenderer::clear()
{
    std::lock_guard lock(m_mutex);
    m_jobs.clear();
}

bool BackgroundRenderer::isIdle() const
{
    std::lock_guard lock(m_mutex);
    return m_jobs.empty() && !m_busy;
}

int BackgroundRenderer::pending() const
{
    std::lock_guard lock(m_mutex);
    return int(m_jobs.size()) + (m_busy ? 1 : 0);
}

void BackgroundRenderer::run(int threads)
{
#ifdef __linux__
    // Below the GUI and the live simulation: previews must not slow down painting.
    setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 10);
#endif
    FrameRenderer renderer(threads);
    for (;;) {
        Job job;
        {
            std::unique_lock lock(m_mutex);
            m_busy = false;
            m_wake.wait(lock, [&] { return m_stop || !m_jobs.empty(); });
            if (m_stop)
                return;
            job = std::move(m_jobs.front());
            m_jobs.pop_front();
            m_busy = true;
        }
        try {
            job(renderer);
        } catch (...) {
            // A frame that cannot be rendered (a layer went away) is skipped; it is asked for again.
        }
    }
}

} // namespace ug::ui
