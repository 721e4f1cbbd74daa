// The simulation backend in the window: the GL one runs interaction on the worker thread
// (on a surface the GUI thread lends it), strokes paint through it, and a session recorded
// on it replays to the same paint on the GL backend headless; Automatic keeps a software
// renderer off it and says why, in the status bar; the CPU one is always there.
#include "UiTestUtil.h"

#include <ui/CanvasView.h>
#include <ui/MainWindow.h>
#include <ui/ProjectSession.h>
#include <ui/SimulationController.h>
#include <ui/ToolsDock.h>

#include <core/Palette.h>
#include <core/Project.h>
#include <core/SessionReplayer.h>
#include <input/SessionPlayer.h>
#include <input/SessionReader.h>
#include <sim/gl/GlBackend.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace ug;

class TestBackend : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<ui::MainWindow> m_window;
    QTemporaryDir m_dir;

    core::Project* project() const { return m_window->session()->project(); }
    ui::SimulationController* sim() const { return m_window->simulation(); }
    void mouseStroke(QPointF a, QPointF b, int steps = 8) { test::mouseStroke(m_window->canvas(), a, b, steps); }
    // GL on a software renderer shares the cores with everything else: allow it time.
    bool settle(int index) { return test::settleTo(sim(), project()->undoStack(), index, 60000); }
    QString backendLabel() const { return m_window->findChild<QLabel*>(QStringLiteral("statusBackend"))->text(); }
    bool waitForBackend(const QString& prefix)
    {
        QElapsedTimer t;
        t.start();
        while (!sim()->backendName().startsWith(prefix) && t.elapsed() < 60000)
            QTest::qWait(20);
        return sim()->waitForIdle(60000) && sim()->backendName().startsWith(prefix);
    }

private Q_SLOTS:
    void initTestCase()
    {
        std::string why;
        if (!sim::gl::registerGlBackend(&why))
            QSKIP(qPrintable(QStringLiteral("no GL 4.3 compute here: %1").arg(QString::fromStdString(why))));
    }

    void init()
    {
        m_window = std::make_unique<ui::MainWindow>();
        m_window->resize(1300, 850);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        core::ProjectSettings s;
        s.geometry = sim::CanvasGeometry{192, 128, 60.0, 40.0};
        s.palette = core::Palette::defaultPalette();
        m_window->setProject(core::Project::create(s, 1, 1, 1, 1));
        QVERIFY(sim()->waitForIdle(60000));
        m_window->toolsDock()->setActiveTool(core::ToolId::Brush);
    }

    void cleanup()
    {
        if (project())
            project()->undoStack()->setClean();
        m_window->close();
        m_window.reset();
    }

    void glPaintsAndReplaysOnGl()
    {
        m_window->setBackendChoice(ui::SimulationController::BackendChoice::Gl);
        QVERIFY2(waitForBackend(QStringLiteral("gl")), qPrintable(sim()->backendName() + QStringLiteral(": ") + sim()->backendReason()));
        QVERIFY(sim()->backendReason().isEmpty());
        QTRY_VERIFY(backendLabel().contains(QStringLiteral("gl")));
        QVERIFY(m_window->action(QStringLiteral("actionBackend-gl"))->isChecked());

        const QString path = m_dir.filePath(QStringLiteral("gl.ugsession"));
        QVERIFY(m_window->startSessionRecording(path));
        mouseStroke({10, 20}, {50, 24});
        QVERIFY(settle(1));
        QTest::qWait(200); // the paint flows on the GPU
        sim()->setRunning(false);
        QVERIFY(sim()->waitForIdle(60000));
        QVERIFY(m_window->stopSessionRecording());
        QVERIFY(sim()->commitLive());
        const core::Shot& gui = *m_window->session()->shot();
        const sim::CanvasState& painted = gui.frames[0].canvases[0];
        QVERIFY(painted.totalSuspended(0) + painted.totalDeposited(0) > 0.0);

        // The same session replayed on the GL backend: the same paint.
        input::SessionHeader header;
        QList<input::SessionEvent> events;
        QString err;
        QVERIFY2(input::SessionReader::readAll(path, &header, &events, &err), qPrintable(err));
        auto replayed = core::SessionReplayer::createProject(header, 1.0, &err);
        QVERIFY2(replayed, qPrintable(err));
        core::SessionReplayer r(*replayed, replayed->scenes()[0].shots[0].id, 0, sim::Backend::Gl);
        r.setHeader(header);
        input::SessionPlayer player;
        player.setSink(&r);
        player.setEvents(events);
        player.playAll();
        QVERIFY2(!r.hasError(), qPrintable(r.error()));
        r.finish();
        const sim::CanvasState& again = replayed->scenes()[0].shots[0].frames[0].canvases[0];
        QCOMPARE(again.total(sim::Channel::Water), painted.total(sim::Channel::Water));
        QCOMPARE(again.totalSuspended(0), painted.totalSuspended(0));
        QVERIFY(again == painted);
    }

    void automaticKeepsSoftwareRenderersOff()
    {
        const QString renderer = QString::fromStdString(sim::gl::glRenderer());
        m_window->setBackendChoice(ui::SimulationController::BackendChoice::Cpu);
        QVERIFY(waitForBackend(QStringLiteral("cpu")));
        QSignalSpy changed(sim(), &ui::SimulationController::backendChanged);
        m_window->setBackendChoice(ui::SimulationController::BackendChoice::Auto);
        QTRY_VERIFY(changed.count() >= 1);
        QVERIFY(sim()->waitForIdle(60000));
        if (sim::gl::isSoftwareRenderer(renderer.toStdString())) {
            QVERIFY(sim()->backendName().startsWith(QStringLiteral("cpu")));
            QVERIFY2(sim()->backendReason().contains(renderer), qPrintable(sim()->backendReason()));
            QVERIFY(m_window->findChild<QLabel*>(QStringLiteral("statusBackend"))->toolTip().contains(renderer));
        } else {
            QVERIFY(sim()->backendName().startsWith(QStringLiteral("gl")));
        }
        // And back to the reference, which always works; a stroke still paints.
        m_window->setBackendChoice(ui::SimulationController::BackendChoice::Cpu);
        QVERIFY(waitForBackend(QStringLiteral("cpu")));
        QVERIFY(sim()->backendReason().isEmpty());
        mouseStroke({10, 10}, {30, 30}, 5);
        QVERIFY(settle(1));
    }
};

UG_UI_TEST_MAIN(TestBackend, "tst_backend")

#include "tst_backend.moc"
