// The backend conformance suite: every scenario runs on the backend under test (a factory)
// and on the CPU reference, and the states, tool results and drying accounts must agree
// within the tolerances stated below; conservation, positivity, determinism and the
// handling of invalid input are checked on the backend by itself.
//
// Built twice: test_gl_conformance (UG_CONFORMANCE_GL, label gl, under xvfb) and
// test_sim_conformance (the CPU against itself, label sim: must agree exactly).
#include "../sim/SimTestUtil.h"

#include <sim/CpuStepper.h>

#if UG_CONFORMANCE_GL
#include <sim/gl/GlBackend.h>
#include <sim/gl/GlContext.h>
#include <sim/gl/GlStepper.h>
#endif

#include <QtTest/QtTest>

#include <cstring>
#include <limits>

using namespace ug::sim;
using namespace ug::sim::test;

namespace {

#if UG_CONFORMANCE_GL
constexpr bool kExact = false;
std::unique_ptr<Stepper> makeBackend(const LayerSetup& s) { return std::make_unique<gl::GlStepper>(s); }
#else
// The CPU against itself on another thread count (determinism whatever the threads).
constexpr bool kExact = true;
std::unique_ptr<Stepper> makeBackend(const LayerSetup& s)
{
    return std::make_unique<CpuStepper>(s, 1);
}
#endif
// The reference the backend is compared with.
constexpr int kReferenceThreads = 3;

// Tolerances (GL against the CPU reference). The GL kernels do the CPU's float arithmetic
// in the CPU's order with `precise` (no FMA contraction); what differs is the GPU's
// division, sqrt and double->float rounding, a few ulps, which a simulation of tens of steps
// amplifies slightly. Per cell: |gl - cpu| <= kAbs[class] + kRel * |cpu|.
constexpr double kRel = 1e-4;
// Totals over the canvas (sums of per-cell amounts): relative.
constexpr double kTotalRel = 1e-5;
// Drying accounts and tool results: relative, plus an absolute floor for near-zero sums.
constexpr double kAccountRel = 1e-5;

double absTolFor(int channel)
{
    switch (Channel(channel)) {
    case Channel::VelocityU:
    case Channel::VelocityV: return 1e-3; // mm/s (faces clamp at 30 mm/s)
    case Channel::Pressure: return 1e-3;  // mm^2/s^2 (values up to ~100)
    case Channel::WetMask:
    case Channel::Wetness: return 1e-5;
    default: return 1e-6; // mm of water, pigment thickness, paint volume
    }
}

struct Diff
{
    double worstRatio = 0.0; // max over cells of |d| / tolerance
    std::string where;
    double maxAbs = 0.0;
    double maxTotalRel = 0.0;
};

Diff compareStates(const CanvasState& got, const CanvasState& want)
{
    Diff d;
    for (int c = 0; c < want.channelCount(); ++c) {
        double chMax = 0.0;
        for (int y = 0; y < want.height(); ++y)
            for (int x = 0; x < want.width(); ++x) {
                const double a = got.grid().at(c, x, y), b = want.grid().at(c, x, y);
                const double err = std::abs(a - b);
                const double tol = absTolFor(c) + kRel * std::abs(b);
                if (!(std::isfinite(a)) && std::isfinite(b)) {
                    d.worstRatio = std::numeric_limits<double>::infinity();
                    d.where = CanvasState::channelName(c) + " not finite at " + std::to_string(x) + "," +
                              std::to_string(y);
                }
                chMax = std::max(chMax, err);
                if (err / tol > d.worstRatio) {
                    d.worstRatio = err / tol;
                    d.where = CanvasState::channelName(c) + " at " + std::to_string(x) + "," + std::to_string(y) +
                              ": " + std::to_string(a) + " vs " + std::to_string(b);
                }
            }
        d.maxAbs = std::max(d.maxAbs, chMax);
        const double ta = got.grid().sum(c), tb = want.grid().sum(c);
        const bool signedCh = c == int(Channel::VelocityU) || c == int(Channel::VelocityV) || c == int(Channel::Pressure);
        if (!signedCh && std::abs(tb) > 1e-9)
            d.maxTotalRel = std::max(d.maxTotalRel, std::abs(ta - tb) / std::abs(tb));
    }
    return d;
}

bool closeAccount(double a, double b, double floor = 1e-7) { return std::abs(a - b) <= kAccountRel * std::abs(b) + floor; }

bool sameResult(const ToolResult& a, const ToolResult& b)
{
    bool ok = a.cellsTouched == b.cellsTouched && closeAccount(a.waterTaken, b.waterTaken) &&
              closeAccount(a.waterGiven, b.waterGiven) && closeAccount(a.volumeTaken, b.volumeTaken) &&
              closeAccount(a.volumeGiven, b.volumeGiven);
    for (int k = 0; k < kMaxPigmentSlots; ++k)
        ok = ok && closeAccount(a.pigmentTaken[std::size_t(k)], b.pigmentTaken[std::size_t(k)]) &&
             closeAccount(a.pigmentGiven[std::size_t(k)], b.pigmentGiven[std::size_t(k)]);
    return ok;
}

using Scenario = std::function<void(Stepper&, std::vector<ToolResult>&)>;

// Runs the scenario on the backend and on the reference and checks agreement.
void conform(const char* name, const LayerSetup& setup, const Scenario& run)
{
    std::unique_ptr<Stepper> got = makeBackend(setup);
    CpuStepper want(setup, kReferenceThreads);
    std::vector<ToolResult> rg, rw;
    run(*got, rg);
    run(want, rw);
    const CanvasState sg = got->state(), sw = want.state();
    const Diff d = compareStates(sg, sw);
    const StepStats& tg = got->totals();
    const StepStats& tw = want.totals();
    qInfo("%s [%s]: bit-identical %s; worst cell error %.3g of tolerance (%s), max abs %.3g, totals rel %.3g; "
          "evaporated %.9g/%.9g, absorbed %.9g/%.9g",
          name, got->backendName(), sg == sw ? "yes" : "no", d.worstRatio, d.where.c_str(), d.maxAbs, d.maxTotalRel,
          tg.evaporated,
          tw.evaporated, tg.absorbed, tw.absorbed);
    if (kExact) {
        QVERIFY2(sg == sw, name);
    }
    QVERIFY2(d.worstRatio <= 1.0, (std::string(name) + ": " + d.where).c_str());
    QVERIFY2(d.maxTotalRel <= kTotalRel, name);
    QVERIFY2(closeAccount(tg.evaporated, tw.evaporated), name);
    QVERIFY2(closeAccount(tg.capillaryEvaporated, tw.capillaryEvaporated), name);
    QVERIFY2(closeAccount(tg.absorbed, tw.absorbed), name);
    QCOMPARE(tg.substeps, tw.substeps);
    QCOMPARE(tg.steppedTiles, tw.steppedTiles);
    QCOMPARE(rg.size(), rw.size());
    for (std::size_t i = 0; i < rg.size(); ++i)
        QVERIFY2(sameResult(rg[i], rw[i]), (std::string(name) + ": tool result " + std::to_string(i)).c_str());
    QCOMPARE(got->activeTiles(), want.activeTiles());
    double mn = 0.0;
    QVERIFY2(allFinite(sg, &mn), name);
    QVERIFY2(mn >= 0.0, name);
}

ToolOp circling(int i, double c, double r, double speed, double dt, double radius = 3.0)
{
    const double a = i * speed * dt / r;
    return pushOp(c + r * std::cos(a), c + r * std::sin(a), -speed * std::sin(a), speed * std::cos(a), radius, dt);
}

std::vector<Pigment> palette(int n)
{
    const char* names[] = {"Quinacridone Rose", "Ultramarine Blue", "Indian Red",    "Phthalo Green",
                           "Burnt Sienna",      "Hansa Yellow",     "Cerulean Blue", "Cadmium Red",
                           "Hookers Green",     "Burnt Umber"};
    std::vector<Pigment> v;
    for (int i = 0; i < n; ++i)
        v.push_back(curtis(names[i % 10]));
    return v;
}

std::string message(const std::function<void()>& fn)
{
    try {
        fn();
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

} // namespace

class TestConformance : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void watercolourWash();
    void paperPasses_data();
    void paperPasses();
    void gouacheOnHotPress();
    void pushWetWatercolour();
    void impastoPushSpatulaDrying();
    void pointwiseTools();
    void scrubAndTissueOnSettledPaint();
    void dryMedia();
    void masks();
    void sampledFootprintAndTilt();
    void dryNowAndPermanentlyWet();
    void manyPigmentsDryNow_data();
    void manyPigmentsDryNow();
    void nonSquareCanvas_data();
    void nonSquareCanvas();
    void depositIntakeLimit();
    void splitDispatchesAgree();
    void glErrorsAreReported();
    void kernelsBuiltAtConstruction();
    void uploadedZeroPlanesCountAsPaint();
    void conservationAndPositivity();
    void extremeInputs();
    void invalidInputsRejectedAlike();
    void deterministic();
    void transferMovesOnlyChangedPlanes();
    void selectionThroughCreateStepper();
};

void TestConformance::initTestCase()
{
#if UG_CONFORMANCE_GL
    std::string why;
    if (!gl::registerGlBackend(&why))
        QFAIL(("GL backend unavailable: " + why).c_str());
    qInfo("GL renderer: %s, %s", gl::glRenderer().c_str(), gl::glVersion().c_str());
#endif
}

void TestConformance::watercolourWash()
{
    const double mm = 40.0, c = mm / 2;
    // 160 cells: 3 x 3 tiles, the last row and column partly padding.
    LayerSetup s = setup(160, mm, Medium::Watercolour, Substrate::ColdPress,
                         {curtis("Quinacridone Rose"), curtis("Ultramarine Blue")});
    s.drying.globalSpeed = 4.0;
    conform("wash", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(c - 4, c, 7.0, 0.25, 0, 0.6f)));
        r.push_back(st.apply(deposit(c + 5, c + 2, 6.0, 0.3, 1, 0.8f)));
        r.push_back(st.apply(deposit(mm - 2, mm - 2, 3.0, 0.2, 1, 0.5f))); // over the padded corner
        for (int i = 0; i < 24; ++i)
            st.step(1.0 / 30);
    });
}

// Coarse steps on fine cells: the paper transfer runs in several passes of dt / n
// (paperTransferPasses), its drying accounts summed over all of them. The last row's drift needs
// more than the 16 passes, so each donor's limit of half its pigment per pass binds.
void TestConformance::paperPasses_data()
{
    QTest::addColumn<bool>("depositing");
    QTest::addColumn<int>("substrate");
    QTest::addColumn<double>("drift"); // granulation drift, mm/s per unit slope (0: the medium's)
    QTest::newRow("diffusion only") << false << int(Substrate::Glass) << 0.0;
    QTest::newRow("wash drying on cold-press") << true << int(Substrate::ColdPress) << 0.0;
    QTest::newRow("drift beyond its passes on rough") << false << int(Substrate::Rough) << 400.0;
}

void TestConformance::paperPasses()
{
    QFETCH(bool, depositing);
    QFETCH(int, substrate);
    QFETCH(double, drift);
    const double mm = 16.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate(substrate),
                         {curtis("Hansa Yellow"), curtis("French Ultramarine")});
    s.params.pigmentDiffusion = 0.3; // 0.3 * 0.1 s / (0.125 mm)^2 = 1.92 per face: 16 passes
    if (drift > 0.0)
        s.params.granulationDrift = drift;
    if (!depositing) {
        s.params.depositRate = 0.0;
        s.params.liftRate = 0.0;
        s.drying.paused = true;
    } else {
        s.drying.globalSpeed = 4.0;
    }
    conform(QTest::currentDataTag(), s, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(c - 2, c, 4.0, 0.25, 0, 0.6f)));
        r.push_back(st.apply(deposit(c + 2, c, 4.0, 0.25, 1, 0.6f)));
        for (int i = 0; i < 6; ++i) {
            st.step(0.1);
            QCOMPARE(st.lastStats().paperPasses, 16);
        }
    });
}

void TestConformance::gouacheOnHotPress()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Gouache, Substrate::HotPress, {curtis("Burnt Sienna"), curtis("Hansa Yellow")});
    s.params.boardTiltY = 40.0;
    conform("gouache", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(c, c, 8.0, 0.2, 0, 0.5f)));
        r.push_back(st.apply(deposit(c + 2, c - 3, 4.0, 0.25, 1, 0.9f)));
        for (int i = 0; i < 15; ++i)
            st.step(1.0 / 20);
    });
}

void TestConformance::pushWetWatercolour()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::Glass, {curtis("Indian Red"), curtis("Phthalo Green")});
    conform("push watercolour", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(c - 3, c, 5.0, 0.2, 0, 0.5f)));
        r.push_back(st.apply(deposit(c + 3, c, 5.0, 0.3, 1, 0.8f)));
        CanvasState s0 = st.state();
        for (int y = 40; y < 88; ++y)
            for (int x = 40; x < 88; ++x)
                s0.grid().set(CanvasState::depositedChannel(0), x, y, 0.2f + 0.001f * float(x));
        st.setState(s0);
        for (int i = 0; i < 30; ++i) {
            st.apply(circling(i, c, 5.0, 40.0, 1.0 / 60));
            st.step(1.0 / 60);
        }
        // A 240 Hz pen: the film's drag over a quarter of kToolRateSeconds (fractionOver's series).
        for (int i = 0; i < 12; ++i) {
            st.apply(circling(30 + i, c, 5.0, 40.0, 1.0 / 240));
            if (i % 4 == 3)
                st.step(1.0 / 60);
        }
    });
}

void TestConformance::impastoPushSpatulaDrying()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Impasto, Substrate::Glass, {curtis("Burnt Umber"), curtis("Hansa Yellow")});
    s.params.paintDryTime = 0.4; // the clock runs out during the scenario
    conform("impasto", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(c - 2, c, 4.0, 0.0, 0, 0.8f)));
        r.push_back(st.apply(deposit(c + 3, c + 1, 3.0, 0.0, 1, 1.2f)));
        for (int i = 0; i < 30; ++i) {
            ToolOp op = circling(i, c, 4.0, 25.0, 1.0 / 60);
            op.kind = i % 5 == 0 ? ToolKind::Spatula : ToolKind::Push;
            if (i % 10 == 5)
                op.dt = 1.0 / 20; // the knife's flattening in two passes (ops::flattenPasses)
            st.apply(op);
            st.step(1.0 / 60);
            if (i == 12) {
                // A drier brush picks wet paint back up.
                r.push_back(st.apply(deposit(c, c, 3.0, 0.0, 0, 0.1f)));
            }
        }
    });
}

void TestConformance::pointwiseTools()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::Rough, {curtis("Cerulean Blue"), curtis("Indian Red")});
    conform("tools", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(c, c, 9.0, 0.3, 0, 0.7f)));
        st.step(0.1);
        ToolOp op = deposit(c - 5, c, 3.0, 0.1, 1, 0.9f);
        op.drybrush = 0.5;
        r.push_back(st.apply(op));
        op = deposit(c + 2, c, 3.0, 0.0, -1, 0.0f); // a thirsty clean brush lifts
        r.push_back(st.apply(op));
        for (ToolKind k : {ToolKind::Absorb, ToolKind::RemovePigment, ToolKind::RemoveWater, ToolKind::Dry,
                           ToolKind::Wet}) {
            ToolOp t;
            t.kind = k;
            t.x = c + 3.0 * (int(k) - 4);
            t.y = c + 1.0;
            t.radius = 3.5;
            t.hardness = 0.3;
            t.strength = 0.7;
            t.water = 0.15;
            t.seed = 1234u + unsigned(k);
            if (k == ToolKind::RemovePigment)
                t.pigment.weights[1] = 1.0f;
            r.push_back(st.apply(t));
            st.step(1.0 / 30);
        }
        // The rate tools over other intervals than their rate's (a 240 Hz sample, a 50 ms one).
        for (ToolKind k : {ToolKind::Absorb, ToolKind::RemoveWater, ToolKind::Dry, ToolKind::Wet})
            for (double dt : {1.0 / 240, 0.05}) {
                ToolOp t;
                t.kind = k;
                t.x = c - 2.0;
                t.y = c - 1.0;
                t.radius = 3.0;
                t.strength = 0.5;
                t.water = 0.15;
                t.dt = dt;
                t.seed = 99u + unsigned(k);
                r.push_back(st.apply(t));
            }
        // The contact tools at their rate (contactExposure): a 240 Hz sample of a crawl, a 50 ms
        // one held still, and a quick stroke (several applications in one op).
        const std::pair<double, double> samples[] = {{1.0 / 240, 3.0}, {0.05, 0.0}, {1.0 / 60, 200.0}};
        for (ToolKind k : {ToolKind::Deposit, ToolKind::RemovePigment})
            for (const auto& [dt, vx] : samples) {
                ToolOp t = deposit(c + 1.0, c - 2.0, 3.0, 0.2, 0, 0.6f);
                t.kind = k;
                t.dt = dt;
                t.vx = vx;
                t.strength = 0.4;
                r.push_back(st.apply(t));
            }
        st.step(1.0 / 30);
    });
}

// Tools on paint that is already there: a clean wet brush scrubbing dried watercolour (a
// staining and a non-staining pigment lift differently), and a tissue on wet oil paint
// (it takes volume with the pigment).
void TestConformance::scrubAndTissueOnSettledPaint()
{
    const double mm = 32.0, c = mm / 2;
    const std::vector<Pigment> pig = {curtis("Cerulean Blue"), curtis("Burnt Umber")};
    LayerSetup wc = setup(128, mm, Medium::Watercolour, Substrate::ColdPress, pig);
    conform("scrub", wc, [&](Stepper& st, std::vector<ToolResult>& r) {
        CanvasState s(128, 128, 2);
        s.grid().fill(CanvasState::depositedChannel(0), 0.4f);
        s.grid().fill(CanvasState::depositedChannel(1), 0.4f);
        st.setState(s);
        for (int i = 0; i < 4; ++i)
            r.push_back(st.apply(deposit(c + i, c, 4.0, 0.3, -1, 0.0f)));
        st.step(1.0 / 30);
    });
    LayerSetup oil = setup(128, mm, Medium::Impasto, Substrate::Glass, pig);
    conform("tissue on oil", oil, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(c, c, 8.0, 0.0, 0, 0.6f)));
        r.push_back(st.apply(deposit(c + 3, c, 5.0, 0.0, 1, 0.4f)));
        ToolOp t;
        t.kind = ToolKind::Absorb;
        t.x = c + 1.0;
        t.y = c;
        t.radius = 4.0;
        t.strength = 0.7;
        t.seed = 77;
        r.push_back(st.apply(t));
        QVERIFY(r.back().volumeTaken > 0.0);
        st.step(1.0 / 30);
    });
}

void TestConformance::dryMedia()
{
    const double mm = 32.0, c = mm / 2;
    for (Medium m : {Medium::Pastel, Medium::Pencil})
        for (Substrate sub : {Substrate::ColdPress, Substrate::Glass}) {
            LayerSetup s = setup(128, mm, m, sub, {curtis("Cadmium Red"), curtis("Hookers Green")});
            const std::string name = std::string(m == Medium::Pastel ? "pastel" : "pencil") +
                                     (sub == Substrate::Glass ? " on glass" : "");
            conform(name.c_str(), s, [&](Stepper& st, std::vector<ToolResult>& r) {
                for (int i = 0; i < 6; ++i) {
                    ToolOp op = deposit(c - 6 + 2 * i, c + 0.5 * i, 2.5, 0.0, i % 2, 0.6f);
                    op.pressure = 0.3 + 0.1 * i;
                    // Other intervals and speeds than one application's (contactExposure).
                    op.dt = i < 3 ? 1.0 / 60 : 1.0 / (40 * i);
                    op.vx = 50.0 * (i % 3);
                    r.push_back(st.apply(op));
                }
                for (int i = 0; i < 10; ++i) {
                    st.apply(circling(i, c, 3.0, 30.0, 1.0 / 60));
                    st.step(1.0 / 60);
                }
            });
        }
}

void TestConformance::masks()
{
    const double mm = 32.0, c = mm / 2;
    for (Medium m : {Medium::Watercolour, Medium::Impasto}) {
        LayerSetup s = setup(128, mm, m, Substrate::HotPress, {curtis("Quinacridone Rose")});
        auto mask = std::make_shared<TiledGrid>(128, 128, 1);
        for (int y = 0; y < 128; ++y)
            for (int x = 70; x < 90; ++x)
                mask->set(0, x, y, 1.0f);
        s.mask = mask;
        conform(m == Medium::Watercolour ? "mask watercolour" : "mask impasto", s,
                [&](Stepper& st, std::vector<ToolResult>& r) {
                    r.push_back(st.apply(deposit(c + 1, c, 6.0, 0.3, 0, 0.8f)));
                    for (int i = 0; i < 15; ++i) {
                        st.apply(pushOp(c - 2, c, 40.0, 0.0, 3.0, 1.0 / 60));
                        st.step(1.0 / 30);
                    }
                });
    }
}

void TestConformance::sampledFootprintAndTilt()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::ColdPress, {curtis("Ultramarine Blue")});
    conform("footprint", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        ToolOp op = deposit(c, c, 4.0, 0.25, 0, 0.6f);
        op.tiltX = 0.6;
        op.tiltY = -0.3;
        r.push_back(st.apply(op));
        ToolOp f = deposit(c + 4, c - 2, 1.0, 0.2, 0, 0.9f);
        f.footprint.width = 17;
        f.footprint.height = 11;
        f.footprint.cellMm = 0.37;
        for (int j = 0; j < 11; ++j)
            for (int i = 0; i < 17; ++i)
                f.footprint.values.push_back(float(std::max(0.0, 1.0 - std::hypot(i - 8.0, (j - 5.0) * 1.5) / 8.0)));
        r.push_back(st.apply(f));
        ToolOp p = pushOp(c, c, 30.0, 10.0, 1.0, 0.1);
        p.footprint = f.footprint;
        p.pressure = 0.8;
        st.apply(p);
        for (int i = 0; i < 8; ++i)
            st.step(1.0 / 30);
    });
}

void TestConformance::dryNowAndPermanentlyWet()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::ColdPress, {curtis("Indian Red")});
    s.drying.permanentlyWet = true;
    conform("permanently wet + dryNow", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(c, c, 6.0, 0.3, 0, 0.8f)));
        for (int i = 0; i < 10; ++i)
            st.step(1.0 / 30);
        st.dryNow();
        st.step(1.0 / 30);
    });
}

// Every pigment slot the layer may have: dryNow must find and dry every tile (it queries every
// channel), and the paint must go on simulating after it.
void TestConformance::manyPigmentsDryNow_data()
{
    QTest::addColumn<int>("pigments");
    QTest::newRow("15") << 15;
    QTest::newRow("16") << kMaxPigmentSlots;
}

void TestConformance::manyPigmentsDryNow()
{
    QFETCH(int, pigments);
    const int cells = 128;
    const double mm = 32.0;
    LayerSetup s = setup(cells, mm, Medium::Watercolour, Substrate::ColdPress, palette(pigments));
    conform(
        ("pigments " + std::to_string(pigments)).c_str(), s, [&](Stepper& st, std::vector<ToolResult>& r) {
            for (int k = 0; k < pigments; ++k)
                r.push_back(
                    st.apply(deposit(2 + (k % 8) * (mm - 4) / 8, 4 + (k / 8) * (mm / 2), 5.0, 0.3, k, 0.5f)));
            for (int i = 0; i < 4; ++i)
                st.step(1.0 / 30);
            st.dryNow();
            const CanvasState dried = st.state();
            QCOMPARE(dried.total(Channel::Water), 0.0);
            for (int k = 0; k < pigments; ++k)
                QCOMPARE(dried.totalSuspended(k), 0.0);
            QVERIFY(st.activeTiles().empty());
            r.push_back(st.apply(deposit(mm / 2, mm / 2, 3.0, 0.3, pigments - 1, 0.5f)));
            for (int i = 0; i < 4; ++i)
                st.step(1.0 / 30);
            QVERIFY(st.totals().steppedTiles > 0);
            QVERIFY(st.state().total(Channel::Water) > 0.0);
        });
}

// A canvas wider than high, neither a multiple of the tile size (padding on both edges, a
// tile row and column of different lengths), with paint at the far corners and a mask.
void TestConformance::nonSquareCanvas_data()
{
    QTest::addColumn<int>("medium");
    QTest::newRow("watercolour") << int(Medium::Watercolour);
    QTest::newRow("impasto") << int(Medium::Impasto);
}

void TestConformance::nonSquareCanvas()
{
    QFETCH(int, medium);
    const CanvasGeometry gm{200, 90, 50.0, 22.5};
    LayerSetup s = LayerSetup::make(gm, Medium(medium), Substrate::ColdPress, 7, palette(3));
    auto mask = std::make_shared<TiledGrid>(200, 90, 1);
    for (int y = 60; y < 90; ++y)
        for (int x = 150; x < 200; ++x)
            mask->set(0, x, y, 1.0f);
    s.mask = mask;
    conform("non-square", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        r.push_back(st.apply(deposit(48.5, 21.0, 5.0, 0.3, 0, 0.8f)));
        r.push_back(st.apply(deposit(1.0, 21.5, 4.0, 0.3, 1, 0.8f)));
        r.push_back(st.apply(deposit(49.0, 1.0, 4.0, 0.3, 2, 0.8f)));
        r.push_back(st.apply(deposit(25.0, 11.0, 8.0, 0.3, 2, 0.8f)));
        for (int i = 0; i < 12; ++i) {
            ToolOp p = pushOp(40 + 0.3 * i, 18, 30.0, 20.0, 3.0, 1.0 / 60);
            if (i % 4 == 0)
                p.kind = ToolKind::Spatula;
            st.apply(p);
            st.step(1.0 / 30);
        }
        ToolOp t;
        t.kind = ToolKind::Absorb;
        t.x = 49.5;
        t.y = 22.0;
        t.radius = 4.0;
        t.strength = 0.6;
        t.seed = 99;
        r.push_back(st.apply(t));
        st.step(1.0 / 30);
    });
}

// A thirsty brush with little room (ToolOp::maxWaterIntake) on a flood: the op runs again at
// a lower strength on both backends, and takes no more than the limit.
void TestConformance::depositIntakeLimit()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::Glass,
                         {curtis("Indian Red"), curtis("Phthalo Green")});
    const double cellArea = (mm / 128) * (mm / 128);
    conform("intake limit", s, [&](Stepper& st, std::vector<ToolResult>& r) {
        ToolOp wash = deposit(c, c, 12.0, 3.0, 1, 1.0f);
        wash.hardness = 1.0;
        st.apply(wash);
        for (double limit : {5.0, 0.5, 0.0}) {
            ToolOp op = deposit(c - 4 + limit, c, 4.0, 0.0, 0, 0.2f);
            op.maxWaterIntake = limit;
            r.push_back(st.apply(op));
            QVERIFY((r.back().waterTaken - r.back().waterGiven) * cellArea <= limit);
            QVERIFY(limit == 0.0 || r.back().waterTaken * cellArea > 0.9 * limit); // it did take
        }
        st.step(1.0 / 30);
    });
}

// A tile list longer than the device's group count in z is dispatched in pieces: the
// results are the same bits as one dispatch (forced here with a limit of 2 groups).
void TestConformance::splitDispatchesAgree()
{
#if UG_CONFORMANCE_GL
    const double mm = 40.0, c = mm / 2;
    LayerSetup s = setup(160, mm, Medium::Watercolour, Substrate::ColdPress,
                         {curtis("Quinacridone Rose"), curtis("Ultramarine Blue")});
    auto run = [&] {
        gl::GlStepper st(s);
        st.apply(deposit(c - 4, c, 9.0, 0.25, 0, 0.6f));
        st.apply(deposit(c + 5, c + 2, 9.0, 0.3, 1, 0.8f));
        for (int i = 0; i < 6; ++i) {
            st.apply(circling(i, c, 5.0, 40.0, 1.0 / 60));
            st.step(1.0 / 30);
        }
        st.dryNow();
        st.apply(deposit(c, c, 12.0, 0.3, 1, 0.8f));
        st.step(1.0 / 30);
        return std::make_pair(st.state(), st.totals().evaporated);
    };
    const auto whole = run();
    auto ctx = gl::GlContext::current();
    ctx->limitGroupCountZ(2);
    QCOMPARE(ctx->maxGroupCountZ(), 2);
    const auto split = run();
    ctx->limitGroupCountZ(0);
    QVERIFY(ctx->maxGroupCountZ() >= 65535);
    QVERIFY(split.first == whole.first);
    QCOMPARE(split.second, whole.second);
#else
    QSKIP("GL backend only");
#endif
}

// A GL error is an exception naming the operation and the error, not a silent zero.
void TestConformance::glErrorsAreReported()
{
#if UG_CONFORMANCE_GL
    auto ctx = gl::GlContext::current();
    ctx->makeCurrent();
    ctx->check("nothing"); // nothing pending
    gl::GLuint b = ctx->createBuffer(64);
    ctx->clearBuffer(b, 1024, 64); // past the end: GL_INVALID_VALUE
    const std::string m = message([&] { ctx->check("clearing a buffer"); });
    ctx->deleteBuffer(b);
    QCOMPARE(m, std::string("GL backend: clearing a buffer failed: GL_INVALID_VALUE"));
    ctx->check("after the error"); // reported once, then cleared
#else
    QSKIP("GL backend only");
#endif
}

// A driver that rejects one of the kernels fails the construction (the application then falls
// back to the CPU), not the first step that needs the kernel.
void TestConformance::kernelsBuiltAtConstruction()
{
#if UG_CONFORMANCE_GL
    LayerSetup s = setup(64, 16.0, Medium::Watercolour, Substrate::Glass, {curtis("Cadmium Red")});
    for (const char* kernel : {"tool", "flatten", "planeSum", "occupancy"}) {
        gl::GlContext::rejectProgramForTesting(kernel);
        const std::string m = message([&] { gl::GlStepper st(s); });
        gl::GlContext::rejectProgramForTesting({});
        QVERIFY2(m.find(std::string("compute shader ") + kernel + " does not compile") != std::string::npos,
                 m.c_str());
    }
    gl::GlStepper ok(s); // and the kernels build again
    ok.apply(deposit(8, 8, 3.0, 0.2, 0, 0.5f));
    ok.step(1.0 / 30);
#else
    QSKIP("GL backend only");
#endif
}

// The CPU counts a plane that was handed over (even holding zeros) as paint: a tile with
// such a plane is stepped, like one holding water.
void TestConformance::uploadedZeroPlanesCountAsPaint()
{
    LayerSetup s = setup(192, 48.0, Medium::Watercolour, Substrate::Glass, {curtis("Indian Red")});
    conform("zero planes", s, [&](Stepper& st, std::vector<ToolResult>&) {
        CanvasState s0(192, 192, 1);
        s0.grid().mutablePlane(4, int(Channel::Water)); // all zeros, but present
        for (int y = 0; y < 20; ++y)
            for (int x = 0; x < 20; ++x)
                s0.set(Channel::Water, 60 + x, 60 + y, 0.2f);
        st.setState(s0);
        for (int i = 0; i < 5; ++i)
            st.step(1.0 / 30);
    });
}

void TestConformance::conservationAndPositivity()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::Glass, {curtis("Indian Red"), curtis("Phthalo Green")});
    s.drying.paused = true;
    std::unique_ptr<Stepper> st = makeBackend(s);
    st->apply(deposit(c - 3, c, 4.0, 0.2, 0, 0.5f));
    st->apply(deposit(c + 3, c, 4.0, 0.3, 1, 0.8f));
    const CanvasState s0 = st->state();
    auto pig = [](const CanvasState& x, int k) { return x.totalSuspended(k) + x.totalDeposited(k); };
    const double w0 = s0.total(Channel::Water), p0 = pig(s0, 0), q0 = pig(s0, 1);
    for (int i = 0; i < 150; ++i) {
        st->apply(circling(i, c, 5.0, 40.0, 1.0 / 60));
        st->step(1.0 / 60);
    }
    const CanvasState out = st->state();
    const double w1 = out.total(Channel::Water), p1 = pig(out, 0), q1 = pig(out, 1);
    qInfo("[%s] 150 pushes+steps: water %.2e, red %.2e, green %.2e", st->backendName(), (w1 - w0) / w0,
          (p1 - p0) / p0, (q1 - q0) / q0);
    QVERIFY(std::abs(w1 - w0) <= 1e-5 * w0);
    QVERIFY(std::abs(p1 - p0) <= 1e-5 * p0);
    QVERIFY(std::abs(q1 - q0) <= 1e-5 * q0);
    QVERIFY(!(out.grid() == s0.grid()));
    double mn;
    QVERIFY(allFinite(out, &mn));
    QVERIFY(mn >= 0.0);
}

void TestConformance::extremeInputs()
{
    for (Medium m : {Medium::Watercolour, Medium::Impasto, Medium::Pastel}) {
        const double mm = 16.0, c = mm / 2;
        LayerSetup s = setup(64, mm, m, Substrate::Rough, {curtis("Cadmium Red"), curtis("Hookers Green")});
        conform("extreme", s, [&](Stepper& st, std::vector<ToolResult>& r) {
            ToolOp huge = deposit(c, c, 5.0, 1e4, 0, 1e4f);
            huge.pigment.weights[1] = 1.0f;
            r.push_back(st.apply(huge));
            r.push_back(st.apply(deposit(c + 3, c, 2.0, 1e-7, 1, 1e-7f)));
            for (int i = 0; i < 6; ++i) {
                st.apply(pushOp(c, c, (i % 2 ? 1 : -1) * 1e5, 3e4, 4.0, 0.1)); // far beyond any CFL
                st.step(i % 3 == 0 ? 1e3 : 0.5);                                // huge dt
            }
        });
    }
}

void TestConformance::invalidInputsRejectedAlike()
{
    LayerSetup s = setup(64, 16.0, Medium::Watercolour, Substrate::Glass, {curtis("Cadmium Red")});
    std::unique_ptr<Stepper> st = makeBackend(s);
    CpuStepper ref(s, 1);
    st->apply(deposit(8, 8, 3.0, 0.2, 0, 0.5f));
    ref.apply(deposit(8, 8, 3.0, 0.2, 0, 0.5f));
    const CanvasState before = st->state();
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    std::vector<ToolOp> bad;
    ToolOp op = deposit(8, 8, -1.0, 0.1, 0, 0.1f);
    bad.push_back(op);
    op = deposit(8, 8, 1.0, nan, 0, 0.1f);
    bad.push_back(op);
    op = deposit(nan, 8, 1.0, 0.1, 0, 0.1f);
    bad.push_back(op);
    op = deposit(8, 8, 1.0, 0.1, 0, 0.1f);
    op.vx = inf;
    bad.push_back(op);
    op = deposit(8, 8, 1.0, 0.1, 3, 0.1f);
    bad.push_back(op);
    op = deposit(8, 8, 1.0, 0.1, 0, 0.1f);
    op.pigment.weights[0] = float(nan);
    bad.push_back(op);
    op = deposit(8, 8, 1.0, 0.1, 0, 0.1f);
    op.footprint.width = 3;
    op.footprint.height = 3;
    op.footprint.cellMm = 0.1;
    op.footprint.values.assign(9, 0.5f);
    op.footprint.values[4] = float(inf);
    bad.push_back(op);
    op = deposit(8, 8, 1.0, 0.1, 0, 0.1f);
    op.pressure = 1.5;
    bad.push_back(op);
    for (const ToolOp& b : bad) {
        const std::string m1 = message([&] { st->apply(b); }), m2 = message([&] { ref.apply(b); });
        QVERIFY(!m2.empty());
        QCOMPARE(m1, m2);
    }
    for (double dt : {nan, -1.0, inf, 2e4})
        QCOMPARE(message([&] { st->step(dt); }), message([&] { ref.step(dt); }));
    SimParams p = s.params;
    p.relaxXi = nan;
    QCOMPARE(message([&] { st->setParams(p); }), message([&] { ref.setParams(p); }));
    LayerSetup bs = s;
    bs.pigments[0].K[1] = -1.0f;
    QCOMPARE(message([&] { st->setSetup(bs); }), message([&] { ref.setSetup(bs); }));
    QCOMPARE(message([&] { st->setState(CanvasState(32, 32, 1)); }),
             message([&] { ref.setState(CanvasState(32, 32, 1)); }));
    QCOMPARE(message([&] { st->setMask(std::make_shared<TiledGrid>(32, 32, 1)); }),
             message([&] { ref.setMask(std::make_shared<TiledGrid>(32, 32, 1)); }));
    // Nothing of the rejected input reached the state.
    QVERIFY(st->state() == before);
    // A state holding NaN and infinity (e.g. a corrupt plane) behaves as on the CPU: the
    // stepper neither crashes nor hides it.
    CanvasState odd = before;
    odd.set(Channel::Water, 5, 5, float(nan));
    odd.set(Channel::Water, 50, 50, float(inf));
    st->setState(odd);
    ref.setState(odd);
    st->step(1.0 / 30);
    ref.step(1.0 / 30);
    const CanvasState a = st->state(), b = ref.state();
    int mismatch = 0;
    for (int c = 0; c < a.channelCount(); ++c)
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                mismatch += std::isfinite(a.grid().at(c, x, y)) != std::isfinite(b.grid().at(c, x, y));
    qInfo("non-finite pattern mismatches after a step from a NaN/inf state: %d", mismatch);
    QCOMPARE(mismatch, 0);
}

void TestConformance::deterministic()
{
    const double mm = 32.0, c = mm / 2;
    LayerSetup s = setup(128, mm, Medium::Watercolour, Substrate::ColdPress, {curtis("Indian Red"), curtis("Phthalo Green")});
    auto run = [&] {
        std::unique_ptr<Stepper> st = makeBackend(s);
        st->apply(deposit(c - 3, c, 5.0, 0.25, 0, 0.5f));
        st->apply(deposit(c + 3, c, 5.0, 0.3, 1, 0.8f));
        for (int i = 0; i < 12; ++i) {
            st->apply(circling(i, c, 5.0, 40.0, 1.0 / 60));
            st->step(1.0 / 30);
        }
        return std::make_pair(st->state(), st->totals().evaporated);
    };
    const auto a = run(), b = run();
    QVERIFY(a.first == b.first);
    QCOMPARE(a.second, b.second);
}

void TestConformance::transferMovesOnlyChangedPlanes()
{
#if UG_CONFORMANCE_GL
    const int n = 192; // 3 x 3 tiles
    LayerSetup s = setup(n, 48.0, Medium::Watercolour, Substrate::Glass, {curtis("Indian Red")});
    gl::GlStepper st(s);
    const int C = CanvasState::channelCountFor(1);
    CanvasState s0(n, n, 1);
    s0.grid().fill(CanvasState::depositedChannel(0), 0.3f); // 9 planes of dry paint
    st.resetTransferStats();
    st.setState(s0);
    QCOMPARE(st.transferStats().planesUploaded, 9);
    QCOMPARE(st.transferStats().bytesUploaded, 9.0 * kPlaneBytes);
    // The same state again: nothing moves.
    st.resetTransferStats();
    st.setState(s0);
    QCOMPARE(st.transferStats().bytesUploaded, 0.0);
    QCOMPARE(st.transferStats().planesSkipped, 9 * C);
    // Nothing ran: a snapshot downloads nothing and shares every plane.
    CanvasState d0 = st.state();
    QCOMPARE(st.transferStats().bytesDownloaded, 0.0);
    QVERIFY(d0.grid().sharesPlane(s0.grid(), 4, CanvasState::depositedChannel(0)));
    // A frame that differs in one plane uploads that plane only.
    CanvasState s1 = s0;
    s1.set(Channel::Water, 70, 70, 0.2f); // tile 4
    st.resetTransferStats();
    st.setState(s1);
    QCOMPARE(st.transferStats().planesUploaded, 1);
    QCOMPARE(st.transferStats().bytesUploaded, double(kPlaneBytes));
    // A step writes the stepped tiles only; the download reads exactly those planes, and
    // planes that came back unchanged stay shared with the frame they came from.
    st.step(1.0 / 30);
    st.resetTransferStats();
    const CanvasState d1 = st.state();
    const double planes = st.transferStats().planesDownloaded;
    qInfo("one wet cell: %d planes downloaded (%.0f bytes), %d skipped", st.transferStats().planesDownloaded,
          st.transferStats().bytesDownloaded, st.transferStats().planesSkipped);
    QVERIFY(planes > 0 && planes <= 9 * C);
    QCOMPARE(st.transferStats().bytesDownloaded, planes * kPlaneBytes);
    QVERIFY(d1.grid().sharesPlane(s1.grid(), 0, CanvasState::depositedChannel(0)) ||
            !(d1.grid().at(CanvasState::depositedChannel(0), 5, 5) == 0.3f));
    QVERIFY(!(d1 == s1));
    // The second download moves nothing.
    st.resetTransferStats();
    const CanvasState d2 = st.state();
    QCOMPARE(st.transferStats().bytesDownloaded, 0.0);
    QVERIFY(d2 == d1);
    // Undo: back to s1, only the planes the step changed go up again.
    st.resetTransferStats();
    st.setState(s1);
    QVERIFY(st.transferStats().planesUploaded + st.transferStats().planesCleared <= int(planes));
    QVERIFY(st.state() == s1);
    // And a tool operation marks only its tiles.
    st.resetTransferStats();
    st.apply(deposit(2.0, 2.0, 1.0, 0.1, 0, 0.2f)); // tile 0
    (void)st.state();
    QVERIFY(st.transferStats().planesDownloaded <= C);
#else
    QSKIP("GL backend only");
#endif
}

void TestConformance::selectionThroughCreateStepper()
{
    LayerSetup s = setup(64, 16.0, Medium::Watercolour, Substrate::Glass, {curtis("Cadmium Red")});
#if UG_CONFORMANCE_GL
    QVERIFY(isBackendRegistered(Backend::Gl));
    std::unique_ptr<Stepper> st = createStepper(Backend::Gl, s);
    QCOMPARE(std::string(st->backendName()), std::string("gl"));
    Backend b;
    QVERIFY(parseBackend("gl", b) && b == Backend::Gl);
#else
    // Without ug::sim_gl nothing is registered, and the error names the backend.
    if (!isBackendRegistered(Backend::Gl)) {
        const std::string m = message([&] { createStepper(Backend::Gl, s); });
        QVERIFY(m.find("gl") != std::string::npos);
    }
    QCOMPARE(std::string(createStepper(Backend::Cpu, s)->backendName()), std::string("cpu"));
#endif
}

QTEST_MAIN(TestConformance)
#include "test_conformance.moc"
