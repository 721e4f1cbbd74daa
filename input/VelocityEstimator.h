#pragma once
// Velocity of a moving contact from its successive positions and times, smoothed so that
// one jittery sample does not fling paint. Shared by the pointer sources; explicit times
// keep it deterministic.
#include <QPointF>
#include <QtGlobal>

namespace ug::input {

class VelocityEstimator
{
public:
    // smoothing: weight of the newest sample, 0 < s <= 1.
    explicit VelocityEstimator(double smoothing = 0.5)
        : m_smoothing(smoothing)
    {
    }

    void reset(QPointF positionMm, qint64 timeUs);
    // Returns the smoothed velocity in mm/s after this sample.
    QPointF update(QPointF positionMm, qint64 timeUs);
    QPointF velocity() const { return m_velocity; }

private:
    // Samples further apart than this do not smooth across the gap.
    static constexpr qint64 kStaleUs = 100'000;

    double m_smoothing;
    QPointF m_last;
    qint64 m_lastUs = 0;
    QPointF m_velocity;
    bool m_hasVelocity = false;
};

} // namespace ug::input
