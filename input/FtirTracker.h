#pragma once
// The FTIR pipeline, from an infrared frame to contacts: background model, hot-pixel filter,
// threshold, blob segmentation, tracking with ids that survive short occlusion and blobs that
// merge and split, a footprint per blob at canvas resolution, and velocity from the tracked
// motion blended with dense optical flow (DIS) inside the footprint, which also yields the
// rotation of a turning tissue. It owns no camera and no clock: frames and times come in.
#include "Contact.h"
#include "FtirCalibration.h"
#include "FtirSettings.h"

#include <QList>
#include <memory>

namespace cv {
class Mat;
}

namespace ug::input {

class FtirTracker
{
public:
    // A track as the tracker sees it, in camera pixels (for calibration and debugging views).
    struct Track
    {
        quint32 id = 0;
        QPointF cameraPx;
        double areaPx = 0.0;
        int missingFrames = 0;
        bool confirmed = false; // its Down was emitted
        bool merged = false;    // shares its blob with another track this frame
    };
    struct Timings
    {
        double preprocessMs = 0.0;
        double segmentMs = 0.0;
        double flowMs = 0.0;
        double trackMs = 0.0;
        double totalMs = 0.0;
    };

    FtirTracker();
    ~FtirTracker();
    FtirTracker(const FtirTracker&) = delete;
    FtirTracker& operator=(const FtirTracker&) = delete;

    void setSettings(const FtirSettings& settings);
    const FtirSettings& settings() const;
    void setCalibration(const FtirCalibration& calibration);
    const FtirCalibration& calibration() const;

    // One frame (8-bit gray or BGR, or 16-bit gray) taken at timeUs. Returns the contacts of
    // this frame: Down for confirmed new blobs, Move for tracked ones, Up for ended tracks.
    QList<Contact> process(const cv::Mat& frame, qint64 timeUs);
    // Ends every track (the video ended, the source stopped).
    QList<Contact> finish(qint64 timeUs);

    bool isLearningBackground() const;
    void resetBackground();
    // Uses this frame as the learned background (skips the learning frames).
    void setBackground(const cv::Mat& frame);

    QList<Track> tracks() const;
    Timings lastTimings() const;
    // The thresholded foreground of the last frame (8-bit, 255 = blob), for a debug view.
    cv::Mat foreground() const;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace ug::input
