// Parameter presets, validation messages, channel names and the backend factory.
#include "SimTestUtil.h"

#include <sim/CpuStepper.h>
#include <sim/SimParams.h>
#include <sim/ThreadPool.h>

#include <QtTest/QtTest>

#include <atomic>
#include <chrono>
#include <thread>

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
    void threadPoolRunsEveryIndexOnce_data();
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
    QVERIFY(g.fillerScattering > w.fillerScattering);                    // opaque
    QVERIFY(g.gravity / g.drag < w.gravity / w.drag);                    // little flow
    QVERIFY(!SimParams::forMedium(Medium::Impasto).fluid);               // moves only when pushed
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
        {"gravity", &SimParams::gravity},
        {"drag", &SimParams::drag},
        {"viscosity", &SimParams::viscosity},
        {"slopeFactor", &SimParams::slopeFactor},
        {"maxSpeed", &SimParams::maxSpeed},
        {"relaxXi", &SimParams::relaxXi},
        {"edgeDarkening", &SimParams::edgeDarkening},
        {"edgeBlurMm", &SimParams::edgeBlurMm},
        {"depositRate", &SimParams::depositRate},
        {"liftRate", &SimParams::liftRate},
        {"fullWater", &SimParams::fullWater},
        {"pigmentDiffusion", &SimParams::pigmentDiffusion},
        {"granulationDrift", &SimParams::granulationDrift},
        {"absorption", &SimParams::absorption},
        {"capillaryDiffusion", &SimParams::capillaryDiffusion},
        {"evaporation", &SimParams::evaporation},
        {"edgeEvaporation", &SimParams::edgeEvaporation},
        {"capillaryEvaporation", &SimParams::capillaryEvaporation},
        {"paintDryTime", &SimParams::paintDryTime},
        {"depositMobility", &SimParams::depositMobility},
        {"momentumTransfer", &SimParams::momentumTransfer},
        {"dryAmount", &SimParams::dryAmount},
        {"grainSoftness", &SimParams::grainSoftness},
        {"toothCapacity", &SimParams::toothCapacity},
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

void TestSimParams::threadPoolRunsEveryIndexOnce_data()
{
    QTest::addColumn<int>("threads");
    QTest::newRow("1") << 1;
    QTest::newRow("2") << 2;
    QTest::newRow("3") << 3;
    QTest::newRow("8 (more than the cores)") << 8;
}

// Every index exactly once, for loops shorter than, as long as and longer than the thread
// count, back to back (workers still spinning) and after a pause (workers asleep), with
// uneven items so that threads finish their bands at different times and help each other.
void TestSimParams::threadPoolRunsEveryIndexOnce()
{
    QFETCH(int, threads);
    ThreadPool pool(threads);
    QCOMPARE(pool.threadCount(), threads);
    for (int count : {0, 1, 2, 3, 7, 64, 1000}) {
        std::vector<int> hits(std::size_t(std::max(count, 1)), 0); // plain: each index has its own
        for (int round = 0; round < 40; ++round) {
            if (round == 20)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            pool.parallelFor(count, [&](int i) {
                if (i % 5 == 0) {
                    volatile float x = 1.0f;
                    for (int k = 0; k < 2000; ++k)
                        x = x * 1.0001f;
                }
                ++hits[std::size_t(i)];
            });
        }
        for (int i = 0; i < count; ++i)
            QVERIFY2(hits[std::size_t(i)] == 40,
                     qPrintable(QStringLiteral("count %1: index %2 ran %3 times")
                                    .arg(count)
                                    .arg(i)
                                    .arg(hits[std::size_t(i)])));
    }
}

QTEST_GUILESS_MAIN(TestSimParams)
#include "test_sim_params.moc"
