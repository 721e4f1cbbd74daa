// Input > Camera Table: the FTIR source in the window. A recorded infrared video played as
// the table's camera pushes the paint through the same router as the mouse (one undo step
// per touch), and the four-corner calibration done on the glass fits the homography the
// source then uses; a missing video is refused with its name.
#include "../input/SyntheticFtirScene.h"
#include "UiTestUtil.h"

#include <ui/CameraTableDialog.h>
#include <ui/CanvasView.h>
#include <ui/MainWindow.h>
#include <ui/ProjectSession.h>
#include <ui/SimulationController.h>
#include <ui/ToolsDock.h>

#include <core/Palette.h>
#include <core/Project.h>
#include <ftir/FtirSource.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

using namespace ug;

class TestCameraTable : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<ui::MainWindow> m_window;
    QTemporaryDir m_dir;

    core::Project* project() const { return m_window->session()->project(); }
    ui::SimulationController* sim() const { return m_window->simulation(); }

    // Four held touches at the canvas corners as the camera sees them (a 320x240 frame, the
    // canvas seen from 40,30 to 280,210), each held 25 frames, with gaps between.
    QString cornerVideo()
    {
        const QString path = m_dir.filePath(QStringLiteral("corners.mkv"));
        cv::VideoWriter w(path.toStdString(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30.0,
                          cv::Size(320, 240), false);
        if (!w.isOpened())
            return {};
        const cv::Point corners[4] = {{40, 30}, {280, 30}, {280, 210}, {40, 210}};
        cv::Mat f(240, 320, CV_8UC1);
        auto frame = [&](const cv::Point* at) {
            f.setTo(cv::Scalar(8));
            if (at)
                cv::circle(f, *at, 6, cv::Scalar(230), cv::FILLED, cv::LINE_AA);
            w.write(f);
        };
        for (int i = 0; i < 10; ++i)
            frame(nullptr);
        for (const cv::Point& c : corners) {
            for (int i = 0; i < 25; ++i)
                frame(&c);
            for (int i = 0; i < 8; ++i)
                frame(nullptr);
        }
        return path;
    }

private Q_SLOTS:
    void init()
    {
        m_window = std::make_unique<ui::MainWindow>();
        m_window->resize(1300, 850);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        core::ProjectSettings s;
        s.geometry = sim::CanvasGeometry{240, 180, 64.0, 48.0};
        s.palette = core::Palette::defaultPalette();
        m_window->setProject(core::Project::create(s, 1, 1, 1, 1));
        QVERIFY(sim()->waitForIdle());
        QVERIFY(m_window->ftirSource());
        m_window->ftirSource()->setRealTime(false);
    }

    void cleanup()
    {
        if (m_window->ftirSource())
            m_window->ftirSource()->stop();
        if (project())
            project()->undoStack()->setClean();
        m_window->close();
        m_window.reset();
    }

    void recordedTablePushesPaint()
    {
        // Paint to push: a wet wash across the middle.
        m_window->toolsDock()->setActiveTool(core::ToolId::Brush);
        core::ToolSettings b = core::ToolSettings::defaultsFor(core::ToolId::Brush);
        b.sizeMm = 12.0;
        b.load = 1.0;
        m_window->toolsDock()->setSettings(core::ToolId::Brush, b);
        for (int row = 0; row < 5; ++row)
            test::mouseStroke(m_window->canvas(), {4.0, 8.0 + row * 8.0}, {60.0, 8.0 + row * 8.0}, 10);
        QVERIFY(sim()->waitForIdle());
        QTRY_COMPARE(project()->undoStack()->index(), 5);
        m_window->toolsDock()->setActiveTool(core::ToolId::Finger);
        QVERIFY(sim()->waitForIdle());
        const sim::CanvasState before = *project()->canvas(m_window->session()->shotId(), m_window->session()->frameId(),
                                                           m_window->session()->activeLayerId());

        const input::test::SyntheticFtirScene scene(320, 240, 75, 30.0, 3);
        const QString video = m_dir.filePath(QStringLiteral("table.mkv"));
        QString err;
        QVERIFY2(scene.writeVideo(video, &err), qPrintable(err));
        ui::CameraTableDialog* dialog = m_window->cameraTable();
        QVERIFY(dialog);
        m_window->action(QStringLiteral("actionCameraTable"))->trigger();
        QVERIFY(dialog->isVisible());
        QSignalSpy contacts(m_window->ftirSource(), &input::InputSource::contactReady);
        QSignalSpy finished(m_window->ftirSource(), &input::FtirSource::finished);
        dialog->useVideoFile(video);
        QVERIFY2(dialog->start(), qPrintable(dialog->statusText()));
        QVERIFY(finished.wait(30000));
        QVERIFY(sim()->waitForIdle());
        QVERIFY(contacts.count() > 20);
        // Every touch that lifted is an undo step; the paint moved.
        QTRY_VERIFY_WITH_TIMEOUT(project()->undoStack()->index() > 5, 5000);
        QVERIFY(sim()->commitLive());
        const sim::CanvasState& after = *project()->canvas(m_window->session()->shotId(), m_window->session()->frameId(),
                                                           m_window->session()->activeLayerId());
        QVERIFY(!(after == before));
        QVERIFY(dialog->statusText().contains(QStringLiteral("touch")));
        if (qEnvironmentVariableIsSet("UG_SHOT_DIR")) // for the user guide
            dialog->grab().save(qEnvironmentVariable("UG_SHOT_DIR") + QStringLiteral("/camera-table.png"));
    }

    void cornersCalibrateTheTable()
    {
        const QString video = cornerVideo();
        QVERIFY(!video.isEmpty());
        ui::CameraTableDialog* dialog = m_window->cameraTable();
        dialog->useVideoFile(video);
        QSignalSpy finished(m_window->ftirSource(), &input::FtirSource::finished);
        dialog->startCalibration();
        QVERIFY(dialog->isCalibrating());
        QVERIFY(finished.wait(30000));
        QTRY_VERIFY(!dialog->isCalibrating());
        const input::FtirCalibration c = m_window->ftirSource()->calibration();
        QVERIFY2(c.isFitted(), qPrintable(dialog->statusText()));
        const QPointF centre = c.toCanvas(QPointF(160, 120));
        QVERIFY2(std::abs(centre.x() - 32.0) < 1.0 && std::abs(centre.y() - 24.0) < 1.0,
                 qPrintable(QStringLiteral("%1, %2").arg(centre.x()).arg(centre.y())));
        const QPointF corner = c.toCanvas(QPointF(280, 210));
        QVERIFY(std::abs(corner.x() - 64.0) < 1.0 && std::abs(corner.y() - 48.0) < 1.0);
        // Kept for the next start.
        input::FtirSource other;
        ui::CameraTableDialog::restoreSettings(&other);
        QVERIFY(other.calibration().isFitted());
    }

    // Load… names the file once in its errors (the calibration's own message names it); a
    // calibration from another camera resolution is refused when the table starts, naming
    // the file and both resolutions, and no touch reaches the canvas through it.
    void calibrationErrorsNameTheFileOnce()
    {
        ui::CameraTableDialog* dialog = m_window->cameraTable();
        const QString broken = m_dir.filePath(QStringLiteral("broken-calibration.json"));
        {
            QFile f(broken);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{");
        }
        QVERIFY(!dialog->loadCalibrationFile(broken));
        QCOMPARE(dialog->statusText().count(QStringLiteral("broken-calibration.json")), 1);
        QVERIFY(dialog->statusText().startsWith(broken + QStringLiteral(": not a JSON calibration")));

        input::FtirCalibration vga(QSizeF(640, 480), QSizeF(64.0, 48.0));
        QVERIFY(vga.fitFourCorners({QPointF(8, 6), QPointF(632, 12), QPointF(624, 474), QPointF(14, 466)}));
        const QString file = m_dir.filePath(QStringLiteral("vga-calibration.json"));
        QVERIFY(vga.saveFile(file));
        QVERIFY2(dialog->loadCalibrationFile(file), qPrintable(dialog->statusText()));
        const QString video = cornerVideo(); // 320 x 240
        QVERIFY(!video.isEmpty());
        QSignalSpy contacts(m_window->ftirSource(), &input::InputSource::contactReady);
        QSignalSpy finished(m_window->ftirSource(), &input::FtirSource::finished);
        dialog->useVideoFile(video);
        QVERIFY2(dialog->start(), qPrintable(dialog->statusText()));
        QVERIFY(finished.wait(30000));
        QTRY_VERIFY(dialog->statusText().contains(QStringLiteral("640 x 480")));
        QVERIFY2(dialog->statusText().contains(QStringLiteral("320 x 240")),
                 qPrintable(dialog->statusText()));
        QCOMPARE(dialog->statusText().count(QStringLiteral("vga-calibration.json")), 1);
        QCOMPARE(contacts.size(), 0);
        m_window->ftirSource()->setCalibration(input::FtirCalibration(QSizeF(320, 240), QSizeF(64.0, 48.0)));
        ui::CameraTableDialog::saveSettings(m_window->ftirSource());
    }

    void missingVideoIsRefused()
    {
        ui::CameraTableDialog* dialog = m_window->cameraTable();
        dialog->useVideoFile(m_dir.filePath(QStringLiteral("nothing.mkv")));
        QVERIFY(!dialog->start());
        QVERIFY(dialog->statusText().contains(QStringLiteral("nothing.mkv")));
        QVERIFY(!m_window->ftirSource()->isRunning());
    }
};

UG_UI_TEST_MAIN(TestCameraTable, "tst_cameratable")

#include "tst_cameratable.moc"
