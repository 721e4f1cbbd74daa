// The FTIR pipeline against synthetic infrared videos with exact ground truth: ids that stay
// stable through merges, splits and short dropouts; position and velocity within stated
// bounds; rotation of a turning tissue from dense optical flow; footprints; tool hints from
// shape; calibration fit and persistence; and a clear refusal of an unreadable video.
#include "SyntheticFtirScene.h"

#include <input/FootprintClassifier.h>
#include <input/FootprintFeatures.h>
#include <input/FtirCalibration.h>
#include <input/FtirCapture.h>
#include <input/FtirCornerCalibrator.h>
#include <input/FtirTracker.h>
#include <input/InputRegistry.h>
#include <ftir/FtirSource.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QMap>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace ug::input;
using ug::input::test::SyntheticFtirScene;

namespace {
// Stated bounds (canvas 400 x 300 mm seen by a 320 x 240 camera: about 1.25 mm per pixel).
constexpr double kMaxPositionErrorMm = 1.5;       // a separate blob
constexpr double kMaxMergedPositionErrorMm = 6.0; // while two contacts share one blob, or one splits off
constexpr double kVelocityRelError = 0.1;         // |v - v_true| <= 10 % of |v_true| + 5 mm/s
constexpr double kVelocityAbsErrorMmPerS = 5.0;   // (fingers move at 40..80 mm/s here)

QPointF mapVelocity(const FtirCalibration& cal, QPointF p, QPointF vPx)
{
    const double h = 1e-3;
    return (cal.toCanvas(p + vPx * h) - cal.toCanvas(p)) / h;
}

double len(QPointF p)
{
    return std::hypot(p.x(), p.y());
}
} // namespace

class TestInputFtir : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_video;
    QJsonObject m_truth;
    FtirCalibration m_calibration;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_video = m_dir.filePath(QStringLiteral("scene.mkv"));
        const QString truth = m_dir.filePath(QStringLiteral("scene.json"));
        QProcess synth;
        synth.start(QStringLiteral(UG_FTIR_SYNTH), {m_video, truth});
        QVERIFY(synth.waitForFinished(60000));
        QCOMPARE(synth.exitCode(), 0);
        QFile f(truth);
        QVERIFY(f.open(QIODevice::ReadOnly));
        m_truth = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(m_truth.value(QStringLiteral("frames")).toArray().size(), 75);

        // A camera that sees the canvas a little skewed: the four corners as it would be calibrated.
        m_calibration = FtirCalibration(QSizeF(320, 240), QSizeF(400, 300));
        QVERIFY(m_calibration.fitFourCorners({QPointF(4, 3), QPointF(316, 6), QPointF(312, 237), QPointF(7, 233)}));
    }

    void videoIsLossless()
    {
        const SyntheticFtirScene scene;
        FtirCapture capture;
        QVERIFY2(capture.openFile(m_video), qPrintable(capture.errorString()));
        QCOMPARE(capture.frameSize(), QSize(320, 240));
        cv::Mat frame, gray;
        qint64 t = 0;
        for (int i = 0; i <= 20; ++i)
            QVERIFY(capture.read(&frame, &t));
        QCOMPARE(t, qint64(std::llround(20 * 1e6 / 30.0)));
        cv::extractChannel(frame, gray, 0);
        QCOMPARE(cv::norm(gray, scene.render(20), cv::NORM_INF), 0.0);
    }

    void trackSyntheticScene()
    {
        FtirCapture capture;
        QVERIFY(capture.openFile(m_video));
        FtirTracker tracker;
        tracker.setCalibration(m_calibration);
        const FtirSettings settings;
        tracker.setSettings(settings);

        const QJsonArray frames = m_truth.value(QStringLiteral("frames")).toArray();
        QMap<QString, quint32> idOf;   // truth key (name#segment) -> contact id
        QMap<quint32, int> upFrame;    // contact id -> frame of its Up
        QMap<quint32, QString> toolVotes;
        double maxPos = 0, maxMergedPos = 0, maxVelExcess = 0, sumVelErr = 0;
        int velSamples = 0, posSamples = 0;
        double tissueOmega = 0, fingerOmega = 0;
        int tissueSamples = 0, fingerSamples = 0;
        QMap<QString, QMap<QString, int>> tools;
        double footprintOffset = 0;

        cv::Mat frame;
        qint64 t = 0;
        int f = 0;
        for (; capture.read(&frame, &t); ++f) {
            const QList<Contact> contacts = tracker.process(frame, t);
            QHash<quint32, Contact> live;
            for (const Contact& c : contacts) {
                QVERIFY(c.timeUs == t);
                if (c.phase == ContactPhase::Up) {
                    QVERIFY2(!upFrame.contains(c.id), "an id went up twice");
                    upFrame.insert(c.id, f);
                } else {
                    QVERIFY2(!upFrame.contains(c.id), "an id came back after its Up");
                    live.insert(c.id, c);
                }
            }
            if (qEnvironmentVariableIsSet("UG_FTIR_DEBUG"))
                for (const Contact& c : std::as_const(live))
                    if (!idOf.values().contains(c.id))
                        qInfo("f %d unadopted id %u at %.1f %.1f", f, c.id, c.positionMm.x(), c.positionMm.y());
            for (const QJsonValue& v : frames.at(f).toObject().value(QStringLiteral("objects")).toArray()) {
                const QJsonObject o = v.toObject();
                if (!o.value(QStringLiteral("visible")).toBool())
                    continue;
                const QString name = o.value(QStringLiteral("name")).toString();
                const QString key = name + QLatin1Char('#') + QString::number(o.value(QStringLiteral("segment")).toInt());
                const QPointF px(o.value(QStringLiteral("x")).toDouble(), o.value(QStringLiteral("y")).toDouble());
                const QPointF mm = m_calibration.toCanvas(px);
                const QPointF vMm = mapVelocity(m_calibration, px,
                    QPointF(o.value(QStringLiteral("vx")).toDouble(), o.value(QStringLiteral("vy")).toDouble()));
                const bool merged = o.value(QStringLiteral("merged")).toBool();
                if (!idOf.contains(key)) {
                    // The first frame it is reported: adopt the nearest new contact.
                    double best = 1e9;
                    quint32 bestId = 0;
                    for (const Contact& c : std::as_const(live)) {
                        const double dist = len(c.positionMm - mm);
                        if (dist < best && !idOf.values().contains(c.id)) {
                            best = dist;
                            bestId = c.id;
                        }
                    }
                    if (bestId != 0 && best < 6.0)
                        idOf.insert(key, bestId);
                    continue;
                }
                const quint32 id = idOf.value(key);
                QVERIFY2(live.contains(id),
                         qPrintable(QStringLiteral("frame %1: %2 (id %3) not reported").arg(f).arg(key).arg(id)));
                const Contact& c = live.value(id);
                const double err = len(c.positionMm - mm);
                if (qEnvironmentVariableIsSet("UG_FTIR_DEBUG"))
                    qInfo("f %d %s err %.2f pos %.2f %.2f truth %.2f %.2f v %.1f %.1f vt %.1f %.1f w %.2f", f,
                          qPrintable(key), err, c.positionMm.x(), c.positionMm.y(), mm.x(), mm.y(),
                          c.velocityMmPerS.x(), c.velocityMmPerS.y(), vMm.x(), vMm.y(), c.angularVelocity);
                if (merged) {
                    maxMergedPos = std::max(maxMergedPos, err);
                } else {
                    maxPos = std::max(maxPos, err);
                    ++posSamples;
                }
                QVERIFY2(err <= (merged ? kMaxMergedPositionErrorMm : kMaxPositionErrorMm),
                         qPrintable(QStringLiteral("frame %1: %2 is %3 mm off").arg(f).arg(key).arg(err)));
                if (!merged && o.value(QStringLiteral("steadyFrames")).toInt() >= 4) {
                    const double verr = len(c.velocityMmPerS - vMm);
                    const double allowed = kVelocityRelError * len(vMm) + kVelocityAbsErrorMmPerS;
                    maxVelExcess = std::max(maxVelExcess, verr);
                    sumVelErr += verr;
                    ++velSamples;
                    QVERIFY2(verr <= allowed, qPrintable(QStringLiteral("frame %1: %2 velocity (%3, %4) vs (%5, %6)")
                                                             .arg(f).arg(key).arg(c.velocityMmPerS.x())
                                                             .arg(c.velocityMmPerS.y()).arg(vMm.x()).arg(vMm.y())));
                }
                if (name == QLatin1String("T") && o.value(QStringLiteral("steadyFrames")).toInt() >= 2) {
                    QVERIFY(c.has(Contact::HasAngularVelocity));
                    tissueOmega += c.angularVelocity;
                    ++tissueSamples;
                } else if ((name == QLatin1String("A") || name == QLatin1String("C")) && !merged) {
                    fingerOmega += std::abs(c.angularVelocity);
                    ++fingerSamples;
                }
                tools[name][toolHintName(c.tool)] += 1;
                // The footprint lies around the contact, on the canvas grid.
                QVERIFY(c.has(Contact::HasFootprint));
                QCOMPARE(c.footprint.cellMm(), settings.footprintCellMm);
                double sw = 0, sx = 0, sy = 0;
                for (int y = 0; y < c.footprint.height(); ++y)
                    for (int x = 0; x < c.footprint.width(); ++x) {
                        const double w = c.footprint.weight(x, y);
                        sw += w;
                        sx += w * (c.footprint.originMm().x() + (x + 0.5) * c.footprint.cellMm());
                        sy += w * (c.footprint.originMm().y() + (y + 0.5) * c.footprint.cellMm());
                    }
                QVERIFY(sw > 0);
                if (!merged)
                    footprintOffset = std::max(footprintOffset, len(QPointF(sx / sw, sy / sw) - c.positionMm));
            }
        }
        QCOMPARE(f, 75);

        // Every truth object got its own id.
        const QStringList keys = {QStringLiteral("A#0"), QStringLiteral("B#0"), QStringLiteral("C#0"),
                                  QStringLiteral("C#1"), QStringLiteral("D1#0"), QStringLiteral("D2#0"),
                                  QStringLiteral("T#0")};
        QSet<quint32> ids;
        for (const QString& k : keys) {
            QVERIFY2(idOf.contains(k), qPrintable(k + QStringLiteral(" never tracked")));
            ids.insert(idOf.value(k));
        }
        QCOMPARE(ids.size(), keys.size());
        // C's two-frame dropout (frames 30, 31) kept its id; its long lift ended it within
        // maxMissingFrames + 1 of the lift (frame 45), before it landed again (frame 61).
        QVERIFY(upFrame.contains(idOf.value(QStringLiteral("C#0"))));
        const int cUp = upFrame.value(idOf.value(QStringLiteral("C#0")));
        QVERIFY2(cUp >= 45 && cUp <= 45 + settings.maxMissingFrames + 1, qPrintable(QString::number(cUp)));
        QVERIFY(!upFrame.contains(idOf.value(QStringLiteral("A#0"))));

        // The tissue turns at 1.8 rad/s (+x toward +y); the flow must see it, fingers must not spin.
        const double omega = tissueOmega / tissueSamples;
        const double fingerSpin = fingerOmega / fingerSamples;
        qInfo("FTIR: max position error %.3f mm (%d samples), while merged %.3f mm; velocity error mean %.2f max %.2f "
              "mm/s (%d samples); tissue omega %.3f rad/s (truth 1.8); finger |omega| %.3f rad/s; footprint offset "
              "%.2f mm",
              maxPos, posSamples, maxMergedPos, sumVelErr / velSamples, maxVelExcess, velSamples, omega, fingerSpin,
              footprintOffset);
        QVERIFY2(omega > 1.8 * 0.7 && omega < 1.8 * 1.3, qPrintable(QString::number(omega)));
        QVERIFY2(fingerSpin < 0.3, qPrintable(QString::number(fingerSpin)));
        QVERIFY(footprintOffset < 1.5);

        // Tool hints from shape: most frames right.
        const auto majority = [&tools](const QString& name) {
            QString best;
            int n = -1;
            for (auto it = tools[name].cbegin(); it != tools[name].cend(); ++it)
                if (it.value() > n) {
                    n = it.value();
                    best = it.key();
                }
            return best;
        };
        QCOMPARE(majority(QStringLiteral("A")), QStringLiteral("finger"));
        QCOMPARE(majority(QStringLiteral("C")), QStringLiteral("finger"));
        QCOMPARE(majority(QStringLiteral("T")), QStringLiteral("tissue"));
        QVERIFY(tracker.lastTimings().totalMs > 0.0);
    }

    void finishEndsAllTracks()
    {
        const SyntheticFtirScene scene;
        FtirTracker tracker;
        tracker.setCalibration(m_calibration);
        for (int f = 0; f < 30; ++f)
            tracker.process(scene.render(f), qint64(f) * 33333);
        const QList<FtirTracker::Track> tracks = tracker.tracks();
        const qsizetype live = std::count_if(tracks.cbegin(), tracks.cend(),
                                             [](const FtirTracker::Track& t) { return t.confirmed; });
        QVERIFY(live >= 4);
        const QList<Contact> ends = tracker.finish(30 * 33333);
        QCOMPARE(ends.size(), live);
        for (const Contact& c : ends)
            QCOMPARE(c.phase, ContactPhase::Up);
        QVERIFY(tracker.tracks().isEmpty());
    }

    void pluginSourceMatchesTheTracker()
    {
        // The FTIR plugin, as the application uses it: its own capture thread, contacts
        // delivered on ours, the same contacts as the tracker run directly on the file.
        InputRegistry registry;
        std::unique_ptr<InputSource> source(registry.create(QStringLiteral("ftir")));
        QVERIFY2(source, qPrintable(registry.errorString()));
        auto* ftir = qobject_cast<FtirSource*>(source.get());
        QVERIFY(ftir);
        QVariantMap settings = ftir->settings();
        settings.insert(QStringLiteral("videoFile"), m_video);
        settings.insert(QStringLiteral("calibration"), m_calibration.toVariantMap());
        ftir->setSettings(settings);
        ftir->setRealTime(false);
        QSignalSpy contacts(ftir, &InputSource::contactReady);
        QSignalSpy finished(ftir, &FtirSource::finished);
        QVERIFY(ftir->start());
        QVERIFY(finished.wait(30000));
        QTRY_VERIFY(!ftir->isRunning());

        FtirCapture capture;
        QVERIFY(capture.openFile(m_video));
        FtirTracker tracker;
        tracker.setCalibration(m_calibration);
        QList<Contact> direct;
        cv::Mat frame;
        qint64 t = 0;
        while (capture.read(&frame, &t))
            direct += tracker.process(frame, t);
        direct += tracker.finish(t);
        QCoreApplication::processEvents(); // the last queued batch
        QCOMPARE(contacts.size(), direct.size());
        for (qsizetype i = 0; i < direct.size(); ++i)
            QVERIFY2(contacts.at(i).at(0).value<Contact>().isIdenticalTo(direct[i]), qPrintable(QString::number(i)));

        // A missing video is reported, not crashed on.
        FtirSource broken;
        broken.setVideoFile(m_dir.filePath(QStringLiteral("gone.mkv")));
        QSignalSpy errors(&broken, &InputSource::errorOccurred);
        broken.start();
        QVERIFY(errors.wait(5000));
        QCOMPARE(errors.first().at(0).toString(), m_dir.filePath(QStringLiteral("gone.mkv")) + QStringLiteral(": no such file"));
    }

    // A run that ended by itself (a camera that did not open, the video's end) leaves the
    // source ready to start again: Start in the camera table dialog must not do nothing.
    void sourceStartsAgainAfterItsRunEnded()
    {
        FtirSource source;
        source.setRealTime(false);
        source.setCalibration(m_calibration);
        source.setVideoFile(m_dir.filePath(QStringLiteral("gone.mkv")));
        QSignalSpy errors(&source, &InputSource::errorOccurred);
        QSignalSpy finished(&source, &FtirSource::finished);
        QSignalSpy contacts(&source, &InputSource::contactReady);
        QVERIFY(source.start());
        QVERIFY(errors.wait(5000));
        QTRY_VERIFY(!source.isRunning());

        source.setVideoFile(m_video);
        finished.clear();
        QVERIFY(source.start());
        QVERIFY(source.isRunning());
        QVERIFY(finished.wait(30000));
        QTRY_VERIFY(!source.isRunning());
        QCoreApplication::processEvents();
        const qsizetype first = contacts.size();
        QVERIFY(first > 0);

        // The same file again: the same contacts again.
        finished.clear();
        QVERIFY(source.start());
        QVERIFY(finished.wait(30000));
        QCoreApplication::processEvents();
        QCOMPARE(contacts.size(), 2 * first);
    }

    // A video that opens but holds no frame ends the run with the reason, not in silence.
    void sourceSaysWhyItsCaptureEnded()
    {
        QFile whole(m_video);
        QVERIFY(whole.open(QIODevice::ReadOnly));
        const QByteArray bytes = whole.readAll();
        const QString cut = m_dir.filePath(QStringLiteral("cut.mkv"));
        FtirCapture probe;
        // The header alone: as short as OpenCV still opens, with no whole frame in it.
        qsizetype size = 0;
        for (qsizetype n = 256; n < bytes.size() / 4 && size == 0; n += 256) {
            QFile f(cut);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(bytes.left(n));
            f.close();
            cv::Mat frame;
            qint64 t = 0;
            if (probe.openFile(cut) && !probe.read(&frame, &t))
                size = n;
            probe.close();
        }
        if (size == 0)
            QSKIP("no cut of the video opens without a frame");
        FtirSource source;
        source.setRealTime(false);
        source.setVideoFile(cut);
        QStringList said;
        connect(&source, &InputSource::errorOccurred, this, [&said](const QString& e) { said << e; });
        connect(&source, &FtirSource::finished, this, [&said] { said << QStringLiteral("finished"); });
        QVERIFY(source.start());
        QTRY_COMPARE(said.size(), 2);
        // The reason comes last: the camera table dialog shows it, not "the recording ended".
        QCOMPARE(said, QStringList({QStringLiteral("finished"),
                                    QStringLiteral("the video holds no readable frame")}));
        source.disconnect(this);
    }

    // A blob wider than 255 footprint cells (a fine footprint setting) keeps its whole shape,
    // in coarser cells, instead of a mask cut off at its right and bottom.
    void largeBlobFootprintIsNotCropped()
    {
        FtirSettings s;
        s.confirmFrames = 1;
        s.opticalFlow = false;
        s.footprintCellMm = 0.1;
        FtirTracker tracker;
        tracker.setSettings(s);
        tracker.setCalibration(FtirCalibration(QSizeF(320, 240), QSizeF(400, 300))); // 1.25 mm per px
        const cv::Mat blank(240, 320, CV_8U, cv::Scalar(10));
        tracker.setBackground(blank);
        cv::Mat frame = blank.clone();
        cv::circle(frame, cv::Point(160, 120), 20, cv::Scalar(250), cv::FILLED);
        const QList<Contact> c = tracker.process(frame, 33333);
        QCOMPARE(c.size(), 1);
        QCOMPARE(c[0].phase, ContactPhase::Down);
        const Footprint& f = c[0].footprint;
        QVERIFY(f.width() <= 255 && f.height() <= 255);
        const double area = std::numbers::pi * 25.0 * 25.0; // a 20 px radius
        QVERIFY2(std::abs(f.areaMm2() - area) < 0.1 * area, qPrintable(QString::number(f.areaMm2())));
    }

    void unreadableVideoIsRefused()
    {
        FtirCapture capture;
        const QString missing = m_dir.filePath(QStringLiteral("missing.mkv"));
        QVERIFY(!capture.openFile(missing));
        QCOMPARE(capture.errorString(), missing + QStringLiteral(": no such file"));
        const QString junk = m_dir.filePath(QStringLiteral("junk.mkv"));
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a video\n");
        f.close();
        QVERIFY(!capture.openFile(junk));
        QCOMPARE(capture.errorString(), junk + QStringLiteral(": not a video OpenCV can read"));
    }

    void calibrationFitsHomography()
    {
        // A known perspective mapping; its four canvas corners seen in the camera.
        const cv::Matx33d truth(1.3, 0.05, -6.0, -0.03, 1.25, -4.0, 0.0002, -0.0001, 1.0);
        const auto apply = [&truth](QPointF p) {
            const cv::Vec3d v = truth * cv::Vec3d(p.x(), p.y(), 1.0);
            return QPointF(v[0] / v[2], v[1] / v[2]);
        };
        const cv::Matx33d inv = truth.inv();
        const auto applyInv = [&inv](QPointF p) {
            const cv::Vec3d v = inv * cv::Vec3d(p.x(), p.y(), 1.0);
            return QPointF(v[0] / v[2], v[1] / v[2]);
        };
        FtirCalibration cal(QSizeF(320, 240), QSizeF(400, 300));
        QVERIFY(!cal.isFitted());
        QCOMPARE(cal.toCanvas(QPointF(160, 120)), QPointF(200, 150)); // uncalibrated: frame onto canvas
        const std::array<QPointF, 4> corners = {applyInv(QPointF(0, 0)), applyInv(QPointF(400, 0)),
                                                applyInv(QPointF(400, 300)), applyInv(QPointF(0, 300))};
        QVERIFY(cal.fitFourCorners(corners));
        QVERIFY(cal.isFitted());
        for (const QPointF& p : {QPointF(10, 20), QPointF(300, 200), QPointF(160, 120)}) {
            // getPerspectiveTransform takes float corners: about 1e-4 mm.
            QVERIFY(len(cal.toCanvas(p) - apply(p)) < 1e-3);
            QVERIFY(len(cal.toCamera(cal.toCanvas(p)) - p) < 1e-9);
        }
        // Corners in the wrong order (a bow tie) are refused with a reason.
        FtirCalibration bad(QSizeF(320, 240), QSizeF(400, 300));
        QVERIFY(!bad.fitFourCorners({corners[0], corners[2], corners[1], corners[3]}));
        QVERIFY(!bad.errorString().isEmpty());

        // Many noisy pairs plus an outlier: RANSAC least squares.
        QList<QPointF> cam, canvas;
        cv::RNG rng(3);
        for (int i = 0; i < 12; ++i) {
            const QPointF p(rng.uniform(0.0, 320.0), rng.uniform(0.0, 240.0));
            cam << p;
            canvas << apply(p) + QPointF(rng.gaussian(0.2), rng.gaussian(0.2));
        }
        cam << QPointF(100, 100);
        canvas << QPointF(10, 280);
        FtirCalibration ls(QSizeF(320, 240), QSizeF(400, 300));
        QVERIFY(ls.fit(cam, canvas));
        QVERIFY2(len(ls.toCanvas(QPointF(200, 50)) - apply(QPointF(200, 50))) < 1.0,
                 qPrintable(QString::number(len(ls.toCanvas(QPointF(200, 50)) - apply(QPointF(200, 50))))));

        // Persistence: QVariantMap through QSettings (INI) and JSON give the very same mapping.
        const QString ini = m_dir.filePath(QStringLiteral("cal.ini"));
        {
            QSettings s(ini, QSettings::IniFormat);
            s.setValue(QStringLiteral("ftir/calibration"), cal.toVariantMap());
        }
        QSettings s(ini, QSettings::IniFormat);
        FtirCalibration back;
        QString error;
        QVERIFY2(FtirCalibration::fromVariantMap(s.value(QStringLiteral("ftir/calibration")).toMap(), &back, &error),
                 qPrintable(error));
        QCOMPARE(back.homography(), cal.homography());
        QVERIFY(back.isFitted());
        FtirCalibration fromJson;
        QVERIFY(FtirCalibration::fromJson(
            QJsonDocument::fromJson(QJsonDocument(cal.toJson()).toJson()).object(), &fromJson, &error));
        QCOMPARE(fromJson.homography(), cal.homography());
        const QString file = m_dir.filePath(QStringLiteral("cal.json"));
        QVERIFY(cal.saveFile(file));
        // A save that cannot be written says why (the dialog showed "FILE: " and nothing).
        const QString nowhere = m_dir.filePath(QStringLiteral("no/such/dir/cal.json"));
        QVERIFY(!cal.saveFile(nowhere));
        QVERIFY2(cal.errorString().startsWith(nowhere + QStringLiteral(": cannot write: ")),
                 qPrintable(cal.errorString()));
        QVERIFY(cal.errorString().size() > nowhere.size() + 16);
        FtirCalibration loaded;
        QVERIFY(loaded.loadFile(file));
        QCOMPARE(loaded.homography(), cal.homography());
        // A damaged calibration is refused, not half applied.
        QVariantMap broken = cal.toVariantMap();
        broken.insert(QStringLiteral("homography"), QVariantList{1, 2, 3});
        QVERIFY(!FtirCalibration::fromVariantMap(broken, &back, &error));
        QCOMPARE(error, QStringLiteral("the calibration homography must have 9 numbers, not 3"));
        // A JSON file that is not an object says so (it said "no error occurred").
        const QString array = m_dir.filePath(QStringLiteral("array.json"));
        QFile a(array);
        QVERIFY(a.open(QIODevice::WriteOnly));
        a.write("[1, 2]");
        a.close();
        QVERIFY(!loaded.loadFile(array));
        QCOMPARE(loaded.errorString(),
                 array + QStringLiteral(": not a JSON calibration: the file holds no JSON object"));
    }

    void cornerCalibratorFromHeldTouches()
    {
        FtirCornerCalibrator calibrator(QSizeF(320, 240), QSizeF(400, 300));
        calibrator.setHoldFrames(10);
        const QList<QPointF> corners = {QPointF(12, 9), QPointF(305, 14), QPointF(300, 230), QPointF(15, 226)};
        int captured = 0;
        for (const QPointF& c : corners) {
            // A touch that wanders is not taken; one held still is, once.
            for (int i = 0; i < 6; ++i)
                QVERIFY(!calibrator.feed({c + QPointF(i * 5.0, 0)}));
            for (int i = 0; i < 30; ++i)
                captured += calibrator.feed({c + QPointF((i % 2) * 0.5, 0)});
            QVERIFY(!calibrator.feed({}));
        }
        QCOMPARE(captured, 4);
        QVERIFY(calibrator.isComplete());
        QVERIFY(calibrator.calibration().isFitted());
        QVERIFY(len(calibrator.calibration().toCanvas(QPointF(12.25, 9)) - QPointF(0, 0)) < 0.5);
        QVERIFY(len(calibrator.calibration().toCanvas(QPointF(300.25, 230)) - QPointF(400, 300)) < 0.5);
    }

    void classifierThresholds_data()
    {
        QTest::addColumn<double>("area");
        QTest::addColumn<double>("roundness");
        QTest::addColumn<double>("softness");
        QTest::addColumn<QString>("expected");
        QTest::newRow("speck") << 1.0 << 1.0 << 0.0 << QStringLiteral("unknown");
        QTest::newRow("finger") << 150.0 << 0.9 << 0.2 << QStringLiteral("finger");
        QTest::newRow("brush streak") << 80.0 << 0.3 << 0.3 << QStringLiteral("brush");
        QTest::newRow("soft tissue") << 1500.0 << 0.7 << 0.5 << QStringLiteral("tissue");
        QTest::newRow("ragged tissue") << 1500.0 << 0.3 << 0.2 << QStringLiteral("tissue");
        QTest::newRow("palm") << 2500.0 << 0.8 << 0.2 << QStringLiteral("palm");
    }

    void classifierThresholds()
    {
        QFETCH(double, area);
        QFETCH(double, roundness);
        QFETCH(double, softness);
        QFETCH(QString, expected);
        const FootprintClassifier classifier;
        QCOMPARE(toolHintName(classifier.classify({area, roundness, softness})), expected);
    }

    void classifierIsConfigurable()
    {
        FootprintThresholds t;
        t.fingerMaxAreaMm2 = 2000.0;
        const FootprintThresholds back = FootprintThresholds::fromVariantMap(t.toVariantMap());
        QCOMPARE(back.fingerMaxAreaMm2, 2000.0);
        QCOMPARE(FootprintClassifier(back).classify({1500.0, 0.9, 0.6}), ToolHint::Finger);
        QCOMPARE(FootprintClassifier().classify({1500.0, 0.9, 0.6}), ToolHint::Tissue);
        FtirSettings s;
        s.threshold = 44;
        s.tools = t;
        FtirSettings sb;
        QString error;
        QVERIFY2(FtirSettings::fromVariantMap(s.toVariantMap(), &sb, &error), qPrintable(error));
        QCOMPARE(sb.threshold, 44);
        QCOMPARE(sb.tools.fingerMaxAreaMm2, 2000.0);
        // The same through JSON (numbers come back as doubles or integers) and QSettings (INI).
        QVERIFY2(FtirSettings::fromVariantMap(QJsonObject::fromVariantMap(s.toVariantMap()).toVariantMap(),
                                              &sb, &error),
                 qPrintable(error));
        QCOMPARE(sb.threshold, 44);
        const QString ini = m_dir.filePath(QStringLiteral("tracker.ini"));
        QSettings(ini, QSettings::IniFormat).setValue(QStringLiteral("ftir/tracker"), s.toVariantMap());
        QVERIFY2(FtirSettings::fromVariantMap(
                     QSettings(ini, QSettings::IniFormat).value(QStringLiteral("ftir/tracker")).toMap(), &sb,
                     &error),
                 qPrintable(error));
        QCOMPARE(sb.tools.fingerMaxAreaMm2, 2000.0);
        // What is not there keeps its default.
        QVERIFY(FtirSettings::fromVariantMap({}, &sb, &error));
        QCOMPARE(sb.threshold, FtirSettings().threshold);
    }

    // A damaged setting is refused with its name and its value as written, never read as a
    // default, a truthy string or an out-of-range int.
    void trackerSettingsAreStrict_data()
    {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("threshold text") << QStringLiteral(R"({"threshold":"abc"})")
                                        << QStringLiteral("setting 'threshold' is \"abc\", not a number");
        QTest::newRow("threshold numeric text")
            << QStringLiteral(R"({"threshold":"30"})")
            << QStringLiteral("setting 'threshold' is \"30\", not a number");
        QTest::newRow("threshold range") << QStringLiteral(R"({"threshold":300})")
                                         << QStringLiteral("setting 'threshold' is 300, outside 0..255");
        QTest::newRow("threshold fraction")
            << QStringLiteral(R"({"threshold":30.5})")
            << QStringLiteral("setting 'threshold' is 30.5, not a whole number");
        QTest::newRow("threshold bool") << QStringLiteral(R"({"threshold":true})")
                                        << QStringLiteral("setting 'threshold' is true, not a number");
        QTest::newRow("huge int") << QStringLiteral(R"({"confirmFrames":1e300})")
                                  << QStringLiteral("setting 'confirmFrames' is 1e+300, outside 1..100000");
        QTest::newRow("optical flow text")
            << QStringLiteral(R"({"opticalFlow":"nope"})")
            << QStringLiteral("setting 'opticalFlow' is \"nope\", not true or false");
        QTest::newRow("optical flow number")
            << QStringLiteral(R"({"opticalFlow":0})")
            << QStringLiteral("setting 'opticalFlow' is 0, not true or false");
        QTest::newRow("hot pixel negative")
            << QStringLiteral(R"({"hotPixelFilter":-5})")
            << QStringLiteral("setting 'hotPixelFilter' is -5, outside 0..31");
        QTest::newRow("hot pixel even")
            << QStringLiteral(R"({"hotPixelFilter":4})")
            << QStringLiteral("setting 'hotPixelFilter' is 4: it must be 0 or 1 (off) or an odd aperture");
        QTest::newRow("cell negative")
            << QStringLiteral(R"({"footprintCellMm":-1})")
            << QStringLiteral("setting 'footprintCellMm' is -1, outside 0.001..100");
        QTest::newRow("adapt rate") << QStringLiteral(R"({"backgroundAdaptRate":2})")
                                    << QStringLiteral("setting 'backgroundAdaptRate' is 2, outside 0..1");
        QTest::newRow("tools not object")
            << QStringLiteral(R"({"tools":3})") << QStringLiteral("setting 'tools' is 3, not an object");
        QTest::newRow("tool threshold text")
            << QStringLiteral(R"({"tools":{"fingerMaxAreaMm2":"big"}})")
            << QStringLiteral("tools: setting 'fingerMaxAreaMm2' is \"big\", not a number");
        // A misspelt setting would keep its default in silence: it is refused, with the nearest name.
        QTest::newRow("misspelt") << QStringLiteral(R"({"treshold":40})")
                                  << QStringLiteral("unknown setting 'treshold' (did you mean 'threshold'?)");
        QTest::newRow("wrong case") << QStringLiteral(R"({"Threshold":40})")
                                    << QStringLiteral(
                                           "unknown setting 'Threshold' (did you mean 'threshold'?)");
        QTest::newRow("not a setting")
            << QStringLiteral(R"({"colour":1})") << QStringLiteral("unknown setting 'colour'");
        QTest::newRow("misspelt tool threshold")
            << QStringLiteral(R"({"tools":{"fingerMaxArea":3}})")
            << QStringLiteral("tools: unknown setting 'fingerMaxArea' (did you mean 'fingerMaxAreaMm2'?)");
    }

    void trackerSettingsAreStrict()
    {
        QFETCH(QString, json);
        QFETCH(QString, expected);
        const QVariantMap map = QJsonDocument::fromJson(json.toUtf8()).object().toVariantMap();
        FtirSettings s;
        s.threshold = 77;
        QString error;
        QVERIFY(!FtirSettings::fromVariantMap(map, &s, &error));
        QCOMPARE(error, expected);
        QCOMPARE(s.threshold, 77); // untouched
    }

    // A calibration file's fields are real numbers and booleans of the right range, and its
    // homography a proper mapping of the camera frame onto the canvas; messages name the
    // file, the field and its value as written.
    void calibrationFilesAreStrict_data()
    {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("expected");
        const auto cal = [](const QString& fields) {
            QString base =
                QStringLiteral(R"("cameraWidthPx":320,"cameraHeightPx":240,"canvasWidthMm":320,)"
                               R"("canvasHeightMm":240,"homography":[1,0,0,0,1,0,0,0,1],"fitted":true,)"
                               R"("residualMm":0)");
            // fields replace the base's of the same name
            QJsonObject o = QJsonDocument::fromJson(QStringLiteral("{%1}").arg(base).toUtf8()).object();
            const QJsonObject f =
                QJsonDocument::fromJson(QStringLiteral("{%1}").arg(fields).toUtf8()).object();
            for (auto it = f.begin(); it != f.end(); ++it) {
                if (it.value().isNull())
                    o.remove(it.key());
                else
                    o.insert(it.key(), it.value());
            }
            return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
        };
        QTest::newRow("camera width text")
            << cal(QStringLiteral(R"("cameraWidthPx":"320")"))
            << QStringLiteral("the calibration's 'cameraWidthPx' is \"320\", not a number");
        QTest::newRow("camera height bool")
            << cal(QStringLiteral(R"("cameraHeightPx":true)"))
            << QStringLiteral("the calibration's 'cameraHeightPx' is true, not a number");
        QTest::newRow("camera width fraction")
            << cal(QStringLiteral(R"("cameraWidthPx":320.5)"))
            << QStringLiteral("the calibration's 'cameraWidthPx' is 320.5, not a whole number of pixels from "
                              "1 to 65536");
        QTest::newRow("canvas negative")
            << cal(QStringLiteral(R"("canvasHeightMm":-240)"))
            << QStringLiteral(
                   "the calibration's 'canvasHeightMm' is -240, not a size above 0 and up to 100000 mm");
        QTest::newRow("homography text")
            << cal(QStringLiteral(R"("homography":["1",0,0,0,1,0,0,0,1])"))
            << QStringLiteral("the calibration homography's entry 1 is \"1\", not a finite number");
        QTest::newRow("homography bool")
            << cal(QStringLiteral(R"("homography":[1,0,0,0,1,0,0,0,true])"))
            << QStringLiteral("the calibration homography's entry 9 is true, not a finite number");
        QTest::newRow("homography not a list")
            << cal(QStringLiteral(R"("homography":7)"))
            << QStringLiteral("the calibration's 'homography' is 7, not a list of 9 numbers");
        QTest::newRow("fitted text") << cal(QStringLiteral(R"("fitted":"no")"))
                                     << QStringLiteral(
                                            "the calibration's 'fitted' is \"no\", not true or false");
        QTest::newRow("fitted missing")
            << cal(QStringLiteral(R"("fitted":null)")) << QStringLiteral("the calibration has no 'fitted'");
        QTest::newRow("residual text")
            << cal(QStringLiteral(R"("residualMm":"abc")"))
            << QStringLiteral("the calibration's 'residualMm' is \"abc\", not a distance of 0 mm or more");
        QTest::newRow("horizon across the frame")
            << cal(QStringLiteral(R"("homography":[1,0,0,0,1,0,0.01,0,-1])"))
            << QStringLiteral(
                   "the calibration puts the horizon across the camera frame (the corner (0, 0) px maps "
                   "to w = -1, not in front of the camera)");
        // (A frame in front of the horizon maps to a convex quadrilateral: that check has no row.)
        QTest::newRow("flat") << cal(QStringLiteral(R"("homography":[1,0,0,0,0.000001,0,0,0,1])"))
                              << QStringLiteral(
                                     "the calibration maps the camera frame onto 0.0768 mm², absurd next "
                                     "to the 320 x 240 mm canvas");
        QTest::newRow("speck") << cal(QStringLiteral(R"("homography":[0.01,0,0,0,0.01,0,0,0,1])"))
                               << QStringLiteral(
                                      "the calibration maps the camera frame onto 7.68 mm², absurd next "
                                      "to the 320 x 240 mm canvas");
        QTest::newRow("huge") << cal(QStringLiteral(R"("homography":[1e12,0,0,0,1e12,0,0,0,1])"))
                              << QStringLiteral(
                                     "the calibration maps the camera frame onto 7.68e+28 mm², absurd "
                                     "next to the 320 x 240 mm canvas");
    }

    void calibrationFilesAreStrict()
    {
        QFETCH(QString, json);
        QFETCH(QString, expected);
        const QString file = m_dir.filePath(QStringLiteral("strict.json"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(json.toUtf8());
        f.close();
        FtirCalibration c(QSizeF(320, 240), QSizeF(400, 300));
        const auto before = c.homography();
        QVERIFY2(!c.loadFile(file), qPrintable(json));
        QCOMPARE(c.errorString(), file + QStringLiteral(": ") + expected);
        QCOMPARE(c.homography(), before); // not half applied
    }

    // A broken calibration in the source's settings is said and leaves the one it had; a
    // broken tracker setting too.
    void sourceRefusesBrokenSettings()
    {
        FtirSource source;
        FtirCalibration fitted(QSizeF(320, 240), QSizeF(400, 300));
        QVERIFY(
            fitted.fitFourCorners({QPointF(10, 10), QPointF(300, 12), QPointF(305, 230), QPointF(8, 228)}));
        source.setCalibration(fitted);
        QVariantMap calibration = fitted.toVariantMap();
        calibration.remove(QStringLiteral("fitted"));
        FtirSettings tracker;
        tracker.threshold = 50;
        QVariantMap trackerMap = tracker.toVariantMap();
        trackerMap.insert(QStringLiteral("threshold"), QStringLiteral("abc"));
        source.setSettings(
            {{QStringLiteral("calibration"), calibration}, {QStringLiteral("tracker"), trackerMap}});
        QCOMPARE(source.errorString(), QStringLiteral("the calibration has no 'fitted'"));
        QVERIFY(source.calibration().isFitted());
        QCOMPARE(source.calibration().homography(), fitted.homography());
        QCOMPARE(source.trackerSettings().threshold, FtirSettings().threshold);
        source.setSettings({{QStringLiteral("tracker"), trackerMap}});
        QCOMPARE(source.errorString(),
                 QStringLiteral("FTIR tracker settings: setting 'threshold' is \"abc\", not a number"));
    }

    // Settings read from a file say which file: a misspelt tracker setting or a group the
    // source does not know is refused naming the file and the key; the rest still applies.
    void settingsFileNamesItsMistakes()
    {
        const QString ini = m_dir.filePath(QStringLiteral("misspelt.ini"));
        FtirSettings tracker;
        QVariantMap trackerMap = tracker.toVariantMap();
        trackerMap.remove(QStringLiteral("threshold"));
        trackerMap.insert(QStringLiteral("treshold"), 44);
        {
            QSettings q(ini, QSettings::IniFormat);
            q.setValue(QStringLiteral("ftir/settings"),
                       QVariantMap{{QStringLiteral("tracker"), trackerMap},
                                   {QStringLiteral("calibraton"), m_calibration.toVariantMap()},
                                   {QStringLiteral("cameraIndex"), 3}});
        }
        const QVariantMap read =
            QSettings(ini, QSettings::IniFormat).value(QStringLiteral("ftir/settings")).toMap();
        FtirSource source;
        FtirSettings before;
        before.threshold = 61;
        source.setTrackerSettings(before);
        QSignalSpy errors(&source, &InputSource::errorOccurred);
        source.setSettings(read, ini);
        QCOMPARE(errors.size(), 2);
        QCOMPARE(errors.at(0).at(0).toString(),
                 ini + QStringLiteral(
                           ": 'calibraton' is not an FTIR setting (they are cameraIndex, videoFile, tracker, "
                           "calibration)"));
        QCOMPARE(errors.at(1).at(0).toString(),
                 ini + QStringLiteral(": FTIR tracker settings: unknown setting 'treshold' (did you mean "
                                      "'threshold'?)"));
        QCOMPARE(source.trackerSettings().threshold, 61); // refused whole
        QCOMPARE(source.cameraIndex(), 3);
        QVERIFY(!source.calibration().isFitted());
        // A calibration from the file carries its name, for the messages about it.
        source.setSettings({{QStringLiteral("calibration"), m_calibration.toVariantMap()}}, ini);
        QCOMPARE(source.calibration().origin(), ini);
    }

    // A fit belongs to the camera resolution it was made at: the source refuses frames of
    // another size, naming the calibration file and both resolutions, and tracks nothing.
    void calibrationFromAnotherCameraIsRefused()
    {
        FtirCalibration vga(QSizeF(640, 480), QSizeF(400, 300));
        QVERIFY(vga.fitFourCorners({QPointF(8, 6), QPointF(632, 12), QPointF(624, 474), QPointF(14, 466)}));
        const QString file = m_dir.filePath(QStringLiteral("vga-calibration.json"));
        QVERIFY2(vga.saveFile(file), qPrintable(vga.errorString()));
        FtirCalibration loaded;
        QVERIFY2(loaded.loadFile(file), qPrintable(loaded.errorString()));
        QCOMPARE(loaded.origin(), file);
        const QString expected =
            file + QStringLiteral(": the calibration is for a 640 x 480 camera, but the camera "
                                  "gives 320 x 240 frames; calibrate again or load a "
                                  "calibration made with this camera");
        QCOMPARE(loaded.checkCamera(QSize(320, 240)), expected);
        QCOMPARE(loaded.checkCamera(QSize(640, 480)), QString());
        QCOMPARE(FtirCalibration(QSizeF(640, 480), QSizeF(400, 300)).checkCamera(QSize(320, 240)),
                 QString()); // unfitted: the whole frame is mapped, whatever its size

        FtirSource source;
        source.setRealTime(false);
        source.setCalibration(loaded);
        source.setVideoFile(m_video); // 320 x 240
        QSignalSpy errors(&source, &InputSource::errorOccurred);
        QSignalSpy contacts(&source, &InputSource::contactReady);
        QSignalSpy finished(&source, &FtirSource::finished);
        QVERIFY(source.start());
        QVERIFY(finished.wait(30000));
        QTRY_COMPARE(errors.size(), 1);
        QCOMPARE(errors.first().at(0).toString(), expected);
        QCOMPARE(contacts.size(), 0);
        QVERIFY(!source.isRunning());
        // The right calibration tracks the same video.
        source.setCalibration(m_calibration);
        finished.clear();
        QVERIFY(source.start());
        QVERIFY(finished.wait(30000));
        QCoreApplication::processEvents();
        QVERIFY(contacts.size() > 0);
        QCOMPARE(errors.size(), 1);
    }

    void featuresOfFootprints()
    {
        const Footprint disc = Footprint::ellipse(QPointF(50, 50), 12.0, 12.0, 0.0, 0.5);
        const FootprintFeatures f = FootprintFeatures::fromFootprint(disc);
        QVERIFY2(std::abs(f.areaMm2 - std::numbers::pi * 36.0) < 8.0, qPrintable(QString::number(f.areaMm2)));
        QVERIFY2(f.roundness > 0.85, qPrintable(QString::number(f.roundness)));
        const Footprint streak = Footprint::ellipse(QPointF(50, 50), 30.0, 3.0, 30.0, 0.5);
        QVERIFY(FootprintFeatures::fromFootprint(streak).roundness < 0.5);
        QCOMPARE(FootprintClassifier().classify(FootprintFeatures::fromFootprint(disc)), ToolHint::Finger);
        QCOMPARE(FootprintClassifier().classify(FootprintFeatures::fromFootprint(streak)), ToolHint::Brush);
    }
};

QTEST_GUILESS_MAIN(TestInputFtir)
#include "test_input_ftir.moc"
