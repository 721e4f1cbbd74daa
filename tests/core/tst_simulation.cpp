// Contacts reach the paint through ToolEngine and FrameSimulation: strokes change the
// document as one undo step, locked layers refuse paint, mask tools paint the mask, and
// the same contacts give the same paint.
#include "TestUtil.h"

#include <core/FrameSimulation.h>
#include <core/ToolEngine.h>

#include <QtTest>

#include <cmath>
#include <limits>

using namespace ug;
using namespace ug::core;

namespace {
input::Contact contact(input::ContactPhase phase, double x, double y, qint64 us, quint32 id = 1)
{
    input::Contact c;
    c.id = id;
    c.phase = phase;
    c.positionMm = {x, y};
    c.timeUs = us;
    c.pressure = 0.8;
    c.capabilities = input::Contact::HasPressure;
    c.tool = input::ToolHint::Stylus;
    return c;
}
// A straight stroke from (x0, y0) to (x1, y1) in n moves, 8 ms apart.
std::vector<input::Contact> stroke(double x0, double y0, double x1, double y1, int n = 20, quint32 id = 1)
{
    std::vector<input::Contact> out{contact(input::ContactPhase::Down, x0, y0, 0, id)};
    for (int i = 1; i <= n; ++i)
        out.push_back(contact(input::ContactPhase::Move, x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n, i * 8000, id));
    out.push_back(contact(input::ContactPhase::Up, x1, y1, (n + 1) * 8000, id));
    return out;
}
const Shot& firstShot(const Project& p)
{
    return p.scenes().front().shots.front();
}
} // namespace

class TestSimulation : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void brushStrokeIsOneUndoStep()
    {
        auto p = test::makeProject(128, 128, 1, 2, false);
        const Shot& s = firstShot(*p);
        FrameSimulation sim(p->settings(), s, 0, sim::Backend::Cpu, 1);
        sim.setActiveLayer(1);
        sim.tools().setActiveTool(ToolId::Brush);
        ToolSettings b = sim.tools().settings(ToolId::Brush);
        b.pigment = 10; // French Ultramarine
        sim.tools().setSettings(ToolId::Brush, b);
        const sim::CanvasState before = s.frames[0].canvases[1];
        for (const auto& c : stroke(5, 10, 20, 12))
            sim.applyContact(c);
        QVERIFY(sim.hasPendingStroke());
        StrokeRecord r = sim.takeStroke();
        QCOMPARE(r.layer, 1);
        QVERIFY(r.layerChanged); // the brush's pigment took a slot
        QCOMPARE(r.layerAfter.pigmentSlots[0], 10);
        QVERIFY(r.after.total(sim::Channel::Water) > 0.0);
        QVERIFY(r.after.totalSuspended(0) + r.after.totalDeposited(0) > 0.0);
        QVERIFY(r.before == before);
        pushStroke(*p, s.id, s.frames[0].id, r);
        QCOMPARE(p->undoStack()->count(), 1);
        QVERIFY(firstShot(*p).frames[0].canvases[1] == r.after);
        QCOMPARE(firstShot(*p).layers[1].pigmentSlots[0], 10);
        p->undoStack()->undo();
        QVERIFY(firstShot(*p).frames[0].canvases[1] == before);
        QCOMPARE(firstShot(*p).layers[1].pigmentSlots[0], -1);
        p->undoStack()->redo();
        QVERIFY(firstShot(*p).frames[0].canvases[1] == r.after);
    }

    // A flick at 1.25 m/s (samples 10 mm apart, more than twice the brush's width) is one
    // continuous line, not a row of dabs (laid at one spot per sample it had gaps with no
    // pigment at all). The tuft lags after landing, so the line thins there but never breaks.
    void fastStrokeIsContinuous()
    {
        auto p = test::makeProject(256, 96, 1, 1, false);
        const Shot& s = firstShot(*p);
        FrameSimulation sim(p->settings(), s, 0, sim::Backend::Cpu, 1);
        ToolSettings b = sim.tools().settings(ToolId::Brush);
        b.load = 1.0;
        sim.tools().setSettings(ToolId::Brush, b);
        for (const auto& c : stroke(5, 10, 45, 10, 4))
            sim.applyContact(c);
        QVERIFY(sim.hasPendingStroke());
        const sim::CanvasState st = sim.takeStroke().after;
        const int row = int(10 / 0.2);
        double lo = 1e30, hi = 0.0;
        for (int x = int(12 / 0.2); x <= int(40 / 0.2); ++x) {
            double v = 0.0;
            for (int dy = -2; dy <= 2; ++dy)
                v += st.grid().at(sim::CanvasState::suspendedChannel(0), x, row + dy) +
                     st.grid().at(sim::CanvasState::depositedChannel(0), x, row + dy);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        QVERIFY(hi > 0.0);
        QVERIFY2(lo > 0.15 * hi, qPrintable(QStringLiteral("pigment along the stroke %1..%2").arg(lo).arg(hi)));
    }

    // The same stroke sampled at 60, 120, 240 and 480 Hz lays the same paint, with no gap, at a
    // painter's and at a flick's speed: the tuft follows a quick sample in substeps, each laying
    // its own contact, and a sample's footprint (which covers what it swept) is laid once. (A
    // round at 1 m/s laid 104 at 60 Hz and 77 at 480; at 1 m/s and 60 Hz it left 8 mm gaps.)
    void strokeDoesNotFollowTheSampleRate_data()
    {
        QTest::addColumn<QString>("brush");
        QTest::addColumn<double>("speed"); // mm/s
        QTest::addColumn<double>("tolerance");
        QTest::newRow("round, 200 mm/s") << QStringLiteral("round") << 200.0 << 0.03;
        QTest::newRow("round, 1 m/s") << QStringLiteral("round") << 1000.0 << 0.03;
        QTest::newRow("round, 2 m/s") << QStringLiteral("round") << 2000.0 << 0.03;
        QTest::newRow("flat, 1 m/s") << QStringLiteral("flat") << 1000.0 << 0.03;
        QTest::newRow("mop, 1 m/s") << QStringLiteral("mop") << 1000.0 << 0.03;
        QTest::newRow("fan, 200 mm/s") << QStringLiteral("fan") << 200.0 << 0.03;
        QTest::newRow("filbert, 1 m/s") << QStringLiteral("filbert") << 1000.0 << 0.03;
        // The knife's edge is a line a tenth of a sample thick: looser.
        QTest::newRow("knife, 200 mm/s") << QStringLiteral("knife") << 200.0 << 0.2;
        QTest::newRow("knife, 1 m/s") << QStringLiteral("knife") << 1000.0 << 0.05;
    }
    void strokeDoesNotFollowTheSampleRate()
    {
        QFETCH(QString, brush);
        QFETCH(double, speed);
        QFETCH(double, tolerance);
        const double cell = 0.2, x0 = 10.0, len = 50.0, y = 10.0;
        struct Laid
        {
            double pigment = 0.0;
            int gaps = 0;
        };
        auto run = [&](double hz) {
            auto p = test::makeProject(400, 100, 1, 1, false);
            FrameSimulation sim(p->settings(), firstShot(*p), 0, sim::Backend::Cpu, 1);
            sim.tools().setActiveTool(ToolId::Brush);
            const auto presets = sim::brush::BrushPreset::defaults();
            sim.tools().setActiveBrush(sim::brush::BrushPreset::find(presets, brush.toStdString()));
            ToolSettings b = sim.tools().settings(ToolId::Brush);
            b.load = 1.0;
            sim.tools().setSettings(ToolId::Brush, b);
            const qint64 dtUs = qint64(std::lround(1e6 / hz));
            const int n = int(std::lround(len / speed * hz));
            sim.applyContact(contact(input::ContactPhase::Down, x0, y, 0));
            for (int i = 1; i <= n; ++i)
                sim.applyContact(contact(input::ContactPhase::Move, x0 + len * i / n, y, i * dtUs));
            sim.applyContact(contact(input::ContactPhase::Up, x0 + len, y, (n + 1) * dtUs));
            const sim::CanvasState st = sim.takeStroke().after;
            Laid l;
            l.pigment = (st.totalSuspended(0) + st.totalDeposited(0)) * cell * cell;
            for (int x = int((x0 + 3.0) / cell); x < int((x0 + len - 3.0) / cell); ++x) {
                double v = 0.0;
                for (int yy = 0; yy < st.height(); ++yy)
                    v += st.grid().at(sim::CanvasState::suspendedChannel(0), x, yy) +
                         st.grid().at(sim::CanvasState::depositedChannel(0), x, yy);
                l.gaps += v <= 1e-6 ? 1 : 0;
            }
            return l;
        };
        const Laid ref = run(480.0);
        QVERIFY(ref.pigment > 0.0);
        QCOMPARE(ref.gaps, 0);
        for (const double hz : {60.0, 120.0, 240.0}) {
            const Laid l = run(hz);
            qInfo("%s at %.0f mm/s, %.0f Hz: pigment %.3f (480 Hz: %.3f), %d empty columns",
                  qPrintable(brush), speed, hz, l.pigment, ref.pigment, l.gaps);
            QCOMPARE(l.gaps, 0);
            QVERIFY2(std::abs(l.pigment - ref.pigment) <= tolerance * ref.pigment,
                     qPrintable(
                         QStringLiteral("%1 Hz laid %2, 480 Hz %3").arg(hz).arg(l.pigment).arg(ref.pigment)));
        }
    }

    // A rinsed brush lays water and no pigment, its lift included: the lift's substeps are
    // filled from the brush that lifted (they took the palette's paint once the contact was let go).
    void rinsedBrushLaysNoPigment()
    {
        auto p = test::makeProject(128, 64, 1, 1, false);
        FrameSimulation sim(p->settings(), firstShot(*p), 0, sim::Backend::Cpu, 1);
        sim.tools().setActiveTool(ToolId::Brush);
        ToolSettings b = sim.tools().settings(ToolId::Brush);
        b.load = 1.0;
        sim.tools().setSettings(ToolId::Brush, b);
        sim.tools().cleanBrush();
        for (const auto& c : stroke(10, 10, 30, 10, 8))
            sim.applyContact(c);
        QVERIFY(sim.hasPendingStroke());
        const sim::CanvasState after = sim.takeStroke().after;
        QVERIFY(after.total(sim::Channel::Water) > 0.0);
        QCOMPARE(after.totalSuspended(0) + after.totalDeposited(0), 0.0);
    }

    // A sample the brush model refuses (here a pressure that is not a number) has no op and says
    // why; the contact goes on, and ends with its stroke recorded, and the next stroke is a new
    // one (a refused sample used to leave the contact behind: every later stroke painted nothing).
    void refusedSampleLeavesNoContactBehind()
    {
        auto p = test::makeProject(128, 64, 1, 1, false);
        FrameSimulation sim(p->settings(), firstShot(*p), 0, sim::Backend::Cpu, 1);
        sim.tools().setActiveTool(ToolId::Brush);
        input::Contact bad = contact(input::ContactPhase::Down, 10, 10, 0);
        bad.pressure = std::numeric_limits<double>::quiet_NaN();
        FrameSimulation::ContactResult r = sim.applyContact(bad);
        QVERIFY(!r.warning.isEmpty());
        QCOMPARE(sim.tools().activeContacts(), 0);
        // A stroke with a refused sample in the middle: recorded when it lifts.
        const auto good = stroke(10, 10, 30, 10, 8);
        for (std::size_t i = 0; i < good.size(); ++i) {
            input::Contact c = good[i];
            if (i == 4)
                c.pressure = std::numeric_limits<double>::quiet_NaN();
            r = sim.applyContact(c);
            QCOMPARE(r.warning.isEmpty(), i != 4);
        }
        QCOMPARE(sim.tools().activeContacts(), 0);
        QVERIFY(sim.hasPendingStroke());
        QVERIFY(sim.takeStroke().after.totalSuspended(0) + sim.state(0).totalDeposited(0) > 0.0);
        for (const auto& c : stroke(10, 30, 30, 30, 8))
            sim.applyContact(c);
        QVERIFY(sim.hasPendingStroke());
    }

    // Tools and presets: a pen lying flat (90 degrees, as a tablet reports) draws as far as the
    // model leans (it refused every sample above 86 degrees); another preset is another brush,
    // which starts from the palette; a kept load at another size creates no paint.
    void brushChangesAndFlatPens()
    {
        ToolEngine e;
        e.setCanvasCellMm(0.2);
        for (const ToolId tool : {ToolId::Pencil, ToolId::Pastel, ToolId::Brush}) {
            e.setActiveTool(tool);
            input::Contact c = contact(input::ContactPhase::Down, 10, 10, 0);
            c.capabilities = input::Contact::HasPressure | input::Contact::HasTilt;
            c.tiltXDeg = 90.0;
            ToolEngine::Output out = e.process(c, [](int) { return 0; });
            QVERIFY2(out.error.isEmpty(), qPrintable(out.error));
            c.phase = input::ContactPhase::Move;
            c.positionMm = {12, 10};
            c.timeUs = 16000;
            out = e.process(c, [](int) { return 0; });
            QVERIFY2(out.error.isEmpty(), qPrintable(out.error));
            QVERIFY(out.hasOp);
            if (tool != ToolId::Brush)
                QCOMPARE(out.op.tiltX, 1.5);
            c.phase = input::ContactPhase::Up;
            e.process(c, [](int) { return 0; });
        }
        // Keep the load; a round's load does not become a mop's.
        e.setActiveTool(ToolId::Brush);
        e.setKeepBrushLoad(true);
        const auto presets = sim::brush::BrushPreset::defaults();
        e.setActiveBrush(sim::brush::BrushPreset::find(presets, "round"));
        auto touch = [&](qint64 us) {
            input::Contact c = contact(input::ContactPhase::Down, 10, 10, us);
            e.process(c, [](int) { return 0; });
            const double held = e.brushLoad(c)->totalPigment();
            c.phase = input::ContactPhase::Up;
            c.timeUs = us + 10000;
            e.process(c, [](int) { return 0; });
            return held;
        };
        touch(100000);
        QVERIFY(e.carriedLoad());
        const double carried = e.carriedLoad()->totalPigment();
        ToolSettings b = e.settings(ToolId::Brush);
        b.sizeMm *= 2.0;
        e.setSettings(ToolId::Brush, b);
        QVERIFY(touch(200000) <= carried * (1.0 + 1e-12)); // bigger: what it held, no more
        e.setActiveBrush(sim::brush::BrushPreset::find(presets, "mop"));
        QVERIFY(!e.carriedLoad());
    }

    void fingerPushMovesPaintAndKeepsIt()
    {
        auto p = test::makeProject(128, 128, 1, 1, false);
        FrameSimulation sim(p->settings(), firstShot(*p), 0, sim::Backend::Cpu, 1);
        sim.tools().setActiveTool(ToolId::Brush);
        for (const auto& c : stroke(10, 12, 11, 12, 4))
            sim.applyContact(c);
        sim.takeStroke();
        const sim::CanvasState painted = sim.state(0);
        const double water = painted.total(sim::Channel::Water);
        sim.tools().setActiveTool(ToolId::Finger);
        for (const auto& c : stroke(8, 12, 18, 12, 30, 2))
            sim.applyContact(c);
        const StrokeRecord r = sim.takeStroke();
        QVERIFY(!(r.after == painted));
        QVERIFY(qAbs(r.after.total(sim::Channel::Water) - water) <= 1e-5 * water);
        // Paint moved to the right: its centre of mass in x grew.
        auto centre = [](const sim::CanvasState& c) {
            double m = 0, mx = 0;
            for (int y = 0; y < c.height(); ++y)
                for (int x = 0; x < c.width(); ++x) {
                    const double w = c.at(sim::Channel::Water, x, y);
                    m += w;
                    mx += w * x;
                }
            return mx / m;
        };
        QVERIFY(centre(r.after) > centre(painted) + 1.0);
    }

    void lockedLayerRefusesPaint()
    {
        auto p = test::makeProject(64, 64, 1, 1, false);
        Shot shot = firstShot(*p);
        shot.layers[0].locked = true;
        FrameSimulation sim(p->settings(), shot, 0, sim::Backend::Cpu, 1);
        const auto res = sim.applyContact(contact(input::ContactPhase::Down, 5, 5, 0));
        QCOMPARE(res.warning, QStringLiteral("layer 'Layer 1' is locked"));
        sim.applyContact(contact(input::ContactPhase::Up, 5, 5, 1000));
        QVERIFY(!sim.hasPendingStroke());
        QCOMPARE(sim.state(0).grid().nonEmptyPlanes(), 0);
    }

    void maskToolPaintsTheMaskAndMaskBlocksPaint()
    {
        auto p = test::makeProject(64, 64, 1, 1, false);
        FrameSimulation sim(p->settings(), firstShot(*p), 0, sim::Backend::Cpu, 1);
        sim.tools().setActiveTool(ToolId::MaskBrush);
        ToolSettings m = sim.tools().settings(ToolId::MaskBrush);
        m.sizeMm = 6.0;
        m.hardness = 1.0;
        sim.tools().setSettings(ToolId::MaskBrush, m);
        for (const auto& c : stroke(2, 6, 10, 6, 8))
            sim.applyContact(c);
        StrokeRecord r = sim.takeStroke();
        QVERIFY(r.layerChanged);
        QVERIFY(!r.layerAfter.mask.isNull());
        QVERIFY(r.layerAfter.mask.at(0, 30, 30) > 0.5f); // (6 mm, 6 mm) at 0.2 mm cells
        QCOMPARE(r.layerAfter.mask.at(0, 30, 55), 0.0f);
        pushStroke(*p, firstShot(*p).id, firstShot(*p).frames[0].id, r);
        // Enable it and paint across: nothing lands under the mask.
        Shot shot = firstShot(*p);
        shot.layers[0].maskEnabled = true;
        FrameSimulation sim2(p->settings(), shot, 0, sim::Backend::Cpu, 1);
        sim2.tools().setActiveTool(ToolId::Brush);
        for (const auto& c : stroke(1, 6, 12, 6, 20))
            sim2.applyContact(c);
        const sim::CanvasState after = sim2.takeStroke().after;
        QCOMPARE(after.at(sim::Channel::Water, 30, 30), 0.0f);
        QVERIFY(after.total(sim::Channel::Water) > 0.0);
        // Beyond the mask the brush lays pigment too (it did not spend it on masked cells).
        double pigment = 0.0;
        for (int k = 0; k < after.pigmentSlots(); ++k)
            pigment += after.totalSuspended(k) + after.totalDeposited(k);
        qInfo("pigment beyond the mask %g, water %g", pigment, after.total(sim::Channel::Water));
        QVERIFY(pigment > 0.0);
        p->undoStack()->undo();
        QVERIFY(firstShot(*p).layers[0].mask.isNull());
    }

    void brushAfterMaskInTheSameSimulation()
    {
        // As the application does it: one live simulation, the mask painted, then enabled
        // (the layer settings reloaded), then a long brush stroke across it.
        auto p = test::makeProject(256, 192, 1, 1, false);
        FrameSimulation sim(p->settings(), firstShot(*p), 0, sim::Backend::Cpu, 1);
        sim.tools().setActiveTool(ToolId::MaskBrush);
        ToolSettings m = sim.tools().settings(ToolId::MaskBrush);
        m.sizeMm = 20.0;
        m.hardness = 1.0;
        sim.tools().setSettings(ToolId::MaskBrush, m);
        for (double y = 5; y <= 35; y += 10) {
            for (const auto& c : stroke(2, y, 20, y, 4))
                sim.applyContact(c);
            pushStroke(*p, firstShot(*p).id, firstShot(*p).frames[0].id, sim.takeStroke());
        }
        Shot shot = firstShot(*p);
        shot.layers[0].maskEnabled = true;
        sim.load(p->settings(), shot, 0); // the application reloads the frame
        sim.tools().setActiveTool(ToolId::Brush);
        for (const auto& c : stroke(3, 18, 48, 18, 60))
            sim.applyContact(c);
        const sim::CanvasState after = sim.takeStroke().after;
        double left = 0.0, right = 0.0;
        for (int y = 80; y <= 100; ++y)
            for (int x = 0; x < 256; ++x) {
                double v = 0.0;
                for (int k = 0; k < after.pigmentSlots(); ++k)
                    v += after.grid().at(sim::CanvasState::suspendedChannel(k), x, y) + after.grid().at(sim::CanvasState::depositedChannel(k), x, y);
                (x < 100 ? left : right) += v;
            }
        qInfo("pigment under the mask %g, beyond it %g", left, right);
        QCOMPARE(left, 0.0);
        QVERIFY(right > 0.0);
    }

    void sameContactsSamePaint()
    {
        auto p = test::makeProject(128, 96, 1, 1, false);
        auto run = [&](int threads) {
            FrameSimulation sim(p->settings(), firstShot(*p), 0, sim::Backend::Cpu, threads);
            sim.tools().setActiveTool(ToolId::Brush);
            for (const auto& c : stroke(4, 4, 20, 15, 25))
                sim.applyContact(c);
            sim.step(0.05);
            sim.tools().setActiveTool(ToolId::Finger);
            for (const auto& c : stroke(6, 4, 22, 10, 25, 7))
                sim.applyContact(c);
            sim.step(0.05);
            return sim.state(0);
        };
        const sim::CanvasState a = run(1);
        QVERIFY(a == run(1));
        QVERIFY(a == run(2));
    }

    // The live composite reuses the tiles of the one before whose inputs did not change: after
    // every kind of change it must be what a composite from nothing gives, bit for bit.
    void compositeFollowsEveryChange()
    {
        auto p = test::makeProject(160, 96, 3, 2, true);
        Shot shot = firstShot(*p);
        shot.layers[1].medium = sim::Medium::Impasto; // lit from its height, glossier wet
        FrameSimulation sim(p->settings(), shot, 0, sim::Backend::Cpu, 2);
        auto fresh = [&](bool alpha) {
            Shot one = shot;
            one.layers = std::vector<Layer>(sim.layerCount());
            for (int l = 0; l < sim.layerCount(); ++l)
                one.layers[std::size_t(l)] = sim.layer(l);
            Frame f;
            f.id = sim.frameId();
            f.canvases = sim.states();
            one.frames = {f};
            FrameSimulation ref(sim.settings(), one, 0, sim::Backend::Cpu, 1);
            return ref.composite(alpha);
        };
        auto same = [&](const char* after, bool alpha = false) {
            const sim::Image a = sim.composite(alpha), b = fresh(alpha);
            if (a.channels != b.channels || a.pixels != b.pixels)
                qWarning("the composite after %s differs from one made from nothing", after);
            return a.channels == b.channels && a.pixels == b.pixels;
        };
        QVERIFY(same("the first load"));
        QVERIFY(same("nothing"));
        sim.tools().setActiveTool(ToolId::Brush);
        for (const auto& c : stroke(4, 4, 20, 15, 25))
            sim.applyContact(c);
        QVERIFY(same("a stroke"));
        sim.step(0.05);
        QVERIFY(same("a step"));
        QVERIFY(same("a step, with alpha", true));
        QVERIFY(same("going back without alpha"));
        sim.load(p->settings(), shot, 1);
        QVERIFY(same("loading the next frame"));
        Shot changed = shot;
        changed.layers[1].opacity = 0.5f;
        sim.updateLayers(p->settings(), changed);
        QVERIFY(same("a layer's opacity"));
        changed.layers[0].visible = false;
        sim.updateLayers(p->settings(), changed);
        QVERIFY(same("a hidden layer"));
        changed.layers[0].visible = true;
        sim.updateLayers(p->settings(), changed);
        sim.dryNow(-1);
        QVERIFY(same("Dry now"));
        sim.setState(0, shot.frames[2].canvases[0]);
        QVERIFY(same("a state set from another frame"));
        // One cell of one channel that the composite reads, in a tile nothing else changed.
        struct Edit
        {
            int layer;
            int channel;
            const char* what;
            int x = 100, y = 70; // in tile (1, 1)
        };
        const Edit edits[] = {{0, sim::CanvasState::suspendedChannel(0), "suspended pigment"},
                              {0, sim::CanvasState::depositedChannel(0), "deposited pigment"},
                              {1, sim::CanvasState::suspendedChannel(0), "impasto's suspended pigment"},
                              {1, int(sim::Channel::PaintVolume), "paint height"},
                              {1, int(sim::Channel::DryVolume), "dried paint height"},
                              {1, int(sim::Channel::Wetness), "wetness"},
                              // Lights the edge of tile (1, 1), whose planes are unchanged.
                              {1, int(sim::Channel::PaintVolume), "paint height next door", 128, 70}};
        {
            sim::CanvasState st = sim.state(1); // wet impasto paint to light
            for (const int x : {100, 127, 128}) {
                st.grid().set(sim::CanvasState::suspendedChannel(0), x, 70, 0.5f);
                st.grid().set(int(sim::Channel::PaintVolume), x, 70, 0.2f);
                st.grid().set(int(sim::Channel::Wetness), x, 70, 0.5f);
            }
            sim.setState(1, st);
            QVERIFY(same("wet impasto paint"));
        }
        for (const Edit& e : edits) {
            const sim::Image before = sim.composite(false);
            sim::CanvasState st = sim.state(e.layer);
            st.grid().set(e.channel, e.x, e.y, st.grid().at(e.channel, e.x, e.y) + 0.3f);
            sim.setState(e.layer, st);
            if (!same(e.what))
                QFAIL(e.what);
            if (sim.composite(false).pixels == before.pixels)
                QFAIL(qPrintable(
                    QStringLiteral("%1 changed nothing in the picture").arg(QLatin1String(e.what))));
        }
        ProjectSettings other = p->settings();
        other.substrate = sim::Substrate::ColdPress;
        sim.load(other, changed, 2);
        QVERIFY(same("another substrate"));
    }

    void engineMapsDevicesToTools()
    {
        ToolEngine e;
        e.setActiveTool(ToolId::Brush);
        input::Contact c = contact(input::ContactPhase::Down, 1, 1, 0);
        c.tool = input::ToolHint::Eraser;
        QCOMPARE(e.toolFor(c), ToolId::PigmentEraser);
        c.tool = input::ToolHint::Stylus;
        QCOMPARE(e.toolFor(c), ToolId::Brush);
        // Velocity of a move comes from the motion over its interval.
        e.process(contact(input::ContactPhase::Down, 1, 1, 0), {});
        const auto out = e.process(contact(input::ContactPhase::Move, 3, 1, 20000), {});
        QVERIFY(out.hasOp);
        QCOMPARE(out.op.dt, 0.02);
        QCOMPARE(out.op.vx, 100.0);
        QCOMPARE(out.op.x, 1.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, e.setSettings(ToolId::Brush, ToolSettings{-1, 1, 0, 0, 0, 1, 0}));
    }
};

QTEST_MAIN(TestSimulation)
#include "tst_simulation.moc"
