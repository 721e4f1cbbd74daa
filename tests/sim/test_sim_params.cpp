// Parameter presets, validation messages, channel names and the backend factory.
#include "SimTestUtil.h"

#include <sim/CpuStepper.h>
#include <sim/SimParams.h>
#include <sim/ThreadPool.h>

#include <QtTest/QtTest>

#include <atomic>

using namespace ug::sim;
using namespace ug::sim::test;

class TestSimParams : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void presetsAreValidAndDistinct();
    void everyFieldIsChecked();
    void channelNamesRoundTrip();
    void factoryAndSetup();
    void threadPoolRunsEveryIndexOnce();
};

void TestSimParams::presetsAreValidAndDistinct()
{
    for (int i = 0; i < kMediumCount; ++i) {
        const SimParams p = SimParams::forMedium(Medium(i));
        QVERIFY2(p.validate().empty(), p.validate().c_str());
        QCOMPARE(int(p.medium), i);
    }
    const SimParams w = SimParams::forMedium(Medium::Watercolour), g = SimParams::forMedium(Medium::Gouache);
    QVERIFY(w.fluid && g.fluid);
    QVERIFY(g.fillerScattering > w.fillerScattering);           // opaque
    QVERIFY(g.gravity / g.drag < w.gravity / w.drag);           // little flow
    QVERIFY(!SimParams::forMedium(Medium::Impasto).fluid);      // moves only when pushed
    QVERIFY(SimParams::forMedium(Medium::Impasto).paintDryTime > 600.0); // slow drying
    QVERIFY(SimParams::forMedium(Medium::Pastel).dryMedium && SimParams::forMedium(Medium::Pencil).dryMedium);
}

// Setting any numeric field to NaN is rejected with a message naming it.
void TestSimParams::everyFieldIsChecked()
{
    const SimParams base = SimParams::forMedium(Medium::Watercolour);
    struct Field
    {
        const char* name;
        double SimParams::*ptr;
    };
    const Field fields[] = {
        {"gravity", &SimParams::gravity}, {"drag", &SimParams::drag}, {"viscosity", &SimParams::viscosity},
        {"slopeFactor", &SimParams::slopeFactor}, {"maxSpeed", &SimParams::maxSpeed}, {"relaxXi", &SimParams::relaxXi},
        {"edgeDarkening", &SimParams::edgeDarkening}, {"edgeBlurMm", &SimParams::edgeBlurMm},
        {"depositRate", &SimParams::depositRate}, {"liftRate", &SimParams::liftRate},
        {"fullWater", &SimParams::fullWater}, {"pigmentDiffusion", &SimParams::pigmentDiffusion},
        {"granulationDrift", &SimParams::granulationDrift}, {"absorption", &SimParams::absorption},
        {"capillaryDiffusion", &SimParams::capillaryDiffusion}, {"evaporation", &SimParams::evaporation},
        {"edgeEvaporation", &SimParams::edgeEvaporation}, {"capillaryEvaporation", &SimParams::capillaryEvaporation},
        {"paintDryTime", &SimParams::paintDryTime}, {"depositMobility", &SimParams::depositMobility},
        {"momentumTransfer", &SimParams::momentumTransfer}, {"dryAmount", &SimParams::dryAmount},
        {"grainSoftness", &SimParams::grainSoftness}, {"toothCapacity", &SimParams::toothCapacity},
        {"courant", &SimParams::courant},
    };
    for (const Field& f : fields) {
        SimParams p = base;
        p.*(f.ptr) = std::numeric_limits<double>::quiet_NaN();
        const std::string e = p.validate();
        QVERIFY2(e.find(f.name) != std::string::npos, f.name);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, p.validateOrThrow());
    }
    SimParams p = base;
    p.maxSubsteps = 0;
    QVERIFY(p.validate().find("maxSubsteps") != std::string::npos);
    p = base;
    p.capacityMax = p.capacityMin - 0.01;
    QVERIFY(p.validate().find("capacityMax") != std::string::npos);
}

void TestSimParams::channelNamesRoundTrip()
{
    for (int c = 0; c < CanvasState::channelCountFor(kMaxPigmentSlots); ++c)
        QCOMPARE(CanvasState::channelFromName(CanvasState::channelName(c)), c);
    QCOMPARE(CanvasState::channelName(int(Channel::DryVolume)), std::string("paint.volume.dry"));
    QCOMPARE(CanvasState::channelName(int(Channel::Water)), std::string("water"));
}

void TestSimParams::factoryAndSetup()
{
    LayerSetup s = setup(64, 16.0, Medium::Gouache, Substrate::ColdPress, {curtis("Indian Red")});
    auto st = createStepper(Backend::Cpu, s, 2);
    QCOMPARE(std::string(st->backendName()), std::string("cpu"));
    QCOMPARE(st->threadCount(), 2);
    QCOMPARE(st->state().pigmentSlots(), 1);
    st->apply(deposit(8, 8, 3.0, 0.1, 0, 0.5f));
    st->step(0.05);
    QVERIFY(st->state().totalSuspended(0) + st->state().totalDeposited(0) > 0.0);
    // A setup whose paper was made for another canvas is rejected.
    LayerSetup bad = s;
    bad.paper = std::make_shared<Paper>(Substrate::Glass, 0, CanvasGeometry{32, 32, 16.0, 16.0});
    QVERIFY(bad.validate().find("paper") != std::string::npos);
    LayerSetup rect = setup(64, 16.0, Medium::Gouache, Substrate::ColdPress, {});
    rect.geometry.heightMm = 20.0;
    QVERIFY(rect.validate().find("square") != std::string::npos);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, st->setSetup(bad));
}

void TestSimParams::threadPoolRunsEveryIndexOnce()
{
    ThreadPool pool(4);
    std::vector<int> hits(1000, 0);
    for (int round = 0; round < 20; ++round)
        pool.parallelFor(1000, [&](int i) { ++hits[std::size_t(i)]; });
    QVERIFY(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 20; }));
}

QTEST_GUILESS_MAIN(TestSimParams)
#include "test_sim_params.moc"
