#pragma once
// Replays recorded events to a SessionSink in timestamp order: as fast as possible for
// headless runs, or in real time against a SessionClock. Because the sink is the same one
// live input reaches through InputRouter, a replay runs exactly the code live input ran. It
// adds nothing of its own: the repeats InputRouter sends for a contact held still are in the
// recording, and are replayed as they were recorded.
#include "SessionEvent.h"

#include <QList>
#include <QObject>

class QTimer;

namespace ug::input {

class SessionClock;
class SessionSink;

class SessionPlayer : public QObject
{
    Q_OBJECT

public:
    explicit SessionPlayer(QObject* parent = nullptr);
    ~SessionPlayer() override;

    // Sorted by time (stable: equal times keep their file order).
    void setEvents(const QList<SessionEvent>& events);
    const QList<SessionEvent>& events() const { return m_events; }
    void setSink(SessionSink* sink) { m_sink = sink; }
    SessionSink* sink() const { return m_sink; }
    // Not owned; null means an internal steady clock.
    void setClock(SessionClock* clock) { m_clock = clock; }
    // Replay speed in real-time mode: 2 = twice as fast.
    void setSpeed(double speed);
    double speed() const { return m_speed; }

    // Headless: delivers every remaining event now; returns how many.
    int playAll();

    // Real time: start() notes the clock; poll() delivers what is due. With
    // setAutoPoll(true) (the default) a timer calls poll() when the next event is due.
    void start();
    void stop();
    int poll();
    void setAutoPoll(bool autoPoll) { m_autoPoll = autoPoll; }
    bool isRunning() const { return m_running; }
    bool atEnd() const { return m_next >= m_events.size(); }
    int position() const { return int(m_next); }
    // Clock time (us) at which the next event is due, or -1 at the end.
    qint64 nextDueUs() const;

Q_SIGNALS:
    void finished();

private:
    void deliver(const SessionEvent& event);
    void schedule();
    qint64 now() const;

    QList<SessionEvent> m_events;
    qsizetype m_next = 0;
    SessionSink* m_sink = nullptr;
    SessionClock* m_clock = nullptr;
    SessionClock* m_ownClock = nullptr;
    QTimer* m_timer = nullptr;
    double m_speed = 1.0;
    qint64 m_startClockUs = 0;
    qint64 m_startSessionUs = 0;
    bool m_running = false;
    bool m_autoPoll = true;
};

} // namespace ug::input
