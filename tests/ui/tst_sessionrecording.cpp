// File > Record Session: what an artist does in the window — strokes on a painted frame,
// tool and layer changes, undo, new and duplicated frames, keys and holds, masks, going
// back to an earlier frame — lands in a session file that `underglass-cli replay` (the
// SessionReplayer) turns into the same shot, bit for bit. Changes a session cannot hold end
// the recording with the reason, and the file still replays.
#include <ui/BrushPresetDialog.h>
#include "UiTestUtil.h"

#include <ui/CanvasView.h>
#include <ui/FrameOperations.h>
#include <ui/LayersDock.h>
#include <ui/MainWindow.h>
#include <ui/ProjectSession.h>
#include <ui/SimulationController.h>
#include <ui/ToolsDock.h>

#include <core/FrameSimulation.h>
#include <core/LayerModel.h>
#include <core/LiveSessionRecorder.h>
#include <core/Palette.h>
#include <core/Project.h>
#include <core/SessionReplayer.h>
#include <core/commands/FrameCommands.h>
#include <core/commands/LayerCommands.h>
#include <input/Contact.h>
#include <input/SessionPlayer.h>
#include <input/SessionReader.h>

#include <QAbstractButton>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <csignal>
#ifdef Q_OS_UNIX
#include <sys/resource.h>
#endif

using namespace ug;

class TestSessionRecording : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<ui::MainWindow> m_window;
    QTemporaryDir m_dir;

    core::Project* project() const { return m_window->session()->project(); }
    QUndoStack* stack() const { return project()->undoStack(); }
    ui::CanvasView* canvas() const { return m_window->canvas(); }
    ui::SimulationController* sim() const { return m_window->simulation(); }

    void mouseStroke(QPointF fromMm, QPointF toMm, int steps = 8) { test::mouseStroke(canvas(), fromMm, toMm, steps); }
    bool settle(int index) { return test::settleTo(sim(), stack(), index); }
    QAbstractButton* button(QWidget* in, const QString& name) const { return in->findChild<QAbstractButton*>(name); }

    // LiveSessionRecorder on its own, on a frame of the window's project.
    struct Recorder
    {
        std::unique_ptr<core::FrameSimulation> sim;
        core::LiveSessionRecorder rec;
        core::LiveSessionRecorder::FrameInfo frame;
    };
    void startRecorder(Recorder& r, const QString& path, bool* ok, QString* error)
    {
        const core::Shot& shot = *m_window->session()->shot();
        r.sim =
            std::make_unique<core::FrameSimulation>(project()->settings(), shot, 0, ug::sim::Backend::Cpu, 1);
        r.frame = {shot.frames[0].id, 1, false, {}};
        *ok = r.rec.start(path, *r.sim, r.frame, 1000, error);
    }
    static input::Contact contactAt(input::ContactPhase phase, qint64 t, QPointF mm)
    {
        input::Contact c;
        c.id = 1;
        c.phase = phase;
        c.timeUs = t;
        c.positionMm = mm;
        c.tool = input::ToolHint::Mouse;
        return c;
    }
    static QByteArray contents(const QString& path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }
    static void writeFile(const QString& path, const QByteArray& data)
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(data);
    }

    // Replays `path` headless as the CLI does; empty string or the error.
    static QString replay(const QString& path, std::unique_ptr<core::Project>& out)
    {
        if (qEnvironmentVariableIsSet("UG_KEEP_SESSIONS")) // to look at them
            QFile::copy(path, qEnvironmentVariable("UG_KEEP_SESSIONS") + QLatin1Char('/') + QFileInfo(path).fileName());
        input::SessionHeader header;
        QList<input::SessionEvent> events;
        QString err;
        if (!input::SessionReader::readAll(path, &header, &events, &err))
            return err;
        out = core::SessionReplayer::createProject(header, 1.0, &err);
        if (!out)
            return err;
        core::SessionReplayer r(*out, out->scenes().front().shots.front().id, 0);
        r.setHeader(header);
        input::SessionPlayer player;
        player.setSink(&r);
        player.setEvents(events);
        player.playAll();
        if (r.hasError())
            return r.error();
        r.finish();
        return {};
    }

    // The GUI's shot against the replayed one: frames, marks, layers, masks and paint.
    static void compareShots(const core::Shot& gui, const core::Shot& rep)
    {
        QCOMPARE(rep.frames.size(), gui.frames.size());
        QCOMPARE(rep.layers.size(), gui.layers.size());
        for (std::size_t l = 0; l < gui.layers.size(); ++l) {
            const core::Layer& a = gui.layers[l];
            const core::Layer& b = rep.layers[l];
            QCOMPARE(b.name, a.name);
            QCOMPARE(b.medium, a.medium);
            QCOMPARE(b.opacity, a.opacity);
            QCOMPARE(b.visible, a.visible);
            QCOMPARE(b.maskEnabled, a.maskEnabled);
            QVERIFY(b.pigmentSlots == a.pigmentSlots);
            QVERIFY2(b.mask == a.mask, qPrintable(QStringLiteral("mask of layer %1").arg(l)));
        }
        for (std::size_t f = 0; f < gui.frames.size(); ++f) {
            const core::Frame& a = gui.frames[f];
            const core::Frame& b = rep.frames[f];
            QCOMPARE(b.hold, a.hold);
            QCOMPARE(b.isKey, a.isKey);
            QCOMPARE(b.keyLabel, a.keyLabel);
            for (std::size_t l = 0; l < gui.layers.size(); ++l)
                QVERIFY2(b.canvases[l] == a.canvases[l],
                         qPrintable(QStringLiteral("frame %1 layer %2 differs").arg(f + 1).arg(l + 1)));
        }
    }

    // Stops the paint moving, so what the window holds is final, then stops recording.
    void stopAndCommit()
    {
        sim()->setRunning(false);
        QVERIFY(sim()->waitForIdle());
        QVERIFY(m_window->stopSessionRecording());
        QVERIFY(sim()->commitLive());
    }

private Q_SLOTS:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_window = std::make_unique<ui::MainWindow>();
        m_window->resize(1300, 850);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        core::ProjectSettings s;
        s.name = QStringLiteral("recorded");
        s.geometry = sim::CanvasGeometry{192, 128, 60.0, 40.0};
        s.palette = core::Palette::defaultPalette();
        m_window->setProject(core::Project::create(s, 1, 1, 1, 2));
        QVERIFY(sim()->waitForIdle());
        m_window->toolsDock()->setActiveTool(core::ToolId::Brush);
        core::ToolSettings brush = core::ToolSettings::defaultsFor(core::ToolId::Brush);
        brush.sizeMm = 5.0;
        brush.load = 1.0;
        m_window->toolsDock()->setSettings(core::ToolId::Brush, brush);
    }

    void cleanup()
    {
        if (project())
            stack()->setClean();
        m_window->close();
        m_window.reset();
    }

    void wholeSessionReplaysToTheSameShot()
    {
        // Paint before the recording starts: the file must carry it.
        mouseStroke({8, 10}, {40, 14});
        QVERIFY(settle(1));

        const QString path = m_dir.filePath(QStringLiteral("take1.ugsession"));
        QVERIFY(m_window->startSessionRecording(path));
        QVERIFY(m_window->action(QStringLiteral("actionRecordSession"))->isChecked());
        QVERIFY(QFile::exists(path + QStringLiteral(".part")));
        int steps = stack()->index();

        // A stroke, a size change, a stroke on the other layer, an undo of it.
        mouseStroke({10, 25}, {50, 30});
        QVERIFY(settle(++steps));
        core::ToolSettings brush = m_window->toolsDock()->settings(core::ToolId::Brush);
        brush.sizeMm = 3.0;
        brush.pigment = 5;
        m_window->toolsDock()->setSettings(core::ToolId::Brush, brush);
        const core::Shot* shot = m_window->session()->shot();
        m_window->session()->setActiveLayer(shot->layers[1].id);
        mouseStroke({20, 5}, {20, 35});
        QVERIFY(settle(++steps));
        m_window->action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(settle(--steps));
        mouseStroke({30, 5}, {45, 35});
        QVERIFY(settle(++steps));
        QTest::qWait(150); // the paint flows a little

        // Next frame from this one; push the paint with the finger.
        m_window->frameOperations()->newFrameFromThis();
        QVERIFY(settle(++steps));
        m_window->toolsDock()->setActiveTool(core::ToolId::Finger);
        mouseStroke({12, 26}, {22, 28});
        QVERIFY(settle(++steps));

        // A new layer on top, painted, with a lower opacity; a key and a hold.
        QTest::mouseClick(button(m_window->layersDock(), QStringLiteral("addLayer")), Qt::LeftButton);
        QVERIFY(sim()->waitForIdle());
        steps = stack()->index();
        m_window->toolsDock()->setActiveTool(core::ToolId::Brush);
        mouseStroke({5, 30}, {55, 32});
        QVERIFY(settle(++steps));
        core::Layer top = *m_window->session()->activeLayer();
        top.opacity = 0.6f;
        top.name = QStringLiteral("Glaze");
        stack()->push(new core::SetLayerCommand(project(), m_window->session()->shotId(), top, QStringLiteral("glaze")));
        m_window->frameOperations()->toggleKey();
        m_window->frameOperations()->setHold(2);
        QVERIFY(sim()->waitForIdle());

        // A duplicate (we stay), a blank frame we go to and paint, then back to the first.
        m_window->frameOperations()->duplicateFrame();
        m_window->frameOperations()->newBlankFrame();
        QVERIFY(sim()->waitForIdle());
        steps = stack()->index();
        mouseStroke({10, 10}, {50, 10});
        QVERIFY(settle(++steps));
        m_window->frameOperations()->goToFrame(0);
        QVERIFY(sim()->waitForIdle());
        mouseStroke({10, 35}, {30, 20});
        QVERIFY(settle(++steps));
        m_window->frameOperations()->goToFrame(3);
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(100);

        stopAndCommit();
        QVERIFY(QFile::exists(path));
        QVERIFY(!QFile::exists(path + QStringLiteral(".part")));
        QVERIFY(!m_window->action(QStringLiteral("actionRecordSession"))->isChecked());

        std::unique_ptr<core::Project> replayed;
        const QString err = replay(path, replayed);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        QCOMPARE(m_window->session()->shot()->frames.size(), std::size_t(4));
        compareShots(*m_window->session()->shot(), replayed->scenes().front().shots.front());
        if (QTest::currentTestFailed())
            return;
    }

    void undoOfAFrameAndALayerIsRecorded()
    {
        const QString path = m_dir.filePath(QStringLiteral("take2.ugsession"));
        QVERIFY(m_window->startSessionRecording(path));
        mouseStroke({10, 20}, {40, 20});
        QVERIFY(settle(1));
        m_window->frameOperations()->newFrameFromThis();
        QVERIFY(settle(2));
        mouseStroke({10, 30}, {40, 30});
        QVERIFY(settle(3));
        QTest::mouseClick(button(m_window->layersDock(), QStringLiteral("addLayer")), Qt::LeftButton);
        QVERIFY(settle(4));
        // Back through the layer, the stroke and the frame: the History view's kind of undo.
        stack()->setIndex(1);
        QVERIFY(sim()->waitForIdle());
        mouseStroke({20, 5}, {25, 35});
        QVERIFY(settle(2));
        stopAndCommit();
        std::unique_ptr<core::Project> replayed;
        const QString err = replay(path, replayed);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        compareShots(*m_window->session()->shot(), replayed->scenes().front().shots.front());
    }

    void unrecordableChangeEndsTheRecording()
    {
        // A frame made before the recording began is outside it: selecting it ends the recording.
        m_window->frameOperations()->newFrameFromThis();
        QVERIFY(sim()->waitForIdle());
        const QString path = m_dir.filePath(QStringLiteral("take3.ugsession"));
        QVERIFY(m_window->startSessionRecording(path));
        mouseStroke({10, 20}, {40, 20});
        QVERIFY(sim()->waitForIdle());
        QSignalSpy stopped(sim(), &ui::SimulationController::sessionRecordingStopped);
        m_window->frameOperations()->goToFrame(0);
        QVERIFY(sim()->waitForIdle());
        QTRY_COMPARE(stopped.count(), 1);
        QVERIFY(stopped.at(0).at(1).toString().contains(QStringLiteral("frame 1")));
        QVERIFY(!m_window->action(QStringLiteral("actionRecordSession"))->isChecked());
        QVERIFY(QFile::exists(path));
        std::unique_ptr<core::Project> replayed;
        const QString err = replay(path, replayed);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        QCOMPARE(replayed->scenes().front().shots.front().frames.size(), std::size_t(1));
    }

    // The brush's preset, its load between strokes, reload and clean, and edited presets go
    // through the tools dock and the brush dialog into the worker, the document and the file.
    void brushControlsAreRecorded()
    {
        ui::ToolsDock* tools = m_window->toolsDock();
        auto* box = tools->findChild<QWidget*>(QStringLiteral("brushBox"));
        QVERIFY(box && box->isVisibleTo(tools));
        auto* presets = tools->findChild<QComboBox*>(QStringLiteral("brushPreset"));
        QCOMPARE(presets->count(), 7);
        QCOMPARE(presets->itemText(6), ui::ToolsDock::brushDisplayName(QStringLiteral("knife")));

        const QString path = m_dir.filePath(QStringLiteral("take4.ugsession"));
        QVERIFY(m_window->startSessionRecording(path));
        presets->setCurrentIndex(1); // flat
        Q_EMIT presets->activated(1);
        QCOMPARE(tools->activeBrush(), 1);
        tools->findChild<QCheckBox*>(QStringLiteral("keepBrushLoad"))->setChecked(true);
        mouseStroke({10, 20}, {45, 22});
        QVERIFY(settle(1));
        mouseStroke({10, 30}, {45, 30}); // with what the first stroke left on the brush
        QVERIFY(settle(2));
        QTest::mouseClick(tools->findChild<QPushButton*>(QStringLiteral("cleanBrush")), Qt::LeftButton);
        mouseStroke({20, 10}, {20, 35}); // a clean brush drags the wet paint
        QVERIFY(settle(3));
        QTest::mouseClick(tools->findChild<QPushButton*>(QStringLiteral("reloadBrush")), Qt::LeftButton);

        // A new preset from the dialog, one undo step; the dock lists it.
        ui::BrushPresetDialog dialog(project()->settings().brushPresets, m_window.get());
        dialog.selectPreset(4);
        dialog.addPreset();
        QCOMPARE(dialog.presets().size(), std::size_t(8));
        QCOMPARE(dialog.presets()[5].name, std::string("rigger 2"));
        auto* name = dialog.findChild<QLineEdit*>(QStringLiteral("brushName"));
        name->setText(QStringLiteral("rigger"));
        Q_EMIT name->textEdited(name->text());
        QVERIFY(dialog.problem().contains(QStringLiteral("rigger"))); // two of that name
        name->setText(QStringLiteral("liner"));
        Q_EMIT name->textEdited(name->text());
        dialog.findChild<QDoubleSpinBox*>(QStringLiteral("brushLength"))->setValue(25.0);
        QVERIFY2(dialog.problem().isEmpty(), qPrintable(dialog.problem()));
        if (qEnvironmentVariableIsSet("UG_SHOT_DIR")) { // for the user guide
            dialog.show();
            QVERIFY(QTest::qWaitForWindowExposed(&dialog));
            dialog.grab().save(qEnvironmentVariable("UG_SHOT_DIR") + QStringLiteral("/brushes.png"));
            tools->grab().save(qEnvironmentVariable("UG_SHOT_DIR") + QStringLiteral("/tools-dock.png"));
            dialog.hide();
        }
        QVERIFY(m_window->applyBrushPresets(dialog.presets()));
        QVERIFY(settle(4));
        QCOMPARE(presets->count(), 8);
        QCOMPARE(presets->itemText(5), QStringLiteral("liner"));
        QCOMPARE(project()->settings().brushPresets[5].lengthMm, 25.0);
        presets->setCurrentIndex(5);
        Q_EMIT presets->activated(5);
        mouseStroke({5, 35}, {50, 5});
        QVERIFY(settle(5));
        stopAndCommit();

        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        for (const char* type : {"\"brush.select\"", "\"brush.keep\"", "\"brush.clean\"", "\"brush.reload\"", "\"brush.presets\""})
            QVERIFY2(text.contains(type), type);
        std::unique_ptr<core::Project> replayed;
        const QString err = replay(path, replayed);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        QVERIFY(replayed->settings().brushPresets == project()->settings().brushPresets);
        compareShots(*m_window->session()->shot(), replayed->scenes().front().shots.front());
    }

    // A contact the writer refuses (far off the canvas) ends the recording with the reason;
    // the stroke gets its up, and the file replaces the old recording whole and replays.
    // A stroke dragged and released far past the canvas (more than the margin a recording
    // holds): neither the paint nor the recording sees the samples out there, the stroke ends
    // where it last was in reach, the recording goes on and replays to the same shot.
    void strokeDraggedFarOffTheCanvasReplays()
    {
        const QString path = m_dir.filePath(QStringLiteral("offcanvas.ugsession"));
        QVERIFY(m_window->startSessionRecording(path));
        const int steps = stack()->index();
        mouseStroke({20, 20}, {200, 20}, 12); // the canvas is 60 mm wide
        QVERIFY(settle(steps + 1));
        mouseStroke({-150, 30}, {30, 30}, 12); // pressed far outside, comes in
        QVERIFY(settle(steps + 2));
        QVERIFY(m_window->action(QStringLiteral("actionRecordSession"))->isChecked());
        stopAndCommit();
        std::unique_ptr<core::Project> replayed;
        const QString err = replay(path, replayed);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        compareShots(*m_window->session()->shot(), replayed->scenes().front().shots.front());
    }

    void refusedContactEndsTheRecording()
    {
        const QString path = m_dir.filePath(QStringLiteral("refused.ugsession"));
        writeFile(path, "an older recording\n");
        Recorder r;
        bool ok = false;
        QString error;
        startRecorder(r, path, &ok, &error);
        QVERIFY2(ok, qPrintable(error));
        r.rec.contact(contactAt(input::ContactPhase::Down, 2000, {10, 10}));
        r.rec.contact(contactAt(input::ContactPhase::Move, 3000, {12, 10}));
        QVERIFY(r.rec.isOpen());
        r.rec.contact(contactAt(input::ContactPhase::Move, 4000, {5000, 10}));
        QVERIFY(!r.rec.isOpen());
        QCOMPARE(r.rec.stopReason(),
                 QStringLiteral("the recording ended where a contact could not be recorded: "
                                "contact 1 at 4000 us: position (5000, 10) mm is far outside "
                                "the 60 x 40 mm canvas"));
        QVERIFY(!QFile::exists(path + QStringLiteral(".part")));
        input::SessionHeader header;
        QList<input::SessionEvent> events;
        QVERIFY2(input::SessionReader::readAll(path, &header, &events, &error), qPrintable(error));
        QCOMPARE(events.last().kind, input::SessionEvent::Kind::Contact);
        QCOMPARE(events.last().contact.phase, input::ContactPhase::Up);
        QCOMPARE(events.last().contact.positionMm, QPointF(12, 10));
        QVERIFY(!r.rec.finish(nullptr, {}, {}, &error));
        QCOMPARE(error, r.rec.stopReason());
    }

    // Stopping with a contact still down ends its stroke there: the file replays.
    void finishEndsContactsStillDown()
    {
        const QString path = m_dir.filePath(QStringLiteral("down.ugsession"));
        Recorder r;
        bool ok = false;
        QString error;
        startRecorder(r, path, &ok, &error);
        QVERIFY2(ok, qPrintable(error));
        r.rec.contact(contactAt(input::ContactPhase::Down, 2000, {10, 10}));
        r.rec.contact(contactAt(input::ContactPhase::Move, 3000, {11, 12}));
        QVERIFY2(r.rec.finish(r.sim.get(), {r.frame}, {}, &error), qPrintable(error));
        QList<input::SessionEvent> events;
        QVERIFY2(input::SessionReader::readAll(path, nullptr, &events, &error), qPrintable(error));
        QCOMPARE(events.last().contact.phase, input::ContactPhase::Up);
        QCOMPARE(events.last().contact.positionMm, QPointF(11, 12));
    }

    // A recording that cannot be written keeps its .part and leaves the old file alone; the
    // .part, cut short inside its last line, is refused by the reader, which says so.
    void failedWriteKeepsTheOldRecording()
    {
#ifdef Q_OS_UNIX
        const QString path = m_dir.filePath(QStringLiteral("full.ugsession"));
        const QByteArray old = "the good recording\n";
        writeFile(path, old);
        Recorder r;
        bool ok = false;
        QString error;
        startRecorder(r, path, &ok, &error);
        QVERIFY2(ok, qPrintable(error));
        r.rec.contact(contactAt(input::ContactPhase::Down, 2000, {10, 10}));
        const QString part = path + QStringLiteral(".part");
        const qint64 written = QFileInfo(part).size();
        // The disk fills up 40 bytes into the next line.
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit before{};
        QCOMPARE(getrlimit(RLIMIT_FSIZE, &before), 0);
        rlimit full = before;
        full.rlim_cur = rlim_t(written + 40);
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &full), 0);
        for (int i = 1; i <= 3 && r.rec.isOpen(); ++i)
            r.rec.contact(contactAt(input::ContactPhase::Move, 2000 + i * 1000, {10.0 + i, 10}));
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &before), 0);
        QVERIFY(!r.rec.isOpen());
        QVERIFY2(r.rec.stopReason().startsWith(QStringLiteral("cannot write '%1'").arg(part)),
                 qPrintable(r.rec.stopReason()));
        QVERIFY2(
            r.rec.stopReason().endsWith(QStringLiteral("(the recording could not be written: it is cut short "
                                                       "in '%1', and '%2' was left as it was)")
                                            .arg(part, path)),
            qPrintable(r.rec.stopReason()));
        QCOMPARE(contents(path), old);
        QVERIFY(QFile::exists(part));
        QList<input::SessionEvent> events;
        QVERIFY(!input::SessionReader::readAll(part, nullptr, &events, &error));
        const int lines = int(contents(part).count('\n'));
        QCOMPARE(error,
                 QStringLiteral("%1:%2: the file is cut short: it ends inside this line (the last complete "
                                "line is %3)")
                     .arg(part)
                     .arg(lines + 1)
                     .arg(lines));
        QVERIFY(!r.rec.finish(nullptr, {}, {}, &error));
#else
        QSKIP("fills the disk with RLIMIT_FSIZE");
#endif
    }

    void unwritableFileIsRefused()
    {
        const QString path = m_dir.filePath(QStringLiteral("no/such/dir/take.ugsession"));
        QVERIFY(!m_window->startSessionRecording(path));
        QVERIFY(!sim()->isRecordingSession());
        QVERIFY(!m_window->action(QStringLiteral("actionRecordSession"))->isChecked());
    }
};

UG_UI_TEST_MAIN(TestSessionRecording, "tst_sessionrecording")

#include "tst_sessionrecording.moc"
