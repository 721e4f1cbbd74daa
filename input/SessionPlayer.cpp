#include "SessionPlayer.h"

#include "SessionClock.h"
#include "SessionSink.h"

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace ug::input {

SessionPlayer::SessionPlayer(QObject* parent)
    : QObject(parent)
    , m_ownClock(new SteadySessionClock)
    , m_timer(new QTimer(this))
{
    m_timer->setSingleShot(true);
    m_timer->setTimerType(Qt::PreciseTimer);
    connect(m_timer, &QTimer::timeout, this, [this] { poll(); });
}

SessionPlayer::~SessionPlayer()
{
    delete m_ownClock;
}

void SessionPlayer::setEvents(const QList<SessionEvent>& events)
{
    m_events = events;
    std::stable_sort(m_events.begin(), m_events.end(),
                     [](const SessionEvent& a, const SessionEvent& b) { return a.timeUs() < b.timeUs(); });
    m_next = 0;
}

void SessionPlayer::setSpeed(double speed)
{
    if (!(speed > 0.0 && std::isfinite(speed)))
        return;
    if (m_running) {
        // Go on from where the replay is now: rescaling the time already played would deliver
        // a burst (faster) or stall (slower).
        const qint64 t = now();
        m_startSessionUs += qint64(std::floor(double(t - m_startClockUs) * m_speed));
        m_startClockUs = t;
    }
    m_speed = speed;
    if (m_running)
        schedule();
}

qint64 SessionPlayer::now() const
{
    return (m_clock ? m_clock : m_ownClock)->nowUs();
}

void SessionPlayer::deliver(const SessionEvent& event)
{
    if (!m_sink)
        return;
    if (event.kind == SessionEvent::Kind::Contact)
        m_sink->onContact(event.contact);
    else
        m_sink->onCommand(event.command);
}

int SessionPlayer::playAll()
{
    int n = 0;
    while (m_next < m_events.size()) {
        deliver(m_events.at(m_next++));
        ++n;
    }
    m_running = false;
    Q_EMIT finished();
    return n;
}

void SessionPlayer::start()
{
    m_startClockUs = now();
    m_startSessionUs = atEnd() ? 0 : m_events.at(m_next).timeUs();
    m_running = true;
    poll();
}

void SessionPlayer::stop()
{
    m_running = false;
    m_timer->stop();
}

qint64 SessionPlayer::nextDueUs() const
{
    if (atEnd())
        return -1;
    const double offset = double(m_events.at(m_next).timeUs() - m_startSessionUs) / m_speed;
    return m_startClockUs + qint64(std::ceil(offset));
}

int SessionPlayer::poll()
{
    if (!m_running)
        return 0;
    int n = 0;
    const qint64 t = now();
    while (m_running && !atEnd() && nextDueUs() <= t) {
        deliver(m_events.at(m_next++));
        ++n;
    }
    if (!m_running)
        return n; // the sink stopped the replay
    if (atEnd()) {
        m_running = false;
        Q_EMIT finished();
    } else {
        schedule();
    }
    return n;
}

void SessionPlayer::schedule()
{
    if (!m_autoPoll)
        return;
    const qint64 waitUs = std::max<qint64>(0, nextDueUs() - now());
    m_timer->start(int(std::min<qint64>(waitUs / 1000, 1000)));
}

} // namespace ug::input
