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

    Contact c;
    if ((type == QEvent::MouseButtonPress || type == QEvent::MouseButtonDblClick) && e->button() == Qt::LeftButton) {
        if (m_down)
            return true;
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
    e->accept();
    Q_EMIT contactReady(c);
    return true;
}

} // namespace ug::input
