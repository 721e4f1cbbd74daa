#pragma once
// The live path from sources to the application: numbers the sources, puts every contact
// and command on one monotonic clock, records them when a SessionWriter is set, and hands
// them to the SessionSink, the same sink a SessionPlayer feeds on replay.
//
// A contact's own timestamp (the device's: a pointer event's, a video frame's) keeps its
// spacing on the session clock: each source's timeline is mapped by an offset taken when
// the source first speaks, and taken again when the device falls behind the arrivals by
// more than kBehindUs (a stalled device clock) or runs ahead by more than kAheadUs (events
// stamped faster than they come: synthesized ones). So events the window system delivers
// in a burst keep the intervals the hand made, and velocities stay those of the hand.
// Contacts without a timestamp (0) get the arrival time.
//
// A contact held still sends nothing from a mouse (and from some tablets and touch screens),
// yet a rate tool (dryer, spray, tissue) acts for the time its samples cover: a contact that
// is down and has had no sample for kRepeatUs is repeated, its latest sample again with zero
// velocity at the session time, every kRepeatUs until a real sample or its up comes. Repeats
// are recorded like any sample, so a replay (which never adds any) gives the same paint.
// Sources that report every contact all the time (InputSource::reportsWhileStill(): a camera)
// are not repeated.
#include "Contact.h"
#include "SessionCommand.h"

#include <QList>
#include <QHash>
#include <QObject>
#include <QPointer>

class QTimer;

namespace ug::input {

class InputSource;
class SessionClock;
class SessionSink;
class SessionWriter;

class InputRouter : public QObject
{
    Q_OBJECT

public:
    explicit InputRouter(QObject* parent = nullptr);
    ~InputRouter() override;

    void setSink(SessionSink* sink) { m_sink = sink; }
    SessionSink* sink() const { return m_sink; }
    // Not owned; null stops recording. Write errors are reported by recordingFailed().
    void setRecorder(SessionWriter* writer) { m_recorder = writer; }
    SessionWriter* recorder() const { return m_recorder; }
    // Not owned; null means an internal steady clock.
    void setClock(SessionClock* clock) { m_clock = clock; }

    // Connects the source; its contacts get source number `number` (1, 2, ... if 0).
    quint32 addSource(InputSource* source, quint32 number = 0);
    void removeSource(InputSource* source);

    // The entry points: a contact from a source, a command from the UI.
    void dispatchContact(const Contact& contact);
    void dispatchCommand(const QString& type, const QJsonObject& args = {});

    qint64 now() const;

    // Repeats every contact down and silent for kRepeatUs or more on the clock, once each, at
    // the session time now; returns how many. A timer calls it when the next repeat is due
    // (setAutoRepeat(false) leaves it to the caller: tests with a fake clock).
    int repeatSilentContacts();
    void setAutoRepeat(bool autoRepeat);
    bool autoRepeat() const { return m_autoRepeat; }
    static constexpr qint64 kRepeatUs = 16'667; // 1/60 s

Q_SIGNALS:
    void recordingFailed(const QString& message);

private:
    qint64 stamp();
    void send(const Contact& c);
    bool repeats(quint32 sourceNumber) const;
    void scheduleRepeat();

    struct Connection
    {
        QPointer<InputSource> source;
        quint32 number = 0;
        QMetaObject::Connection connection;
    };
    QList<Connection> m_sources;
    SessionSink* m_sink = nullptr;
    SessionWriter* m_recorder = nullptr;
    SessionClock* m_clock = nullptr;
    SessionClock* m_ownClock = nullptr;
    qint64 m_lastUs = 0;
    quint32 m_nextNumber = 1;
    static constexpr qint64 kBehindUs = 100'000;
    static constexpr qint64 kAheadUs = 2'000'000;
    struct Timeline
    {
        qint64 offsetUs = 0;
        qint64 lastDeviceUs = 0;
    };
    QHash<quint32, Timeline> m_timelines; // by source number
    struct Down
    {
        Contact last;         // the latest sample as its source gave it
        Contact sent;         // the latest sample (or repeat) as it was sent, on the session clock
        bool repeats = false; // silent, it is repeated
    };
    QHash<quint64, Down> m_down; // each contact down, by key
    QTimer* m_repeatTimer = nullptr;
    bool m_autoRepeat = true;
};

} // namespace ug::input
