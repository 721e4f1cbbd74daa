#include "InputRouter.h"

#include "ContactJson.h"
#include "InputSource.h"
#include "SessionClock.h"
#include "SessionSink.h"
#include "SessionWriter.h"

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
    : QObject(parent)
    , m_ownClock(new SteadySessionClock)
{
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
            m_sources.removeAt(i);
        }
    }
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
        Contact up = *last;
        up.phase = ContactPhase::Up;
        up.timeUs = in.timeUs;
        dispatchContact(up);
        return;
    }
    if (in.phase == ContactPhase::Up)
        m_down.remove(in.key());
    else
        m_down.insert(in.key(), in);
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
    if (m_recorder && m_recorder->isOpen() && !m_recorder->writeContact(c))
        Q_EMIT recordingFailed(m_recorder->errorString());
    if (m_sink)
        m_sink->onContact(c);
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
