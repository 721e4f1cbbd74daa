// Watercolour effects, each measured on a small canvas (Curtis 1997 section 2 effects).
#include "SimTestUtil.h"

#include <sim/Compositor.h>
#include <sim/CpuStepper.h>
#include <sim/KubelkaMunk.h>

#include <QtTest/QtTest>

#include <tuple>

using namespace ug::sim;
using namespace ug::sim::test;

class TestSimWatercolour : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void edgeDarkening_data();
    void edgeDarkening();
    void granulation();
    void granulationDriftWithoutDiffusion();
    void granulationDriftFollowsRelief();
    void granulationDriftIndependentOfStep();
    void granulationDriftOnlyThroughWater();
    void wetOnWet();
    void backrun();
    void glazing();
};

// A blob dried on paper leaves more pigment at its rim than inside (flow towards the
// faster-evaporating edge carries suspended pigment there), at the default drying speed and
// faster, and at two resolutions of the same physical canvas.
void TestSimWatercolour::edgeDarkening_data()
{
    QTest::addColumn<int>("cells");
    QTest::addColumn<double>("speed");
    QTest::newRow("128 cells, drying x1") << 128 << 1.0;
    QTest::newRow("256 cells, drying x1") << 256 << 1.0;
    QTest::newRow("128 cells, drying x4") << 128 << 4.0;
}

void TestSimWatercolour::edgeDarkening()
{
    QFETCH(int, cells);
    QFETCH(double, speed);
    const double mm = 32.0;
    LayerSetup s = setup(cells, mm, Medium::Watercolour, Substrate::HotPress, {curtis("Quinacridone Rose")});
    s.drying.globalSpeed = speed;
    CpuStepper st(s, 2);
    const double R = 6.0, c = mm / 2;
    ToolOp op = deposit(c, c, R, 0.25, 0, 0.4f);
    op.hardness = 0.95;
    st.apply(op);
    const int steps = stepUntilDry(st, 0.1, 3000);
    const CanvasState out = st.state();
    const double dx = mm / cells;
    auto dep = [&](int x, int y) { return double(out.grid().at(CanvasState::depositedChannel(0), x, y)); };
    const auto [inSum, inN] = ring(out, dx, c, c, 0.0, R / 2, dep);
    const double interior = inSum / inN;
    // The blob's edge: the outermost ring of one cell whose deposit is at least half the
    // interior's (the faint fringe beyond it is not what an eye calls the blob). The rim is the
    // outermost millimetre inside that edge.
    double edge = 0.0;
    for (double r = 0.0; r < 2.0 * R; r += dx) {
        const auto [sum, n] = ring(out, dx, c, c, r, r + dx, dep);
        if (n > 0 && sum / n >= 0.5 * interior)
            edge = r + dx;
    }
    const auto [rimSum, rimN] = ring(out, dx, c, c, edge - 1.0, edge, dep);
    const double rim = rimSum / rimN;
    qInfo("edge darkening: %d steps, edge at %.2f mm, rim %.4f interior %.4f ratio %.2f", steps, edge, rim,
          interior, rim / interior);
    QVERIFY(out.total(Channel::Water) == 0.0);
    QVERIFY(edge > R - 1.0 && edge < R + 2.0);
    QVERIFY2(rim >= 1.5 * interior, qPrintable(QStringLiteral("rim/interior %1").arg(rim / interior)));
}

// A strongly granulating pigment settles into the paper's valleys: its deposit correlates
// (negatively) with paper height, much more than a non-granulating pigment's does.
void TestSimWatercolour::granulation()
{
    const double mm = 24.0;
    auto corrFor = [&](const Pigment& p) {
        LayerSetup s = setup(96, mm, Medium::Watercolour, Substrate::Rough, {p}, 11);
        s.drying.globalSpeed = 4.0;
        CpuStepper st(s, 2);
        ToolOp op = deposit(mm / 2, mm / 2, 9.0, 0.2, 0, 0.4f);
        op.hardness = 0.9;
        st.apply(op);
        stepUntilDry(st, 0.1, 3000);
        const CanvasState out = st.state();
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        int n = 0;
        const double dx = mm / 96;
        for (int y = 0; y < 96; ++y)
            for (int x = 0; x < 96; ++x) {
                const double ddx = (x + 0.5) * dx - mm / 2, ddy = (y + 0.5) * dx - mm / 2;
                if (std::sqrt(ddx * ddx + ddy * ddy) > 6.0)
                    continue;
                const double h = s.paper->height(x, y);
                const double d = pigmentAt(out, 0, x, y);
                sx += h;
                sy += d;
                sxx += h * h;
                syy += d * d;
                sxy += h * d;
                ++n;
            }
        const double cov = sxy / n - sx / n * sy / n, varH = sxx / n - sx / n * sx / n;
        // Correlation, and the regression slope relative to the mean deposit.
        return std::pair<double, double>{cov / std::sqrt(varH * (syy / n - sy / n * sy / n)), cov / varH / (sy / n)};
    };
    const auto [highCorr, highSlope] = corrFor(curtis("French Ultramarine")); // gamma 0.91
    const auto [lowCorr, lowSlope] = corrFor(curtis("Hansa Yellow"));         // gamma 0.08
    qInfo("granulation: corr with height ultramarine %.3f (slope %.3f), hansa yellow %.3f (slope %.3f)", highCorr,
          highSlope, lowCorr, lowSlope);
    QVERIFY(highCorr < -0.5);
    QVERIFY(std::abs(highSlope) > 2.0 * std::abs(lowSlope));
}

// A stroke into a wet area spreads further than the same stroke on dry paper.
void TestSimWatercolour::wetOnWet()
{
    const double mm = 32.0, c = mm / 2;
    auto spread = [&](bool prewet) {
        LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::ColdPress, {curtis("Cerulean Blue")});
        CpuStepper st(s, 2);
        if (prewet) {
            st.apply(deposit(c, c, 12.0, 0.15, -1, 0.0f));
            for (int i = 0; i < 5; ++i)
                st.step(0.1);
        }
        ToolOp op = deposit(c, c, 2.0, 0.3, 0, 0.5f);
        st.apply(op);
        for (int i = 0; i < 60; ++i)
            st.step(0.1);
        const CanvasState out = st.state();
        return spreadRadius(out, mm / 128, c, c, [&](int x, int y) { return pigmentAt(out, 0, x, y); });
    };
    const double dry = spread(false), wet = spread(true);
    qInfo("wet-on-wet: pigment rms radius dry %.3f mm, into wet %.3f mm", dry, wet);
    QVERIFY(wet > 1.3 * dry);
}

// Water dropped into a half-dry wash pushes pigment outward: the drop's centre loses
// pigment and a ring around it gains, compared with the same wash left alone.
void TestSimWatercolour::backrun()
{
    const double mm = 32.0, c = mm / 2;
    auto run = [&](bool drop) {
        LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::ColdPress, {curtis("Cerulean Blue")});
        s.drying.globalSpeed = 3.0;
        CpuStepper st(s, 2);
        ToolOp wash = deposit(c, c, 12.0, 0.2, 0, 0.3f);
        wash.hardness = 0.9;
        st.apply(wash);
        // Half dry: most surface water gone, paper still damp.
        for (int i = 0; i < 500 && st.state().total(Channel::Water) > 0.25 * 0.2 * 3.14159 * 144 / (0.25 * 0.25); ++i)
            st.step(0.1);
        if (drop)
            st.apply(deposit(c, c, 2.5, 0.4, -1, 0.0f));
        stepUntilDry(st, 0.1, 4000);
        return st.state();
    };
    const CanvasState a = run(false), b = run(true);
    const double dx = mm / 128;
    auto pa = [&](int x, int y) { return pigmentAt(a, 0, x, y); };
    auto pb = [&](int x, int y) { return pigmentAt(b, 0, x, y); };
    const double centreA = ring(a, dx, c, c, 0, 1.5, pa).first, centreB = ring(b, dx, c, c, 0, 1.5, pb).first;
    // Where the front stopped: the ring with the largest gain.
    double bestGain = 0.0, bestR = 0.0;
    for (double r = 1.5; r < 10.0; r += 0.5) {
        const double ga = ring(a, dx, c, c, r, r + 0.5, pa).first, gb = ring(b, dx, c, c, r, r + 0.5, pb).first;
        if (gb - ga > bestGain) {
            bestGain = gb - ga;
            bestR = r;
        }
    }
    qInfo("backrun: centre pigment without drop %.3f, with drop %.3f; largest gain %.3f at r=%.1f mm", centreA,
          centreB, bestGain, bestR);
    QVERIFY(centreB < 0.8 * centreA);
    QVERIFY(bestGain > 0.1 * (centreA - centreB));
    QVERIFY(bestR > 1.5);
}

// Glazing: a dried layer under a new wash keeps its colour (its pigment stays put), and
// the glaze reads as a Kubelka-Munk combination of both.
void TestSimWatercolour::glazing()
{
    const double mm = 16.0, c = mm / 2;
    const std::vector<Pigment> pig = {curtis("Cadmium Yellow"), curtis("Cerulean Blue")};
    LayerSetup s = setup(64, mm, Medium::Watercolour, Substrate::HotPress, pig);
    s.drying.globalSpeed = 4.0;
    CpuStepper bottom(s, 2);
    bottom.apply(deposit(c, c, 6.0, 0.2, 0, 0.5f));
    stepUntilDry(bottom, 0.1, 3000);
    const CanvasState dried = bottom.state();
    CpuStepper top(s, 2);
    top.apply(deposit(c, c, 6.0, 0.2, 1, 0.5f));
    const int topSteps = stepUntilDry(top, 0.1, 3000);
    // The dry layer, stepped alongside while the wash on the layer above dries, keeps every
    // bit (and goes idle); in one layer, a new wash over dried, staining pigment lifts little
    // of it.
    for (int i = 0; i < topSteps; ++i)
        bottom.step(0.1);
    QVERIFY(bottom.state() == dried);
    QCOMPARE(bottom.lastStats().steppedTiles, 0);
    CpuStepper same(s, 2);
    same.setState(dried);
    const double before = dried.totalDeposited(0);
    const ToolResult brush = same.apply(deposit(c, c, 6.0, 0.2, 1, 0.5f));
    stepUntilDry(same, 0.1, 3000);
    const double after = same.state().totalDeposited(0) + same.state().totalSuspended(0);
    qInfo("glazing: yellow before %.3f, after a blue wash %.3f, picked up by the brush %.3f", before, after,
          brush.pigmentTaken[0]);
    // Nothing created or lost: what is missing is what the brush picked up.
    QVERIFY(std::abs(after + brush.pigmentTaken[0] - before) < 1e-4 * before);
    QVERIFY(brush.pigmentTaken[0] < 0.1 * before);
    const CanvasState glazed = same.state();
    const auto [inner, n] = ring(glazed, mm / 64, c, c, 0, 3, [&](int x, int y) {
        return double(glazed.grid().at(CanvasState::depositedChannel(0), x, y));
    });
    const auto [innerBefore, n2] = ring(dried, mm / 64, c, c, 0, 3, [&](int x, int y) {
        return double(dried.grid().at(CanvasState::depositedChannel(0), x, y));
    });
    Q_UNUSED(n);
    Q_UNUSED(n2);
    QVERIFY(inner > 0.8 * innerBefore); // the yellow stays where it was
    const CanvasState topState = top.state();
    Compositor comp(2);
    const Image img = comp.composite({CompositeLayer{&dried, pig, Medium::Watercolour, 1.0f, true},
                                      CompositeLayer{&topState, pig, Medium::Watercolour, 1.0f, true}},
                                     *s.paper);
    const int m = 32;
    qInfo("glazing: glazed centre rgb %.3f %.3f %.3f", img.at(m, m, 0), img.at(m, m, 1), img.at(m, m, 2));
    QVERIFY(img.at(m, m, 1) > img.at(m, m, 0) && img.at(m, m, 1) > img.at(m, m, 2)); // reads green
}

QTEST_GUILESS_MAIN(TestSimWatercolour)
// Granulating pigment drifts downhill even where suspended pigment does not diffuse: the drift
// used to ride on the diffusion's plane and vanished with pigmentDiffusion = 0.
namespace {
// Granulating pigment left to drift (no diffusion, drying paused) on a substrate: its total
// and its pigment-weighted mean paper height, with and without drift, and the paper's mean
// squared height step between neighbouring cells under the paint.
struct DriftRun
{
    double still = 0.0, drifted = 0.0;             // pigment totals
    double stillHeight = 0.0, driftedHeight = 0.0; // pigment-weighted mean paper height
    double stepSquared = 0.0;                      // mean (h_a - h_b)^2 over faces
};
DriftRun driftOn(Substrate substrate, double drift, int steps = 20)
{
    constexpr int n = 64;
    double stepSquared = 0.0;
    auto run = [&](double k) {
        LayerSetup s = setup(n, 16.0, Medium::Watercolour, substrate, {curtis("French Ultramarine")}, 5);
        s.params.pigmentDiffusion = 0.0;
        s.params.granulationDrift = k;
        s.drying.paused = true;
        CpuStepper st(s, 1);
        st.apply(deposit(8.0, 8.0, 6.0, 0.3, 0, 0.5f));
        for (int i = 0; i < steps; ++i)
            st.step(0.05);
        const CanvasState out = st.state();
        double total = 0.0, weighted = 0.0, sq = 0.0;
        int faces = 0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double g = pigmentAt(out, 0, x, y);
                const double h = s.paper->height(x, y);
                total += g;
                weighted += g * h;
                if (x + 1 < n && y + 1 < n && std::hypot(x - n / 2, y - n / 2) < n / 4) {
                    sq += std::pow(s.paper->height(x + 1, y) - h, 2) +
                          std::pow(s.paper->height(x, y + 1) - h, 2);
                    faces += 2;
                }
            }
        stepSquared = sq / faces;
        return std::pair{total, weighted / total};
    };
    DriftRun r;
    std::tie(r.still, r.stillHeight) = run(0.0);
    std::tie(r.drifted, r.driftedHeight) = run(drift);
    r.stepSquared = stepSquared;
    return r;
}
} // namespace

void TestSimWatercolour::granulationDriftWithoutDiffusion()
{
    const DriftRun r = driftOn(Substrate::Rough, 50.0);
    qInfo("pigment-weighted paper height: no drift %.6f, drift %.6f", r.stillHeight, r.driftedHeight);
    QVERIFY(std::abs(r.drifted - r.still) <= 1e-5 * r.still); // drift moves pigment, creates none
    QVERIFY(r.driftedHeight < r.stillHeight - 1e-4);          // and moves it into the valleys
}

// The drift is a speed per unit slope of the paper's real relief (mm per mm), not of its
// normalised height texture: the shallow grain of hot-press (5 um) draws pigment into its
// valleys far less than rough paper's (40 um) for the same normalised height steps. Measured
// where the drift is linear (weak, short, below its cap): the pigment-weighted height lost
// per mean squared height step goes as relief, 1/8 from rough to hot-press (it was the same
// for every paper).
void TestSimWatercolour::granulationDriftFollowsRelief()
{
    const double k = 0.1 * SimParams::forMedium(Medium::Watercolour).granulationDrift;
    double perStep[3] = {};
    const Substrate papers[3] = {Substrate::HotPress, Substrate::ColdPress, Substrate::Rough};
    for (int i = 0; i < 3; ++i) {
        const DriftRun r = driftOn(papers[i], k, 4);
        QVERIFY(std::abs(r.drifted - r.still) <= 1e-5 * r.still);
        QVERIFY(r.driftedHeight < r.stillHeight);
        perStep[i] = (r.stillHeight - r.driftedHeight) / r.stepSquared;
    }
    qInfo("height lost per mean squared height step: hot-press %.4f, cold-press %.4f, rough %.4f", perStep[0],
          perStep[1], perStep[2]);
    QVERIFY2(perStep[0] < 0.5 * perStep[1], "hot-press (5 um) drifts much less than cold-press (20 um)");
    QVERIFY2(perStep[1] < 0.75 * perStep[2], "cold-press (20 um) drifts less than rough (40 um)");
}

namespace {
// A still film (no gravity, no edge pressure: the water does not move) on rough paper, evenly
// mixed with a granulating pigment that only drifts (no diffusion, deposition or lifting,
// drying paused); `dryRight` leaves the right half without surface water, its paper full.
LayerSetup stillDriftSetup(int cells, double mm)
{
    LayerSetup s = setup(cells, mm, Medium::Watercolour, Substrate::Rough, {curtis("French Ultramarine")}, 5);
    s.params.pigmentDiffusion = 0.0;
    s.params.depositRate = 0.0;
    s.params.liftRate = 0.0;
    s.params.gravity = 0.0;
    s.params.edgeDarkening = 0.0;
    s.drying.paused = true;
    return s;
}
CanvasState stillDriftState(const LayerSetup& s, bool dryRight)
{
    const int n = s.geometry.width;
    CanvasState init(n, n, s.pigments.size());
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const bool dry = dryRight && x >= n / 2;
            const float h = s.paper->height(x, y);
            const float cap = float(s.params.capacityMin + h * (s.params.capacityMax - s.params.capacityMin));
            init.set(Channel::Capillary, x, y, dry ? cap : 0.0f);
            init.set(Channel::Water, x, y, dry ? 0.0f : 0.2f);
            init.grid().set(CanvasState::suspendedChannel(0), x, y, dry ? 0.0f : 0.4f);
        }
    return init;
}
double weightedHeight(const LayerSetup& s, const CanvasState& c)
{
    double total = 0.0, weighted = 0.0;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) {
            const double g = pigmentAt(c, 0, x, y);
            total += g;
            weighted += g * s.paper->height(x, y);
        }
    return weighted / total;
}
} // namespace

// The drift moves as far in 0.4 s whatever the step: the paper transfer takes as many passes
// as its steepest donor needs (each donor's downhill faces move at most half its pigment per
// pass). With the drift capped at 1/8 per face and not counted in the passes, the 0.2 s steps
// drew the pigment into the valleys far less than the 1/80 s ones.
void TestSimWatercolour::granulationDriftIndependentOfStep()
{
    const double T = 0.4;
    double lost[3] = {};
    int passes[3] = {};
    const double steps[3] = {0.2, 0.05, 0.0125};
    for (int i = 0; i < 3; ++i) {
        const LayerSetup s = stillDriftSetup(64, 16.0);
        CpuStepper st(s, 2);
        const CanvasState init = stillDriftState(s, false);
        st.setState(init);
        const double before = weightedHeight(s, init);
        const int n = int(std::lround(T / steps[i]));
        for (int k = 0; k < n; ++k)
            st.step(steps[i]);
        passes[i] = st.lastStats().paperPasses;
        lost[i] = before - weightedHeight(s, st.state());
    }
    qInfo("pigment-weighted height lost in %.1f s: steps of 0.2 s %.5f (%d passes), 0.05 s %.5f (%d), 0.0125 "
          "s %.5f (%d)",
          T, lost[0], passes[0], lost[1], passes[1], lost[2], passes[2]);
    QVERIFY(lost[2] > 0.01); // the drift is strong here
    QVERIFY(passes[0] > passes[2]);
    for (int i = 0; i < 2; ++i)
        QVERIFY2(std::abs(lost[i] - lost[2]) <= 0.1 * lost[2],
                 qPrintable(
                     QStringLiteral("steps of %1 s: %2 against %3").arg(steps[i]).arg(lost[i]).arg(lost[2])));
}

// Heavy particles settle through water: no drift reaches a cell without surface water, even
// where the step's wet mask counts it wet (its paper full of water) or it dried earlier in the
// step. The right half holds no surface water; its paper is saturated, so its cells are wet in
// the mask, lower ones beside the wet half's higher ones.
void TestSimWatercolour::granulationDriftOnlyThroughWater()
{
    const LayerSetup s = stillDriftSetup(64, 16.0);
    CpuStepper st(s, 2);
    const CanvasState init = stillDriftState(s, true);
    st.setState(init);
    const double total = init.grid().sum(CanvasState::suspendedChannel(0));
    for (int k = 0; k < 10; ++k)
        st.step(0.05);
    const CanvasState out = st.state();
    double arrived = 0.0, maskedDry = 0.0;
    int wetInMask = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 32; x < 64; ++x) {
            arrived += pigmentAt(out, 0, x, y);
            maskedDry += out.at(Channel::Water, x, y);
            wetInMask += out.at(Channel::WetMask, x, y) > 0.0f ? 1 : 0;
        }
    qInfo("right half: %d cells wet in the mask, surface water %.3g, pigment arrived %.3g of %.3g", wetInMask,
          maskedDry, arrived, total);
    QVERIFY(wetInMask > 32 * 32 / 2); // the mask counts the saturated paper wet
    QCOMPARE(maskedDry, 0.0);         // the film did not move
    QCOMPARE(arrived, 0.0);
    double left = 0.0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 32; ++x)
            left += pigmentAt(out, 0, x, y);
    QVERIFY(std::abs(left - total) <= 1e-5 * total);
}

#include "test_sim_watercolour.moc"
