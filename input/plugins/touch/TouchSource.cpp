#include "TouchSource.h"

#include <QPointingDevice>
#include <QTouchEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ug::input {

TouchSource::TouchSource(QObject* parent)
    : InputSource(parent)
{
    setRunning(true);
}

bool TouchSource::handleEvent(QEvent* event)
{
    const QEvent::Type type = event->type();
    if (type != QEvent::TouchBegin && type != QEvent::TouchUpdate && type != QEvent::TouchEnd
        && type != QEvent::TouchCancel)
        return false;
    auto* e = static_cast<QTouchEvent*>(event);
    const QPointingDevice* device = e->pointingDevice();
    const qint64 deviceId = device ? device->systemId() : 0;
    const qint64 t = m_clock.timeUs(e->timestamp());
    e->accept(); // without accepting TouchBegin there are no updates
    if (type == QEvent::TouchCancel) {
        cancelDevice(deviceId, t);
        return true;
    }
    const QInputDevice::Capabilities caps = device ? device->capabilities() : QInputDevice::Capabilities();
    for (const QEventPoint& p : e->points()) {
        Point point;
        point.deviceId = deviceId;
        point.pointId = p.id();
        switch (p.state()) {
        case QEventPoint::Pressed:
            point.phase = ContactPhase::Down;
            break;
        case QEventPoint::Released:
            point.phase = ContactPhase::Up;
            break;
        case QEventPoint::Updated:
            point.phase = ContactPhase::Move;
            break;
        default:
            continue; // stationary: nothing changed
        }
        point.position = p.position();
        if (caps.testFlag(QInputDevice::Capability::Area)) {
            point.ellipseDiameters = p.ellipseDiameters();
            point.ellipseRotationDeg = p.rotation();
        }
        point.hasPressure = caps.testFlag(QInputDevice::Capability::Pressure);
        point.pressure = point.hasPressure ? p.pressure() : 1.0;
        point.hasVelocity = caps.testFlag(QInputDevice::Capability::Velocity);
        point.velocity = p.velocity().toPointF();
        handlePoint(point, t);
    }
    return true;
}

void TouchSource::handlePoint(const Point& point, qint64 timeUs)
{
    const quint64 k = key(point.deviceId, point.pointId);
    auto it = m_active.find(k);
    Contact c;
    c.phase = point.phase;
    if (point.phase == ContactPhase::Down) {
        if (it != m_active.end()) {
            // A press for a point we think is down: the release was lost; end it first.
            Point up = point;
            up.phase = ContactPhase::Up;
            up.position = m_lastPosition.value(k, point.position);
            handlePoint(up, timeUs);
        }
        Active a;
        a.id = allocateId();
        a.deviceId = point.deviceId;
        a.pointId = point.pointId;
        it = m_active.insert(k, a);
    } else if (it == m_active.end()) {
        return; // a move or release of a touch that began before we were attached
    }
    c.id = it->id;
    c.timeUs = timeUs;
    const QTransform& view = viewTransform();
    c.positionMm = view.map(point.position);
    c.tool = ToolHint::Finger;
    c.pressure = std::clamp(point.pressure, 0.0, 1.0);
    c.capabilities = Contact::HasVelocity | Contact::HasFootprint;
    if (point.hasPressure)
        c.capabilities |= Contact::HasPressure;

    // Velocity: the device's when it measures one, else from successive positions.
    if (point.phase == ContactPhase::Down) {
        it->velocity.reset(c.positionMm, timeUs);
    } else if (point.hasVelocity) {
        const QPointF origin = view.map(QPointF(0, 0));
        c.velocityMmPerS = view.map(point.velocity) - origin;
    } else {
        c.velocityMmPerS = it->velocity.update(c.positionMm, timeUs);
    }

    // Footprint: the touch ellipse scaled to mm (view scale and rotation), or a default disc.
    const double scale = std::sqrt(std::abs(view.determinant()));
    double dx = m_defaultDiameterMm;
    double dy = m_defaultDiameterMm;
    double rotation = 0.0;
    if (!point.ellipseDiameters.isEmpty()) {
        dx = point.ellipseDiameters.width() * scale;
        dy = point.ellipseDiameters.height() * scale;
        rotation = point.ellipseRotationDeg + std::atan2(view.m12(), view.m11()) * 180.0 / std::numbers::pi;
        c.rotationDeg = rotation;
        c.capabilities |= Contact::HasRotation;
    }
    c.footprint = Footprint::ellipse(c.positionMm, dx, dy, rotation, footprintCellMm());
    if (point.phase == ContactPhase::Up) {
        m_active.erase(it);
        m_lastPosition.remove(k);
    } else {
        m_lastPosition.insert(k, point.position);
    }
    Q_EMIT contactReady(c);
}

void TouchSource::cancelDevice(qint64 deviceId, qint64 timeUs)
{
    QList<quint64> keys;
    for (auto it = m_active.cbegin(); it != m_active.cend(); ++it)
        if (it->deviceId == deviceId)
            keys.append(it.key());
    std::sort(keys.begin(), keys.end());
    for (quint64 k : keys) {
        Point up;
        up.deviceId = deviceId;
        up.pointId = m_active.value(k).pointId;
        up.phase = ContactPhase::Up;
        up.position = m_lastPosition.value(k);
        handlePoint(up, timeUs);
    }
}

} // namespace ug::input
