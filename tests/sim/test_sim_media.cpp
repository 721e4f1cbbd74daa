// Impasto, dry media, drying control, tools, paper and the fill helper.
#include "SimTestUtil.h"

#include <sim/Compositor.h>
#include <sim/CpuStepper.h>
#include <sim/Fill.h>
#include <sim/Paper.h>

#include <QtCore/QElapsedTimer>
#include <QtTest/QtTest>

using namespace ug::sim;
using namespace ug::sim::test;

class TestSimMedia : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void impastoRidgeMovesAndKeepsVolume();
    void impastoStaysPutUnlessPushed();
    void impastoLightingFollowsHeight();
    void compositeUsesTheLayersFiller();
    void spatulaFlattens();
    void spatulaFlattensAtARate_data();
    void spatulaFlattensAtARate();
    void pushDragsTheFilmAtARate_data();
    void pushDragsTheFilmAtARate();
    void dryMediaOnGlassFollowPressure();
    void pastelPrefersGrainPeaks();
    void pastelSmearsWithoutCreatingPigment();
    void pencilIsLighterThanPastel();
    void pausedDryingKeepsWater();
    void permanentlyWetNeverDries();
    void dryingSpeedScalesDrying();
    void toolsRemoveAndAdd();
    void tissueLiftsWetOilPaint();
    void scrubbingLiftsStainingPigmentLess();
    void rateToolsActForTheirTime_data();
    void rateToolsActForTheirTime();
    void contactToolsActAtARate_data();
    void contactToolsActAtARate();
    void paperIsDeterministicAndResolutionIndependent();
    void paperMaxDownhillSum();
    void fillIsDeterministicAndFast();
};

namespace {
double centroidX(const CanvasState& s, int ch, double dx)
{
    double m0 = 0.0, mx = 0.0;
    for (int y = 0; y < s.height(); ++y)
        for (int x = 0; x < s.width(); ++x) {
            const double v = s.grid().at(ch, x, y);
            m0 += v;
            mx += v * (x + 0.5) * dx;
        }
    return mx / m0;
}
// A ridge of impasto paint along y at x = x0 mm.
void ridge(CanvasState& s, double dx, double x0, float height)
{
    for (int y = 0; y < s.height(); ++y)
        for (int x = 0; x < s.width(); ++x) {
            const double d = std::abs((x + 0.5) * dx - x0);
            if (d < 1.5 && y > 16 && y < s.height() - 16) {
                const float h = height * float(1.0 - d / 1.5);
                s.set(Channel::PaintVolume, x, y, h);
                s.grid().set(CanvasState::suspendedChannel(0), x, y, h);
                s.set(Channel::Wetness, x, y, 1.0f);
            }
        }
}
} // namespace

void TestSimMedia::impastoRidgeMovesAndKeepsVolume()
{
    const double mm = 32.0, dx = mm / 128;
    LayerSetup s = setup(128, mm, Medium::Impasto, Substrate::Glass, {curtis("Cadmium Red")});
    CpuStepper st(s, 2);
    CanvasState s0(128, 128, 1);
    ridge(s0, dx, 10.0, 1.0f);
    st.setState(s0);
    const double v0 = s0.total(Channel::PaintVolume), x0 = centroidX(s0, int(Channel::PaintVolume), dx);
    // A wide spatula-like finger sweeps across the ridge, 6 mm in 0.3 s.
    for (int i = 0; i < 18; ++i) {
        ToolOp p = pushOp(10.0 + i * 20.0 / 60, 16, 20.0, 0.0, 14.0, 1.0 / 60);
        p.hardness = 0.8;
        st.apply(p);
        st.step(1.0 / 60);
    }
    const CanvasState out = st.state();
    const double v1 = out.total(Channel::PaintVolume) + out.total(Channel::DryVolume);
    const double x1 = centroidX(out, int(Channel::PaintVolume), dx);
    qInfo("ridge: centroid %.2f -> %.2f mm, volume %.6g -> %.6g", x0, x1, v0, v1);
    QVERIFY(x1 - x0 > 4.0);
    QVERIFY(std::abs(v1 - v0) <= 1e-5 * v0);
}

void TestSimMedia::impastoStaysPutUnlessPushed()
{
    LayerSetup s = setup(64, 16.0, Medium::Impasto, Substrate::Glass, {curtis("Cadmium Red")});
    CpuStepper st(s, 1);
    CanvasState s0(64, 64, 1);
    ridge(s0, 0.25, 8.0, 1.0f);
    st.setState(s0);
    for (int i = 0; i < 50; ++i)
        st.step(0.5);
    const CanvasState out = st.state();
    // Only the drying clock ran: volume and pigment did not move.
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            QCOMPARE(out.at(Channel::PaintVolume, x, y), s0.at(Channel::PaintVolume, x, y));
    QVERIFY(out.at(Channel::Wetness, 32, 32) < 1.0f && out.at(Channel::Wetness, 32, 32) > 0.99f);
    // Slow drying: an hour at normal speed; dry it now and pushing no longer moves it.
    st.dryNow();
    const CanvasState dried = st.state();
    QCOMPARE(dried.total(Channel::PaintVolume), 0.0);
    QVERIFY(std::abs(dried.total(Channel::DryVolume) - s0.total(Channel::PaintVolume)) < 1e-6 * s0.total(Channel::PaintVolume));
    st.apply(pushOp(8.0, 8.0, 30.0, 0.0, 6.0, 0.1));
    QVERIFY(st.state() == dried);
}

void TestSimMedia::impastoLightingFollowsHeight()
{
    const CanvasGeometry g{64, 64, 16.0, 16.0};
    const Paper paper(Substrate::HotPress, 1, g);
    const std::vector<Pigment> pig = {curtis("Cadmium Yellow")};
    CanvasState flat(64, 64, 1), bumpy(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            flat.set(Channel::PaintVolume, x, y, 0.5f);
            flat.grid().set(CanvasState::suspendedChannel(0), x, y, 0.5f);
            const float h = 0.5f + 0.3f * float(std::sin(x * 0.3));
            bumpy.set(Channel::PaintVolume, x, y, h);
            bumpy.grid().set(CanvasState::suspendedChannel(0), x, y, 0.5f);
        }
    Compositor comp(1);
    const Image a = comp.composite({{&flat, pig, Medium::Impasto, 1.0f, true}}, paper);
    const Image b = comp.composite({{&bumpy, pig, Medium::Impasto, 1.0f, true}}, paper);
    CompositeSettings off;
    off.impastoLighting = false;
    const Image c = comp.composite({{&flat, pig, Medium::Impasto, 1.0f, true}}, paper, off);
    // Flat paint: lighting only adds the same gloss everywhere (paper texture aside).
    // Slopes facing the light (it comes from -x: rising towards +x) are brighter than
    // slopes facing away.
    double lit = 0.0, away = 0.0;
    for (int x = 2; x < 62; ++x) {
        const double slope = std::cos(x * 0.3); // sign of dh/dx
        if (slope > 0.5)
            lit += b.at(x, 32, 1) - c.at(x, 32, 1);
        if (slope < -0.5)
            away += b.at(x, 32, 1) - c.at(x, 32, 1);
    }
    qInfo("impasto lighting: flat %.4f (unlit %.4f); lit minus unlit, facing light %.3f, facing away %.3f",
          a.at(32, 32, 1), c.at(32, 32, 1), lit, away);
    QVERIFY(std::abs((a.at(32, 32, 1) - c.at(32, 32, 1)) - (a.at(10, 32, 1) - c.at(10, 32, 1))) < 1e-5);
    QVERIFY(lit > away + 0.5);
}

// A layer's white filler is the one of the parameters it runs with (CompositeLayer's filler),
// its medium's preset when unset: the same image for the preset's values, another for others.
void TestSimMedia::compositeUsesTheLayersFiller()
{
    LayerSetup s = setup(64, 16.0, Medium::Gouache, Substrate::Glass, {curtis("Ultramarine Blue")});
    CpuStepper st(s, 1);
    st.apply(deposit(8, 8, 5.0, 0.2, 0, 0.8f));
    st.step(0.1);
    const CanvasState painted = st.state();
    CompositeLayer l{&painted, s.pigments, Medium::Gouache, 1.0f, true};
    Compositor comp(1);
    const Image preset = comp.composite({l}, *s.paper, {});
    l.fillerScattering = float(s.params.fillerScattering);
    l.fillerAbsorption = float(s.params.fillerAbsorption);
    const Image same = comp.composite({l}, *s.paper, {});
    l.fillerScattering = 0.0f; // no body: the pigment alone
    const Image none = comp.composite({l}, *s.paper, {});
    QVERIFY(s.params.fillerScattering > 0.0);
    QVERIFY(preset.pixels == same.pixels);
    double apart = 0.0;
    for (std::size_t i = 0; i < none.pixels.size(); ++i)
        apart = std::max(apart, double(std::abs(none.pixels[i] - preset.pixels[i])));
    qInfo("gouache without its filler differs by up to %.4f", apart);
    QVERIFY(apart > 0.01);
}

void TestSimMedia::spatulaFlattens()
{
    const double mm = 25.6, dx = mm / 128; // the application's 0.2 mm cells
    LayerSetup s = setup(128, mm, Medium::Impasto, Substrate::Glass, {curtis("Cadmium Red")});
    CpuStepper st(s, 2);
    CanvasState s0(128, 128, 1);
    ridge(s0, dx, 16.0, 1.0f);
    st.setState(s0);
    auto peak = [](const CanvasState& o) {
        float m = 0.0f;
        for (int x = 0; x < 128; ++x)
            m = std::max(m, o.at(Channel::PaintVolume, x, 64));
        return m;
    };
    const double v0 = s0.total(Channel::PaintVolume);
    for (int i = 0; i < 20; ++i) {
        ToolOp op = pushOp(16, 16, 0.0, 0.0, 8.0, 1.0 / 60);
        op.kind = ToolKind::Spatula;
        st.apply(op);
    }
    const CanvasState out = st.state();
    qInfo("spatula: ridge peak %.3f -> %.3f", peak(s0), peak(out));
    QVERIFY(peak(out) < 0.8f * peak(s0));
    QVERIFY(std::abs(out.total(Channel::PaintVolume) - v0) <= 1e-5 * v0);
}

// The knife flattens as a diffusion (ops::kFlattenDiffusion): held on a ridge for the same
// time, a 240 Hz pen flattens it as much as a 60 Hz mouse, and a canvas of 0.1 mm cells as one
// of 0.2 mm. (It flattened by a fixed fraction per op: three times as much at 240 Hz, a quarter
// as much at 0.1 mm.)
void TestSimMedia::spatulaFlattensAtARate_data()
{
    QTest::addColumn<int>("hz");
    QTest::addColumn<int>("cells");
    QTest::newRow("240 Hz, 0.2 mm") << 240 << 128;
    QTest::newRow("60 Hz, 0.1 mm") << 60 << 256;
    QTest::newRow("120 Hz, 0.1 mm") << 120 << 256;
}

void TestSimMedia::spatulaFlattensAtARate()
{
    QFETCH(int, hz);
    QFETCH(int, cells);
    // A ridge 1 mm high (Gaussian, 1 mm wide) under a knife held still for 0.25 s.
    auto held = [](int rate, int n) {
        const double mm = 25.6, dx = mm / n;
        LayerSetup s = setup(n, mm, Medium::Impasto, Substrate::Glass, {curtis("Burnt Umber")});
        CpuStepper st(s, 2);
        CanvasState c(n, n, 1);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double X = (x + 0.5) * dx - mm / 2;
                const float v = float(std::exp(-X * X / 2.0));
                c.set(Channel::PaintVolume, x, y, v);
                c.set(Channel::Wetness, x, y, 1.0f);
                c.grid().set(CanvasState::suspendedChannel(0), x, y, 0.5f * v);
            }
        st.setState(c);
        const double v0 = c.total(Channel::PaintVolume) * dx * dx;
        for (int i = 0; i < rate / 4; ++i) {
            ToolOp op = pushOp(mm / 2, mm / 2, 0.0, 0.0, 4.0, 1.0 / rate);
            op.kind = ToolKind::Spatula;
            op.hardness = 0.8;
            op.strength = 0.5;
            st.apply(op);
        }
        const CanvasState o = st.state();
        float peak = 0.0f;
        for (int x = 0; x < n; ++x)
            peak = std::max(peak, o.at(Channel::PaintVolume, x, n / 2));
        const double v1 = o.total(Channel::PaintVolume) * dx * dx;
        return std::pair{1.0 - double(peak), std::abs(v1 - v0) / v0};
    };
    const auto [ref, refErr] = held(60, 128);
    const auto [lost, err] = held(hz, cells);
    qInfo("ridge peak lowered by %.4f at 60 Hz and 0.2 mm, %.4f at %d Hz and %.2f mm", ref, lost, hz,
          25.6 / cells);
    QVERIFY(ref > 0.03); // it flattens
    QVERIFY2(std::abs(lost - ref) <= 0.1 * ref, qPrintable(QString::number(lost / ref)));
    QVERIFY(refErr <= 1e-5 && err <= 1e-5); // volume kept
}

// A finger in a wet film drags the water towards momentumTransfer times its velocity at a rate:
// a 240 Hz pen leaves the film moving as a 60 Hz mouse does, never faster than the finger. (It
// added momentumTransfer times its velocity per op: four times as much at 240 Hz, and the film
// ran at three times the finger's speed.)
void TestSimMedia::pushDragsTheFilmAtARate_data()
{
    QTest::addColumn<double>("speed"); // mm/s
    QTest::newRow("5 mm/s") << 5.0;
    QTest::newRow("20 mm/s") << 20.0;
}

void TestSimMedia::pushDragsTheFilmAtARate()
{
    QFETCH(double, speed);
    auto film = [speed](int hz) {
        const int n = 128;
        const double mm = 25.6;
        LayerSetup s = setup(n, mm, Medium::Watercolour, Substrate::Glass, {curtis("Hansa Yellow")});
        s.drying.paused = true;
        CpuStepper st(s, 2);
        CanvasState c(n, n, 1);
        c.grid().fill(int(Channel::Water), 0.2f);
        st.setState(c);
        const int per = hz / 60;
        double x = 6.0;
        for (int i = 0; i < hz / 4; ++i) { // 0.25 s, stepped at 60 Hz
            ToolOp op = pushOp(x, mm / 2, speed, 0.0, 2.0, 1.0 / hz);
            op.hardness = 0.5;
            st.apply(op);
            x += speed * op.dt;
            if ((i + 1) % per == 0)
                st.step(1.0 / 60);
        }
        const CanvasState o = st.state();
        double sum = 0.0, most = 0.0;
        for (int y = 0; y < n; ++y)
            for (int xx = 0; xx < n; ++xx) {
                const double u = o.at(Channel::VelocityU, xx, y);
                sum += u;
                most = std::max(most, std::abs(u));
            }
        return std::pair{sum, most};
    };
    const auto [sum60, max60] = film(60);
    const auto [sum240, max240] = film(240);
    qInfo("film momentum (sum of u) %.1f at 60 Hz, %.1f at 240 Hz; fastest face %.2f and %.2f mm/s (finger "
          "%.0f)",
          sum60, sum240, max60, max240, speed);
    QVERIFY(sum60 > 0.0);
    QVERIFY2(std::abs(sum240 - sum60) <= 0.1 * sum60, qPrintable(QString::number(sum240 / sum60)));
    QVERIFY(max60 <= speed && max240 <= speed);
}

// On glass every cell stands at the same height, so the grain's threshold (1 - pressure) would
// switch pencil and pastel on and off at half pressure; there they lay in proportion to it.
void TestSimMedia::dryMediaOnGlassFollowPressure()
{
    for (Medium m : {Medium::Pencil, Medium::Pastel}) {
        auto laid = [m](double pressure) {
            LayerSetup s = setup(64, 12.8, m, Substrate::Glass, {curtis("Burnt Umber")});
            CpuStepper st(s, 1);
            ToolOp op = deposit(6.4, 6.4, 2.0, 0.0, 0, 1.0f);
            op.pressure = pressure;
            op.strength = 0.2; // below the tooth's room, which caps a full-strength dab
            st.apply(op);
            return st.state().totalDeposited(0);
        };
        const double full = laid(1.0);
        QVERIFY(full > 0.0);
        for (double p : {0.1, 0.3, 0.45, 0.6, 0.8}) {
            const double d = laid(p);
            qInfo("%s on glass at pressure %.2f: %.4f of full pressure's",
                  m == Medium::Pencil ? "pencil" : "pastel", p, d / full);
            QVERIFY2(std::abs(d / full - p) <= 1e-4, qPrintable(QString::number(d / full)));
        }
    }
}

void TestSimMedia::pastelPrefersGrainPeaks()
{
    const int n = 96;
    const double mm = 24.0;
    LayerSetup s = setup(n, mm, Medium::Pastel, Substrate::ColdPress, {curtis("Cadmium Red")}, 5);
    CpuStepper st(s, 2);
    ToolOp op = deposit(mm / 2, mm / 2, 10.0, 0.0, 0, 0.5f);
    op.hardness = 0.9;
    op.pressure = 0.5; // light pressure: only the peaks
    st.apply(op);
    const CanvasState out = st.state();
    QCOMPARE(out.total(Channel::Water), 0.0);
    double peaks = 0.0, valleys = 0.0;
    int np = 0, nv = 0;
    for (int y = 24; y < 72; ++y)
        for (int x = 24; x < 72; ++x) {
            const float h = s.paper->height(x, y);
            const double d = out.grid().at(CanvasState::depositedChannel(0), x, y);
            if (h > 0.65f) {
                peaks += d;
                ++np;
            } else if (h < 0.35f) {
                valleys += d;
                ++nv;
            }
        }
    qInfo("pastel: mean deposit on peaks %.4f (%d cells), in valleys %.4f (%d cells)", peaks / np, np, valleys / nv, nv);
    QVERIFY(np > 20 && nv > 20);
    QVERIFY(peaks / np > 3.0 * (valleys / nv));
}

void TestSimMedia::pastelSmearsWithoutCreatingPigment()
{
    const double mm = 32.0, dx = mm / 128;
    LayerSetup s = setup(128, mm, Medium::Pastel, Substrate::ColdPress, {curtis("Cadmium Red"), curtis("Cerulean Blue")});
    CpuStepper st(s, 2);
    ToolOp a = deposit(10, 16, 3.0, 0.0, 0, 0.6f);
    a.pressure = 0.8;
    st.apply(a);
    ToolOp b = deposit(14, 16, 3.0, 0.0, 1, 0.6f);
    b.pressure = 0.8;
    st.apply(b);
    const CanvasState s0 = st.state();
    const double r0 = s0.totalDeposited(0), b0 = s0.totalDeposited(1);
    const double x0 = centroidX(s0, CanvasState::depositedChannel(0), dx);
    for (int i = 0; i < 30; ++i)
        st.apply(pushOp(8 + i * 0.2, 16, 12.0, 0.0, 4.0, 1.0 / 60));
    const CanvasState out = st.state();
    const double r1 = out.totalDeposited(0), b1 = out.totalDeposited(1);
    qInfo("pastel smear: red %.6g -> %.6g, blue %.6g -> %.6g, centroid %.2f -> %.2f", r0, r1, b0, b1, x0,
          centroidX(out, CanvasState::depositedChannel(0), dx));
    QVERIFY(std::abs(r1 - r0) <= 1e-5 * r0 && std::abs(b1 - b0) <= 1e-5 * b0);
    QVERIFY(centroidX(out, CanvasState::depositedChannel(0), dx) > x0 + 1.0);
    QCOMPARE(st.lastStats().steppedTiles, 0); // dry media never step
}

void TestSimMedia::pencilIsLighterThanPastel()
{
    auto laid = [](Medium m) {
        LayerSetup s = setup(64, 16.0, m, Substrate::HotPress, {curtis("Burnt Umber")});
        CpuStepper st(s, 1);
        ToolOp op = deposit(8, 8, 4.0, 0.0, 0, 1.0f);
        op.pressure = 0.7;
        for (int i = 0; i < 10; ++i)
            st.apply(op);
        return st.state().totalDeposited(0);
    };
    const double pastel = laid(Medium::Pastel), pencil = laid(Medium::Pencil);
    qInfo("ten passes: pastel %.3f, pencil %.3f", pastel, pencil);
    QVERIFY(pencil > 0.0 && pencil < 0.6 * pastel);
}

void TestSimMedia::pausedDryingKeepsWater()
{
    LayerSetup s = setup(96, 24.0, Medium::Watercolour, Substrate::ColdPress, {curtis("Hookers Green")});
    s.drying.paused = true;
    CpuStepper st(s, 2);
    st.apply(deposit(12, 12, 6.0, 0.25, 0, 0.4f));
    const CanvasState s0 = st.state();
    const double w0 = s0.total(Channel::Water) + s0.total(Channel::Capillary);
    for (int i = 0; i < 200; ++i)
        st.step(0.1);
    const CanvasState out = st.state();
    const double w1 = out.total(Channel::Water) + out.total(Channel::Capillary);
    qInfo("paused: water %.9g -> %.9g, evaporated %.3g", w0, w1, st.totals().evaporated);
    QVERIFY(std::abs(w1 - w0) <= 1e-5 * w0);
    QCOMPARE(st.totals().evaporated + st.totals().capillaryEvaporated, 0.0);
    // Resuming dries it.
    DryingSettings d;
    d.globalSpeed = 5.0;
    st.setDrying(d);
    stepUntilDry(st, 0.1, 3000);
    QCOMPARE(st.state().total(Channel::Water), 0.0);
}

void TestSimMedia::permanentlyWetNeverDries()
{
    for (Medium m : {Medium::Watercolour, Medium::Impasto}) {
        LayerSetup s = setup(64, 16.0, m, Substrate::Glass, {curtis("Hookers Green")});
        s.drying.permanentlyWet = true;
        s.drying.globalSpeed = 100.0;
        CpuStepper st(s, 1);
        st.apply(deposit(8, 8, 4.0, 0.2, 0, 0.5f));
        const CanvasState s0 = st.state();
        for (int i = 0; i < 300; ++i)
            st.step(1.0);
        const CanvasState out = st.state();
        if (m == Medium::Watercolour) {
            QVERIFY(std::abs(out.total(Channel::Water) - s0.total(Channel::Water)) <= 1e-5 * s0.total(Channel::Water));
            QVERIFY(out.totalSuspended(0) > 0.0);
        } else {
            QCOMPARE(out.total(Channel::DryVolume), 0.0);
            QCOMPARE(out.at(Channel::Wetness, 32, 32), 1.0f);
        }
    }
    // Without it, impasto at speed 100 dries in 36 s.
    LayerSetup s = setup(64, 16.0, Medium::Impasto, Substrate::Glass, {curtis("Hookers Green")});
    s.drying.globalSpeed = 100.0;
    CpuStepper st(s, 1);
    st.apply(deposit(8, 8, 4.0, 0.0, 0, 0.5f));
    for (int i = 0; i < 40; ++i)
        st.step(1.0);
    QCOMPARE(st.state().total(Channel::PaintVolume), 0.0);
    QVERIFY(st.state().total(Channel::DryVolume) > 0.0);
    QVERIFY(st.activeTiles().empty());
}

void TestSimMedia::dryingSpeedScalesDrying()
{
    auto stepsToDry = [](double global, double layer) {
        LayerSetup s = setup(64, 16.0, Medium::Watercolour, Substrate::HotPress, {curtis("Cadmium Red")});
        s.drying.globalSpeed = global;
        s.drying.layerSpeed = layer;
        CpuStepper st(s, 1);
        st.apply(deposit(8, 8, 4.0, 0.2, 0, 0.5f));
        return stepUntilDry(st, 0.1, 5000);
    };
    const int slow = stepsToDry(2.0, 1.0), fast = stepsToDry(2.0, 4.0), fast2 = stepsToDry(8.0, 1.0);
    qInfo("steps to dry: speed 2 -> %d, 2 x 4 -> %d, 8 -> %d", slow, fast, fast2);
    QVERIFY(fast < slow / 2);
    QCOMPARE(fast, fast2);
}

void TestSimMedia::toolsRemoveAndAdd()
{
    LayerSetup s = setup(64, 16.0, Medium::Watercolour, Substrate::ColdPress, {curtis("Cadmium Red")});
    CpuStepper st(s, 2);
    st.apply(deposit(8, 8, 6.0, 0.3, 0, 0.6f));
    const CanvasState s0 = st.state();
    auto op = [](ToolKind k, double strength) {
        ToolOp o = deposit(8, 8, 3.0, 0.0, -1, 0.0f);
        o.kind = k;
        o.strength = strength;
        o.dt = kToolRateSeconds; // the rate tools act for the time an op covers
        return o;
    };
    // Tissue: takes water and suspended pigment, unevenly; what it took is reported.
    CpuStepper a(s, 2);
    a.setState(s0);
    const ToolResult ra = a.apply(op(ToolKind::Absorb, 0.8));
    const CanvasState sa = a.state();
    QVERIFY(ra.waterTaken > 0.0 && ra.pigmentTaken[0] > 0.0);
    QVERIFY(std::abs(s0.total(Channel::Water) + s0.total(Channel::Capillary) - ra.waterTaken -
                     sa.total(Channel::Water) - sa.total(Channel::Capillary)) < 1e-3);
    QVERIFY(std::abs(s0.totalSuspended(0) - ra.pigmentTaken[0] - sa.totalSuspended(0)) < 1e-3);
    QVERIFY(sa.at(Channel::Water, 32, 32) != sa.at(Channel::Water, 33, 32)); // textured
    // Pigment eraser, water eraser, dryer, spray.
    CpuStepper b(s, 2);
    b.setState(s0);
    b.apply(op(ToolKind::RemovePigment, 1.0));
    QVERIFY(b.state().totalSuspended(0) < 0.8 * s0.totalSuspended(0));
    QCOMPARE(b.state().grid().at(CanvasState::suspendedChannel(0), 32, 32), 0.0f);
    b.apply(op(ToolKind::RemoveWater, 1.0));
    QCOMPARE(b.state().at(Channel::Water, 32, 32), 0.0f);
    CpuStepper c(s, 2);
    c.setState(s0);
    c.apply(op(ToolKind::Dry, 1.0));
    QCOMPARE(c.state().at(Channel::Water, 32, 32), 0.0f);
    QVERIFY(c.state().grid().at(CanvasState::depositedChannel(0), 32, 32) > 0.0f); // settled
    ToolOp spray = op(ToolKind::Wet, 1.0);
    spray.water = 0.2;
    const ToolResult rw = c.apply(spray);
    QVERIFY(rw.waterGiven > 0.0);
    QVERIFY(std::abs(c.state().total(Channel::Water) - rw.waterGiven) < 1e-3 + s0.total(Channel::Water));
    // A brush loaded with water only, dragged through the paint, picks some up
    // (bidirectional transfer), and a loaded brush lays it down.
    CpuStepper d(s, 2);
    d.setState(s0);
    ToolOp brush = deposit(8, 8, 2.0, 0.3, 0, 0.0f);
    const ToolResult rb = d.apply(brush);
    QVERIFY(rb.pigmentTaken[0] > 0.0 && rb.pigmentGiven[0] == 0.0);
    ToolOp loaded = deposit(8, 8, 2.0, 0.3, 0, 3.0f);
    const ToolResult rl = d.apply(loaded);
    QVERIFY(rl.pigmentGiven[0] > 0.0);
}

// A tissue on wet oil paint takes paint, not just its pigment: the volume goes with the
// pigment in the same proportion, so what stays keeps its colour, and what went is reported.
void TestSimMedia::tissueLiftsWetOilPaint()
{
    LayerSetup s = setup(64, 16.0, Medium::Impasto, Substrate::Glass, {curtis("Cadmium Red")});
    CpuStepper st(s, 2);
    st.apply(deposit(8, 8, 6.0, 0.0, 0, 0.6f));
    const CanvasState s0 = st.state();
    ToolOp tissue = deposit(8, 8, 3.0, 0.0, -1, 0.0f);
    tissue.kind = ToolKind::Absorb;
    tissue.strength = 0.8;
    tissue.dt = kToolRateSeconds;
    const ToolResult r = st.apply(tissue);
    const CanvasState s1 = st.state();
    const double v0 = s0.total(Channel::PaintVolume), v1 = s1.total(Channel::PaintVolume);
    qInfo("tissue on wet oil paint: volume %.4f -> %.4f (taken %.4f), pigment taken %.4f", v0, v1,
          r.volumeTaken, r.pigmentTaken[0]);
    QVERIFY(r.volumeTaken > 0.0);
    QVERIFY(std::abs(v0 - r.volumeTaken - v1) <= 1e-5 * v0);
    QVERIFY(std::abs(s0.totalSuspended(0) - r.pigmentTaken[0] - s1.totalSuspended(0)) <=
            1e-5 * s0.totalSuspended(0));
    // Under the tissue's centre the paint is thinner, at the concentration it had.
    const float pv0 = s0.at(Channel::PaintVolume, 32, 32), pv1 = s1.at(Channel::PaintVolume, 32, 32);
    const float g0 = s0.grid().at(CanvasState::suspendedChannel(0), 32, 32);
    const float g1 = s1.grid().at(CanvasState::suspendedChannel(0), 32, 32);
    QVERIFY(pv0 > 0.0f && pv1 < 0.5f * pv0);
    QVERIFY(std::abs(g1 / pv1 - g0 / pv0) <= 1e-5f * (g0 / pv0));
}

// A clean wet brush scrubbed over dried paint lifts some of it: a staining pigment (Burnt
// Umber, staining 9.3) much less than a non-staining one (Cerulean Blue, 1.0) with the same
// deposit.
void TestSimMedia::scrubbingLiftsStainingPigmentLess()
{
    LayerSetup s = setup(64, 16.0, Medium::Watercolour, Substrate::HotPress,
                         {curtis("Cerulean Blue"), curtis("Burnt Umber")});
    CanvasState dried(64, 64, 2);
    dried.grid().fill(CanvasState::depositedChannel(0), 0.5f);
    dried.grid().fill(CanvasState::depositedChannel(1), 0.5f);
    CpuStepper st(s, 2);
    st.setState(dried);
    for (int i = 0; i < 30; ++i)
        st.apply(deposit(8, 8, 4.0, 0.3, -1, 0.0f)); // clean, wet
    const double d0 = dried.totalDeposited(0), d1 = st.state().totalDeposited(0);
    const double u0 = dried.totalDeposited(1), u1 = st.state().totalDeposited(1);
    qInfo("scrubbing: cerulean deposit %.3f -> %.3f, burnt umber %.3f -> %.3f", d0, d1, u0, u1);
    QVERIFY(d1 < d0 && u1 < u0);
    QVERIFY((u0 - u1) < 0.25 * (d0 - d1));
}

// The dryer, spray, tissue and water eraser act for the time they are held: a tablet that
// sends four samples where a mouse sends one does what the mouse does, and so does one op
// covering the four samples' time.
void TestSimMedia::rateToolsActForTheirTime_data()
{
    QTest::addColumn<int>("kind");
    QTest::newRow("dryer") << int(ToolKind::Dry);
    QTest::newRow("spray") << int(ToolKind::Wet);
    QTest::newRow("tissue") << int(ToolKind::Absorb);
    QTest::newRow("water eraser") << int(ToolKind::RemoveWater);
}

void TestSimMedia::rateToolsActForTheirTime()
{
    QFETCH(int, kind);
    LayerSetup s = setup(64, 16.0, Medium::Watercolour, Substrate::ColdPress, {curtis("Cadmium Red")});
    CpuStepper seed(s, 1);
    seed.apply(deposit(8, 8, 7.0, 0.4, 0, 0.6f));
    const CanvasState s0 = seed.state();
    // Held still for 1/15 s, sampled at 15, 60 and 240 Hz.
    auto held = [&](int samples) {
        CpuStepper st(s, 1);
        st.setState(s0);
        double taken = 0.0, given = 0.0;
        for (int i = 0; i < samples; ++i) {
            ToolOp op = deposit(8, 8, 3.0, 0.0, -1, 0.0f);
            op.kind = ToolKind(kind);
            op.strength = 0.3;
            op.water = 0.2;
            op.seed = 5;
            op.dt = (1.0 / 15.0) / samples;
            const ToolResult r = st.apply(op);
            taken += r.waterTaken;
            given += r.waterGiven;
        }
        return std::make_tuple(st.state().total(Channel::Water), st.state().total(Channel::Capillary),
                               taken + given);
    };
    const auto [w15, c15, m15] = held(1);
    const auto [w60, c60, m60] = held(4);
    const auto [w240, c240, m240] = held(16);
    const double w0 = s0.total(Channel::Water);
    qInfo("water %.4f -> %.4f / %.4f / %.4f at 15 / 60 / 240 Hz (moved %.4f / %.4f / %.4f)", w0, w15, w60,
          w240, m15, m60, m240);
    QVERIFY(std::abs(w15 - w0) > 0.02 * w0); // it did something
    for (double w : {w60, w240})
        QVERIFY2(std::abs(w - w15) <= 1e-4 * w0, qPrintable(QString::number(w - w15)));
    for (double c : {c60, c240})
        QVERIFY(std::abs(c - c15) <= 1e-4 * std::max(1.0, c15));
    for (double m : {m60, m240})
        QVERIFY(std::abs(m - m15) <= 1e-4 * m15);
}

// The contact tools (brush, pastel and pencil, pigment eraser) apply their strength at a rate
// (contactExposure): held still or crawling (slower than a few tenths of their size per 1/60 s)
// once per 1/60 s, so a 240 Hz pen lays what a 60 Hz mouse lays along the same way in the same
// time. They used to apply it once per sample: four times as often at 240 Hz.
void TestSimMedia::contactToolsActAtARate_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("medium");
    QTest::addColumn<double>("speed"); // mm/s
    QTest::newRow("brush held still") << int(ToolKind::Deposit) << int(Medium::Watercolour) << 0.0;
    QTest::newRow("brush crawling") << int(ToolKind::Deposit) << int(Medium::Watercolour) << 4.0;
    QTest::newRow("oil brush crawling") << int(ToolKind::Deposit) << int(Medium::Impasto) << 4.0;
    QTest::newRow("pastel crawling") << int(ToolKind::DryDeposit) << int(Medium::Pastel) << 4.0;
    QTest::newRow("pigment eraser crawling")
        << int(ToolKind::RemovePigment) << int(Medium::Watercolour) << 4.0;
}

void TestSimMedia::contactToolsActAtARate()
{
    QFETCH(int, kind);
    QFETCH(int, medium);
    QFETCH(double, speed);
    LayerSetup s = setup(64, 16.0, Medium(medium), Substrate::ColdPress,
                         {curtis("Cadmium Red"), curtis("Cerulean Blue")});
    CpuStepper seed(s, 1);
    if (ToolKind(kind) == ToolKind::RemovePigment) {
        seed.apply(deposit(8, 8, 7.0, 0.4, 0, 0.6f));
        seed.step(0.1);
    }
    const CanvasState s0 = seed.state();
    const double T = 0.1;
    auto stroke = [&](int samples) {
        CpuStepper st(s, 1);
        st.setState(s0);
        for (int i = 0; i < samples; ++i) {
            const double dt = T / samples;
            ToolOp op = deposit(6 + speed * i * dt, 8, 3.0, 0.3,
                                ToolKind(kind) == ToolKind::RemovePigment ? -1 : 1, 0.8f);
            op.kind = ToolKind(kind);
            op.vx = speed;
            op.strength = 0.05;
            op.dt = dt;
            st.apply(op);
        }
        return st.state();
    };
    const CanvasState a = stroke(6), b = stroke(24); // 60 and 240 Hz
    const int channels[] = {int(Channel::Water),
                            int(Channel::PaintVolume),
                            CanvasState::suspendedChannel(0),
                            CanvasState::depositedChannel(0),
                            CanvasState::suspendedChannel(1),
                            CanvasState::depositedChannel(1)};
    double changed = 0.0, apart = 0.0;
    for (int c : channels)
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const double v0 = s0.grid().at(c, x, y), va = a.grid().at(c, x, y), vb = b.grid().at(c, x, y);
                changed += std::abs(va - v0);
                apart += std::abs(vb - va);
            }
    qInfo("changed %.4f at 60 Hz; 240 Hz differs by %.4f (%.2f%%)", changed, apart, 100.0 * apart / changed);
    QVERIFY(changed > 0.0);
    QVERIFY2(apart <= 0.02 * changed, qPrintable(QStringLiteral("%1 of %2").arg(apart).arg(changed)));
}

// The steepest donor of the granulation drift (what its paper passes follow): the largest sum
// over a cell's neighbours inside the grid of how far it stands above them, cell by cell, on
// grids with partial tiles, a single row and a single column.
void TestSimMedia::paperMaxDownhillSum()
{
    for (const auto& [w, h] : {std::pair{300, 170}, {64, 64}, {129, 1}, {1, 200}, {1, 1}}) {
        const Paper p(Substrate::ColdPress, 4, {w, h, w * 0.2, h * 0.2});
        float most = 0.0f;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float c = p.height(x, y);
                const float l = x > 0 ? std::max(0.0f, c - p.height(x - 1, y)) : 0.0f;
                const float r = x + 1 < w ? std::max(0.0f, c - p.height(x + 1, y)) : 0.0f;
                const float u = y > 0 ? std::max(0.0f, c - p.height(x, y - 1)) : 0.0f;
                const float d = y + 1 < h ? std::max(0.0f, c - p.height(x, y + 1)) : 0.0f;
                most = std::max(most, ((l + r) + u) + d);
            }
        QCOMPARE(p.maxDownhillSum(), most);
        QVERIFY(w * h == 1 ? most == 0.0f : most > 0.0f);
    }
    QCOMPARE(Paper(Substrate::Glass, 4, {64, 64, 12.8, 12.8}).maxDownhillSum(), 0.0f); // flat
}

void TestSimMedia::paperIsDeterministicAndResolutionIndependent()
{
    const Paper a(Substrate::ColdPress, 9, {256, 256, 32.0, 32.0});
    const Paper b(Substrate::ColdPress, 9, {256, 256, 32.0, 32.0});
    const Paper c(Substrate::ColdPress, 10, {256, 256, 32.0, 32.0});
    const Paper lo(Substrate::ColdPress, 9, {128, 128, 32.0, 32.0});
    QVERIFY(a.grid() == b.grid());
    QVERIFY(!(a.grid() == c.grid()));
    // The same texture sampled at a coarser resolution: cell centres of `lo` are the corner
    // points of 2x2 blocks of `a`, so compare with the continuous function directly.
    double err = 0.0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x)
            err = std::max(err, double(std::abs(lo.height(x, y) -
                                                 Paper::sampleHeight(Substrate::ColdPress, 9, (x + 0.5) * 0.25,
                                                                     (y + 0.5) * 0.25))));
    QCOMPARE(err, 0.0);
    // Statistics: rough paper has more relief variation than hot-press; glass is flat.
    auto spread = [](const Paper& p) {
        double s = 0.0, s2 = 0.0;
        const int n = p.geometry().width;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                s += p.height(x, y);
                s2 += double(p.height(x, y)) * p.height(x, y);
            }
        const double m = s / (n * n);
        return std::sqrt(s2 / (n * n) - m * m);
    };
    const CanvasGeometry g{128, 128, 32.0, 32.0};
    const double hot = spread(Paper(Substrate::HotPress, 1, g)), rough = spread(Paper(Substrate::Rough, 1, g));
    qInfo("height std: hot-press %.3f, rough %.3f", hot, rough);
    QVERIFY(rough > 1.5 * hot && hot > 0.02);
    QCOMPARE(spread(Paper(Substrate::Glass, 1, g)), 0.0);
}

void TestSimMedia::fillIsDeterministicAndFast()
{
    const CanvasGeometry g{1024, 1024, 300.0, 300.0};
    CanvasState a(1024, 1024, 4), b(1024, 1024, 4);
    QElapsedTimer t;
    t.start();
    fillDemoPaint(a, g, 3);
    const qint64 ms = t.elapsed();
    fillDemoPaint(b, g, 3);
    qInfo("fillDemoPaint 1024^2, 4 slots: %lld ms", ms);
    QVERIFY(a == b);
    QVERIFY(ms < 200);
    for (int k = 0; k < 4; ++k)
        QVERIFY(a.totalSuspended(k) + a.totalDeposited(k) > 0.0);
    QVERIFY(a.total(Channel::Water) > 0.0 && a.total(Channel::PaintVolume) > 0.0);
    CanvasState c(1024, 1024, 4);
    fillDemoPaint(c, g, 4);
    QVERIFY(!(a == c));
}

QTEST_GUILESS_MAIN(TestSimMedia)
#include "test_sim_media.moc"
