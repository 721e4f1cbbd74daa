#include "FtirCornerCalibrator.h"

#include <cmath>

namespace ug::input {

FtirCornerCalibrator::FtirCornerCalibrator(QSizeF cameraSizePx, QSizeF canvasSizeMm)
    : m_cameraSize(cameraSizePx)
    , m_canvasSize(canvasSizeMm)
    , m_calibration(cameraSizePx, canvasSizeMm)
{
}

void FtirCornerCalibrator::reset()
{
    m_done = 0;
    m_held = 0;
    m_waitRelease = false;
    m_calibration = FtirCalibration(m_cameraSize, m_canvasSize);
}

bool FtirCornerCalibrator::feed(const QList<QPointF>& points)
{
    if (isComplete())
        return false;
    if (m_waitRelease) {
        // The next corner only counts after the finger left the last one.
        if (points.isEmpty())
            m_waitRelease = false;
        return false;
    }
    if (points.size() != 1) {
        m_held = 0;
        return false;
    }
    const QPointF p = points.first();
    if (m_held == 0 || std::hypot(p.x() - m_anchor.x(), p.y() - m_anchor.y()) > m_tolerancePx) {
        m_anchor = p;
        m_sum = p;
        m_held = 1;
        return false;
    }
    m_sum += p;
    if (++m_held < m_holdFrames)
        return false;
    m_corners[size_t(m_done)] = m_sum / m_held;
    ++m_done;
    m_held = 0;
    m_waitRelease = true;
    if (m_done == 4)
        m_calibration.fitFourCorners(m_corners);
    return true;
}

} // namespace ug::input
