#pragma once
// One low-priority worker thread with a FrameRenderer, for the caches that composite
// frames in the background (thumbnails, onion-skin neighbours, flipbook). Jobs run in the
// order posted; the GUI thread never waits on them, results come back as queued calls.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace ug::ui {

class FrameRenderer;

class BackgroundRenderer
{
public:
    using Job = std::function<void(FrameRenderer&)>;
    explicit BackgroundRenderer(int threads = 1);
    ~BackgroundRenderer(); // drops pending jobs, waits for the running one

    void post(Job job);
    void clear(); // drops jobs not started yet
    bool isIdle() const;
    int pending() const;

private:
    void run(int threads);

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::deque<Job> m_jobs;
    bool m_busy = false;
    bool m_stop = false;
    std::thread m_thread;
};

} // namespace ug::ui
