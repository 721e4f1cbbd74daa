#include "TabletSource.h"

#include <QPointingDevice>
#include <QTabletEvent>

#include <algorithm>

namespace ug::input {

TabletSource::TabletSource(QObject* parent)
    : InputSource(parent)
{
    setRunning(true);
}

bool TabletSource::handleEvent(QEvent* event)
{
    const QEvent::Type type = event->type();
    if (type != QEvent::TabletPress && type != QEvent::TabletMove && type != QEvent::TabletRelease)
        return false;
    auto* e = static_cast<QTabletEvent*>(event);
    Contact c;
    if (type == QEvent::TabletPress) {
        if (m_down) {
            // The release of the contact that is down never came (the pen left the window's
            // grab): end it where it was last seen, or this press would go on drawing its stroke.
            Contact up = m_last;
            up.phase = ContactPhase::Up;
            up.timeUs = m_clock.timeUs(e->timestamp());
            up.pressure = 0.0;
            up.velocityMmPerS = m_velocity.update(up.positionMm, up.timeUs);
            m_down = false;
            Q_EMIT contactReady(up);
        }
        m_down = true;
        m_contactId = allocateId();
        c.phase = ContactPhase::Down;
    } else if (type == QEvent::TabletMove) {
        if (!m_down)
            return false; // hover: let the widget show a cursor
        c.phase = ContactPhase::Move;
    } else {
        if (!m_down)
            return false;
        m_down = false;
        c.phase = ContactPhase::Up;
    }
    c.id = m_contactId;
    c.timeUs = m_clock.timeUs(e->timestamp());
    c.positionMm = viewTransform().map(e->position());
    c.pressure = std::clamp(double(e->pressure()), 0.0, 1.0);
    c.tiltXDeg = std::clamp(double(e->xTilt()), -90.0, 90.0);
    c.tiltYDeg = std::clamp(double(e->yTilt()), -90.0, 90.0);
    c.rotationDeg = e->rotation();
    c.capabilities = Contact::HasPressure | Contact::HasVelocity;

    const QPointingDevice* device = e->pointingDevice();
    if (device) {
        if (device->capabilities().testFlag(QInputDevice::Capability::XTilt))
            c.capabilities |= Contact::HasTilt;
        if (device->capabilities().testFlag(QInputDevice::Capability::Rotation))
            c.capabilities |= Contact::HasRotation;
        if (device->pointerType() == QPointingDevice::PointerType::Eraser)
            c.tool = ToolHint::Eraser;
        else if (device->type() == QInputDevice::DeviceType::Airbrush)
            c.tool = ToolHint::Airbrush;
        else
            c.tool = ToolHint::Stylus;
    } else {
        c.tool = ToolHint::Stylus;
    }
    if (!(c.capabilities & Contact::HasTilt))
        c.tiltXDeg = c.tiltYDeg = 0.0;
    if (!(c.capabilities & Contact::HasRotation))
        c.rotationDeg = 0.0;
    if (c.phase == ContactPhase::Up)
        c.pressure = 0.0;

    if (c.phase == ContactPhase::Down)
        m_velocity.reset(c.positionMm, c.timeUs);
    else
        c.velocityMmPerS = m_velocity.update(c.positionMm, c.timeUs);
    m_last = c;
    e->accept();
    Q_EMIT contactReady(c);
    return true;
}

} // namespace ug::input
