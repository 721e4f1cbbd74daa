// Contacts reach the paint through ToolEngine and FrameSimulation: strokes change the
// document as one undo step, locked layers refuse paint, mask tools paint the mask, and
// the same contacts give the same paint.
#include "TestUtil.h"

#include <core/FrameSimulation.h>
#include <core/ToolEngine.h>

#include <QtTest>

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
