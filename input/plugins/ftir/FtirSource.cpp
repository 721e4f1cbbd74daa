#include "FtirSource.h"

#include <input/FtirCapture.h>
#include <input/FtirTracker.h>

#include <QElapsedTimer>
#include <QMutexLocker>
#include <QThread>

#include <opencv2/core.hpp>

#include <utility>

namespace ug::input {

FtirSource::FtirSource(QObject* parent)
    : InputSource(parent)
{
}

FtirSource::~FtirSource()
{
    stop();
}

void FtirSource::setTrackerSettings(const FtirSettings& settings)
{
    QMutexLocker lock(&m_mutex);
    m_settings = settings;
    m_changed = true;
}

FtirSettings FtirSource::trackerSettings() const
{
    QMutexLocker lock(&m_mutex);
    return m_settings;
}

void FtirSource::setCalibration(const FtirCalibration& calibration)
{
    QMutexLocker lock(&m_mutex);
    m_calibration = calibration;
    m_changed = true;
}

FtirCalibration FtirSource::calibration() const
{
    QMutexLocker lock(&m_mutex);
    return m_calibration;
}

QVariantMap FtirSource::settings() const
{
    QMutexLocker lock(&m_mutex);
    return {
        {QStringLiteral("cameraIndex"), m_cameraIndex},
        {QStringLiteral("videoFile"), m_videoFile},
        {QStringLiteral("tracker"), m_settings.toVariantMap()},
        {QStringLiteral("calibration"), m_calibration.toVariantMap()},
    };
}

void FtirSource::setSettings(const QVariantMap& settings)
{
    setSettings(settings, QString());
}

void FtirSource::setSettings(const QVariantMap& settings, const QString& file)
{
    const auto say = [this, &file](const QString& problem) {
        setErrorString(file.isEmpty() ? problem : tr("%1: %2").arg(file, problem));
    };
    static const QStringList known = {QStringLiteral("cameraIndex"), QStringLiteral("videoFile"),
                                      QStringLiteral("tracker"), QStringLiteral("calibration")};
    for (auto it = settings.cbegin(); it != settings.cend(); ++it)
        if (!known.contains(it.key()))
            say(tr("'%1' is not an FTIR setting (they are %2)")
                    .arg(it.key(), known.join(QStringLiteral(", "))));
    m_cameraIndex = settings.value(QStringLiteral("cameraIndex"), m_cameraIndex).toInt();
    m_videoFile = settings.value(QStringLiteral("videoFile"), m_videoFile).toString();
    // A damaged part is refused whole and said; the source keeps what it had.
    QString error;
    const QVariant tracker = settings.value(QStringLiteral("tracker"));
    FtirSettings trackerSettings;
    if (tracker.isValid() && tracker.metaType().id() != QMetaType::QVariantMap)
        say(tr("FTIR tracker settings: not a group of settings"));
    else if (FtirSettings::fromVariantMap(tracker.toMap(), &trackerSettings, &error))
        setTrackerSettings(trackerSettings);
    else
        say(tr("FTIR tracker settings: %1").arg(error));
    FtirCalibration calibration;
    if (settings.contains(QStringLiteral("calibration"))) {
        if (FtirCalibration::fromVariantMap(settings.value(QStringLiteral("calibration")).toMap(),
                                            &calibration, &error)) {
            calibration.setOrigin(file);
            setCalibration(calibration);
        } else {
            say(error);
        }
    }
}

bool FtirSource::start()
{
    if (m_thread && !m_thread->isFinished())
        return true;
    // A run that ended by itself (the video's end, a camera that failed) leaves its thread:
    // clear it, or Start would do nothing until the source is destroyed.
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
        m_thread = nullptr;
    }
    m_stop = false;
    {
        QMutexLocker lock(&m_mutex);
        m_failure.clear();
    }
    m_thread = QThread::create([this] { run(); });
    const quint64 runNumber = ++m_runs;
    connect(m_thread, &QThread::finished, this, [this, runNumber] {
        if (runNumber != m_runs)
            return; // an earlier run's end, queued before this run started
        setRunning(false);
        Q_EMIT finished();
        // Why the run ended, after the end itself: a listener's last word is the reason.
        QString failure;
        {
            QMutexLocker lock(&m_mutex);
            failure = std::exchange(m_failure, QString());
        }
        if (!failure.isEmpty())
            setErrorString(failure);
    });
    setRunning(true);
    m_thread->start();
    return true;
}

void FtirSource::stop()
{
    if (!m_thread)
        return;
    m_stop = true;
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    setRunning(false);
}

void FtirSource::run()
{
    FtirCapture capture;
    const bool opened = m_videoFile.isEmpty() ? capture.openCamera(m_cameraIndex) : capture.openFile(m_videoFile);
    if (!opened) {
        QMutexLocker lock(&m_mutex);
        m_failure = capture.errorString();
        return;
    }
    FtirTracker tracker;
    cv::Mat frame;
    qint64 t = 0;
    QElapsedTimer wall;
    wall.start();
    QSize size;
    QString refused; // why the frames may not be tracked
    while (!m_stop && capture.read(&frame, &t)) {
        const QSize now(frame.cols, frame.rows);
        {
            QMutexLocker lock(&m_mutex);
            if (m_changed || now != size) {
                // A fit made at another resolution would put every touch in the wrong place.
                refused = m_calibration.checkCamera(now);
                if (!refused.isEmpty())
                    break;
                tracker.setSettings(m_settings);
                // Without a fit the whole camera frame maps onto the canvas, whatever its size.
                tracker.setCalibration(m_calibration.isFitted()
                                           ? m_calibration
                                           : FtirCalibration(QSizeF(now), m_calibration.canvasSizeMm()));
                m_changed = false;
            }
        }
        if (now != size) {
            size = now;
            QMetaObject::invokeMethod(this, [this, now] { Q_EMIT cameraSizeKnown(now); }, Qt::QueuedConnection);
        }
        if (capture.isFile() && m_realTime) {
            const qint64 ahead = t / 1000 - wall.elapsed();
            if (ahead > 0)
                QThread::msleep(ulong(ahead));
        }
        const QList<Contact> contacts = tracker.process(frame, t);
        QList<QPointF> points;
        for (const FtirTracker::Track& track : tracker.tracks())
            if (track.missingFrames == 0)
                points.append(track.cameraPx);
        QMetaObject::invokeMethod(this, [this, contacts, points] {
            for (const Contact& c : contacts)
                Q_EMIT contactReady(c);
            Q_EMIT cameraPointsReady(points);
        }, Qt::QueuedConnection);
    }
    // A capture that failed (a camera unplugged, a video without a readable frame) says why.
    if (!refused.isEmpty() || !m_stop) {
        QMutexLocker lock(&m_mutex);
        m_failure = refused.isEmpty() ? capture.errorString() : refused;
    }
    const QList<Contact> ends = tracker.finish(t);
    QMetaObject::invokeMethod(this, [this, ends] {
        for (const Contact& c : ends)
            Q_EMIT contactReady(c);
    }, Qt::QueuedConnection);
}

} // namespace ug::input
