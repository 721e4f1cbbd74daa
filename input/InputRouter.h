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
#include "Contact.h"
#include "SessionCommand.h"

#include <QList>
#include <QHash>
#include <QObject>
#include <QPointer>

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

Q_SIGNALS:
    void recordingFailed(const QString& message);

private:
    qint64 stamp();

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
    QHash<quint64, Contact> m_down;       // the latest sample of each contact down, by key
};

} // namespace ug::input
