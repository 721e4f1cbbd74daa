#pragma once
// The four-corner calibration as the artist does it: touch each canvas corner in turn
// (top-left, top-right, bottom-right, bottom-left) and hold still; each held touch becomes
// one corner, and after the fourth the homography is fitted. Fed camera positions per frame,
// so it works the same on a live camera and on a recorded video.
#include "FtirCalibration.h"

#include <QList>
#include <QPointF>

#include <array>

namespace ug::input {

class FtirCornerCalibrator
{
public:
    FtirCornerCalibrator(QSizeF cameraSizePx, QSizeF canvasSizeMm);

    void setHoldFrames(int frames) { m_holdFrames = frames; }
    void setTolerancePx(double px) { m_tolerancePx = px; }
    void reset();

    // The blobs of one frame, in camera px. True when this frame completed a corner.
    bool feed(const QList<QPointF>& cameraPoints);
    int cornersDone() const { return m_done; }
    bool isComplete() const { return m_done == 4; }
    std::array<QPointF, 4> corners() const { return m_corners; }
    // The fitted calibration once complete (check isFitted()).
    FtirCalibration calibration() const { return m_calibration; }

private:
    QSizeF m_cameraSize;
    QSizeF m_canvasSize;
    std::array<QPointF, 4> m_corners;
    int m_done = 0;
    int m_holdFrames = 15;
    double m_tolerancePx = 3.0;
    int m_held = 0;
    QPointF m_sum;
    QPointF m_anchor;
    bool m_waitRelease = false;
    FtirCalibration m_calibration;
};

} // namespace ug::input
