#pragma once
// The FTIR camera table as an input source: captures on its own thread (a V4L2 camera or a
// video file), runs FtirTracker there and delivers contacts on the thread that owns the
// source, so the GUI never waits on a frame.
#include <input/FtirCalibration.h>
#include <input/FtirSettings.h>
#include <input/InputSource.h>

#include <QMutex>
#include <QSize>
#include <atomic>

class QThread;

namespace ug::input {

class FtirSource : public InputSource
{
    Q_OBJECT

public:
    explicit FtirSource(QObject* parent = nullptr);
    ~FtirSource() override;
    QString id() const override { return QStringLiteral("ftir"); }
    // Every tracked contact is in every frame (a frame it is missing from is occlusion, which
    // the tracker bridges, not stillness).
    bool reportsWhileStill() const override { return true; }

    // A camera index (/dev/videoN) or, when a file is set, a video file instead.
    void setCameraIndex(int index) { m_cameraIndex = index; }
    int cameraIndex() const { return m_cameraIndex; }
    void setVideoFile(const QString& path) { m_videoFile = path; }
    QString videoFile() const { return m_videoFile; }
    // Files play at their frame rate when true, as fast as possible when false.
    void setRealTime(bool realTime) { m_realTime = realTime; }

    void setTrackerSettings(const FtirSettings& settings);
    FtirSettings trackerSettings() const;
    // A fitted calibration made at another resolution than the frames' stops the run, saying
    // why (FtirCalibration::checkCamera()).
    void setCalibration(const FtirCalibration& calibration);
    FtirCalibration calibration() const;

    QVariantMap settings() const override;
    void setSettings(const QVariantMap& settings) override;
    // As setSettings(), for settings read from `file` (a QSettings file): what is refused is
    // said with the file's name, and a calibration from there names it too.
    void setSettings(const QVariantMap& settings, const QString& file);

    bool start() override;
    void stop() override;

Q_SIGNALS:
    // Camera positions of the blobs in each frame, for FtirCornerCalibrator.
    void cameraPointsReady(const QList<QPointF>& cameraPoints);
    // The capture's frame size, once its first frame is in (an unfitted calibration maps
    // that whole frame onto the canvas).
    void cameraSizeKnown(const QSize& size);
    void finished();

private:
    void run();

    int m_cameraIndex = 0;
    QString m_videoFile;
    bool m_realTime = true;
    mutable QMutex m_mutex;
    FtirSettings m_settings;
    FtirCalibration m_calibration;
    bool m_changed = true;
    QThread* m_thread = nullptr;
    QString m_failure;  // why the capture ended, set by the run, said once it has finished
    quint64 m_runs = 0; // start() count: tells a queued end of an earlier run from this one's
    std::atomic<bool> m_stop{false};
};

} // namespace ug::input
