#include "MouseSource.h"

#include <QMouseEvent>

namespace ug::input {

MouseSource::MouseSource(QObject* parent)
    : InputSource(parent)
{
    setRunning(true);
}

bool MouseSource::handleEvent(QEvent* event)
{
    const QEvent::Type type = event->type();
    if (type != QEvent::MouseButtonPress && type != QEvent::MouseButtonDblClick && type != QEvent::MouseMove
        && type != QEvent::MouseButtonRelease)
        return false;
    auto* e = static_cast<QMouseEvent*>(event);
    if (e->source() != Qt::MouseEventNotSynthesized)
        return false;

    const bool press = (type == QEvent::MouseButtonPress || type == QEvent::MouseButtonDblClick) &&
                       e->button() == Qt::LeftButton;
    // The release of the contact that is down never came (a popup or another window took the
    // grab): end it where it was last seen, or the next press would go on drawing its stroke.
    if (m_down && ((press && type == QEvent::MouseButtonPress) ||
                   (type == QEvent::MouseMove && !(e->buttons() & Qt::LeftButton))))
        endLostContact(m_clock.timeUs(e->timestamp()));
    Contact c;
    if (press) {
        if (m_down)
            return true; // a double click's own event, after the press that began the contact
        m_down = true;
        m_contactId = allocateId();
        c.phase = ContactPhase::Down;
    } else if (type == QEvent::MouseMove && m_down) {
        c.phase = ContactPhase::Move;
    } else if (type == QEvent::MouseButtonRelease && e->button() == Qt::LeftButton && m_down) {
        m_down = false;
        c.phase = ContactPhase::Up;
    } else {
        return false;
    }
    c.id = m_contactId;
    c.timeUs = m_clock.timeUs(e->timestamp());
    c.positionMm = viewTransform().map(e->position());
    c.pressure = 1.0;
    c.tool = ToolHint::Mouse;
    if (c.phase == ContactPhase::Down)
        m_velocity.reset(c.positionMm, c.timeUs);
    else
        c.velocityMmPerS = m_velocity.update(c.positionMm, c.timeUs);
    c.capabilities = Contact::HasVelocity;
    m_lastMm = c.positionMm;
    e->accept();
    Q_EMIT contactReady(c);
    return true;
}

void MouseSource::endLostContact(qint64 timeUs)
{
    Contact c;
    c.id = m_contactId;
    c.phase = ContactPhase::Up;
    c.timeUs = timeUs;
    c.positionMm = m_lastMm;
    c.pressure = 1.0;
    c.tool = ToolHint::Mouse;
    c.velocityMmPerS = m_velocity.update(c.positionMm, c.timeUs);
    c.capabilities = Contact::HasVelocity;
    m_down = false;
    Q_EMIT contactReady(c);
}

} // namespace ug::input
