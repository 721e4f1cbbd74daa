// A frame's recorded input, made through the real window, replays on the frame before it to
// the frame bit for bit whatever the animator did meanwhile: undo from another frame, a kept
// rehearsal undone, a stamp, a recording continued from an earlier run, a lock or a tool
// changed in a discarded rehearsal, a store or a frame change in the middle of a stroke, a
// store mid-visit. And a re-run never replaces paint its recordings cannot make (a frame
// painted out of place, layers reordered since).
#include "TimelineHarness.h"

using namespace ug;
using core::TimelineModel;

class TestRecordings : public test::TimelineHarness
{
    Q_OBJECT

    // Replays frame `k`'s recording on frame k-1's canvases and says whether it gives frame k.
    bool replaysToItself(int k, QString* err = nullptr)
    {
        std::vector<core::Layer> layers = shot().layers;
        std::vector<sim::CanvasState> states = shot().frames[std::size_t(k - 1)].canvases;
        QString e;
        if (!core::Resimulator::replayFrame(project()->settings(), layers, states,
                                            shot().frames[std::size_t(k)].recordedInput, &e)) {
            qWarning("replay failed: %s", qPrintable(e));
            if (err) *err = e;
            return false;
        }
        return states == shot().frames[std::size_t(k)].canvases;
    }
    // Frame 1 painted, frame 2 made from it (recording), paused.
    void twoFrames()
    {
        mouseStroke({15, 25}, {65, 35});
        QVERIFY(waitForSteps(1));
        act("actionPauseSimulation")->trigger();
        QVERIFY(sim()->waitForIdle());
        act("actionNewFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(sim()->isRecording());
    }

    void checkUndoOfAnotherFramesStroke(bool trigger)
    {
        twoFrames();
        const int n = stack()->count();
        mouseStroke({10, 20}, {60, 20});
        QVERIFY(waitForSteps(n + 1));
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY(replaysToItself(1));
        if (trigger) { act("actionUndo")->trigger(); } // frame 2's stroke, from frame 1
        QVERIFY(sim()->waitForIdle());
        act("actionNextFrame")->trigger();
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY2(replaysToItself(1), "frame 2's recording still paints the undone stroke");
    }
    void checkKeptRehearsalUndone(bool trigger)
    {
        twoFrames();
        const int n = stack()->count();
        mouseStroke({10, 50}, {60, 50});
        QVERIFY(waitForSteps(n + 1));
        act("actionRehearse")->trigger();
        mouseStroke({10, 20}, {60, 30});
        mouseStroke({10, 40}, {60, 40});
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(100);
        act("actionKeepRehearsal")->trigger();
        QVERIFY(waitForSteps(n + 2));
        if (trigger) act("actionUndo")->trigger();
        QVERIFY(sim()->waitForIdle());
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY2(replaysToItself(1), "replay undid one rehearsed stroke, live undid the rehearsal");
    }
    void checkStampOnRecordedFrame(bool trigger)
    {
        ui::PaintLibraryDock* lib = m_window->paintLibraryDock();
        mouseStroke({10, 10}, {40, 40}, 8);
        QVERIFY(waitForSteps(1));
        QString error;
        QVERIFY2(lib->saveActiveLayer(QStringLiteral("reviewwash"), &error), qPrintable(error));
        act("actionPauseSimulation")->trigger();
        act("actionNewFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY(sim()->isRecording());
        mouseStroke({10, 50}, {60, 50});
        QVERIFY(waitForSteps(3));
        if (trigger) { QVERIFY2(lib->stampIntoActiveLayer(QStringLiteral("reviewwash"), &error), qPrintable(error)); }
        QVERIFY(sim()->waitForIdle());
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY2(replaysToItself(1), "the stamp is not in the recording");
    }
    void checkTimesOfAnEarlierRun(bool trigger)
    {
        twoFrames();
        mouseStroke({10, 20}, {60, 20});
        QVERIFY(waitForSteps(3));
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        // As if frame 2 had been recorded an hour into an earlier run of the program.
        {
            input::SessionHeader h;
            QList<input::SessionEvent> ev;
            QString why;
            QVERIFY(input::SessionReader::readAll(shot().frames[1].recordedInput, QStringLiteral("x"), &h, &ev, &why,
                                                  input::SessionReader::OpenAtEnd::Allow));
            QBuffer b;
            b.open(QIODevice::WriteOnly);
            input::SessionWriter w;
            QVERIFY(w.open(&b, h));
            const qint64 shift = trigger ? 3600LL * 1000000 : 0;
            for (input::SessionEvent e : ev) {
                if (e.kind == input::SessionEvent::Kind::Contact) {
                    e.contact.timeUs += shift;
                    w.writeContact(e.contact);
                } else {
                    e.command.timeUs += shift;
                    w.writeCommand(e.command);
                }
            }
            w.close();
            project()->setRecordedInput(session()->shotId(), shot().frames[1].id, b.data());
            QVERIFY(sim()->waitForIdle());
        }
        QVERIFY(replaysToItself(1));
        act("actionNextFrame")->trigger(); // continued: m_recLastUs = an hour from now
        QVERIFY(sim()->waitForIdle());
        act("actionNewFrame")->trigger(); // frame 3, a fresh recording
        QVERIFY(sim()->waitForIdle());
        QCOMPARE(session()->frameIndex(), 2);
        const int n = stack()->count();
        mouseStroke({10, 40}, {60, 45}, 20);
        QVERIFY(waitForSteps(n + 1));
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        const QByteArray rec = shot().frames[2].recordedInput;
        qInfo("frame 3 recording: %s", rec.mid(rec.indexOf("\"contact\"") - 10, 300).constData());
        QVERIFY2(replaysToItself(2), "frame 3's contacts were clamped to one time");
    }
    void checkLockInDiscardedRehearsal(bool trigger)
    {
        twoFrames();
        if (trigger) { act("actionRehearse")->trigger(); QVERIFY(sim()->isRehearsing()); }
        editLayer([](core::Layer& l) { l.locked = true; });
        QVERIFY(sim()->waitForIdle());
        if (trigger) act("actionDiscardRehearsal")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY(shot().layers[0].locked);
        mouseStroke({10, 20}, {60, 20}); // refused live: the layer is locked
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(200);
        editLayer([](core::Layer& l) { l.locked = false; });
        QVERIFY(sim()->waitForIdle());
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY2(replaysToItself(1), "the replay painted the stroke the lock refused");
    }
    void checkToolInDiscardedRehearsal(bool trigger)
    {
        twoFrames();
        if (trigger) act("actionRehearse")->trigger();
        setBrush(core::ToolId::Finger, 8.0);
        QVERIFY(sim()->waitForIdle());
        if (trigger) act("actionDiscardRehearsal")->trigger();
        QVERIFY(sim()->waitForIdle());
        const int n = stack()->count();
        mouseStroke({20, 20}, {50, 40});
        QVERIFY(waitForSteps(n + 1));
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY2(replaysToItself(1), "the replay used the brush, live the finger");
    }
    void checkStoreMidStroke(bool trigger)
    {
        twoFrames();
        const int n = stack()->count();
        QTest::mousePress(canvas()->inputWindow(), Qt::LeftButton, Qt::NoModifier, at(10, 20), 8);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(canvas()->inputWindow(), at(10 + 5 * i, 20), 8);
        QVERIFY(sim()->waitForIdle());
        sim()->commitLive();
        if (trigger) { sim()->storeRecording(); } // what commitForSave and RippleRunner::run do
        QVERIFY(sim()->waitForIdle());
        for (int i = 6; i <= 10; ++i)
            QTest::mouseMove(canvas()->inputWindow(), at(10 + 5 * i, 20), 8);
        QTest::mouseRelease(canvas()->inputWindow(), Qt::LeftButton, Qt::NoModifier, at(60, 20), 8);
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(200);
        qInfo("undo steps %d (was %d)", int(stack()->count()), n);
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY2(replaysToItself(1), "live lost the stroke, the recording has it");
    }
    void checkPaintedWhileMoved(bool trigger)
    {
        twoFrames();
        mouseStroke({10, 20}, {60, 20});
        QVERIFY(sim()->waitForIdle());
        act("actionNewFrame")->trigger(); // frame 3
        QVERIFY(sim()->waitForIdle());
        stack()->push(new core::MoveFrameCommand(project(), session()->shotId(), 1, 2)); // [1, 3, 2]
        QVERIFY(sim()->waitForIdle());
        session()->setFrameIndex(2); // frame 2, out of place: not continued
        QVERIFY(sim()->waitForIdle());
        QVERIFY(!sim()->isRecording());
        const int n = stack()->count();
        if (trigger) { mouseStroke({10, 45}, {60, 45}); QVERIFY(waitForSteps(n + 1)); }
        session()->setFrameIndex(0);
        QVERIFY(sim()->waitForIdle());
        stack()->push(new core::MoveFrameCommand(project(), session()->shotId(), 2, 1)); // back: [1, 2, 3]
        QVERIFY(sim()->waitForIdle());
        const double before = pigment(shot().frames[1].canvases[0]);
        ui::RippleRunner* ripple = m_window->ripple();
        ripple->setShowDifferences(false);
        const core::Resimulator::Result r = ripple->run(0);
        qInfo("ripple ok=%d err=%s stoppedAt=%d", r.ok, qPrintable(r.error), r.stoppedAt);
        QVERIFY2(!(r.ok && pigment(shot().frames[1].canvases[0]) < before),
                 "the re-run silently dropped the stroke painted while the frame was moved");
    }

    void checkLeaveMidStroke(bool trigger)
    {
        twoFrames();
        QTest::mousePress(canvas()->inputWindow(), Qt::LeftButton, Qt::NoModifier, at(10, 20), 8);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(canvas()->inputWindow(), at(10 + 5 * i, 20), 8);
        QVERIFY(sim()->waitForIdle());
        if (trigger)
            act("actionPreviousFrame")->trigger(); // keyboard while the button is down
        QTest::mouseRelease(canvas()->inputWindow(), Qt::LeftButton, Qt::NoModifier, at(40, 20), 8);
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(100);
        if (!trigger)
            act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        act("actionNextFrame")->trigger(); // continued
        QVERIFY(sim()->waitForIdle());
        QVERIFY(sim()->isRecording());
        mouseStroke({10, 45}, {60, 45});
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(100);
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QString err;
        const bool same = replaysToItself(1, &err);
        QVERIFY2(same, qPrintable(QStringLiteral("left mid-stroke then continued: ") + err));
    }
    void checkSaveThenSteps(bool trigger)
    {
        twoFrames();
        const int n = stack()->count();
        setBrush(core::ToolId::Brush, 10.0);
        mouseStroke({10, 20}, {60, 40});
        QVERIFY(waitForSteps(n + 1));
        setBrush(core::ToolId::Tissue, 10.0);
        mouseStroke({20, 20}, {40, 30});
        QVERIFY(waitForSteps(n + 2));
        if (trigger) {
            sim()->commitLive();
            sim()->storeRecording(); // File > Save, mid-visit
        }
        QVERIFY(sim()->waitForIdle());
        act("actionPauseSimulation")->trigger(); // resume
        QTest::qWait(400);
        act("actionPauseSimulation")->trigger();
        QVERIFY(sim()->waitForIdle());
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY2(replaysToItself(1), "steps after a mid-visit store differ from the replay's");
    }

    void checkLayerMoved(bool trigger)
    {
        smallProject(2);
        setBrush();
        QVERIFY(sim()->waitForIdle());
        act("actionPauseSimulation")->trigger();
        act("actionNewFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY(sim()->isRecording());
        const int n = stack()->count();
        mouseStroke({10, 20}, {60, 30});
        QVERIFY(waitForSteps(n + 1));
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY(replaysToItself(1));
        if (trigger) {
            stack()->push(new core::MoveLayerCommand(project(), session()->shotId(), 0, 1));
            QVERIFY(sim()->waitForIdle());
        }
        // A recording names layers by index: after a move it would paint the other layer, so a
        // re-run does not take it.
        QString why;
        if (trigger) {
            QVERIFY(!core::Resimulator::followsPredecessor(shot(), 1, &why));
            QVERIFY2(why.contains(QStringLiteral("layers")), qPrintable(why));
        } else {
            QVERIFY(core::Resimulator::followsPredecessor(shot(), 1, &why));
            QVERIFY2(replaysToItself(1), "the recording no longer makes its frame");
        }
    }

private Q_SLOTS:
    void init() { openWindow(); }
    void cleanup() { closeWindow(); }

    // Every test below replays a frame's recording on the frame before it and asks for the
    // frame, bit for bit, after something an animator does that the recording must follow (a
    // row with it, a row without).
    void undoOfAnotherFramesStroke_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("the stroke undone from another frame") << true;
        QTest::newRow("nothing undone") << false;
    }
    void undoOfAnotherFramesStroke()
    {
        QFETCH(bool, trigger);
        checkUndoOfAnotherFramesStroke(trigger);
    }

    void keptRehearsalUndone_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("the kept rehearsal undone") << true;
        QTest::newRow("kept") << false;
    }
    void keptRehearsalUndone()
    {
        QFETCH(bool, trigger);
        checkKeptRehearsalUndone(trigger);
    }

    void stampOnRecordedFrame_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("a stamp from the paint library") << true;
        QTest::newRow("no stamp") << false;
    }
    void stampOnRecordedFrame()
    {
        QFETCH(bool, trigger);
        checkStampOnRecordedFrame(trigger);
    }

    void timesOfAnEarlierRun_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("recorded an hour into an earlier run") << true;
        QTest::newRow("recorded in this run") << false;
    }
    void timesOfAnEarlierRun()
    {
        QFETCH(bool, trigger);
        checkTimesOfAnEarlierRun(trigger);
    }

    void lockInDiscardedRehearsal_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("locked during a discarded rehearsal") << true;
        QTest::newRow("locked outside a rehearsal") << false;
    }
    void lockInDiscardedRehearsal()
    {
        QFETCH(bool, trigger);
        checkLockInDiscardedRehearsal(trigger);
    }

    void toolInDiscardedRehearsal_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("tool chosen during a discarded rehearsal") << true;
        QTest::newRow("tool chosen outside a rehearsal") << false;
    }
    void toolInDiscardedRehearsal()
    {
        QFETCH(bool, trigger);
        checkToolInDiscardedRehearsal(trigger);
    }

    void storeMidStroke_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("stored during a stroke") << true;
        QTest::newRow("stored after it") << false;
    }
    void storeMidStroke()
    {
        QFETCH(bool, trigger);
        checkStoreMidStroke(trigger);
    }

    void paintedWhileMoved_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("painted while out of place") << true;
        QTest::newRow("not painted then") << false;
    }
    void paintedWhileMoved()
    {
        QFETCH(bool, trigger);
        checkPaintedWhileMoved(trigger);
    }

    void leaveMidStroke_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("left during a stroke") << true;
        QTest::newRow("left after it") << false;
    }
    void leaveMidStroke()
    {
        QFETCH(bool, trigger);
        checkLeaveMidStroke(trigger);
    }

    void saveThenSteps_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("stored mid-visit, then steps") << true;
        QTest::newRow("not stored mid-visit") << false;
    }
    void saveThenSteps()
    {
        QFETCH(bool, trigger);
        checkSaveThenSteps(trigger);
    }

    void layerMoved_data()
    {
        QTest::addColumn<bool>("trigger");
        QTest::newRow("a layer moved after") << true;
        QTest::newRow("layers kept") << false;
    }
    void layerMoved()
    {
        QFETCH(bool, trigger);
        checkLayerMoved(trigger);
    }
};

int main(int argc, char** argv)
{
    QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toLocal8Bit());
    qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toLocal8Bit());
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("UnderglassTest"));
    QApplication::setApplicationName(QStringLiteral("tst_recordings"));
    TestRecordings t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_recordings.moc"
