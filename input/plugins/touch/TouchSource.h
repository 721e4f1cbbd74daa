#pragma once
// Touch input: every finger on every touch device is its own contact (several people at a
// table at once), with the touch ellipse as its footprint. Qt point ids are per device and
// reused, so each press gets a fresh contact id.
#include <input/InputSource.h>
#include <input/PointerClock.h>
#include <input/VelocityEstimator.h>

#include <QHash>
#include <QSizeF>

namespace ug::input {

class TouchSource : public InputSource
{
    Q_OBJECT

public:
    // One touch point as the platform reports it, in widget logical pixels.
    struct Point
    {
        qint64 deviceId = 0;
        int pointId = 0;
        ContactPhase phase = ContactPhase::Move;
        QPointF position;
        QSizeF ellipseDiameters; // empty when the device does not report an area
        double ellipseRotationDeg = 0.0;
        double pressure = 1.0;
        bool hasPressure = false;
        QPointF velocity; // px/s, when hasVelocity
        bool hasVelocity = false;
    };

    explicit TouchSource(QObject* parent = nullptr);
    QString id() const override { return QStringLiteral("touch"); }
    bool handleEvent(QEvent* event) override;

    // The part of handleEvent that turns one point into a contact (QEventPoint's ellipse and
    // pressure have no public setters, so tests feed points here directly).
    void handlePoint(const Point& point, qint64 timeUs);

    // Diameter assumed when the device reports no touch area.
    void setDefaultDiameterMm(double mm) { m_defaultDiameterMm = mm; }
    double defaultDiameterMm() const { return m_defaultDiameterMm; }
    int activeContacts() const { return int(m_active.size()); }

private:
    struct Active
    {
        quint32 id = 0;
        qint64 deviceId = 0; // the key's halves cannot be read back for every device id
        int pointId = 0;
        VelocityEstimator velocity;
    };
    static quint64 key(qint64 deviceId, int pointId) { return (quint64(deviceId) << 32) ^ quint32(pointId); }
    void cancelDevice(qint64 deviceId, qint64 timeUs);

    QHash<quint64, Active> m_active;
    QHash<quint64, QPointF> m_lastPosition;
    PointerClock m_clock;
    double m_defaultDiameterMm = 9.0;
};

} // namespace ug::input
