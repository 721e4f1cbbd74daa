#include "VelocityEstimator.h"

namespace ug::input {

void VelocityEstimator::reset(QPointF positionMm, qint64 timeUs)
{
    m_last = positionMm;
    m_lastUs = timeUs;
    m_velocity = QPointF();
    m_hasVelocity = false;
}

QPointF VelocityEstimator::update(QPointF positionMm, qint64 timeUs)
{
    const qint64 dt = timeUs - m_lastUs;
    if (dt > 0) {
        const QPointF v = (positionMm - m_last) * (1.0e6 / double(dt));
        // After a pause (a finger held still sends no moves) the old velocity is of a motion
        // that ended: blended in, it would push the paint on in the old direction.
        const bool stale = dt > kStaleUs;
        m_velocity = m_hasVelocity && !stale ? m_velocity + (v - m_velocity) * m_smoothing : v;
        m_hasVelocity = true;
        m_last = positionMm;
        m_lastUs = timeUs;
    }
    return m_velocity;
}

} // namespace ug::input
