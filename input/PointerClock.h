#pragma once
// Time for pointer events: the event's own timestamp (ms) when the platform gives one,
// otherwise a monotonic clock, so velocities stay sane with synthesized events too.
#include <QElapsedTimer>
#include <QtGlobal>

namespace ug::input {

class PointerClock
{
public:
    PointerClock() { m_timer.start(); }
    qint64 timeUs(quint64 eventTimestampMs)
    {
        const qint64 t = eventTimestampMs != 0 ? qint64(eventTimestampMs) * 1000 : m_timer.nsecsElapsed() / 1000;
        m_last = t > m_last ? t : m_last;
        return m_last;
    }

private:
    QElapsedTimer m_timer;
    qint64 m_last = 0;
};

} // namespace ug::input
