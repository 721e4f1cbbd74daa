#include "InputRouter.h"

#include "ContactJson.h"
#include "InputSource.h"
#include "SessionClock.h"
#include "SessionSink.h"
#include "SessionWriter.h"

#include <QTimer>

#include <algorithm>

namespace ug::input {

namespace {
// JSON has no -0: make live values the ones a replay will read back.
double canonical(double v)
{
    return v == 0.0 ? 0.0 : v;
}
} // namespace

InputRouter::InputRouter(QObject* parent)
    : QObject(parent), m_ownClock(new SteadySessionClock), m_repeatTimer(new QTimer(this))
{
    m_repeatTimer->setSingleShot(true);
    m_repeatTimer->setTimerType(Qt::PreciseTimer);
    connect(m_repeatTimer, &QTimer::timeout, this, [this] {
        repeatSilentContacts();
        scheduleRepeat(); // nothing was due yet (the clock is not the timer's): look again
    });
}

InputRouter::~InputRouter()
{
    delete m_ownClock;
}

quint32 InputRouter::addSource(InputSource* source, quint32 number)
{
    if (number == 0)
        number = m_nextNumber;
    m_nextNumber = std::max(m_nextNumber, number + 1);
    Connection c;
    c.source = source;
    c.number = number;
    c.connection = connect(source, &InputSource::contactReady, this, [this, number](const Contact& contact) {
        Contact numbered = contact;
        numbered.source = number;
        dispatchContact(numbered);
    });
    m_sources.append(c);
    return number;
}

void InputRouter::removeSource(InputSource* source)
{
    for (qsizetype i = m_sources.size() - 1; i >= 0; --i) {
        if (m_sources.at(i).source == source) {
            disconnect(m_sources.at(i).connection);
            // Its contacts still down will get no up from it: they are not repeated forever.
            for (Down& d : m_down)
                if (d.last.source == m_sources.at(i).number)
                    d.repeats = false;
            m_sources.removeAt(i);
        }
    }
    scheduleRepeat();
}

bool InputRouter::repeats(quint32 sourceNumber) const
{
    for (const Connection& c : m_sources)
        if (c.number == sourceNumber && c.source)
            return !c.source->reportsWhileStill();
    return true; // dispatched by hand (tests, scripts): treated as a pointer
}

qint64 InputRouter::now() const
{
    return (m_clock ? m_clock : m_ownClock)->nowUs();
}

qint64 InputRouter::stamp()
{
    m_lastUs = std::max(m_lastUs, now());
    return m_lastUs;
}

void InputRouter::dispatchContact(const Contact& in)
{
    // A source bug must not reach the paint live and then be missing from the recording: the
    // sample is dropped. A release is not: dropped, it would leave its stroke down until the
    // source's next contact, so it ends the contact where its last sample was.
    if (!ContactJson::isFinite(in)) {
        const auto last = m_down.constFind(in.key());
        if (in.phase != ContactPhase::Up || last == m_down.cend())
            return;
        Contact up = last->last;
        up.phase = ContactPhase::Up;
        up.timeUs = in.timeUs;
        dispatchContact(up);
        return;
    }
    Contact c = in;
    const qint64 arrived = now();
    if (in.timeUs > 0) {
        auto it = m_timelines.find(in.source);
        qint64 mapped = it != m_timelines.end() ? in.timeUs + it->offsetUs : 0;
        if (it == m_timelines.end() || in.timeUs < it->lastDeviceUs || arrived - mapped > kBehindUs ||
            mapped - arrived > kAheadUs) {
            it = m_timelines.insert(in.source, Timeline{arrived - in.timeUs, in.timeUs});
            mapped = arrived;
        }
        it->lastDeviceUs = in.timeUs;
        m_lastUs = std::max(m_lastUs, mapped);
        c.timeUs = m_lastUs;
    } else {
        c.timeUs = stamp();
    }
    c.positionMm = QPointF(canonical(c.positionMm.x()), canonical(c.positionMm.y()));
    c.velocityMmPerS = QPointF(canonical(c.velocityMmPerS.x()), canonical(c.velocityMmPerS.y()));
    c.angularVelocity = canonical(c.angularVelocity);
    c.pressure = canonical(c.pressure);
    c.tiltXDeg = canonical(c.tiltXDeg);
    c.tiltYDeg = canonical(c.tiltYDeg);
    c.rotationDeg = canonical(c.rotationDeg);
    c.footprint.setOriginMm(QPointF(canonical(c.footprint.originMm().x()), canonical(c.footprint.originMm().y())));
    if (in.phase == ContactPhase::Up) {
        m_down.remove(in.key());
    } else {
        // A move never seen going down (a stream joined mid-stroke) is no stroke to go on with.
        const auto was = m_down.constFind(in.key());
        const bool stroke = in.phase == ContactPhase::Down || (was != m_down.cend() && was->repeats);
        m_down.insert(in.key(), Down{in, c, stroke && repeats(in.source)});
    }
    send(c);
    scheduleRepeat();
}

void InputRouter::send(const Contact& c)
{
    if (m_recorder && m_recorder->isOpen() && !m_recorder->writeContact(c))
        Q_EMIT recordingFailed(m_recorder->errorString());
    if (m_sink)
        m_sink->onContact(c);
}

int InputRouter::repeatSilentContacts()
{
    const qint64 t = now();
    QList<quint64> due;
    for (auto it = m_down.cbegin(); it != m_down.cend(); ++it)
        if (it->repeats && t - it->sent.timeUs >= kRepeatUs)
            due.append(it.key());
    std::sort(due.begin(), due.end()); // the hash's order is not the same from run to run
    int sent = 0;
    for (const quint64 key : std::as_const(due)) {
        const auto it = m_down.find(key); // a sink may have ended it since (a dialog's event loop)
        if (it == m_down.end() || !it->repeats)
            continue;
        Contact r = it->sent;
        r.phase = ContactPhase::Move;
        r.velocityMmPerS = QPointF();
        r.angularVelocity = 0.0;
        r.timeUs = stamp();
        it->sent = r;
        send(r);
        ++sent;
    }
    return sent;
}

void InputRouter::setAutoRepeat(bool autoRepeat)
{
    m_autoRepeat = autoRepeat;
    scheduleRepeat();
}

void InputRouter::scheduleRepeat()
{
    qint64 next = -1;
    for (const Down& d : std::as_const(m_down))
        if (d.repeats && (next < 0 || d.sent.timeUs + kRepeatUs < next))
            next = d.sent.timeUs + kRepeatUs;
    if (!m_autoRepeat || next < 0) {
        m_repeatTimer->stop();
        return;
    }
    const qint64 waitUs = std::clamp<qint64>(next - now(), 0, kRepeatUs);
    m_repeatTimer->start(int((waitUs + 999) / 1000));
}

void InputRouter::dispatchCommand(const QString& type, const QJsonObject& args)
{
    SessionCommand command;
    command.timeUs = stamp();
    command.type = type;
    command.args = args;
    if (m_recorder && m_recorder->isOpen() && !m_recorder->writeCommand(command))
        Q_EMIT recordingFailed(m_recorder->errorString());
    if (m_sink)
        m_sink->onCommand(command);
}

} // namespace ug::input
