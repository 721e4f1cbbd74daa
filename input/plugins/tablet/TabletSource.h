#pragma once
// Tablet input: a pen touching the surface is one contact with pressure, tilt and barrel
// rotation; the eraser end and the airbrush are passed on as tool hints. Hovering is ignored.
#include <input/InputSource.h>
#include <input/PointerClock.h>
#include <input/VelocityEstimator.h>

namespace ug::input {

class TabletSource : public InputSource
{
    Q_OBJECT

public:
    explicit TabletSource(QObject* parent = nullptr);
    QString id() const override { return QStringLiteral("tablet"); }
    bool handleEvent(QEvent* event) override;

private:
    bool m_down = false;
    quint32 m_contactId = 0;
    Contact m_last; // the contact's latest sample, to end it when its release was lost
    PointerClock m_clock;
    VelocityEstimator m_velocity;
};

} // namespace ug::input
