// GL compositing against sim::Compositor: Kubelka-Munk glazing on paper and on glass, alpha
// output, opacity and hidden layers, impasto lighting; unchanged layers upload nothing.
//
// Tolerance: |gl - cpu| <= 1e-5 + 5e-5 * |cpu| per pixel and channel. The arithmetic is
// the CPU's float order; exp, sqrt and pow are the GPU's (a few ulps), and the impasto
// specular term raises a float to the 40th power, which multiplies its relative error.
#include "../sim/SimTestUtil.h"

#include <sim/Compositor.h>
#include <sim/CpuStepper.h>
#include <sim/gl/GlBackend.h>
#include <sim/gl/GlCompositor.h>

#include <QtTest/QtTest>

#include <limits>

using namespace ug::sim;
using namespace ug::sim::test;

class TestGlCompositor : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void matchesCpu_data();
    void matchesCpu();
    void unchangedLayersUploadNothing();
    void badLayersRejectedAlike();
};

namespace {

constexpr double kAbs = 1e-5, kRel = 5e-5;

CanvasState paint(const LayerSetup& s, Medium m, int seed)
{
    CpuStepper st(s, 2);
    const double c = s.geometry.widthMm / 2;
    st.apply(deposit(c - 3 + seed, c, 5.0, 0.2, 0, 0.6f));
    st.apply(deposit(c + 3, c + seed, 4.0, 0.25, 1, 0.9f));
    if (m == Medium::Impasto) {
        for (int i = 0; i < 6; ++i) {
            st.apply(pushOp(c - 4 + i, c, 20.0, 5.0, 2.5, 1.0 / 30));
            st.step(1.0 / 30);
        }
        CanvasState out = st.state();
        // Some dried paint too, so both height channels light.
        for (int y = 10; y < 30; ++y)
            for (int x = 10; x < 40; ++x)
                out.set(Channel::DryVolume, x, y, 0.05f + 0.002f * float(x));
        return out;
    }
    for (int i = 0; i < 5; ++i)
        st.step(1.0 / 30);
    return st.state();
}

double compare(const Image& a, const Image& b, std::string& where)
{
    double worst = 0.0;
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x)
            for (int c = 0; c < b.channels; ++c) {
                const double u = a.at(x, y, c), v = b.at(x, y, c);
                const double r = std::abs(u - v) / (kAbs + kRel * std::abs(v));
                if (!(r <= worst)) {
                    worst = std::isfinite(r) ? r : std::numeric_limits<double>::infinity();
                    where = std::to_string(x) + "," + std::to_string(y) + " c" + std::to_string(c) + ": " +
                            std::to_string(u) + " vs " + std::to_string(v);
                }
            }
    return worst;
}

} // namespace

void TestGlCompositor::initTestCase()
{
    std::string why;
    if (!gl::glBackendAvailable(&why))
        QFAIL(("GL backend unavailable: " + why).c_str());
}

void TestGlCompositor::matchesCpu_data()
{
    QTest::addColumn<int>("substrate");
    QTest::addColumn<bool>("alpha");
    QTest::addColumn<bool>("impasto");
    QTest::addColumn<bool>("subnormal");
    QTest::addColumn<bool>("ownFiller"); // the gouache layer's filler set, not its preset's
    QTest::newRow("paper") << int(Substrate::ColdPress) << false << false << false << false;
    QTest::newRow("paper, a layer's own filler")
        << int(Substrate::ColdPress) << false << false << false << true;
    QTest::newRow("paper alpha") << int(Substrate::ColdPress) << true << false << false << false;
    QTest::newRow("glass") << int(Substrate::Glass) << false << false << false << false;
    QTest::newRow("glass impasto") << int(Substrate::Glass) << false << true << false << false;
    QTest::newRow("paper impasto alpha") << int(Substrate::HotPress) << true << true << false << false;
    // Amounts left behind as subnormal floats (transport leaves such traces): no paint.
    QTest::newRow("glass subnormal traces") << int(Substrate::Glass) << false << false << true << false;
    QTest::newRow("paper subnormal traces alpha")
        << int(Substrate::ColdPress) << true << false << true << false;
}

void TestGlCompositor::matchesCpu()
{
    QFETCH(int, substrate);
    QFETCH(bool, alpha);
    QFETCH(bool, impasto);
    QFETCH(bool, subnormal);
    QFETCH(bool, ownFiller);
    const int n = 160;
    std::vector<Pigment> pig = {curtis("Quinacridone Rose"), curtis("Ultramarine Blue")};
    LayerSetup w = setup(n, 40.0, Medium::Watercolour, Substrate(substrate), pig);
    LayerSetup g = setup(n, 40.0, Medium::Gouache, Substrate(substrate), {curtis("Hansa Yellow"), curtis("Burnt Umber")});
    LayerSetup im = setup(n, 40.0, Medium::Impasto, Substrate(substrate), {curtis("Burnt Umber"), curtis("Cadmium Red")});
    CanvasState s1 = paint(w, Medium::Watercolour, 0);
    const CanvasState s2 = paint(g, Medium::Gouache, 2);
    if (subnormal)
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < n; ++x) {
                const float tiny = std::numeric_limits<float>::denorm_min() * float(1 + x % 5);
                s1.grid().set(CanvasState::depositedChannel(0), x, y, tiny);
                s1.grid().set(CanvasState::suspendedChannel(1), x, y, y % 2 ? tiny : 0.0f);
            }
    const CanvasState s3 = paint(im, Medium::Impasto, 1);
    std::vector<CompositeLayer> layers;
    layers.push_back({&s1, w.pigments, Medium::Watercolour, 1.0f, true});
    layers.push_back({&s2, g.pigments, Medium::Gouache, 0.6f, true});
    if (ownFiller) {
        layers.back().fillerScattering = 4.0f;
        layers.back().fillerAbsorption = 0.3f;
    }
    layers.push_back({&s1, w.pigments, Medium::Watercolour, 1.0f, false}); // hidden
    if (impasto)
        layers.push_back({&s3, im.pigments, Medium::Impasto, 0.9f, true});
    CompositeSettings cs;
    cs.withAlpha = alpha;
    const Image want = Compositor(2).composite(layers, *w.paper, cs);
    gl::GlCompositor glc;
    const Image got = glc.composite(layers, *w.paper, cs);
    QCOMPARE(got.width, want.width);
    QCOMPARE(got.channels, want.channels);
    std::string where;
    const double worst = compare(got, want, where);
    qInfo("worst pixel error %.3g of tolerance (%s)", worst, where.c_str());
    QVERIFY2(worst <= 1.0, where.c_str());
}

void TestGlCompositor::unchangedLayersUploadNothing()
{
    LayerSetup w = setup(128, 32.0, Medium::Watercolour, Substrate::ColdPress, {curtis("Indian Red"), curtis("Cerulean Blue")});
    const CanvasState s1 = paint(w, Medium::Watercolour, 0);
    std::vector<CompositeLayer> layers = {{&s1, w.pigments, Medium::Watercolour, 1.0f, true}};
    gl::GlCompositor glc;
    const Image a = glc.composite(layers, *w.paper);
    const double first = glc.bytesUploaded();
    QVERIFY(first > 0.0);
    const Image b = glc.composite(layers, *w.paper);
    QCOMPARE(glc.bytesUploaded(), first);
    QVERIFY(a.pixels == b.pixels);
    // One changed plane: only it goes up.
    CanvasState s2 = s1;
    s2.grid().set(CanvasState::depositedChannel(0), 3, 3, 0.5f);
    layers[0].state = &s2;
    (void)glc.composite(layers, *w.paper);
    QCOMPARE(glc.bytesUploaded() - first, double(kPlaneBytes));
}

void TestGlCompositor::badLayersRejectedAlike()
{
    LayerSetup w = setup(64, 16.0, Medium::Watercolour, Substrate::Glass, {curtis("Indian Red")});
    CanvasState s(64, 64, 1), wrong(32, 32, 1);
    gl::GlCompositor glc;
    Compositor cpu(1);
    auto msg = [](const std::function<void()>& fn) -> std::string {
        try {
            fn();
        } catch (const std::exception& e) {
            return e.what();
        }
        return {};
    };
    for (const std::vector<CompositeLayer>& bad :
         {std::vector<CompositeLayer>{{&wrong, w.pigments, Medium::Watercolour, 1.0f, true}},
          std::vector<CompositeLayer>{{&s, {}, Medium::Watercolour, 1.0f, true}},
          std::vector<CompositeLayer>{{&s, w.pigments, Medium::Watercolour, float(std::nan("")), true}}}) {
        const std::string a = msg([&] { glc.composite(bad, *w.paper); }), b = msg([&] { cpu.composite(bad, *w.paper); });
        QVERIFY(!b.empty());
        QCOMPARE(a, b);
    }
}

QTEST_MAIN(TestGlCompositor)
#include "test_gl_compositor.moc"
