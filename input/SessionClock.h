#pragma once
// The time a real-time replay follows. Injected so tests drive replay with a fake clock
// instead of sleeping; the default is a monotonic steady clock.
#include <QElapsedTimer>
#include <QtGlobal>

namespace ug::input {

class SessionClock
{
public:
    virtual ~SessionClock() = default;
    virtual qint64 nowUs() const = 0;
};

class SteadySessionClock final : public SessionClock
{
public:
    SteadySessionClock() { m_timer.start(); }
    qint64 nowUs() const override { return m_timer.nsecsElapsed() / 1000; }

private:
    QElapsedTimer m_timer;
};

} // namespace ug::input
