// The timeline side of the application through its real widgets: frame operations and
// their undo through the timeline, copy-on-write sharing between frames made from frames,
// the onion skin in the canvas framebuffer, flipbook timing with a fake clock, guides drawn
// where their interpolation says, ripple re-simulation from the GUI (and its cancel), and
// rehearsal keep/discard; plus the live paint committed into the document and recorded
// per frame so that a replay of a GUI-made frame reproduces it.
#include "TimelineHarness.h"

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScopeGuard>
#include <QSemaphore>
#include <QStatusBar>

#include <atomic>

using namespace ug;
using core::TimelineModel;

class TestTimeline : public test::TimelineHarness
{
    Q_OBJECT

    // A stroke, New frame from this one, a stroke on the new frame.
    void paintTwoFrames()
    {
        mouseStroke({10, 20}, {60, 30});
        QVERIFY(waitForSteps(1));
        act("actionNewFrame")->trigger();
        mouseStroke({10, 45}, {70, 45});
        QVERIFY(waitForSteps(3));
        QVERIFY(sim()->waitForIdle());
    }

    // The second frame has a recording, and an unedited re-run from the first makes it as it is.
    void rerunRemakesTheSecondFrame()
    {
        QVERIFY(!shot().frames[1].recordedInput.isEmpty());
        session()->setFrameIndex(0);
        QVERIFY(sim()->waitForIdle());
        const double painted = pigment(canvasOf(1, 0));
        QVERIFY(painted > 0.0);
        m_window->ripple()->setShowDifferences(false);
        const core::Resimulator::Result r = m_window->ripple()->run(0);
        QVERIFY2(r.ok, qPrintable(r.error + QLatin1Char(' ') + r.stopReason));
        QVERIFY2(
            std::abs(pigment(canvasOf(1, 0)) - painted) <= 1e-6 * painted,
            qPrintable(QStringLiteral("re-run %1 against %2").arg(pigment(canvasOf(1, 0))).arg(painted)));
    }

private Q_SLOTS:
    void init() { openWindow(); }
    void cleanup() { closeWindow(); }

    void frameOperationsThroughTimeline()
    {
        auto* model = m_window->timelineDock()->model();
        QCOMPARE(model->columnCount(), 1);
        mouseStroke({10, 20}, {60, 30});
        QVERIFY(waitForSteps(1));
        // Next frame from this one: a copy-on-write copy, sharing every plane.
        act("actionNewFrame")->trigger();
        QCOMPARE(model->columnCount(), 2);
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(model->index(0, 1).data(TimelineModel::SharedWithPreviousRole).toBool());
        QVERIFY(!model->index(0, 0).data(TimelineModel::SharedWithPreviousRole).toBool());
        QVERIFY(pigment(canvasOf(1, 0)) > 0.0);
        // Pushing it on: it no longer shares.
        setBrush(core::ToolId::Finger);
        mouseStroke({20, 20}, {40, 40});
        QVERIFY(waitForSteps(3));
        QVERIFY(!model->index(0, 1).data(TimelineModel::SharedWithPreviousRole).toBool());
        // Scrub: pressing on the first column makes it current.
        QTest::mouseClick(timeline()->viewport(), Qt::LeftButton, Qt::NoModifier, cellCentre(0, 0));
        QCOMPARE(session()->frameIndex(), 0);
        QTest::mousePress(timeline()->viewport(), Qt::LeftButton, Qt::NoModifier, cellCentre(0, 0));
        QTest::mouseMove(timeline()->viewport(), cellCentre(0, 1));
        QCOMPARE(session()->frameIndex(), 1);
        QTest::mouseRelease(timeline()->viewport(), Qt::LeftButton, Qt::NoModifier, cellCentre(0, 1));
        // Duplicate, hold, key, move, delete: each one undo step.
        const int base = stack()->count();
        act("actionDuplicateFrame")->trigger();
        QCOMPARE(model->columnCount(), 3);
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(model->setData(model->index(0, 1), 3, TimelineModel::HoldRole));
        QCOMPARE(model->index(0, 2).data(TimelineModel::FrameNumberRole).toInt(), 5);
        act("actionToggleKey")->trigger();
        QVERIFY(model->index(0, 1).data(TimelineModel::IsKeyRole).toBool());
        const core::Id moved = session()->frameId();
        act("actionMoveFrameRight")->trigger();
        QCOMPARE(project()->frameIndex(session()->shotId(), moved), 2);
        act("actionDeleteFrame")->trigger();
        QCOMPARE(model->columnCount(), 2);
        QCOMPARE(stack()->count(), base + 5);
        // Jump between keys.
        for (int i = 0; i < 5; ++i)
            stack()->undo();
        QCOMPARE(model->columnCount(), 2);
        QCOMPARE(model->index(0, 1).data(TimelineModel::HoldRole).toInt(), 1);
        session()->setFrameIndex(0);
        act("actionToggleKey")->trigger();
        session()->setFrameIndex(1);
        act("actionPreviousKey")->trigger();
        QCOMPARE(session()->frameIndex(), 0);
        QVERIFY(m_window->grab().width() > 0);
    }

    // Looking at a frame changes nothing: a frame one goes to holds still (no drying, no flow)
    // until it is painted on, so scrubbing leaves every frame as it was (it used to dry and
    // commit each frame it passed, and export then differed from the file). Painting on it
    // wakes it: its paint moves and dries again.
    void framesGoneToHoldStill()
    {
        mouseStroke({10, 20}, {60, 30});
        QVERIFY(waitForSteps(1));
        act("actionNewFrame")->trigger();
        QVERIFY(!sim()->isHoldingStill()); // a new frame goes on where its source left off
        mouseStroke({10, 40}, {60, 40});
        QVERIFY(waitForSteps(3));
        QVERIFY(sim()->waitForIdle());
        sim()->commitLive();
        const core::Shot before = shot();
        for (int pass = 0; pass < 2; ++pass)
            for (int i = 0; i < session()->frameCount(); ++i) {
                session()->setFrameIndex(i);
                QTest::qWait(250);
                QVERIFY(sim()->isHoldingStill());
            }
        session()->setFrameIndex(0);
        QTest::qWait(250);
        sim()->commitLive();
        for (std::size_t i = 0; i < before.frames.size(); ++i)
            QVERIFY2(before.frames[i].canvases == shot().frames[i].canvases,
                     qPrintable(QStringLiteral("frame %1 changed by being looked at").arg(i + 1)));
        // A stroke a locked layer refuses paints nothing and wakes nothing.
        {
            core::Layer l = *project()->layer(session()->shotId(), session()->activeLayerId());
            l.locked = true;
            project()->setLayer(session()->shotId(), l);
            QVERIFY(sim()->waitForIdle());
            mouseStroke({20, 50}, {40, 50});
            QVERIFY(sim()->waitForIdle());
            QVERIFY(sim()->isHoldingStill());
            l.locked = false;
            project()->setLayer(session()->shotId(), l);
            QVERIFY(sim()->waitForIdle());
        }
        // Painted on, the frame lives: its wet paint goes on moving after the stroke.
        mouseStroke({20, 50}, {40, 50});
        QTRY_VERIFY(!sim()->isHoldingStill()); // once the worker has laid the stroke
        QVERIFY(waitForSteps(4));
        const std::vector<sim::CanvasState> after = sim()->liveStates();
        QTest::qWait(300);
        QVERIFY(!(sim()->liveStates()[0] == after[0]));
    }

    // A frame deleted and brought back by undo has all of its recording: the part recorded since
    // it was last stored went with it (it was thrown away, so a re-run found the frame without
    // its last strokes).
    void deletedFrameKeepsItsRecording()
    {
        paintTwoFrames();
        act("actionDeleteFrame")->trigger();
        QCOMPARE(session()->frameCount(), 1);
        stack()->undo();
        QCOMPARE(session()->frameCount(), 2);
        QVERIFY(sim()->waitForIdle());
        rerunRemakesTheSecondFrame();
    }

    // Undoing "New frame from this one" goes back to the frame it was made from (it went to the
    // frame after it), and deleting a frame shows the one before it.
    void undoneNewFrameGoesBack()
    {
        mouseStroke({10, 20}, {60, 30});
        QVERIFY(waitForSteps(1));
        act("actionNewFrame")->trigger();
        act("actionNewFrame")->trigger();
        QCOMPARE(session()->frameCount(), 3);
        session()->setFrameIndex(0);
        QVERIFY(sim()->waitForIdle());
        const core::Id a = session()->frameId();
        act("actionNewFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 1);
        stack()->undo();
        QCOMPARE(session()->frameCount(), 3);
        QCOMPARE(session()->frameId(), a);
        session()->setFrameIndex(2);
        const core::Id b = shot().frames[1].id;
        act("actionDeleteFrame")->trigger();
        QCOMPARE(session()->frameId(), b);
    }

    // The timeline's label and the status bar count frames as the header does, holds included
    // (a drawing held 3 frames read "Frame 2 of 3" under the header's 1, 4, 5).
    void frameNumbersCountHolds()
    {
        core::Shot shot;
        shot.frames.resize(3);
        QCOMPARE(ui::TimelineDock::frameText(&shot, 1), ui::TimelineDock::tr("Frame %1 of %2").arg(2).arg(3));
        shot.frames[0].hold = 3;
        QCOMPARE(ui::TimelineDock::frameText(&shot, 1),
                 ui::TimelineDock::tr("Frame %1 of %2 (drawing %3 of %4)").arg(4).arg(5).arg(2).arg(3));
        QCOMPARE(ui::TimelineDock::frameText(&shot, 0),
                 ui::TimelineDock::tr("Frame %1 of %2 (drawing %3 of %4)").arg(1).arg(5).arg(1).arg(3));
    }

    // The same for a new frame undone and redone: its recording comes back with it.
    void undoneNewFrameKeepsItsRecording()
    {
        paintTwoFrames();
        const int top = stack()->index();
        stack()->undo(); // the stroke
        stack()->undo(); // the new frame
        QCOMPARE(session()->frameCount(), 1);
        QVERIFY(sim()->waitForIdle());
        while (stack()->index() < top)
            stack()->redo();
        QCOMPARE(session()->frameCount(), 2);
        QVERIFY(sim()->waitForIdle());
        rerunRemakesTheSecondFrame();
    }

    void livePaintCommittedBeforeNextFrame()
    {
        // Wet paint keeps moving after the stroke; "next frame" copies what the artist sees.
        mouseStroke({10, 20}, {60, 30});
        QVERIFY(waitForSteps(1));
        const sim::CanvasState atStrokeEnd = canvasOf(0, 0);
        QTest::qWait(400);
        const std::vector<sim::CanvasState> live = sim()->liveStates();
        QVERIFY(!(live[0] == atStrokeEnd)); // it went on flowing and drying
        act("actionNewFrame")->trigger();
        QVERIFY(!(canvasOf(0, 0) == atStrokeEnd));
        QVERIFY(canvasOf(1, 0) == canvasOf(0, 0));
        QCOMPARE(stack()->count(), 2); // the drying made no undo step
    }

    void onionSkinInCanvas()
    {
        mouseStroke({20, 30}, {60, 30});
        mouseStroke({20, 32}, {60, 32});
        QVERIFY(waitForSteps(2));
        act("actionBlankFrame")->trigger(); // frame 2 holds no paint
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(250);
        const QImage off = canvas()->grabFramebuffer();

        core::OnionSkinSettings s = m_window->onionSkin()->settings();
        s.before = 1;
        s.after = 0;
        s.opacity = 0.8f;
        m_window->onionSkin()->setSettings(s);
        QTest::keyClick(m_window.get(), Qt::Key_O);
        QVERIFY(m_window->onionSkin()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(m_window->onionSkin()->isReady(), 5000);
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(300); // the worker composes within its 33 ms composite interval
        // Expected: the neighbour's composite composed under the live (blank) frame, through
        // the display transform the view uses.
        ui::FrameRenderer r(1);
        sim::Image live = r.composite(project()->settings(), shot(), 1);
        const sim::Image neighbour = r.composite(project()->settings(), shot(), 0);
        std::array<float, 3> backdrop{live.at(0, 0, 0), live.at(0, 0, 1), live.at(0, 0, 2)};
        core::OnionFrame f{0, -1, 0.8f, s.pastTint};
        core::OnionSkin::compose(live, {{&neighbour, f}}, m_window->onionSkin()->settings(), backdrop);
        const auto config = core::ColorConfig::load();
        const QImage expected = ui::FrameRenderer::toDisplay(live, config.get(), config ? config->defaultDisplay() : QString(),
                                                             config ? config->defaultView(config->defaultDisplay()) : QString());
        // The neighbour's darkest cell: where its paint is surely.
        int cx = 0, cy = 0;
        for (int y = 0; y < neighbour.height; ++y)
            for (int x = 0; x < neighbour.width; ++x)
                if (neighbour.at(x, y, 1) < neighbour.at(cx, cy, 1))
                    cx = x, cy = y;
        QVERIFY(neighbour.at(cx, cy, 1) < 0.6f);
        const double mmX = (cx + 0.5) * 80.0 / 128.0, mmY = (cy + 0.5) * 60.0 / 96.0;
        const QColor want = expected.pixelColor(cx, cy);
        const QColor shown = sim()->latestImage()->pixelColor(cx, cy);
        QVERIFY2(std::abs(want.red() - shown.red()) <= 3 && std::abs(want.green() - shown.green()) <= 3 &&
                     std::abs(want.blue() - shown.blue()) <= 3,
                 qPrintable(want.name() + QStringLiteral(" vs ") + shown.name()));
        const QImage on = canvas()->grabFramebuffer();
        const QColor onPx = framebufferAt(on, mmX, mmY);
        const QColor offPx = framebufferAt(off, mmX, mmY);
        // The framebuffer is the same picture, filtered and scaled: within 16 levels.
        QVERIFY2(std::abs(onPx.red() - want.red()) <= 16 && std::abs(onPx.green() - want.green()) <= 16 &&
                     std::abs(onPx.blue() - want.blue()) <= 16,
                 qPrintable(onPx.name() + QStringLiteral(" vs ") + want.name()));
        // And it differs from the bare glass: the past tint (reddish) shows.
        QVERIFY2(offPx.green() - onPx.green() > 20, qPrintable(offPx.name() + QStringLiteral(" / ") + onPx.name()));
        QVERIFY(onPx.red() > onPx.green());
        QTest::keyClick(m_window.get(), Qt::Key_O);
        QVERIFY(!m_window->onionSkin()->isEnabled());
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(300);
        const QColor again = framebufferAt(canvas()->grabFramebuffer(), mmX, mmY);
        QVERIFY(std::abs(again.green() - offPx.green()) <= 3);
    }

    void flipbookFakeClock()
    {
        for (int i = 0; i < 3; ++i)
            act("actionBlankFrame")->trigger();
        QCOMPARE(session()->frameCount(), 4);
        ui::FlipbookPlayer* player = m_window->flipbookPlayer();
        // Cached first: the window's player waits for frames the cache lacks (flipbookWaitsForFrames).
        m_window->flipbookCache()->setProject(project(), session()->shotId());
        m_window->flipbookCache()->fill(0, 3);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->flipbookCache()->isComplete(0, 3), 10000);
        qint64 now = 1'000'000;
        player->setClock([&now] { return now; });
        player->setTimerEnabled(false);
        QList<int> shown;
        connect(player, &ui::FlipbookPlayer::frameDue, this, [&shown](int f) { shown << f; });
        // Frame 2 held for two exposures; 24 fps, looped.
        QVERIFY(player->play(24.0, {1, 2, 1, 1}, 0, 3, core::Flipbook::Mode::Loop));
        QCOMPARE(shown, QList<int>{0});
        const qint64 slot = 1'000'000 / 24;
        for (int k = 1; k <= 5; ++k) {
            now = 1'000'000 + k * slot + 10;
            player->tick();
        }
        QCOMPARE(shown, (QList<int>{0, 1, 2, 3, 0}));
        QCOMPARE(player->flipbook()->lateFrames(), 0);
        now += 3 * slot; // two slots pass unseen
        player->tick();
        QCOMPARE(player->flipbook()->lateFrames(), 2);
        player->stop();
        QVERIFY(!m_window->isFlipping());
        shown.clear();
        const qint64 start = now;
        QVERIFY(player->play(24.0, {1, 1, 1}, 0, 2, core::Flipbook::Mode::PingPong));
        for (int k = 1; k <= 4; ++k) {
            now = start + k * slot + 10;
            player->tick();
        }
        QCOMPARE(shown, (QList<int>{0, 1, 2, 1, 0}));
        player->stop();
        // Held drawings at the turn of a ping-pong: each end drawing for its hold, once.
        const qint64 start2 = now;
        QList<int> perSlot;
        QVERIFY(player->play(24.0, {2, 1, 2}, 0, 2, core::Flipbook::Mode::PingPong));
        perSlot << player->currentFrame();
        for (int k = 1; k <= 9; ++k) {
            now = start2 + k * slot + 10;
            player->tick();
            perSlot << player->currentFrame();
        }
        QCOMPARE(perSlot, (QList<int>{0, 0, 1, 2, 2, 1, 0, 0, 1, 2}));
        player->stop();
        // Through the window: the flipbook shows frames from its cache.
        player->setClock({});
        player->setTimerEnabled(true);
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(m_window->isFlipping());
        QTRY_VERIFY_WITH_TIMEOUT(m_window->flipbookCache()->isComplete(0, 3), 10000);
        QTest::qWait(200);
        const int f = player->currentFrame();
        QVERIFY(f >= 0);
        QTRY_VERIFY(canvas()->image() && *canvas()->image() == m_window->flipbookCache()->image(player->currentFrame()));
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(!m_window->isFlipping());
        // A change of the frames ends a play (it went on asking for frames that were gone), and
        // so does a stroke (it landed on a canvas the flipbook hid).
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(m_window->isFlipping());
        act("actionDeleteFrame")->trigger();
        QVERIFY(!m_window->isFlipping());
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(m_window->isFlipping());
        mouseStroke({10, 20}, {30, 20});
        QVERIFY(!m_window->isFlipping());
    }

    // A frame the cache does not have yet is waited for: the one before stays up, and the
    // awaited one, once ready, is shown for its whole slot; nothing counts as late.
    void flipbookWaitsForFrames()
    {
        ui::FlipbookPlayer player;
        qint64 now = 1'000'000;
        player.setClock([&now] { return now; });
        player.setTimerEnabled(false);
        QSet<int> ready{0, 1};
        player.setReady([&ready](int f) { return ready.contains(f); });
        QList<int> shown, waited;
        connect(&player, &ui::FlipbookPlayer::frameDue, this, [&shown](int f) { shown << f; });
        connect(&player, &ui::FlipbookPlayer::waiting, this, [&waited](int f) { waited << f; });
        QVERIFY(player.play(24.0, {1, 2, 1, 1}, 0, 3, core::Flipbook::Mode::Once));
        const qint64 slot = 1'000'000 / 24 + 1;
        const qint64 start = now;
        for (int k = 1; k <= 3; ++k) { // frame 1 is held for two slots; frame 2 is due at slot 3
            now = start + k * slot + 10;
            player.tick();
        }
        QCOMPARE(shown, (QList<int>{0, 1}));
        QCOMPARE(waited, QList<int>{2});
        QCOMPARE(player.awaitedFrame(), 2);
        now += 10 * slot; // the cache is slow
        player.tick();
        QCOMPARE(shown, (QList<int>{0, 1}));
        ready.insert(2);
        player.tick();
        QCOMPARE(shown, (QList<int>{0, 1, 2}));
        QCOMPARE(waited, (QList<int>{2, -1}));
        QCOMPARE(player.awaitedFrame(), -1);
        const qint64 resumed = now;
        now = resumed + slot - 5; // frame 2 keeps its whole slot, from its start
        player.tick();
        QCOMPARE(shown, (QList<int>{0, 1, 2}));
        QCOMPARE(player.awaitedFrame(), -1); // frame 3 is not due yet
        QCOMPARE(player.waits(), 1);
        now = resumed + slot; // frame 3 is due and not ready
        player.tick();
        QCOMPARE(player.awaitedFrame(), 3);
        ready.insert(3);
        now += 2 * slot;
        player.tick();
        QCOMPARE(shown, (QList<int>{0, 1, 2, 3}));
        QCOMPARE(player.waits(), 2);
        QCOMPARE(player.flipbook()->lateFrames(), 0);
        QSignalSpy stopped(&player, &ui::FlipbookPlayer::stopped);
        now += slot;
        player.tick();
        QCOMPARE(stopped.count(), 1); // played once, to the end
        // Stopped while waiting: the wait ends with it.
        ready = {0};
        waited.clear();
        QVERIFY(player.play(24.0, {1, 1}, 0, 1, core::Flipbook::Mode::Loop));
        now += slot;
        player.tick();
        QCOMPARE(waited, QList<int>{1});
        player.stop();
        QCOMPARE(waited, (QList<int>{1, -1}));
    }

    // A frame the cache drops while the flipbook plays (its paint changed) is composited again
    // when playback comes to it, instead of being waited for forever; one that cannot be
    // composited stops the play and says why.
    void flipbookRecoversDroppedFrames()
    {
        for (int i = 0; i < 3; ++i)
            act("actionBlankFrame")->trigger();
        session()->setFrameIndex(0);
        QVERIFY(sim()->waitForIdle());
        ui::FlipbookCache* cache = m_window->flipbookCache();
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(m_window->isFlipping());
        QTRY_VERIFY_WITH_TIMEOUT(cache->isComplete(0, 3), 10000);
        const core::Id shotId = session()->shotId(), frame2 = shot().frames[2].id,
                       layer = shot().layers[0].id;
        const sim::CanvasState keep = canvasOf(2, 0);
        project()->setCanvas(shotId, frame2, layer, keep); // the same paint, but the image is dropped
        QVERIFY(!cache->contains(2));
        QTRY_VERIFY_WITH_TIMEOUT(cache->contains(2), 10000);
        QVERIFY(m_window->isFlipping());
        project()->setCanvas(shotId, frame2, layer, sim::CanvasState(8, 8, 1)); // not the canvas's size
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->isFlipping(), 10000);
        const QString said = m_window->statusBar()->currentMessage();
        QVERIFY2(said.contains(QLatin1String("drawing 3 could not be composited")), qPrintable(said));
        project()->setCanvas(shotId, frame2, layer, keep);
    }

    void guideDrawnWhereInterpolated()
    {
        act("actionBlankFrame")->trigger();
        act("actionBlankFrame")->trigger();
        session()->setFrameIndex(0);
        ui::GuidesDock* g = m_window->guidesDock();
        g->startOutline();
        QVERIFY(canvas()->isGuideDrawing());
        for (QPointF p : {QPointF(10, 10), QPointF(30, 10), QPointF(30, 25), QPointF(10, 25)})
            QTest::mouseClick(canvas()->inputWindow(), Qt::LeftButton, Qt::NoModifier, at(p.x(), p.y()));
        const int steps = stack()->count();
        QVERIFY(g->finishOutline());
        QCOMPARE(stack()->count(), steps + 1);
        QCOMPARE(shot().guides.size(), std::size_t(1));
        QCOMPARE(shot().guides[0].outline.size(), std::size_t(4));
        QVERIFY(pigment(canvasOf(0, 0)) == 0.0); // the clicks painted nothing
        // A key at frame 3, 30 mm to the right, linear.
        session()->setFrameIndex(2);
        core::GuideKey k = g->pose();
        QVERIFY(std::abs(k.positionMm.x() - shot().guides[0].keys[0].positionMm.x()) < 0.5);
        k.positionMm += QPointF(30, 0);
        g->setPose(k);
        g->setKeyHere();
        QCOMPARE(shot().guides[0].keys.size(), std::size_t(2));
        session()->setFrameIndex(1);
        const core::GuideKey mid = shot().guides[0].evaluate(1);
        QVERIFY(std::abs(mid.positionMm.x() - (shot().guides[0].keys[0].positionMm.x() + 15)) < 0.6);
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(150);
        const QImage fb = canvas()->grabFramebuffer();
        auto cyanNear = [&](QPointF mm) {
            const double scale = fb.width() / double(canvas()->width());
            const QPointF p = canvas()->canvasToWidget().map(mm) * scale;
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx) {
                    const QColor c = fb.pixelColor(int(p.x()) + dx, int(p.y()) + dy);
                    if (c.blue() > c.red() + 80 && c.green() > c.red() + 60)
                        return true;
                }
            return false;
        };
        const std::vector<QPointF> placed = shot().guides[0].placedOutline(mid);
        const QPointF topMid = (placed[0] + placed[1]) / 2.0;
        QVERIFY(cyanNear(topMid));
        QVERIFY(!cyanNear(topMid - QPointF(15, 0) + QPointF(0, 7))); // not where frame 1 had it inside
        stack()->undo();
        QCOMPARE(shot().guides[0].keys.size(), std::size_t(1));
    }

    void rippleFromGui()
    {
        // Frame 2 painted, frame 3 made from it with a push, then frame 2 edited.
        act("actionNewFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 1);
        mouseStroke({15, 25}, {65, 35});
        QVERIFY(waitForSteps(2));
        act("actionNewFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 2);
        QVERIFY(sim()->isRecording());
        setBrush(core::ToolId::Finger, 8.0);
        mouseStroke({30, 20}, {45, 45});
        QVERIFY(waitForSteps(4));
        QTest::qWait(300); // the pushed paint goes on moving: recorded as sim.step
        act("actionPauseSimulation")->trigger();
        QVERIFY(sim()->waitForIdle());
        act("actionPreviousFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(sim()->waitForIdle());
        const QByteArray rec = shot().frames[2].recordedInput;
        QVERIFY(rec.contains("sim.step"));
        QVERIFY(rec.contains("tool.state"));
        QVERIFY(rec.contains("tool.select"));
        const std::vector<sim::CanvasState> stored3 = shot().frames[2].canvases;
        // Replaying frame 3's recording on its unedited predecessor reproduces it, bit for bit.
        {
            std::vector<core::Layer> layers = shot().layers;
            std::vector<sim::CanvasState> states = shot().frames[1].canvases;
            QString err;
            QVERIFY2(core::Resimulator::replayFrame(project()->settings(), layers, states, rec, &err), qPrintable(err));
            QVERIFY(states == stored3);
        }
        // Edit frame 2 and re-run forward; first a cancelled run leaves everything as it was.
        setBrush(core::ToolId::Brush, 6.0);
        mouseStroke({10, 45}, {70, 45});
        QVERIFY(waitForSteps(5));
        const int steps = stack()->count();
        ui::RippleRunner* ripple = m_window->ripple();
        ripple->setShowDifferences(false);
        ripple->setCancelAfter(1);
        core::Resimulator::Result r = ripple->run(1);
        QVERIFY(r.cancelled);
        QCOMPARE(stack()->count(), steps);
        QVERIFY(shot().frames[2].canvases == stored3);
        ripple->setCancelAfter(-1);
        r = ripple->run(1);
        QVERIFY2(r.ok, qPrintable(r.error));
        QCOMPARE(stack()->count(), steps + 1); // one undo step
        QVERIFY(!(shot().frames[2].canvases == stored3));
        QVERIFY(pigment(shot().frames[2].canvases[0]) > pigment(stored3[0]));
        stack()->undo();
        QVERIFY(shot().frames[2].canvases == stored3);

        // The comparison the dialog shows, made off the GUI thread: frame 3 changed, and the
        // difference picture says where.
        {
            core::Resimulator::Ripple rip;
            const core::Shot snap = shot();
            QVERIFY(core::Resimulator::computeRipple(project()->settings(), snap, 1, &rip).ok);
            ui::RippleDiffDialog::Comparison c;
            QVERIFY(!ui::RippleDiffDialog::compare(project()->settings(), snap, rip, nullptr, {}, {}, &c,
                                                   [](int) { return false; }));
            QVERIFY(c.rows.empty());
            QVERIFY(ui::RippleDiffDialog::compare(project()->settings(), snap, rip, nullptr, {}, {}, &c));
            QCOMPARE(c.compared, 1);
            QCOMPARE(c.changed, 1);
            QCOMPARE(int(c.rows.size()), 1);
            QCOMPARE(c.rows[0].frame, 2);
            QCOMPARE(c.rows[0].before.size(), c.rows[0].after.size());
            QVERIFY(c.rows[0].before != c.rows[0].after);
            int lit = 0;
            for (int y = 0; y < c.rows[0].difference.height(); ++y)
                for (int x = 0; x < c.rows[0].difference.width(); ++x)
                    lit += qGray(c.rows[0].difference.pixel(x, y)) > 0 ? 1 : 0;
            QVERIFY(lit > 0);
            QVERIFY(lit < c.rows[0].difference.width() * c.rows[0].difference.height());
        }
        // From the GUI: the dialog comes up as soon as the re-run is applied, before its
        // pictures are composited (row 0 waits here until the dialog is seen), and fills in.
        ripple->setShowDifferences(true);
        auto seen = std::make_shared<QSemaphore>(0);
        std::atomic<bool> waitedInVain{false};
        ripple->setBeforeDiffRow([seen, &waitedInVain](int row) {
            // A deadlock breaker only: without it a dialog shown after the composites would
            // never be seen, and this would wait for ever.
            if (row == 0 && !seen->tryAcquire(1, 30000))
                waitedInVain = true;
        });
        int shown = -1, changed = -1, rowsWhenSeen = -1;
        bool comparingWhenSeen = false;
        QTimer watch;
        connect(&watch, &QTimer::timeout, this, [&] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<ui::RippleDiffDialog*>(w); d && d->isVisible()) {
                    if (rowsWhenSeen < 0) {
                        rowsWhenSeen = d->shownFrames();
                        comparingWhenSeen = d->isComparing();
                        seen->release();
                    }
                    if (d->isComparing())
                        return;
                    shown = d->shownFrames();
                    changed = d->changedFrames();
                    d->reject();
                }
        });
        watch.start(50);
        r = ripple->run(1);
        watch.stop();
        ripple->setShowDifferences(false);
        ripple->setBeforeDiffRow({});
        QVERIFY2(r.ok, qPrintable(r.error));
        QVERIFY(!waitedInVain);
        QCOMPARE(rowsWhenSeen, 0);
        QVERIFY(comparingWhenSeen);
        QCOMPARE(shown, 1);
        QCOMPARE(changed, 1);
        QCOMPARE(stack()->count(), steps + 1);
        stack()->undo();
    }

    // The difference dialog's Stop ends the compositing after the row under way: the rows
    // shown stay, no further row is composited, and the dialog says it stopped.
    void rippleDifferencesStop()
    {
        mouseStroke({15, 25}, {65, 35});
        QVERIFY(waitForSteps(1));
        for (int i = 0; i < 3; ++i)
            act("actionBlankFrame")->trigger();
        QCOMPARE(int(shot().frames.size()), 4);
        // Frames 2 to 4 "re-run" into frame 1's paint: all three changed.
        ui::RippleDiffDialog::Job job;
        job.settings = project()->settings();
        job.before = shot();
        job.ripple.shotId = session()->shotId();
        job.ripple.editedFrame = 0;
        job.ripple.layers = shot().layers;
        job.ripple.frames.assign(3, shot().frames[0].canvases);
        auto gate = std::make_shared<QSemaphore>(0), entered = std::make_shared<QSemaphore>(0);
        auto rowsAsked = std::make_shared<std::atomic<int>>(0);
        ui::RippleDiffDialog dialog(std::move(job), m_window.get(), [gate, entered, rowsAsked](int) {
            ++*rowsAsked;
            entered->release();
            gate->acquire();
        });
        auto unblock = qScopeGuard([gate] { gate->release(100); }); // before the dialog joins its worker
        QSignalSpy rows(&dialog, &ui::RippleDiffDialog::rowShown);
        QSignalSpy finished(&dialog, &ui::RippleDiffDialog::comparisonFinished);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.isComparing());
        QCOMPARE(dialog.shownFrames(), 0);
        auto* progress = dialog.findChild<QProgressBar*>(QStringLiteral("rippleDiffProgress"));
        auto* stop = dialog.findChild<QPushButton*>(QStringLiteral("rippleDiffStop"));
        QVERIFY(progress && progress->isVisible() && stop && stop->isVisible() && stop->isEnabled());
        // Row 1 composited and shown; the worker waits before row 2.
        QVERIFY(entered->tryAcquire(1, 10000));
        gate->release();
        QVERIFY(rows.wait(10000));
        QCOMPARE(dialog.shownFrames(), 1);
        QCOMPARE(dialog.changedFrames(), 3);
        QCOMPARE(progress->maximum(), 3);
        QCOMPARE(progress->value(), 1);
        QVERIFY(entered->tryAcquire(1, 10000));
        QTest::mouseClick(stop, Qt::LeftButton);
        gate->release();
        QVERIFY(finished.wait(10000));
        QVERIFY(!dialog.isComparing());
        QVERIFY(dialog.wasStopped());
        QCOMPARE(dialog.shownFrames(), 1);
        QCOMPARE(rows.count(), 1);
        QCOMPARE(rowsAsked->load(), 2); // row 3 was never begun
        QVERIFY(!progress->isVisible());
        QVERIFY(dialog.findChild<QLabel*>(QStringLiteral("rippleDiffSummary"))
                    ->text()
                    .contains(QLatin1String("stopped")));
        dialog.reject();
    }

    void undoInARecordedFrameReplays()
    {
        // A recorded frame whose strokes are undone in between other steps, from the Undo
        // action and from the History view: its replay on its predecessor gives it again (its
        // recording holds the canvas each undo and redo left).
        mouseStroke({15, 25}, {65, 35});
        QVERIFY(waitForSteps(1));
        act("actionNewFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(sim()->isRecording());
        act("actionPauseSimulation")->trigger();
        QVERIFY(sim()->waitForIdle());
        const int n = stack()->count();
        mouseStroke({10, 20}, {60, 20}); // A
        QVERIFY(waitForSteps(n + 1));
        stack()->push(new core::SetFrameMetaCommand(project(), session()->shotId(), shot().frames[1].id, 3, false, {}));
        act("actionUndo")->trigger(); // the hold: nothing of the frame's paint
        act("actionUndo")->trigger(); // A
        QVERIFY(sim()->waitForIdle());
        QCOMPARE(stack()->index(), n);
        mouseStroke({10, 40}, {60, 40}); // B
        QVERIFY(waitForSteps(n + 1));
        mouseStroke({10, 50}, {60, 50}); // C
        QVERIFY(waitForSteps(n + 2));
        stack()->setIndex(stack()->index() - 2); // as a click in the History view does: C and B
        QVERIFY(sim()->waitForIdle());
        act("actionRedo")->trigger(); // B again
        QVERIFY(sim()->waitForIdle());
        mouseStroke({20, 10}, {20, 50}); // D
        QVERIFY(waitForSteps(n + 2));
        act("actionPreviousFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 0);
        QVERIFY(sim()->waitForIdle());
        const QByteArray rec = shot().frames[1].recordedInput;
        // Each undo and redo of a stroke (A; C and B from the History view; B again) left its
        // canvas in the recording; undoing the hold left nothing there.
        QCOMPARE(int(rec.count("\"canvas.load\"")), 4);
        std::vector<core::Layer> layers = shot().layers;
        std::vector<sim::CanvasState> states = shot().frames[0].canvases;
        QString err;
        QVERIFY2(core::Resimulator::replayFrame(project()->settings(), layers, states, rec, &err), qPrintable(err));
        QVERIFY(states == shot().frames[1].canvases);
        QVERIFY(pigment(states[0]) > pigment(shot().frames[0].canvases[0]));
    }

    void laterVisitsGoOnTheRecording()
    {
        // Frame 2 made from frame 1 with stroke A, left, then visited again: a visit that does
        // nothing leaves its recording as it was; one that paints (stroke B) adds to it, and
        // the recording still makes frame 2 from frame 1.
        mouseStroke({15, 25}, {65, 35});
        QVERIFY(waitForSteps(1));
        act("actionPauseSimulation")->trigger();
        QVERIFY(sim()->waitForIdle());
        act("actionNewFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(sim()->isRecording());
        mouseStroke({10, 20}, {60, 20}); // A
        QVERIFY(waitForSteps(3));
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY(!sim()->isRecording());
        const QByteArray first = shot().frames[1].recordedInput;
        QVERIFY(!first.isEmpty());
        act("actionNextFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(sim()->waitForIdle());
        QVERIFY(sim()->isRecording());
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        QVERIFY(shot().frames[1].recordedInput == first);
        act("actionNextFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        mouseStroke({10, 45}, {60, 45}); // B
        QVERIFY(waitForSteps(4));
        act("actionPreviousFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        const QByteArray both = shot().frames[1].recordedInput;
        QVERIFY(both.size() > first.size());
        QVERIFY(both.startsWith(first.left(first.indexOf('\n'))));
        std::vector<core::Layer> layers = shot().layers;
        std::vector<sim::CanvasState> states = shot().frames[0].canvases;
        QString err;
        QVERIFY2(core::Resimulator::replayFrame(project()->settings(), layers, states, both, &err),
                 qPrintable(err));
        QVERIFY(states == shot().frames[1].canvases);
        // Without the second visit's input, frame 2 is not what it shows.
        layers = shot().layers;
        states = shot().frames[0].canvases;
        QVERIFY(core::Resimulator::replayFrame(project()->settings(), layers, states, first, &err));
        QVERIFY(!(states == shot().frames[1].canvases));
    }

    void rehearseKeepDiscard()
    {
        const int steps = stack()->count();
        act("actionRehearse")->trigger();
        QVERIFY(sim()->isRehearsing());
        mouseStroke({10, 20}, {60, 30});
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(100);
        QCOMPARE(stack()->count(), steps);
        QVERIFY(pigment(sim()->liveStates()[0]) > 0.0);
        QCOMPARE(pigment(canvasOf(0, 0)), 0.0);
        // A new frame or a re-run waits for the rehearsal's verdict (a new frame used to take the
        // paint from before the rehearsal and end it unasked).
        const int frames = session()->frameCount();
        act("actionNewFrame")->trigger();
        QCOMPARE(session()->frameCount(), frames);
        QVERIFY(sim()->isRehearsing());
        m_window->ripple()->setShowDifferences(false);
        QVERIFY(!m_window->ripple()->run(0).ok);
        QVERIFY(sim()->isRehearsing());
        act("actionDiscardRehearsal")->trigger();
        QVERIFY(!sim()->isRehearsing());
        QVERIFY(sim()->waitForIdle());
        QCOMPARE(pigment(sim()->liveStates()[0]), 0.0);
        QCOMPARE(stack()->count(), steps);
        act("actionRehearse")->trigger();
        mouseStroke({10, 20}, {60, 30});
        mouseStroke({10, 40}, {60, 40});
        QVERIFY(sim()->waitForIdle());
        QTest::qWait(100);
        act("actionKeepRehearsal")->trigger();
        QVERIFY(!sim()->isRehearsing());
        QCOMPARE(stack()->count(), steps + 1); // two strokes, one step
        QVERIFY(pigment(canvasOf(0, 0)) > 0.0);
        stack()->undo();
        QCOMPARE(pigment(canvasOf(0, 0)), 0.0);
    }

    void flipbookCacheKeptWhileScrubbing()
    {
        for (int i = 0; i < 3; ++i)
            act("actionBlankFrame")->trigger();
        QVERIFY(sim()->waitForIdle());
        ui::FlipbookCache* cache = m_window->flipbookCache();
        cache->setProject(project(), session()->shotId());
        QSignalSpy progress(cache, &ui::FlipbookCache::progress);
        cache->fill(0, 3);
        QTRY_VERIFY_WITH_TIMEOUT(cache->isComplete(0, 3), 10000);
        QCOMPARE(progress.last().at(0).toInt(), 4);
        QCOMPARE(progress.last().at(1).toInt(), 4);
        // Scrubbing keeps every image, and shows the cached one at once.
        for (int f : {0, 2, 1, 3, 2}) {
            session()->setFrameIndex(f);
            QVERIFY2(cache->isComplete(0, 3), qPrintable(QStringLiteral("after scrubbing to %1").arg(f)));
            QVERIFY(canvas()->image() && *canvas()->image() == cache->image(f));
        }
        QCOMPARE(cache->cachedCount(), 4);
        // Edits that do not change the picture keep them; an opacity change drops them.
        editLayer([](core::Layer& l) { l.name = QStringLiteral("renamed"); });
        editLayer([](core::Layer& l) { l.locked = true; });
        QVERIFY(cache->isComplete(0, 3));
        editLayer([](core::Layer& l) {
            l.locked = false;
            l.opacity = 0.5f;
        });
        QCOMPARE(cache->cachedCount(), 0);
        cache->fill(0, 3);
        QTRY_VERIFY_WITH_TIMEOUT(cache->isComplete(0, 3), 10000);
        // A canvas edit drops its frame only; the count of cached frames follows.
        const core::Id layer = shot().layers[0].id;
        stack()->push(new core::PaintCommand(project(), session()->shotId(), shot().frames[1].id, layer, canvasOf(1, 0),
                                             project()->emptyCanvas(), QStringLiteral("paint")));
        QVERIFY(!cache->contains(1));
        QVERIFY(cache->contains(0) && cache->contains(2) && cache->contains(3));
        progress.clear();
        cache->fill(0, 3);
        QTRY_VERIFY_WITH_TIMEOUT(cache->isComplete(0, 3), 10000);
        QCOMPARE(progress.last().at(0).toInt(), 4);
        // Frames moved: the range holds other frames, counted again.
        stack()->push(
            new core::InsertFrameCommand(project(), session()->shotId(), 0, core::InsertFrameCommand::Blank));
        progress.clear();
        cache->fill(0, 4);
        QTRY_VERIFY_WITH_TIMEOUT(cache->isComplete(0, 4), 10000);
        QCOMPARE(progress.size(), 1);
        QCOMPARE(progress.last().at(0).toInt(), 5);
        QCOMPARE(progress.last().at(1).toInt(), 5);
    }

    void onionSkinDropsAStaleNeighbour()
    {
        onionOverPaintedFrame();
        const core::Id f0 = shot().frames[0].id;
        ui::OnionSkinCache* onion = m_window->onionSkin();
        onion->setEnabled(true); // frame 0's render is on its way...
        QVERIFY(!onion->isReady());
        // ... when frame 0 changes: its paint is wiped, and it is asked for again.
        const core::Id layer = shot().layers[0].id;
        stack()->push(new core::PaintCommand(project(), session()->shotId(), f0, layer, canvasOf(0, 0),
                                             project()->emptyCanvas(), QStringLiteral("wipe")));
        QCOMPARE(pigment(canvasOf(0, 0)), 0.0);
        QTRY_VERIFY_WITH_TIMEOUT(onion->isReady(), 5000);
        QTest::qWait(300); // both renders are back
        ui::FrameRenderer r(1);
        const sim::Image now = r.composite(project()->settings(), shot(), 0);
        QVERIFY(onion->image(f0));
        QVERIFY2(maxDifference(*onion->image(f0), now) < 1e-5, "the onion skin shows frame 0 as it was");
    }

    void onionSkinLayerEditsOffTheGuiThread()
    {
        onionOverPaintedFrame();
        const core::Id f0 = shot().frames[0].id;
        ui::OnionSkinCache* onion = m_window->onionSkin();
        onion->setEnabled(true);
        QVERIFY(!onion->hasBackdrop()); // the worker composites it, not the GUI thread
        QTRY_VERIFY_WITH_TIMEOUT(onion->isReady(), 5000);
        QVERIFY(onion->hasBackdrop());
        const std::shared_ptr<const sim::Image> before = onion->image(f0);
        QVERIFY(before);
        // A rename or a lock changes no picture: nothing is rendered again.
        editLayer([](core::Layer& l) { l.name = QStringLiteral("renamed"); });
        editLayer([](core::Layer& l) { l.locked = true; });
        QVERIFY(onion->isReady());
        QCOMPARE(onion->image(f0), before);
        // An opacity change does: the neighbour and the backdrop come again from the worker.
        editLayer([](core::Layer& l) { l.opacity = 0.4f; });
        QVERIFY(!onion->isReady());
        QVERIFY(!onion->hasBackdrop());
        QVERIFY(!onion->image(f0));
        QTRY_VERIFY_WITH_TIMEOUT(onion->isReady(), 5000);
        QVERIFY(onion->hasBackdrop());
        ui::FrameRenderer r(1);
        QVERIFY(maxDifference(*onion->image(f0), r.composite(project()->settings(), shot(), 0)) < 1e-5);
        QVERIFY(maxDifference(*onion->image(f0), *before) > 1e-3);
    }

    // UG_TIMELINE_SHOT=DIR UG_TIMELINE_PROJECT=demo.ugproj: screenshots for the user guide.
    void screenshots()
    {
        const QString dir = qEnvironmentVariable("UG_TIMELINE_SHOT");
        if (dir.isEmpty())
            QSKIP("UG_TIMELINE_SHOT not set");
        QSignalSpy opened(m_window.get(), &ui::MainWindow::projectOpened);
        QVERIFY(m_window->openFile(qEnvironmentVariable("UG_TIMELINE_PROJECT")));
        QVERIFY(opened.wait(20000));
        session()->setFrameIndex(8);
        core::OnionSkinSettings s = m_window->onionSkin()->settings();
        s.enabled = true;
        s.before = 3;
        s.after = 2;
        s.opacity = 0.6f;
        m_window->onionSkin()->setSettings(s);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->onionSkin()->isReady(), 20000);
        QTest::qWait(3000); // thumbnails
        screen().save(dir + QStringLiteral("/timeline-onion.png"));
        s.enabled = false;
        m_window->onionSkin()->setSettings(s);
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->flipbookCache()->isComplete(0, session()->frameCount() - 1), 60000);
        QTest::qWait(700);
        screen().save(dir + QStringLiteral("/timeline-flipbook.png"));
        QTest::keyClick(m_window.get(), Qt::Key_Space);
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
    QApplication::setApplicationName(QStringLiteral("tst_timelinedock"));
    TestTimeline t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_timelinedock.moc"
