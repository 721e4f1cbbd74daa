// Transport: conservation, positivity, masks, determinism, resolution independence and the
// calibration of pushing (paint follows the finger at the finger's speed).
#include "SimTestUtil.h"

#include <ops/FootprintSampler.h>
#include <ops/PaperTransfer.h>
#include <ops/RelaxDivergence.h>
#include <ops/ToolKernels.h>
#include <ops/WaterVelocity.h>
#include <ops/Window.h>
#include <sim/CpuStepper.h>
#include <sim/Fill.h>
#include <sim/KernelIsa.h>

#include <QtTest/QtTest>

#include <algorithm>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>

using namespace ug::sim;
using namespace ug::sim::test;

class TestSimTransport : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void pushConservesWaterAndPigment();
    void pushConservesPaintVolume();
    void waterBudgetCloses();
    void evaporationAndAbsorptionFormulas();
    void extremeInputsStayFiniteAndPositive();
    void badInputsRejected();
    void footprintFarBeyondTheCanvasReachesEveryTile();
    void sampledPushConservesAtTileBorders();
    void masksBlockTransport();
    void deterministicAcrossThreads();
    void heldStatesKeepTheirContents_data();
    void heldStatesKeepTheirContents();
    void identicalAcrossKernelVariants_data();
    void identicalAcrossKernelVariants();
    void resolutionIndependence();
    void capillaryDiffusesAsItsCoefficient_data();
    void capillaryDiffusesAsItsCoefficient();
    void pigmentDiffusionSpreadsAsItsCoefficient_data();
    void pigmentDiffusionSpreadsAsItsCoefficient();
    void paperTransferPassCounts_data();
    void paperTransferPassCounts();
    void fractionOverApplications();
    void evenlyMixedPigmentStaysEven_data();
    void evenlyMixedPigmentStaysEven();
    void paintFollowsFinger();
    void dryTilesCostNothing();
    void footprintZeroBeyondSupport_data();
    void footprintZeroBeyondSupport();
    void wetInteriorBlurExact_data();
    void wetInteriorBlurExact();
    void dryKernelsMayLeaveZeros_data();
    void dryKernelsMayLeaveZeros();
    void gatherSetMatchesCells_data();
    void gatherSetMatchesCells();
};

namespace {
double pigmentTotal(const CanvasState& s, int k) { return s.totalSuspended(k) + s.totalDeposited(k); }

// Runs fn(isa) with each kernel variant this CPU runs selected in turn, stopping after one
// whose checks fail, and selects the variant of before again. Returns how many ran.
template <class Fn> int forEachKernelVariant(Fn&& fn)
{
    struct Restore
    {
        KernelIsa isa = kernelIsa();
        ~Restore() { setKernelIsa(isa); }
    } restore;
    int ran = 0;
    for (KernelIsa isa : {KernelIsa::Baseline, KernelIsa::Avx2, KernelIsa::Avx512}) {
        if (!kernelIsaSupported(isa))
            continue;
        setKernelIsa(isa);
        ++ran;
        fn(isa);
        if (QTest::currentTestFailed())
            break;
    }
    return ran;
}

// A finger circling over the middle of the canvas: op i of a 1000-step loop.
ToolOp circlingFinger(int i, double c, double r, double speed, double dt)
{
    const double a = i * speed * dt / r;
    ToolOp op = pushOp(c + r * std::cos(a), c + r * std::sin(a), -speed * std::sin(a), speed * std::cos(a), 3.0, dt);
    return op;
}
} // namespace

void TestSimTransport::pushConservesWaterAndPigment()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::Glass,
                         {curtis("Indian Red"), curtis("Phthalo Green")});
    s.drying.paused = true; // water leaves only by evaporation, which is checked elsewhere
    CpuStepper st(s, 2);
    st.apply(deposit(c - 3, c, 4.0, 0.2, 0, 0.5f));
    st.apply(deposit(c + 3, c, 4.0, 0.3, 1, 0.8f));
    CanvasState s0 = st.state();
    // Some pigment settled too, so pushing moves deposits as well.
    for (int y = 40; y < 80; ++y)
        for (int x = 40; x < 80; ++x)
            s0.grid().set(CanvasState::depositedChannel(0), x, y, 0.2f + 0.001f * float(x));
    st.setState(s0);
    const double w0 = s0.total(Channel::Water), p0 = pigmentTotal(s0, 0), q0 = pigmentTotal(s0, 1);
    for (int i = 0; i < 1000; ++i) {
        st.apply(circlingFinger(i, c, 5.0, 40.0, 1.0 / 60));
        st.step(1.0 / 60);
    }
    const CanvasState out = st.state();
    const double w1 = out.total(Channel::Water), p1 = pigmentTotal(out, 0), q1 = pigmentTotal(out, 1);
    qInfo("1000 pushes+steps: water %.9g -> %.9g (%.2e), red %.2e, green %.2e", w0, w1, (w1 - w0) / w0,
          (p1 - p0) / p0, (q1 - q0) / q0);
    QVERIFY(std::abs(w1 - w0) <= 1e-5 * w0);
    QVERIFY(std::abs(p1 - p0) <= 1e-5 * p0);
    QVERIFY(std::abs(q1 - q0) <= 1e-5 * q0);
    // And the paint did move.
    QVERIFY(!(out.grid() == s0.grid()));
    double mn;
    QVERIFY(allFinite(out, &mn));
    QVERIFY(mn >= 0.0);
}

void TestSimTransport::pushConservesPaintVolume()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Impasto, Substrate::Glass, {curtis("Burnt Umber"), curtis("Hansa Yellow")});
    CpuStepper st(s, 2);
    ToolOp a = deposit(c - 2, c, 4.0, 0.0, 0, 0.8f);
    st.apply(a);
    ToolOp b = deposit(c + 3, c + 1, 3.0, 0.0, 1, 1.2f);
    st.apply(b);
    const CanvasState s0 = st.state();
    const double v0 = s0.total(Channel::PaintVolume), p0 = pigmentTotal(s0, 0), q0 = pigmentTotal(s0, 1);
    QVERIFY(v0 > 0.0);
    for (int i = 0; i < 1000; ++i) {
        ToolOp op = circlingFinger(i, c, 4.0, 25.0, 1.0 / 60);
        op.kind = i % 5 == 0 ? ToolKind::Spatula : ToolKind::Push;
        st.apply(op);
        st.step(1.0 / 60);
    }
    const CanvasState out = st.state();
    const double v1 = out.total(Channel::PaintVolume) + out.total(Channel::DryVolume);
    qInfo("1000 impasto pushes: volume %.2e, umber %.2e, yellow %.2e", (v1 - v0) / v0,
          (pigmentTotal(out, 0) - p0) / p0, (pigmentTotal(out, 1) - q0) / q0);
    QVERIFY(std::abs(v1 - v0) <= 1e-5 * v0);
    QVERIFY(std::abs(pigmentTotal(out, 0) - p0) <= 1e-5 * p0);
    QVERIFY(std::abs(pigmentTotal(out, 1) - q0) <= 1e-5 * q0);
}

// On paper with drying on: surface + paper water + what evaporated stays what was laid.
void TestSimTransport::waterBudgetCloses()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::ColdPress, {curtis("Cerulean Blue")});
    s.drying.globalSpeed = 3.0;
    CpuStepper st(s, 2);
    const ToolResult r = st.apply(deposit(c, c, 8.0, 0.25, 0, 0.4f));
    const double w0 = r.waterGiven;
    for (int i = 0; i < 400; ++i) {
        if (i % 4 == 0)
            st.apply(circlingFinger(i, c, 4.0, 20.0, 0.05));
        st.step(0.05);
    }
    const CanvasState out = st.state();
    const StepStats& t = st.totals();
    const double left = out.total(Channel::Water) + out.total(Channel::Capillary);
    const double gone = t.evaporated + t.capillaryEvaporated;
    qInfo("water laid %.6g, left %.6g, evaporated %.6g (surface %.6g, paper %.6g), absorbed %.6g, error %.2e", w0,
          left, gone, t.evaporated, t.capillaryEvaporated, t.absorbed, (left + gone - w0) / w0);
    QVERIFY(gone > 0.1 * w0 && t.absorbed > 0.0);
    QVERIFY(std::abs(left + gone - w0) <= 1e-5 * w0);
}

// A uniform sheet far from any edge loses e * speed * dt per cell and step; the paper takes
// alpha * absorbency * speed * dt until it is full.
void TestSimTransport::evaporationAndAbsorptionFormulas()
{
    const int n = 128;
    LayerSetup s = setup(n, 32.0, Medium::Watercolour, Substrate::Glass, {curtis("Cerulean Blue")});
    s.drying.globalSpeed = 2.0;
    s.params.edgeEvaporation = 0.0;
    CpuStepper st(s, 1);
    CanvasState s0(n, n, 1);
    s0.grid().fill(int(Channel::Water), 0.2f);
    st.setState(s0);
    st.step(0.1);
    const double expect = s.params.evaporation * 2.0 * 0.1 * n * n;
    qInfo("glass sheet evaporated %.6g, formula %.6g", st.lastStats().evaporated, expect);
    QVERIFY(std::abs(st.lastStats().evaporated - expect) <= 1e-4 * expect);
    QVERIFY(std::abs(st.state().total(Channel::Water) - (0.2 * n * n - expect)) <= 1e-4 * expect);

    LayerSetup p = setup(n, 32.0, Medium::Watercolour, Substrate::HotPress, {curtis("Cerulean Blue")});
    p.params.evaporation = 0.0;
    CpuStepper sp(p, 1);
    sp.setState(s0);
    sp.step(0.1);
    double expectAbs = 0.0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            expectAbs += float(p.params.absorption * p.paper->absorbency(x, y) * 0.1);
    qInfo("hot-press absorbed %.6g, formula %.6g", sp.lastStats().absorbed, expectAbs);
    QVERIFY(std::abs(sp.lastStats().absorbed - expectAbs) <= 1e-4 * expectAbs);
}

void TestSimTransport::extremeInputsStayFiniteAndPositive()
{
    for (Medium m : {Medium::Watercolour, Medium::Gouache, Medium::Impasto, Medium::Pastel}) {
        const double mm = 16.0, c = mm / 2;
        LayerSetup s = setup(64, mm, m, Substrate::Rough, {curtis("Cadmium Red"), curtis("Hookers Green")});
        CpuStepper st(s, 2);
        ToolOp huge = deposit(c, c, 5.0, 1e4, 0, 1e4f);
        huge.pigment.weights[1] = 1.0f;
        st.apply(huge);
        st.apply(deposit(c + 3, c, 2.0, 1e-7, 1, 1e-7f));
        int moved = 0;
        for (int i = 0; i < 20; ++i) {
            // Far beyond any CFL, and on the canvas: 12 mm (48 cells) across the paint in
            // 0.12 ms (the largest speed an op may have), more than the push's substeps can
            // follow at its Courant number.
            const double dir = i % 2 ? 1.0 : -1.0;
            const CanvasState before = st.state();
            st.apply(pushOp(c - dir * 6.0, c + (i % 3 - 1) * 2.0, dir * 1e5, (i % 4 < 2 ? 1 : -1) * 3e4, 4.0,
                            1.2e-4));
            if (!(st.state() == before))
                ++moved;
            // What it moves arrives somewhere: every pigment's total is kept.
            for (int k = 0; k < 2; ++k) {
                const CanvasState after = st.state();
                const double a = before.totalSuspended(k) + before.totalDeposited(k);
                const double b = after.totalSuspended(k) + after.totalDeposited(k);
                QVERIFY2(std::abs(b - a) <= 1e-5 * a, mediumId(m).data());
            }
            st.step(i % 3 == 0 ? 1e3 : 0.5); // huge dt
        }
        // The first push (before any step has dried the paint) moves it, in every medium.
        qInfo("%s: %d of 20 extreme pushes changed the canvas", mediumId(m).data(), moved);
        QVERIFY2(moved >= 1, mediumId(m).data());
        double mn;
        const CanvasState out = st.state();
        QVERIFY2(allFinite(out, &mn), mediumId(m).data());
        QVERIFY2(mn >= 0.0, mediumId(m).data());
    }
}

void TestSimTransport::badInputsRejected()
{
    LayerSetup s = setup(64, 16.0, Medium::Watercolour, Substrate::Glass, {curtis("Cadmium Red")});
    CpuStepper st(s, 1);
    auto message = [](const auto& fn) -> std::string {
        try {
            fn();
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return {};
    };
    ToolOp op = deposit(8, 8, -1.0, 0.1, 0, 0.1f);
    QVERIFY(message([&] { st.apply(op); }).find("radius") != std::string::npos);
    op = deposit(8, 8, 1.0, std::nan(""), 0, 0.1f);
    QVERIFY(message([&] { st.apply(op); }).find("water") != std::string::npos);
    op = deposit(8, 8, 1.0, 0.1, 0, 0.1f);
    op.vx = std::numeric_limits<double>::infinity();
    QVERIFY(message([&] { st.apply(op); }).find("vx") != std::string::npos);
    op = deposit(8, 8, 1.0, 0.1, 3, 0.1f);
    QVERIFY(message([&] { st.apply(op); }).find("slot 3") != std::string::npos);
    op = deposit(8, 8, 1.0, 0.1, 0, 0.1f);
    op.footprint.width = 3;
    op.footprint.height = 3;
    op.footprint.cellMm = 0.1;
    op.footprint.values.assign(8, 0.5f);
    QVERIFY(message([&] { st.apply(op); }).find("footprint") != std::string::npos);
    QVERIFY(message([&] { st.step(-1.0); }).find("dt") != std::string::npos);
    QVERIFY(message([&] { st.step(std::nan("")); }).find("dt") != std::string::npos);
    SimParams p = s.params;
    p.drag = -1.0;
    QVERIFY(p.validate().find("drag") != std::string::npos);
    QVERIFY(message([&] { st.setParams(p); }).find("drag") != std::string::npos);
    p = s.params;
    p.relaxXi = 0.3;
    QVERIFY(p.validate().find("relaxXi") != std::string::npos);
    p = s.params;
    p.evaporation = std::nan("");
    QVERIFY(p.validate().find("evaporation") != std::string::npos);
    DryingSettings d;
    d.layerSpeed = -2.0;
    QVERIFY(message([&] { st.setDrying(d); }).find("layerSpeed") != std::string::npos);
    LayerSetup bad = s;
    bad.pigments[0].staining = 0.0f;
    QVERIFY(message([&] { CpuStepper x(bad); }).find("staining") != std::string::npos);
    QVERIFY(message([&] { st.setState(CanvasState(32, 32, 1)); }).find("size") != std::string::npos);
    QVERIFY(SimParams::forMedium(Medium::Pencil).validate().empty());
    // Weights whose sum or product with the amount leaves the float range (Inf, NaN pigment).
    op = deposit(8, 8, 1.0, 0.1, 0, 2.0f);
    op.pigment.weights[0] = 3e38f;
    QVERIFY(message([&] { st.apply(op); }).find("pigment.weights") != std::string::npos);
    // Staining divides the lifting rate: at 1e-38 it overflowed and lost the pigment.
    for (float stain : {1e-38f, 0.001f, 200.0f}) {
        bad = s;
        bad.pigments[0].staining = stain;
        QVERIFY(message([&] { CpuStepper x(bad); }).find("staining must be in [0.01, 100]") !=
                std::string::npos);
    }
    bad = s;
    bad.pigments[0].K[1] = 1e7f;
    QVERIFY(message([&] { CpuStepper x(bad); }).find("K and S") != std::string::npos);
    // Canvases no int indexes, or 78 GB of paper, are refused before anything is allocated.
    QVERIFY(!(CanvasGeometry{70000, 64, 100.0, 0.1}.isValid()));
    QVERIFY(!(CanvasGeometry{64, 64, 1e12, 1e12}.isValid()));
    QVERIFY(message([&] { TiledGrid t(std::numeric_limits<int>::max(), 64, 1); }).find("grid size") !=
            std::string::npos);
    bad = s;
    bad.geometry = {100000, 100000, 1000.0, 1000.0};
    QVERIFY(bad.validate().find("65536") != std::string::npos);
    QVERIFY(message([&] {
                Paper p(Substrate::ColdPress, 1, {64, 64, 1e12, 1e12});
            }).find("paper geometry") != std::string::npos);
}

// A footprint reaching billions of tiles past the canvas: tile indices are clamped before
// they become ints (an out-of-range cast had left only tile 0 painted).
void TestSimTransport::footprintFarBeyondTheCanvasReachesEveryTile()
{
    LayerSetup s = setup(256, 25.6, Medium::Watercolour, Substrate::Glass, {curtis("Cadmium Red")});
    CpuStepper st(s, 2);
    ToolOp op = deposit(12.8, 12.8, 1.0, 0.5, -1, 0.0f);
    op.footprint.width = 4000000;
    op.footprint.height = 1;
    op.footprint.cellMm = 1e4;
    op.footprint.values.assign(4000000, 1.0f);
    st.apply(op);
    const CanvasState& c = st.state();
    int dry = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            dry += c.grid().at(int(Channel::Water), x, y) > 0.0f ? 0 : 1;
    QCOMPARE(dry, 0);
}

// A sampled footprint's bilinear edge reaches half a footprint cell past its extent: the push
// must step every tile that edge touches, or flux across a face into a tile left out is lost.
void TestSimTransport::sampledPushConservesAtTileBorders()
{
    for (Medium m : {Medium::Watercolour, Medium::Impasto}) {
        CanvasGeometry g{128, 64, 32.0, 16.0};
        LayerSetup s = LayerSetup::make(g, m, Substrate::Glass, 3, {curtis("French Ultramarine")});
        s.drying.paused = true;
        CpuStepper st(s, 2);
        ToolOp d = deposit(16.0, 8.0, 7.0, 0.3, 0, 0.5f); // across the tile border at x = 16 mm
        d.hardness = 1.0;
        st.apply(d);
        const CanvasState c0 = st.state();
        const double w0 = c0.total(Channel::Water), g0 = pigmentTotal(c0, 0),
                     v0 = c0.total(Channel::PaintVolume);
        for (int i = 0; i < 10; ++i) {
            ToolOp op = pushOp(10.2, 8.0, 0.5, i % 2 ? -3.0 : 3.0, 1.0, 0.1);
            op.footprint.width = 2;
            op.footprint.height = 1;
            op.footprint.cellMm = 4.0;
            op.footprint.values = {1.0f, 1.0f};
            st.apply(op);
        }
        const CanvasState c = st.state();
        QVERIFY(!(c.grid() == c0.grid())); // the paint moved
        auto rel = [](double a, double b) { return std::abs(a - b) / std::max(1e-30, std::abs(b)); };
        QVERIFY2(rel(c.total(Channel::Water), w0) < 1e-5,
                 qPrintable(QString::number(rel(c.total(Channel::Water), w0))));
        QVERIFY2(rel(pigmentTotal(c, 0), g0) < 1e-5,
                 qPrintable(QString::number(rel(pigmentTotal(c, 0), g0))));
        if (v0 > 0.0)
            QVERIFY2(rel(c.total(Channel::PaintVolume), v0) < 1e-5,
                     qPrintable(QString::number(rel(c.total(Channel::PaintVolume), v0))));
    }
}

void TestSimTransport::masksBlockTransport()
{
    const double mm = 32.0, c = mm / 2;
    for (Medium m : {Medium::Watercolour, Medium::Impasto, Medium::Pastel}) {
        LayerSetup s = setup(128, mm, m, Substrate::ColdPress, {curtis("Cadmium Red")});
        auto mask = std::make_shared<TiledGrid>(128, 128, 1);
        for (int y = 0; y < 128; ++y)
            for (int x = 66; x < 128; ++x) // right half (from 16.5 mm) blocked
                mask->set(0, x, y, 1.0f);
        s.mask = mask;
        CpuStepper st(s, 2);
        // Paint right up to the mask and over it, then push it into the mask and let it flow.
        st.apply(deposit(c - 2.0, c, 5.0, 0.3, 0, 0.6f));
        for (int i = 0; i < 60; ++i) {
            st.apply(pushOp(c - 4.0 + 0.1 * i, c, 30.0, 0.0, 4.0, 1.0 / 30));
            st.step(1.0 / 30);
        }
        const CanvasState out = st.state();
        double inside = 0.0;
        for (int y = 0; y < 128; ++y)
            for (int x = 66; x < 128; ++x)
                for (int ch = 0; ch < out.channelCount(); ++ch)
                    inside += std::abs(out.grid().at(ch, x, y));
        double left = 0.0;
        for (int y = 0; y < 128; ++y)
            left += pigmentAt(out, 0, 65, y);
        qInfo("%s: amount in masked cells %.3g, pigment in the column before the mask %.3g", mediumId(m).data(), inside,
              left);
        QCOMPARE(inside, 0.0);
        QVERIFY(left > 0.0); // paint did reach the mask
    }
}

void TestSimTransport::deterministicAcrossThreads()
{
    const double mm = 48.0;
    auto run = [&](int threads) {
        LayerSetup s = setup(192, mm, Medium::Watercolour, Substrate::ColdPress,
                             {curtis("Indian Red"), curtis("French Ultramarine"), curtis("Hansa Yellow")});
        CpuStepper st(s, threads);
        CanvasState s0(192, 192, 3);
        fillDemoPaint(s0, s.geometry, 42);
        st.setState(s0);
        for (int i = 0; i < 40; ++i) {
            st.apply(circlingFinger(i, mm / 2, 8.0, 30.0, 1.0 / 30));
            if (i % 7 == 0)
                st.apply(deposit(10 + i * 0.5, 20, 3.0, 0.2, i % 3, 0.4f));
            st.step(1.0 / 30);
        }
        return st.state();
    };
    const CanvasState a = run(1), b = run(2), c = run(4);
    QVERIFY(a == b);
    QVERIFY(a == c);
    QVERIFY(a.total(Channel::Water) > 0.0);
}

void TestSimTransport::heldStatesKeepTheirContents_data()
{
    QTest::addColumn<int>("medium");
    QTest::addColumn<int>("threads");
    QTest::newRow("watercolour, 1 thread") << int(Medium::Watercolour) << 1;
    QTest::newRow("watercolour, 2 threads") << int(Medium::Watercolour) << 2;
    QTest::newRow("impasto, 2 threads") << int(Medium::Impasto) << 2;
    QTest::newRow("pastel, 2 threads") << int(Medium::Pastel) << 2;
}

// Undo, the flipbook and the frame cache hold copies of a layer's state, which share its
// planes. The stepper recycles the planes its passes replace (CpuStepper::runPass): a copy held
// before a step keeps its contents bit for bit, whatever the step and the tools do afterwards,
// and holding copies does not change the result.
void TestSimTransport::heldStatesKeepTheirContents()
{
    QFETCH(int, medium);
    QFETCH(int, threads);
    const int n = 192;
    const double mm = 48.0, c = mm / 2;
    auto deepCopy = [](const CanvasState& s) {
        CanvasState d(s.width(), s.height(), s.pigmentSlots());
        const TiledGrid& g = s.grid();
        for (int t = 0; t < g.tileCount(); ++t)
            for (int ch = 0; ch < g.channels(); ++ch)
                if (!g.isEmpty(t, ch))
                    std::memcpy(d.grid().mutablePlane(t, ch), g.plane(t, ch), kPlaneBytes);
        return d;
    };
    auto run = [&](bool hold, std::vector<CanvasState>& held, std::vector<CanvasState>& copies) {
        LayerSetup s = setup(n, mm, Medium(medium), Substrate::ColdPress,
                             {curtis("Indian Red"), curtis("French Ultramarine")});
        CpuStepper st(s, threads);
        CanvasState s0(n, n, 2);
        fillDemoPaint(s0, s.geometry, 11);
        st.setState(s0);
        for (int i = 0; i < 24; ++i) {
            if (hold && i % 3 == 0) {
                held.push_back(st.state());
                copies.push_back(deepCopy(held.back()));
            }
            ToolOp op = circlingFinger(i, c, 8.0, 30.0, 1.0 / 30);
            if (i % 4 == 1)
                op.kind = ToolKind::Spatula;
            st.apply(op);
            if (i % 5 == 2)
                st.apply(deposit(c - 6 + i * 0.5, c, 3.0, 0.2, i % 2, 0.4f));
            st.step(1.0 / 30);
        }
        return st.state();
    };
    std::vector<CanvasState> held, copies, none;
    const CanvasState withHeld = run(true, held, copies);
    const CanvasState without = run(false, none, none);
    QCOMPARE(held.size(), std::size_t(8));
    for (std::size_t i = 0; i < held.size(); ++i) {
        if (!(held[i] == copies[i]))
            QFAIL(qPrintable(QStringLiteral("the state held before step %1 changed").arg(3 * i)));
    }
    QVERIFY(!(held.front() == withHeld)); // the paint did move
    QVERIFY(withHeld == without);
}

void TestSimTransport::identicalAcrossKernelVariants_data()
{
    QTest::addColumn<int>("medium");
    QTest::addColumn<bool>("masked");
    QTest::newRow("watercolour") << int(Medium::Watercolour) << false;
    QTest::newRow("watercolour-masked") << int(Medium::Watercolour) << true;
    QTest::newRow("gouache") << int(Medium::Gouache) << false;
    QTest::newRow("impasto-masked") << int(Medium::Impasto) << true;
    QTest::newRow("pastel") << int(Medium::Pastel) << false;
}

// Every kernel variant this machine can run (baseline SSE2, AVX2, AVX-512) gives the same
// canvas, bit for bit: pushing, a spatula, deposits, the shallow-water step, transfer and
// drying, with and without a mask.
void TestSimTransport::identicalAcrossKernelVariants()
{
    QFETCH(int, medium);
    QFETCH(bool, masked);
    std::vector<KernelIsa> variants;
    for (KernelIsa isa : {KernelIsa::Baseline, KernelIsa::Avx2, KernelIsa::Avx512})
        if (kernelIsaSupported(isa))
            variants.push_back(isa);
    if (variants.size() < 2)
        QSKIP("one kernel variant only in this build or on this CPU");
    struct Restore
    {
        KernelIsa isa = kernelIsa();
        ~Restore() { setKernelIsa(isa); }
    } restore;
    const double mm = 40.0, c = mm / 2;
    auto run = [&](KernelIsa isa) {
        setKernelIsa(isa);
        LayerSetup s = setup(160, mm, Medium(medium), Substrate::ColdPress,
                             {curtis("Indian Red"), curtis("French Ultramarine")});
        if (masked) {
            auto mask = std::make_shared<TiledGrid>(160, 160, 1);
            for (int y = 40; y < 120; ++y)
                for (int x = 100; x < 130; ++x)
                    mask->set(0, x, y, 1.0f);
            s.mask = mask;
        }
        CpuStepper st(s, 2);
        CanvasState s0(160, 160, 2);
        fillDemoPaint(s0, s.geometry, 11);
        st.setState(s0);
        for (int i = 0; i < 30; ++i) {
            ToolOp op = circlingFinger(i, c, 7.0, 40.0, 1.0 / 30);
            if (i % 5 == 4)
                op.kind = ToolKind::Spatula;
            st.apply(op);
            if (i % 6 == 0)
                st.apply(deposit(8 + i * 0.7, 14, 3.0, 0.25, i % 2, 0.5f));
            st.step(1.0 / 30);
        }
        return st.state();
    };
    const CanvasState reference = run(variants.front());
    QVERIFY(reference.total(Channel::Water) + reference.totalDeposited(0) > 0.0);
    for (std::size_t i = 1; i < variants.size(); ++i) {
        const CanvasState other = run(variants[i]);
        for (int ch = 0; ch < reference.channelCount(); ++ch) {
            double diff = 0.0;
            for (int y = 0; y < 160; ++y)
                for (int x = 0; x < 160; ++x)
                    diff += std::abs(double(reference.grid().at(ch, x, y)) - double(other.grid().at(ch, x, y)));
            if (diff != 0.0)
                qWarning("%s differs from %s in channel %d (sum |difference| %.3g)", kernelIsaName(variants[i]),
                         kernelIsaName(variants.front()), ch, diff);
        }
        QVERIFY2(reference == other, kernelIsaName(variants[i]));
    }
    for (KernelIsa isa : {KernelIsa::Avx2, KernelIsa::Avx512})
        if (!kernelIsaSupported(isa))
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setKernelIsa(isa));
}

// Pigment mixed evenly into a film of uneven depth is at rest: the diffusion evens out
// concentrations (pigment per surface water), and the transport carries water and pigment by
// the same fractions, so the concentration stays the same everywhere while the film levels.
// (Diffusing amounts instead moved pigment from the deep half onto the shallow one: on paper,
// from the valleys' pools onto the thin film over the grain's peaks; counting the paper's
// water, which holds no pigment, as the pigment's did the same where the paper is wetter.)
void TestSimTransport::evenlyMixedPigmentStaysEven_data()
{
    QTest::addColumn<bool>("paper");
    QTest::newRow("glass") << false;
    QTest::newRow("cold-press, paper water wetter on the peaks") << true;
}

void TestSimTransport::evenlyMixedPigmentStaysEven()
{
    QFETCH(bool, paper);
    const int cells = 64;
    const double mm = 16.0;
    LayerSetup s = setup(cells, mm, Medium::Watercolour, paper ? Substrate::ColdPress : Substrate::Glass,
                         {curtis("Hansa Yellow")});
    s.params.depositRate = 0.0;
    s.params.liftRate = 0.0;
    s.params.granulationDrift = 0.0; // drift moves pigment by the paper's slope, not by the water
    s.drying.paused = true;          // no absorption or evaporation: only the flow changes the water
    CpuStepper st(s, 2);
    CanvasState init(cells, cells, s.pigments.size());
    const float conc = 2.0f;
    for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x) {
            const float w = x < cells / 2 ? 0.4f : 0.1f;
            init.set(Channel::Water, x, y, w);
            init.grid().set(CanvasState::suspendedChannel(0), x, y, conc * w);
            if (paper)
                init.set(Channel::Capillary, x, y, 0.2f * s.paper->height(x, y));
        }
    st.setState(init);
    for (int i = 0; i < 30; ++i)
        st.step(1.0 / 60);
    const CanvasState out = st.state();
    double worst = 0.0, wMin = 1e9, wMax = 0.0;
    for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x) {
            const double w = out.at(Channel::Water, x, y);
            const double g = out.grid().at(CanvasState::suspendedChannel(0), x, y);
            wMin = std::min(wMin, w);
            wMax = std::max(wMax, w);
            worst = std::max(worst, std::abs(g / w - conc) / conc);
        }
    qInfo("film %.3f..%.3f mm deep; worst concentration error %.2e", wMin, wMax, worst);
    QVERIFY(wMin > 0.0);
    QVERIFY(wMax - wMin > 0.05); // the film is still uneven
    QVERIFY2(worst <= 1e-4, qPrintable(QStringLiteral("concentration off by %1").arg(worst)));
}

// Suspended pigment in a still, uniformly wet film spreads as its coefficient says: the
// explicit diffusion moves the pigment's variance by exactly 2 r dx^2 per axis and pass, so
// over T the second moment grows by 4 D T, however coarse the step or fine the cells (the
// paper transfer then takes several passes of dt / n, paperTransferPasses; with one pass the
// rate was capped at 1/8 per face, and the last two rows spread 4 and 15 times too slowly).
void TestSimTransport::pigmentDiffusionSpreadsAsItsCoefficient_data()
{
    QTest::addColumn<int>("cells");
    QTest::addColumn<double>("dt");
    QTest::addColumn<int>("passes");
    QTest::newRow("0.25 mm cells, 1/60 s") << 64 << 1.0 / 60 << 1;
    QTest::newRow("0.25 mm cells, 0.1 s") << 64 << 0.1 << 4;
    QTest::newRow("0.125 mm cells, 0.1 s") << 128 << 0.1 << 16;
}

void TestSimTransport::pigmentDiffusionSpreadsAsItsCoefficient()
{
    QFETCH(int, cells);
    QFETCH(double, dt);
    QFETCH(int, passes);
    const double mm = 16.0, dx = mm / cells, c = mm / 2;
    LayerSetup s = setup(cells, mm, Medium::Watercolour, Substrate::Glass, {curtis("Hansa Yellow")});
    s.params.pigmentDiffusion = 0.3; // the rows' pass counts are for this coefficient
    s.params.depositRate = 0.0;      // pigment stays suspended
    s.params.liftRate = 0.0;
    s.params.granulationDrift = 0.0;
    s.params.edgeDarkening = 0.0; // no pressure towards the canvas border: the film stays still
    s.drying.paused = true;
    CpuStepper st(s, 2);
    CanvasState init(cells, cells, s.pigments.size());
    for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x)
            init.set(Channel::Water, x, y, 0.2f);
    for (int y = cells / 2 - 1; y <= cells / 2; ++y)
        for (int x = cells / 2 - 1; x <= cells / 2; ++x)
            init.grid().set(CanvasState::suspendedChannel(0), x, y, 1.0f);
    st.setState(init);
    auto moment = [&](const CanvasState& out) {
        double m = 0.0, w = 0.0;
        for (int y = 0; y < cells; ++y)
            for (int x = 0; x < cells; ++x) {
                const double g = out.grid().at(CanvasState::suspendedChannel(0), x, y);
                const double px = (x + 0.5) * dx - c, py = (y + 0.5) * dx - c;
                m += g * (px * px + py * py);
                w += g;
            }
        return std::pair{m / w, w};
    };
    const auto [m0, total0] = moment(st.state());
    const double T = 0.4;
    const int steps = int(std::lround(T / dt));
    for (int i = 0; i < steps; ++i) {
        st.step(dt);
        QCOMPARE(st.lastStats().paperPasses, passes);
    }
    const auto [m1, total1] = moment(st.state());
    const double expected = 4.0 * s.params.pigmentDiffusion * steps * dt;
    qInfo("pigment second moment grew %.5f mm^2, 4 D T = %.5f mm^2 (%d paper passes per step)", m1 - m0,
          expected, passes);
    QVERIFY(std::abs(total1 - total0) <= 1e-5 * total0);
    QVERIFY2(std::abs((m1 - m0) - expected) <= 0.01 * expected,
             qPrintable(QStringLiteral("grew %1 mm^2, expected %2").arg(m1 - m0).arg(expected)));
}

// The paper's water diffuses as capillaryDiffusion says (mm^2/s), where every cell feeds its
// neighbours (above capillarySource of its capacity) and each has room: a cosine of paper water
// that fits the canvas's closed edges (an eigenmode of the face fluxes) decays by exactly
// 1 - 4 r sin^2(k dx / 2) per pass, r = D dt / (passes dx^2), so its rate is D k^2 up to the
// grid's sin^2 correction. (Until 2026-12-18 the flux was divided by 4: the paper water spread
// at a quarter of its coefficient, D_eff = 0.0475 for D = 0.2.)
void TestSimTransport::capillaryDiffusesAsItsCoefficient_data()
{
    QTest::addColumn<int>("cells");
    QTest::addColumn<double>("dt");
    QTest::newRow("0.2 mm cells, 1/30 s") << 128 << 1.0 / 30;
    QTest::newRow("0.2 mm cells, 0.1 s") << 128 << 0.1;
    QTest::newRow("0.1 mm cells, 0.1 s") << 256 << 0.1;
}

void TestSimTransport::capillaryDiffusesAsItsCoefficient()
{
    QFETCH(int, cells);
    QFETCH(double, dt);
    const double mm = 25.6, dx = mm / cells;
    LayerSetup s = setup(cells, mm, Medium::Watercolour, Substrate::HotPress, {curtis("Hansa Yellow")});
    s.drying.paused = true; // no evaporation, no absorption
    CpuStepper st(s, 2);
    // Capacity is 0.03 to 0.05 mm: paper water of 0.0265 +- 0.001 mm feeds (> half of any
    // capacity) and has room everywhere.
    const double k = 16.0 * M_PI / mm; // 8 wavelengths of 3.2 mm
    CanvasState init(cells, cells, 1);
    for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x)
            init.set(Channel::Capillary, x, y, float(0.0265 + 0.001 * std::cos(k * (x + 0.5) * dx)));
    st.setState(init);
    auto amplitude = [&] {
        const CanvasState o = st.state();
        double a = 0.0, n = 0.0;
        for (int y = 0; y < cells; ++y)
            for (int x = 0; x < cells; ++x) {
                const double c = std::cos(k * (x + 0.5) * dx);
                a += (o.at(Channel::Capillary, x, y) - 0.0265) * c;
                n += c * c;
            }
        return a / n;
    };
    const double a0 = amplitude(), T = 2.0;
    const int steps = int(std::lround(T / dt));
    double predicted = 0.0; // log of the amplitude's factor
    const double sin2 = std::pow(std::sin(0.5 * k * dx), 2.0);
    for (int i = 0; i < steps; ++i) {
        st.step(dt);
        const int passes = st.lastStats().paperPasses;
        const double r = s.params.capillaryDiffusion * dt / passes / (dx * dx);
        predicted += passes * std::log(1.0 - 4.0 * r * sin2);
    }
    const double measured = std::log(amplitude() / a0);
    const double dEff = -measured / (k * k * T);
    qInfo("capillary D %.3f mm^2/s: measured %.4f (%.3f of it; the grid's sin^2 correction %.3f), decay %.5f "
          "against %.5f predicted",
          s.params.capillaryDiffusion, dEff, dEff / s.params.capillaryDiffusion,
          sin2 / std::pow(0.5 * k * dx, 2.0), measured, predicted);
    QVERIFY2(std::abs(measured - predicted) <= 0.005 * std::abs(predicted),
             qPrintable(QStringLiteral("decay %1, predicted %2").arg(measured).arg(predicted)));
}

// The same strokes on the same physical canvas at 512^2 and 1024^2: after averaging both
// to 1 mm cells, pigment and water agree within 15% (relative L1; first-order upwind
// transport diffuses in proportion to the cell size) and pigment totals
// within 1e-4.
void TestSimTransport::resolutionIndependence()
{
    const double mm = 128.0;
    auto run = [&](int n) {
        LayerSetup s = setup(n, mm, Medium::Watercolour, Substrate::Glass, {curtis("Cadmium Red"), curtis("Cerulean Blue")});
        CpuStepper st(s, 2);
        st.apply(deposit(40, 40, 6.0, 0.2, 0, 0.5f));
        st.apply(deposit(48, 44, 4.0, 0.3, 1, 0.6f));
        for (int i = 0; i < 30; ++i) {
            st.apply(pushOp(36 + 0.5 * i, 40, 15.0, 5.0, 4.0, 1.0 / 30));
            st.step(1.0 / 30);
        }
        return st.state();
    };
    const CanvasState lo = run(512), hi = run(1024);
    auto down = [&](const CanvasState& s, int ch) {
        const int f = s.width() / 128;
        std::vector<double> out(128 * 128, 0.0);
        for (int y = 0; y < s.height(); ++y)
            for (int x = 0; x < s.width(); ++x)
                out[std::size_t(y / f) * 128 + std::size_t(x / f)] += s.grid().at(ch, x, y) / double(f * f);
        return out;
    };
    auto pigment = [&](const CanvasState& s, int k) {
        auto a = down(s, CanvasState::suspendedChannel(k)), b = down(s, CanvasState::depositedChannel(k));
        for (std::size_t i = 0; i < a.size(); ++i)
            a[i] += b[i];
        return a;
    };
    for (int ch : {-1, 0, 1}) {
        // -1: water; k: pigment of slot k (suspended + deposited).
        const auto a = ch < 0 ? down(lo, int(Channel::Water)) : pigment(lo, ch);
        const auto b = ch < 0 ? down(hi, int(Channel::Water)) : pigment(hi, ch);
        double diff = 0.0, sum = 0.0, ta = 0.0, tb = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            diff += std::abs(a[i] - b[i]);
            sum += std::abs(a[i]);
            ta += a[i];
            tb += b[i];
        }
        qInfo("%s: relative L1 difference %.3f, totals %.6g vs %.6g", ch < 0 ? "water" : ch == 0 ? "red" : "blue",
              diff / sum, ta, tb);
        QVERIFY(diff <= 0.15 * sum);
    }
    const double pa = pigmentTotal(lo, 0) / (512.0 * 512.0), pb = pigmentTotal(hi, 0) / (1024.0 * 1024.0);
    QVERIFY(std::abs(pa - pb) <= 1e-4 * pa);
}

// A finger pushing a blob: the blob's centroid travels with the finger at its speed.
void TestSimTransport::paintFollowsFinger()
{
    for (Medium m : {Medium::Impasto, Medium::Watercolour, Medium::Pastel}) {
        const double mm = 32.0;
        LayerSetup s = setup(128, mm, m, Substrate::Glass, {curtis("Burnt Umber")});
        s.drying.paused = true;
        CpuStepper st(s, 2);
        if (m == Medium::Pastel) {
            ToolOp d = deposit(8, 16, 2.0, 0.0, 0, 0.5f);
            st.apply(d);
        } else {
            st.apply(deposit(8, 16, 2.0, 0.2, 0, 0.8f));
        }
        auto centroid = [&](const CanvasState& o) {
            double m0 = 0.0, mx = 0.0;
            for (int y = 0; y < 128; ++y)
                for (int x = 0; x < 128; ++x) {
                    const double v = pigmentAt(o, 0, x, y);
                    m0 += v;
                    mx += v * (x + 0.5) * 0.25;
                }
            return mx / m0;
        };
        const double x0 = centroid(st.state());
        const double speed = 20.0, dt = 1.0 / 60;
        for (int i = 0; i < 30; ++i) { // 0.5 s: the finger travels 10 mm
            ToolOp p = pushOp(8 + speed * dt * i, 16, speed, 0.0, 5.0, dt);
            p.hardness = 0.6;
            st.apply(p);
        }
        const double moved = centroid(st.state()) - x0;
        qInfo("%s: finger moved 10 mm, paint centroid moved %.3f mm", mediumId(m).data(), moved);
        QVERIFY(std::abs(moved - 10.0) <= 1.0);
    }
}

void TestSimTransport::dryTilesCostNothing()
{
    LayerSetup s = setup(512, 128.0, Medium::Watercolour, Substrate::HotPress, {curtis("Cadmium Red")});
    CpuStepper st(s, 2);
    CanvasState s0(512, 512, 1);
    s0.grid().fill(CanvasState::depositedChannel(0), 0.3f); // dry paint everywhere
    st.setState(s0);
    QVERIFY(st.activeTiles().empty());
    st.step(0.1);
    QCOMPARE(st.lastStats().steppedTiles, 0);
    QVERIFY(st.state() == s0);
    st.apply(deposit(64, 64, 3.0, 0.2, 0, 0.3f));
    st.step(0.1);
    qInfo("one brush dab: %d of %d tiles stepped", st.lastStats().steppedTiles, s0.grid().tileCount());
    QVERIFY(st.lastStats().steppedTiles > 0 && st.lastStats().steppedTiles <= 16);
    // Once dry, the layer goes idle again.
    st.dryNow();
    QVERIFY(st.activeTiles().empty());
}

// The push and the pointwise tools evaluate the footprint only inside its support box
// (FootprintSampler::supportMm): everything outside must weigh exactly +0, or skipping it would
// change results. Checked on a fine grid over a box three times the support, for soft, hard and
// tilted discs and for sampled footprints.
void TestSimTransport::footprintZeroBeyondSupport_data()
{
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("hardness");
    QTest::addColumn<double>("tiltX");
    QTest::addColumn<double>("tiltY");
    QTest::addColumn<int>("maskW");
    QTest::addColumn<int>("maskH");
    QTest::newRow("soft disc") << 2.0 << 0.0 << 0.0 << 0.0 << 0 << 0;
    QTest::newRow("hard disc") << 0.7 << 1.0 << 0.0 << 0.0 << 0 << 0;
    QTest::newRow("tilted disc") << 3.1 << 0.4 << 0.9 << -0.6 << 0 << 0;
    QTest::newRow("steep tilt") << 1.3 << 0.5 << 0.0 << 1.5 << 0 << 0;
    QTest::newRow("footprint 9x7") << 1.0 << 0.5 << 0.0 << 0.0 << 9 << 7;
    QTest::newRow("footprint 1x12") << 1.0 << 0.5 << 0.0 << 0.0 << 1 << 12;
}

void TestSimTransport::footprintZeroBeyondSupport()
{
    QFETCH(double, radius);
    QFETCH(double, hardness);
    QFETCH(double, tiltX);
    QFETCH(double, tiltY);
    QFETCH(int, maskW);
    QFETCH(int, maskH);
    ToolOp op = pushOp(10.3, 7.9, 0.0, 0.0, radius, 1.0 / 60);
    op.hardness = hardness;
    op.tiltX = tiltX;
    op.tiltY = tiltY;
    if (maskW > 0) {
        op.footprint.width = maskW;
        op.footprint.height = maskH;
        op.footprint.cellMm = 0.37;
        op.footprint.values.assign(std::size_t(maskW) * std::size_t(maskH), 1.0f); // full at the edge
    }
    const ops::FootprintSampler fp(op, op.x, op.y);
    const double s = fp.supportMm();
    QVERIFY(s >= fp.extentMm());
    int inside = 0, outside = 0;
    const int n = 600;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double dx = (i * 6.0 / n - 3.0) * s, dy = (j * 6.0 / n - 3.0) * s;
            const float w = fp.weight(op.x + dx, op.y + dy);
            if (std::abs(dx) > s || std::abs(dy) > s) {
                ++outside;
                if (w != 0.0f || std::signbit(w))
                    QFAIL(qPrintable(QStringLiteral("weight %1 at (%2, %3) mm, beyond the support %4 mm")
                                         .arg(double(w))
                                         .arg(dx)
                                         .arg(dy)
                                         .arg(s)));
            } else if (w > 0.0f) {
                ++inside;
            }
        }
    QVERIFY(inside > 0 && outside > 0);
    // The support is tight enough to matter: the footprint reaches at least half of it.
    bool far = false;
    for (int k = 0; k < 720 && !far; ++k) {
        const double a = k * std::numbers::pi / 360.0;
        far = fp.weight(op.x + 0.5 * s * std::cos(a), op.y + 0.5 * s * std::sin(a)) > 0.0f;
    }
    QVERIFY(far);
}

void TestSimTransport::wetInteriorBlurExact_data()
{
    QTest::addColumn<int>("radius");
    QTest::addColumn<double>("edge");
    QTest::addColumn<bool>("normalised");
    QTest::newRow("no blur") << 0 << 10.0 << true;
    QTest::newRow("radius 1") << 1 << 10.0 << true;
    QTest::newRow("radius 5 (1 mm at 0.2 mm)") << 5 << 10.0 << true;
    QTest::newRow("radius 17 (the cap)") << 17 << 10.0 << true;
    // Weights that do not sum to one: the blur of ones is far from 1, so the edge term moves
    // the potential and the velocities too, not only M'.
    QTest::newRow("radius 5, weights not normalised, strong edge") << 5 << 400.0 << false;
    QTest::newRow("radius 17, weights not normalised") << 17 << 40.0 << false;
}

// A tile whose cells within the blur's reach are all wet takes the velocity stage's shortcut
// (its blurred mask is one number, computed once); the same tile with dry cells in the halo
// columns beyond that reach (cells no output depends on) takes the general path, both blurs.
// Both must give the same bits, velocities, potential and M', in every kernel variant.
void TestSimTransport::wetInteriorBlurExact()
{
    using namespace ug::sim::ops;
    QFETCH(int, radius);
    QFETCH(double, edge);
    QFETCH(bool, normalised);
    WaterVelocityParams p;
    p.dt = 0.004f;
    p.dx = 0.2f;
    p.gravity = 9810.0f;
    p.slope = 0.3f;
    p.tiltX = 3.0f;
    p.tiltY = -2.0f;
    p.drag = 40.0f;
    p.viscA = 0.15f;
    p.maxSpeed = 200.0f;
    p.edge = float(edge);
    p.blurRadius = radius;
    if (normalised) { // as the steppers set them
        edgeBlurWeights(radius, p.blurWeights);
    } else {
        for (int k = 0; k <= radius; ++k)
            p.blurWeights[k] = 0.37f / float(k + 1);
    }
    const int E = p.haloScalar();
    struct Out
    {
        std::vector<float> u, v, pressure, wetMask;
    };
    // extra: halo columns beyond E, dry.
    auto run = [&](int extra) {
        const int hs = E + extra, S = kTileSize + 2 * hs;
        std::vector<float> wBuf(std::size_t(S) * S, 0.0f);
        std::vector<std::uint8_t> qBuf(std::size_t(S) * S, 0);
        Window w{hs, S, wBuf.data() + std::ptrdiff_t(hs) * S + hs};
        ByteWindow q{hs, S, qBuf.data() + std::ptrdiff_t(hs) * S + hs};
        for (int y = -hs; y < kTileSize + hs; ++y)
            for (int x = -hs; x < kTileSize + hs; ++x) {
                const bool inReach = x >= -E && x < kTileSize + E && y >= -E && y < kTileSize + E;
                const std::ptrdiff_t i = std::ptrdiff_t(y) * S + x;
                w.base[i] = 0.05f + 0.04f * float(std::sin(0.31 * x) * std::cos(0.17 * y));
                // Wet by its water (1) or by its paper water (2); beyond the reach closed.
                q.base[i] = inReach ? std::uint8_t((x * 7 + y * 3) % 5 == 0 ? 2 : 1) : std::uint8_t(0);
            }
        const int S1 = kTileSize + 2;
        std::vector<float> hBuf(std::size_t(S1) * S1), uBuf(hBuf.size()), vBuf(hBuf.size());
        for (std::size_t i = 0; i < hBuf.size(); ++i) {
            hBuf[i] = 0.5f + 0.5f * float(std::sin(0.013 * double(i)));
            uBuf[i] = 2.0f * float(std::cos(0.007 * double(i)));
            vBuf[i] = -1.5f * float(std::sin(0.011 * double(i)));
        }
        Window h{1, S1, hBuf.data() + S1 + 1}, u{1, S1, uBuf.data() + S1 + 1}, v{1, S1, vBuf.data() + S1 + 1};
        Out o{std::vector<float>(kTileCells), std::vector<float>(kTileCells), std::vector<float>(kTileCells),
              std::vector<float>(kTileCells)};
        waterVelocityTile(p, {&w, &q, &h, &u, &v},
                          {o.u.data(), o.v.data(), o.pressure.data(), o.wetMask.data()});
        return o;
    };
    auto same = [](const std::vector<float>& x, const std::vector<float>& y) {
        return std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0;
    };
    const int variants = forEachKernelVariant([&](KernelIsa) {
        const Out a = run(0), b = run(2);
        QVERIFY(same(a.u, b.u));
        QVERIFY(same(a.v, b.v));
        QVERIFY(same(a.pressure, b.pressure));
        QVERIFY(same(a.wetMask, b.wetMask));
        // Not a trivial case: the faces are open and M' is set on every cell.
        QVERIFY(std::all_of(a.wetMask.begin(), a.wetMask.end(), [](float x) { return x > 0.0f; }));
        QVERIFY(std::any_of(a.u.begin(), a.u.end(), [](float x) { return x != 0.0f; }));
        if (!normalised) // the blur of ones is far from 1 here
            QVERIFY(std::abs(a.wetMask[0] - 1.0f) > 0.1f);
    });
    QVERIFY(variants >= 1);
}

void TestSimTransport::dryKernelsMayLeaveZeros_data()
{
    QTest::addColumn<bool>("relax");
    QTest::addColumn<int>("wetCell"); // -1: none; else the index of the one wet cell's column
    QTest::newRow("velocity, dry") << false << -1;
    QTest::newRow("velocity, one wet cell in the tile") << false << 30;
    QTest::newRow("velocity, one wet cell in the left halo") << false << -2;
    QTest::newRow("relaxation, dry") << true << -1;
    QTest::newRow("relaxation, one wet cell in the tile") << true << 30;
    QTest::newRow("relaxation, one wet cell in the right halo") << true << kTileSize + 1;
}

// The velocity and relaxation kernels tell a dry tile (no wet cell within reach) from its
// inputs: they return true exactly then. With LeaveZeros::No they write its outputs, all +0
// (what the stepper's planes held before it let them leave zeros); with LeaveZeros::Yes they
// leave them as they were and return the same. A tile with one wet cell is not dry, and both
// modes write the same outputs.
void TestSimTransport::dryKernelsMayLeaveZeros()
{
    using namespace ug::sim::ops;
    QFETCH(bool, relax);
    QFETCH(int, wetCell);
    const float sentinel = std::numeric_limits<float>::quiet_NaN();
    auto bits = [](float x) {
        std::uint32_t b;
        std::memcpy(&b, &x, sizeof b);
        return b;
    };
    const int variants = forEachKernelVariant([&](KernelIsa) {
        std::vector<std::vector<float>> outs[2];
        bool dry[2] = {};
        for (int mode = 0; mode < 2; ++mode) {
            const LeaveZeros leave = mode == 0 ? LeaveZeros::No : LeaveZeros::Yes;
            std::vector<std::vector<float>>& o = outs[mode];
            o.assign(relax ? 2 : 4, std::vector<float>(kTileCells, sentinel));
            if (relax) {
                const int halo = RelaxParams::kMaxFused, S = kTileSize + 2 * halo;
                std::vector<float> uBuf(std::size_t(S) * S), vBuf(uBuf.size()), mBuf(uBuf.size(), 0.0f);
                for (std::size_t i = 0; i < uBuf.size(); ++i) {
                    uBuf[i] = 3.0f * float(std::sin(0.01 * double(i)));
                    vBuf[i] = -2.0f * float(std::cos(0.013 * double(i)));
                }
                const std::ptrdiff_t base = std::ptrdiff_t(halo) * S + halo;
                if (wetCell != -1)
                    mBuf[std::size_t(base + 20 * S + wetCell)] = 1.0f;
                const Window u{halo, S, uBuf.data() + base}, v{halo, S, vBuf.data() + base},
                    m{halo, S, mBuf.data() + base};
                RelaxParams rp;
                rp.xi = 0.1f;
                rp.maxSpeed = 100.0f;
                dry[mode] = relaxDivergenceTiles(rp, {&u, &v, &m}, RelaxParams::kMaxFused, o[0].data(),
                                                 o[1].data(), leave);
            } else {
                WaterVelocityParams p;
                p.dt = 0.004f;
                p.dx = 0.2f;
                p.gravity = 500.0f;
                p.drag = 25.0f;
                p.viscA = 0.1f;
                p.maxSpeed = 30.0f;
                p.edge = 0.05f;
                p.blurRadius = 5;
                edgeBlurWeights(p.blurRadius, p.blurWeights);
                const int hs = p.haloScalar(), S = kTileSize + 2 * hs, S1 = kTileSize + 2;
                std::vector<float> wBuf(std::size_t(S) * S, 0.0f);
                std::vector<std::uint8_t> qBuf(std::size_t(S) * S, 1); // open, wet if its water says so
                const std::ptrdiff_t base = std::ptrdiff_t(hs) * S + hs;
                if (wetCell != -1)
                    wBuf[std::size_t(base + 20 * S + wetCell)] = 0.2f;
                std::vector<float> hBuf(std::size_t(S1) * S1, 0.5f), uBuf(hBuf.size(), 0.0f),
                    vBuf(hBuf.size(), 0.0f);
                const Window w{hs, S, wBuf.data() + base}, h{1, S1, hBuf.data() + S1 + 1},
                    u{1, S1, uBuf.data() + S1 + 1}, v{1, S1, vBuf.data() + S1 + 1};
                const ByteWindow q{hs, S, qBuf.data() + base};
                dry[mode] = waterVelocityTile(p, {&w, &q, &h, &u, &v},
                                              {o[0].data(), o[1].data(), o[2].data(), o[3].data()}, leave);
            }
        }
        QCOMPARE(dry[0], wetCell == -1);
        QCOMPARE(dry[1], dry[0]);
        for (std::size_t j = 0; j < outs[0].size(); ++j)
            for (int c = 0; c < kTileCells; ++c) {
                const float no = outs[0][j][std::size_t(c)], yes = outs[1][j][std::size_t(c)];
                if (dry[0]) {
                    QCOMPARE(bits(no), 0u);              // written: +0
                    QCOMPARE(bits(yes), bits(sentinel)); // left as it was
                } else {
                    QCOMPARE(bits(yes), bits(no));
                    QVERIFY(!std::isnan(no));
                }
            }
    });
    QVERIFY(variants >= 1);
}

void TestSimTransport::gatherSetMatchesCells_data()
{
    QTest::addColumn<int>("tileX");
    QTest::addColumn<int>("tileY");
    // A 200 x 150 grid: 4 x 3 tiles, the last column and row of them partly padding.
    QTest::newRow("top-left corner") << 0 << 0;
    QTest::newRow("top edge") << 1 << 0;
    QTest::newRow("interior") << 1 << 1;
    QTest::newRow("right edge, partly padding") << 3 << 1;
    QTest::newRow("bottom-right corner, partly padding") << 3 << 2;
}

// gatherSet (several windows of one tile at once, their rows copied in turn) and gather (one)
// give every window cell the grid's value there (bit for bit), zero outside the grid, for halos
// from 0 to kMaxHalo, whatever grid each window comes from and whether a plane is empty; in
// every kernel variant.
void TestSimTransport::gatherSetMatchesCells()
{
    using namespace ug::sim::ops;
    QFETCH(int, tileX);
    QFETCH(int, tileY);
    const int W = 200, H = 150;
    TiledGrid a(W, H, 3), b(W, H, 1);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            a.set(0, x, y, 1.0f + float(x) + 1000.0f * float(y));
            a.set(1, x, y, -0.5f - 0.25f * float(x * y % 97));
            b.set(0, x, y, 3.0f + float((x * 31 + y * 17) % 101));
        }
    // A negative zero on a tile border, in tile (1, 0) and in the upper halo of tile (1, 1).
    a.set(1, 64, 63, -0.0f);
    // Channel 2 of `a` is empty but for tile (1, 1), so most of its planes read as zero.
    for (int y = 64; y < 128; ++y)
        for (int x = 64; x < 128; ++x)
            a.set(2, x, y, 7.0f + float(x - y));
    const int tile = a.tileIndex(tileX, tileY);
    const int x0 = tileX * kTileSize, y0 = tileY * kTileSize;
    struct Src
    {
        const TiledGrid* grid;
        int channel, halo;
    };
    // Halos of the fixed-width copies (1 to 8) and of the general one (11, kMaxHalo).
    const Src srcs[] = {{&a, 0, 6}, {&b, 0, 1}, {&a, 1, 2},  {&a, 2, 1},
                        {&a, 0, 0}, {&a, 1, 8}, {&b, 0, 11}, {&a, 2, kMaxHalo}};
    constexpr int n = int(std::size(srcs));
    const int variants = forEachKernelVariant([&](KernelIsa isa) {
        for (bool together : {true, false}) {
            std::vector<std::vector<float>> bufs(n);
            Window wins[n];
            GatherSource gs[n];
            for (int k = 0; k < n; ++k) {
                const int S = kTileSize + 2 * srcs[k].halo;
                bufs[std::size_t(k)].assign(std::size_t(S) * std::size_t(S), -99.0f); // every cell is written
                wins[k] = Window{srcs[k].halo, S,
                                 bufs[std::size_t(k)].data() + std::ptrdiff_t(srcs[k].halo) * S + srcs[k].halo};
                gs[k] = {&wins[k], srcs[k].grid, srcs[k].channel};
            }
            if (together) {
                gatherSet(gs, n, tile);
            } else {
                for (int k = 0; k < n; ++k)
                    gather(wins[k], *srcs[k].grid, srcs[k].channel, tile);
            }
            for (int k = 0; k < n; ++k) {
                const int h = srcs[k].halo;
                int wrong = 0;
                for (int y = -h; y < kTileSize + h; ++y)
                    for (int x = -h; x < kTileSize + h; ++x) {
                        const int gx = x0 + x, gy = y0 + y;
                        const bool in = gx >= 0 && gy >= 0 && gx < W && gy < H;
                        const float want = in ? srcs[k].grid->at(srcs[k].channel, gx, gy) : 0.0f;
                        const float got = wins[k].at(x, y);
                        wrong += std::memcmp(&got, &want, sizeof got) == 0 ? 0 : 1; // bits, so -0 != +0
                    }
                if (wrong)
                    qWarning("%s, window %d (halo %d), %s: %d cells wrong", kernelIsaName(isa), k, h,
                             together ? "gatherSet" : "gather", wrong);
                QCOMPARE(wrong, 0);
            }
        }
    });
    QVERIFY(variants >= 1);
    // Too many windows for one set, or a negative count: a caller's mistake, reported.
    GatherSource many[kMaxGatherSet + 1] = {};
    QVERIFY_THROWS_EXCEPTION(std::logic_error, gatherSet(many, kMaxGatherSet + 1, tile));
    QVERIFY_THROWS_EXCEPTION(std::logic_error, gatherSet(many, -1, tile));
}

QTEST_GUILESS_MAIN(TestSimTransport)
// The pass count: each rate against its cap (pigment diffusion 1/8 per face, capillary 1/4, the
// drift 1/2 of a donor), the largest need rounded up, a need within 1e-9 of a whole number
// taking that number (one pass more for a rounding error would cost a whole paper pass), at most
// kMaxPaperPasses.
void TestSimTransport::paperTransferPassCounts_data()
{
    QTest::addColumn<double>("pigment");
    QTest::addColumn<double>("capillary");
    QTest::addColumn<double>("drift");
    QTest::addColumn<double>("dt");
    QTest::addColumn<double>("dx");
    QTest::addColumn<int>("passes");
    QTest::newRow("nothing to diffuse") << 0.0 << 0.0 << 0.0 << 0.1 << 0.1 << 1;
    QTest::newRow("pigment at its cap") << 0.125 << 0.0 << 0.0 << 1.0 << 1.0 << 1;
    QTest::newRow("pigment twice its cap") << 0.25 << 0.0 << 0.0 << 1.0 << 1.0 << 2;
    QTest::newRow("pigment twice its cap, rounded up a hair")
        << 0.25 * (1.0 + 1e-12) << 0.0 << 0.0 << 1.0 << 1.0 << 2;
    QTest::newRow("pigment a little over twice its cap")
        << 0.25 * (1.0 + 1e-6) << 0.0 << 0.0 << 1.0 << 1.0 << 3;
    QTest::newRow("capillary 2.5 times its cap") << 0.0 << 0.625 << 0.0 << 1.0 << 1.0 << 3;
    QTest::newRow("drift 3 times its cap") << 0.0 << 0.0 << 1.5 << 1.0 << 1.0 << 3;
    QTest::newRow("drift beats diffusion") << 0.25 << 0.0 << 2.0 << 1.0 << 1.0 << 4;
    QTest::newRow("cells half as wide") << 0.125 << 0.0 << 0.0 << 1.0 << 0.5 << 4;
    QTest::newRow("at most 16") << 100.0 << 0.0 << 0.0 << 1.0 << 1.0 << ops::kMaxPaperPasses;
}

void TestSimTransport::paperTransferPassCounts()
{
    QFETCH(double, pigment);
    QFETCH(double, capillary);
    QFETCH(double, drift);
    QFETCH(double, dt);
    QFETCH(double, dx);
    QFETCH(int, passes);
    QCOMPARE(ops::paperTransferPasses(pigment, capillary, drift, dt, dx), passes);
}

// 1 - (1 - f)^e in basic float operations (the GL shader's same bits) against std::pow in
// double: within 2e-6 of the result relative (a few float ulps, also for a tiny f, where 1 - f
// rounded in float, as 1 - std::pow(1 - f, e) has it, lost 1% at f = 1e-6), exact at the ends
// (f = 0 and 1, e = 1 and 0), and compounding: e applications then e' make e + e'.
void TestSimTransport::fractionOverApplications()
{
    double worst = 0.0;
    for (float f : {1e-6f, 1e-3f, 0.01f, 0.05f, 0.3f, 0.5f, 0.7f, 0.95f, 0.999f})
        for (float e : {1e-4f, 0.01f, 0.25f, 0.5f, 0.999f, 1.5f, 3.0f, 17.0f, 240.0f, 6e5f}) {
            const double want = 1.0 - std::pow(1.0 - double(f), double(e));
            const double got = ops::fractionOver(f, e);
            worst = std::max(worst, std::abs(got - want) / want);
            QVERIFY2(std::abs(got - want) <= 2e-6 * want + 1e-12,
                     qPrintable(QStringLiteral("f %1 e %2: %3, want %4").arg(f).arg(e).arg(got).arg(want)));
            QVERIFY(got >= 0.0 && got <= 1.0);
        }
    qInfo("worst relative difference from std::pow in double: %.3g", worst);
    for (float e : {0.3f, 1.0f, 7.0f}) {
        QCOMPARE(ops::fractionOver(0.0f, e), 0.0f);
        QCOMPARE(ops::fractionOver(1.0f, e), 1.0f);
    }
    QCOMPARE(ops::fractionOver(0.37f, 1.0f), 0.37f);
    QCOMPARE(ops::fractionOver(0.37f, 0.0f), 0.0f);
    QCOMPARE(ops::fractionOver(1.0f, 0.0f), 0.0f); // no application at all, even of a full one
    const float a = ops::fractionOver(0.2f, 0.75f), b = ops::fractionOver(0.2f, 2.25f);
    const float both = 1.0f - (1.0f - a) * (1.0f - b);
    QVERIFY(std::abs(both - ops::fractionOver(0.2f, 3.0f)) <= 2e-6f);
}

#include "test_sim_transport.moc"
