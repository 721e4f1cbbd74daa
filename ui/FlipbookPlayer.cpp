#include "FlipbookPlayer.h"

#include <QTimer>

#include <chrono>
#include <utility>

namespace ug::ui {

FlipbookPlayer::FlipbookPlayer(QObject* parent) : QObject(parent), m_timer(new QTimer(this))
{
    m_timer->setTimerType(Qt::PreciseTimer);
    connect(m_timer, &QTimer::timeout, this, &FlipbookPlayer::tick);
}

FlipbookPlayer::~FlipbookPlayer() = default;

void FlipbookPlayer::setClock(Clock clock)
{
    m_clock = std::move(clock);
}

void FlipbookPlayer::setTimerEnabled(bool on)
{
    m_timerEnabled = on;
    if (!on)
        m_timer->stop();
}

bool FlipbookPlayer::play(double fps, const std::vector<int>& holds, int firstFrame, int lastFrame,
                          core::Flipbook::Mode mode)
{
    stop();
    if (holds.empty() || firstFrame < 0 || lastFrame >= int(holds.size()) || firstFrame > lastFrame || !(fps > 0))
        return false;
    // The exposures of one pass: the drawings first..last, each for its hold; a ping-pong comes
    // back through the drawings between them, each again for its whole hold, so that the turn
    // shows the end drawings for their holds once, not twice (a pass of exposures reversed
    // would run the last drawing's hold out and back in).
    m_numberToFrame.clear();
    auto expose = [&](int i) {
        for (int h = 0; h < std::max(1, holds[std::size_t(i)]); ++h)
            m_numberToFrame.push_back(i);
    };
    for (int i = firstFrame; i <= lastFrame; ++i)
        expose(i);
    if (mode == core::Flipbook::Mode::PingPong)
        for (int i = lastFrame - 1; i > firstFrame; --i)
            expose(i);
    const core::Flipbook::Mode timing = mode == core::Flipbook::Mode::PingPong
                                            ? core::Flipbook::Mode::Loop
                                            : mode; // the way back is in the list
    try {
        m_book = std::make_unique<core::Flipbook>(fps, 1, int(m_numberToFrame.size()), timing);
    } catch (const std::exception&) {
        return false;
    }
    m_lastShown = -1;
    m_current = -1;
    m_awaited = -1;
    m_waits = 0;
    const qint64 now = m_clock ? m_clock()
                               : std::chrono::duration_cast<std::chrono::microseconds>(
                                     std::chrono::steady_clock::now().time_since_epoch()).count();
    m_book->start(now);
    tick();
    if (m_timerEnabled) // well inside one frame's slot, so no slot passes unseen
        m_timer->start(std::max(1, int(250.0 / fps)));
    return true;
}

void FlipbookPlayer::stop()
{
    m_timer->stop();
    if (!m_book)
        return;
    m_book.reset();
    if (std::exchange(m_awaited, -1) >= 0)
        Q_EMIT waiting(-1);
    Q_EMIT stopped();
}

void FlipbookPlayer::tick()
{
    if (!m_book)
        return;
    const qint64 now = m_clock ? m_clock()
                               : std::chrono::duration_cast<std::chrono::microseconds>(
                                     std::chrono::steady_clock::now().time_since_epoch()).count();
    if (m_awaited >= 0) {
        if (!m_ready(m_awaited))
            return; // still waiting: the frame before stays up
        m_book->delay(now - m_waitSince);
        m_awaited = -1;
        Q_EMIT waiting(-1);
    } else if (m_ready) {
        const int due = m_book->dueAt(now);
        if (due > 0) {
            const int frame = m_numberToFrame[std::size_t(due - 1)];
            if (frame != m_current && !m_ready(frame)) {
                m_awaited = frame;
                m_waitSince = m_book->slotStartUs(now); // it gets its slot from the start
                ++m_waits;
                Q_EMIT waiting(frame);
                return;
            }
        }
    }
    const int number = m_book->present(now);
    if (number < 0) {
        stop();
        return;
    }
    if (m_book->shownFrames() == m_lastShown)
        return; // this slot's frame is already up
    m_lastShown = m_book->shownFrames();
    const int frame = m_numberToFrame[std::size_t(number - 1)];
    const bool changed = frame != m_current;
    m_current = frame;
    if (changed)
        Q_EMIT frameDue(frame);
}

} // namespace ug::ui
