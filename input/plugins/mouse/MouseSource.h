#pragma once
// Mouse input: the left button held down is one contact, at full pressure. Mouse events
// that Qt synthesizes from touch or tablet input are ignored, so a finger is never counted twice.
#include <input/InputSource.h>
#include <input/PointerClock.h>
#include <input/VelocityEstimator.h>

namespace ug::input {

class MouseSource : public InputSource
{
    Q_OBJECT

public:
    explicit MouseSource(QObject* parent = nullptr);
    QString id() const override { return QStringLiteral("mouse"); }
    bool handleEvent(QEvent* event) override;

private:
    void endLostContact(qint64 timeUs);

    bool m_down = false;
    quint32 m_contactId = 0;
    QPointF m_lastMm;
    PointerClock m_clock;
    VelocityEstimator m_velocity;
};

} // namespace ug::input
