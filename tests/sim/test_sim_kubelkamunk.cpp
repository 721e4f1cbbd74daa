// Kubelka-Munk optics, the Curtis palette, swatch inversion and the compositor.
#include "SimTestUtil.h"

#include <sim/Compositor.h>
#include <sim/CurtisPalette.h>
#include <sim/Fill.h>
#include <sim/KubelkaMunk.h>
#include <sim/Paper.h>

#include <QtCore/QElapsedTimer>
#include <QtCore/QFile>
#include <QtCore/QJsonArray>
#include <QtCore/QJsonDocument>
#include <QtCore/QJsonObject>
#include <QtTest/QtTest>

#include <cstring>
#include <limits>

using namespace ug::sim;
using namespace ug::sim::test;

class TestSimKubelkaMunk : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void reflectanceTransmittance();
    void limits();
    void yellowOverBlueIsGreen();
    void swatchInversion();
    void curtisJsonMatchesCode();
    void compositorMatchesReference();
    void compositorGlassAndAlpha();
    void compositorIgnoresThreadCount();
    void compositorCacheMatchesFresh();
    void pureAbsorberLimit();
    void subnormalPaintIsNoPaint();
};

// R and T per channel computed by hand (Python, double, direct sinh/cosh form of Curtis
// section 5) from the float K and S of the table.
void TestSimKubelkaMunk::reflectanceTransmittance()
{
    struct Row
    {
        const char* name;
        double x;
        double R[3], T[3];
    };
    const Row rows[] = {
        {"Quinacridone Rose", 0.5, {0.021913297756, 0.000784891587, 0.011280337552}, {0.873966006643, 0.478787081766, 0.740887130230}},
        {"Quinacridone Rose", 2, {0.061268862818, 0.001015518884, 0.022740748471}, {0.584850550204, 0.052549747773, 0.301475031027}},
        {"Indian Red", 0.5, {0.322715326914, 0.100898178013, 0.050378631819}, {0.476196259734, 0.490069378953, 0.426715338567}},
        {"Indian Red", 2, {0.435379415742, 0.132879345171, 0.061567585698}, {0.076599193413, 0.059813553268, 0.033442939706}},
        {"Cadmium Yellow", 0.5, {0.312511588435, 0.209095863214, 0.000980523052}, {0.638909178145, 0.627626845056, 0.177550984777}},
        {"Cadmium Yellow", 2, {0.570879315957, 0.350105837289, 0.001012438586}, {0.257754704586, 0.185883969853, 0.000993787709}},
        {"French Ultramarine", 0.5, {0.001673263638, 0.001673263638, 0.041813802062}, {0.648886398989, 0.648886398989, 0.928638281193}},
        {"French Ultramarine", 2, {0.002799354712, 0.002799354712, 0.136453920664}, {0.177288094486, 0.177288094486, 0.750848374539}},
    };
    for (const Row& r : rows) {
        const Pigment p = curtis(r.name);
        QVERIFY(!p.name.empty());
        Rgb K, S;
        for (int c = 0; c < 3; ++c) {
            K[std::size_t(c)] = p.K[std::size_t(c)];
            S[std::size_t(c)] = p.S[std::size_t(c)];
        }
        const KmLayer l = KubelkaMunk::layer(K, S, r.x);
        for (int c = 0; c < 3; ++c) {
            QVERIFY2(std::abs(l.R[std::size_t(c)] - r.R[c]) <= 1e-6, r.name);
            QVERIFY2(std::abs(l.T[std::size_t(c)] - r.T[c]) <= 1e-6, r.name);
        }
    }
}

void TestSimKubelkaMunk::limits()
{
    double R, T;
    KubelkaMunk::layer(1.0, 0.0, 2.0, R, T); // pure absorber
    QCOMPARE(R, 0.0);
    QVERIFY(std::abs(T - std::exp(-2.0)) < 1e-12);
    KubelkaMunk::layer(0.0, 1.0, 3.0, R, T); // pure scatterer: R + T = 1
    QVERIFY(std::abs(R - 0.75) < 1e-12 && std::abs(R + T - 1.0) < 1e-12);
    KubelkaMunk::layer(0.5, 0.5, 0.0, R, T); // no paint
    QVERIFY(R == 0.0 && T == 1.0);
    KubelkaMunk::layer(0.5, 0.7, 1e6, R, T); // infinitely thick: R = 1 / (a + b), finite
    const double a = 1.0 + 0.5 / 0.7, b = std::sqrt(a * a - 1.0);
    QVERIFY(std::isfinite(R) && std::abs(R - 1.0 / (a + b)) < 1e-12 && T == 0.0);
    KubelkaMunk::layer(1e-12, 1.0, 1.0, R, T); // nearly pure scatterer: no cancellation
    QVERIFY(std::abs(R - 0.5) < 1e-9);
}

// Hansa yellow glazed over cerulean blue on white reads green, and is not the average of
// the two colours (which is greyish).
void TestSimKubelkaMunk::yellowOverBlueIsGreen()
{
    auto rgbOf = [](const Pigment& p) {
        Rgb K, S;
        for (int c = 0; c < 3; ++c) {
            K[std::size_t(c)] = p.K[std::size_t(c)];
            S[std::size_t(c)] = p.S[std::size_t(c)];
        }
        return KubelkaMunk::layer(K, S, 1.0);
    };
    const KmLayer yellow = rgbOf(curtis("Hansa Yellow")), blue = rgbOf(curtis("Cerulean Blue"));
    const Rgb white{1.0, 1.0, 1.0};
    const Rgb glazed = KubelkaMunk::over(KubelkaMunk::glaze(yellow, blue), white);
    const Rgb y = KubelkaMunk::over(yellow, white), b = KubelkaMunk::over(blue, white);
    qInfo("yellow %.3f %.3f %.3f  blue %.3f %.3f %.3f  glazed %.3f %.3f %.3f", y[0], y[1], y[2], b[0], b[1], b[2],
          glazed[0], glazed[1], glazed[2]);
    QVERIFY(glazed[1] > glazed[0] && glazed[1] > glazed[2]);
    double diff = 0.0;
    for (int c = 0; c < 3; ++c)
        diff += std::abs(glazed[std::size_t(c)] - 0.5 * (y[std::size_t(c)] + b[std::size_t(c)]));
    QVERIFY(diff > 0.1);
    // Order matters in a glaze (the bottom layer sees the light the top one lets through).
    const Rgb reversed = KubelkaMunk::over(KubelkaMunk::glaze(blue, yellow), white);
    QVERIFY(std::abs(reversed[0] - glazed[0]) + std::abs(reversed[2] - glazed[2]) > 1e-3);
}

void TestSimKubelkaMunk::swatchInversion()
{
    for (const Pigment& p : CurtisPalette::pigments()) {
        Rgb K, S, Rw, Rb;
        for (int c = 0; c < 3; ++c) {
            K[std::size_t(c)] = p.K[std::size_t(c)];
            S[std::size_t(c)] = p.S[std::size_t(c)];
        }
        const KmLayer l = KubelkaMunk::layer(K, S, 1.0);
        Rb = l.R;
        Rw = KubelkaMunk::over(l, Rgb{1.0, 1.0, 1.0});
        Rgb K2, S2;
        std::string err;
        QVERIFY2(KubelkaMunk::invertSwatch(Rw, Rb, K2, S2, &err), err.c_str());
        for (int c = 0; c < 3; ++c) {
            QVERIFY2(std::abs(K2[std::size_t(c)] - K[std::size_t(c)]) <= 1e-6 * std::max(1.0, K[std::size_t(c)]),
                     p.name.c_str());
            QVERIFY2(std::abs(S2[std::size_t(c)] - S[std::size_t(c)]) <= 1e-6 * std::max(1.0, S[std::size_t(c)]),
                     p.name.c_str());
        }
    }
    // A user pigment from a swatch at thickness 2 has K, S per unit thickness.
    const Pigment base = curtis("Indian Red");
    Rgb K{base.K[0], base.K[1], base.K[2]}, S{base.S[0], base.S[1], base.S[2]};
    const KmLayer l2 = KubelkaMunk::layer(K, S, 2.0);
    const Pigment user = KubelkaMunk::pigmentFromSwatch("mine", KubelkaMunk::over(l2, {1, 1, 1}), l2.R, 2.0);
    for (int c = 0; c < 3; ++c)
        QVERIFY(std::abs(user.K[std::size_t(c)] - base.K[std::size_t(c)]) < 1e-5);
    // Impossible swatches are rejected with a message.
    Rgb K3, S3;
    std::string err;
    QVERIFY(!KubelkaMunk::invertSwatch({0.5, 0.5, 0.5}, {0.6, 0.1, 0.1}, K3, S3, &err));
    QVERIFY(err.find("red") != std::string::npos);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             KubelkaMunk::pigmentFromSwatch("bad", {1.2, 0.5, 0.5}, {0.1, 0.1, 0.1}));
    // A thickness that puts K or S outside what a pigment may hold (Inf, or 0 from a real
    // absorber) is refused, not turned into an infinite or invisible pigment.
    const Rgb Rw = KubelkaMunk::over(l2, {1, 1, 1});
    for (double t : {1e-300, 1e300}) {
        std::string what;
        try {
            KubelkaMunk::pigmentFromSwatch("thin", Rw, l2.R, t);
        } catch (const std::invalid_argument& e) {
            what = e.what();
        }
        QVERIFY2(what.find("thickness") != std::string::npos, what.c_str());
    }
}

// K/S beyond what q (2 + q) holds: the pure-absorber limit, finite, in the double reference
// and in the float compositor (a K = 1, S = 1e-30 pigment gave NaN pixels).
void TestSimKubelkaMunk::pureAbsorberLimit()
{
    double R = -1.0, T = -1.0;
    KubelkaMunk::layer(1.0, 1e-300, 0.5, R, T);
    QCOMPARE(R, 0.0);
    QVERIFY(std::abs(T - std::exp(-0.5)) < 1e-12);
    const CanvasGeometry g{64, 64, 16.0, 16.0};
    const Paper glass(Substrate::Glass, 0, g);
    CanvasState s(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            s.grid().set(CanvasState::depositedChannel(0), x, y, 0.5f);
    Pigment p;
    p.name = "absorber";
    p.K = {1.0f, 1.0f, 1.0f};
    p.S = {1e-30f, 1e-20f, 1e-10f};
    CompositeSettings st;
    st.backlight = 1.0;
    st.frontLight = 0.0;
    const Image img = Compositor(1).composite({{&s, {p}, Medium::Watercolour, 1.0f, true}}, glass, st);
    const KmLayer l = Compositor::cellLayer({&s, {p}, Medium::Watercolour, 1.0f, true}, 10, 10);
    for (int c = 0; c < 3; ++c) {
        const float v = img.at(10, 10, c);
        QVERIFY2(std::isfinite(v), qPrintable(QString::number(c)));
        QVERIFY2(
            std::abs(double(v) - l.T[std::size_t(c)]) < 1e-5,
            qPrintable(QStringLiteral("channel %1: %2 against %3").arg(c).arg(v).arg(l.T[std::size_t(c)])));
    }
}

void TestSimKubelkaMunk::subnormalPaintIsNoPaint()
{
    // Transport and deposition leave amounts like 4e-45 (subnormal) behind: the mixture's K
    // and S (sums over the amount) must not turn into inf * 0. Such cells composite as no
    // paint, which is Kubelka-Munk's limit for an amount going to 0.
    const CanvasGeometry g{64, 64, 16.0, 16.0};
    for (Substrate sub : {Substrate::Glass, Substrate::ColdPress}) {
        const Paper paper(sub, 3, g);
        CanvasState s(64, 64, 2), none(64, 64, 2);
        const float tiny = std::numeric_limits<float>::denorm_min() * 3.0f; // 4.2e-45
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 32; ++x) {
                s.grid().set(CanvasState::depositedChannel(0), x, y, tiny);
                s.grid().set(CanvasState::suspendedChannel(1), x, y, x % 2 ? tiny : 1e-30f);
            }
        for (int y = 0; y < 64; ++y)
            for (int x = 40; x < 64; ++x)
                s.grid().set(CanvasState::depositedChannel(1), x, y, 0.3f);
        const std::vector<Pigment> pig = {CurtisPalette::pigments()[3], CurtisPalette::pigments()[8]};
        for (bool alpha : {false, true}) {
            CompositeSettings st;
            st.withAlpha = alpha;
            const Image img =
                Compositor(2).composite({{&s, pig, Medium::Watercolour, 1.0f, true}}, paper, st);
            const Image bare =
                Compositor(2).composite({{&none, pig, Medium::Watercolour, 1.0f, true}}, paper, st);
            for (int y = 0; y < 64; ++y)
                for (int x = 0; x < 64; ++x)
                    for (int c = 0; c < img.channels; ++c) {
                        const float v = img.at(x, y, c);
                        QVERIFY2(std::isfinite(v),
                                 qPrintable(
                                     QStringLiteral("(%1, %2) channel %3: %4").arg(x).arg(y).arg(c).arg(v)));
                        if (x < 32)
                            QCOMPARE(v, bare.at(x, y, c));
                    }
            QVERIFY(img.at(50, 10, 0) != bare.at(50, 10, 0)); // the real paint shows
        }
    }
}

void TestSimKubelkaMunk::curtisJsonMatchesCode()
{
    QFile f(QStringLiteral(UG_SOURCE_DIR "/resources/pigments/curtis.json"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray arr = QJsonDocument::fromJson(f.readAll()).array();
    const auto& table = CurtisPalette::pigments();
    QCOMPARE(arr.size(), qsizetype(table.size()));
    for (int i = 0; i < arr.size(); ++i) {
        const QJsonObject o = arr[i].toObject();
        const Pigment& p = table[std::size_t(i)];
        QCOMPARE(o.value(QStringLiteral("name")).toString().toStdString(), p.name);
        for (int c = 0; c < 3; ++c) {
            QCOMPARE(float(o.value(QStringLiteral("K")).toArray()[c].toDouble()), p.K[std::size_t(c)]);
            QCOMPARE(float(o.value(QStringLiteral("S")).toArray()[c].toDouble()), p.S[std::size_t(c)]);
        }
        QCOMPARE(float(o.value(QStringLiteral("density")).toDouble()), p.density);
        QCOMPARE(float(o.value(QStringLiteral("staining")).toDouble()), p.staining);
        QCOMPARE(float(o.value(QStringLiteral("granulation")).toDouble()), p.granulation);
    }
}

// The float compositor agrees with the double reference per cell; 1024^2 composites in
// tens of milliseconds.
void TestSimKubelkaMunk::compositorMatchesReference()
{
    const CanvasGeometry g{96, 80, 48.0, 40.0};
    const Paper paper(Substrate::ColdPress, 3, g);
    const std::vector<Pigment> pig = {curtis("Cadmium Yellow"), curtis("Phthalo Green"), curtis("Indian Red")};
    CanvasState a(96, 80, 3), b(96, 80, 3);
    fillDemoPaint(a, g, 1);
    fillDemoPaint(b, g, 2);
    const CompositeLayer la{&a, pig, Medium::Watercolour, 1.0f, true}, lb{&b, pig, Medium::Gouache, 1.0f, true};
    CompositeSettings st;
    st.impastoLighting = false;
    const Image img = Compositor(2).composite({la, lb}, paper, st);
    double worst = 0.0;
    for (int y = 0; y < 80; y += 3)
        for (int x = 0; x < 96; x += 3) {
            // Bottom-up over the paper (a stack is not symmetric: each layer sees the one below).
            const double white = paper.whiteness() * (0.9 + 0.1 * paper.height(x, y));
            const Rgb ref = KubelkaMunk::over(Compositor::cellLayer(lb, x, y),
                                              KubelkaMunk::over(Compositor::cellLayer(la, x, y), {white, white, white}));
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(ref[std::size_t(c)] - img.at(x, y, c)));
            }
        }
    qInfo("compositor vs double reference: worst %.2e", worst);
    QVERIFY(worst < 1e-5);
    // Invisible layers do not count; zero opacity neither.
    CompositeLayer hidden = lb;
    hidden.visible = false;
    const Image one = Compositor(2).composite({la, hidden}, paper, st);
    const Image ref = Compositor(1).composite({la}, paper, st);
    QVERIFY(one.pixels == ref.pixels);

    const CanvasGeometry big{1024, 1024, 200.0, 200.0};
    const Paper bigPaper(Substrate::HotPress, 1, big);
    CanvasState s1(1024, 1024, 3), s2(1024, 1024, 3);
    fillDemoPaint(s1, big, 5);
    fillDemoPaint(s2, big, 6);
    Compositor comp(2);
    QElapsedTimer t;
    t.start();
    const Image bi = comp.composite({{&s1, pig, Medium::Watercolour, 1.0f, true}, {&s2, pig, Medium::Impasto, 0.8f, true}},
                                    bigPaper);
    const qint64 ms = t.elapsed();
    qInfo("1024^2 two-layer composite with impasto lighting: %lld ms", ms);
    QCOMPARE(bi.width, 1024);
    QVERIFY(std::all_of(bi.pixels.begin(), bi.pixels.end(), [](float v) { return std::isfinite(v) && v >= 0.0f; }));
}

void TestSimKubelkaMunk::compositorGlassAndAlpha()
{
    const CanvasGeometry g{64, 64, 16.0, 16.0};
    const Paper glass(Substrate::Glass, 0, g);
    CanvasState s(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 32; x < 64; ++x)
            s.grid().set(CanvasState::depositedChannel(0), x, y, 1.0f);
    const std::vector<Pigment> pig = {curtis("Cerulean Blue")};
    CompositeSettings st;
    const Image img = Compositor(1).composite({{&s, pig, Medium::Watercolour, 1.0f, true}}, glass, st);
    // Bare glass over the light table: the backlight plus nothing reflected.
    QVERIFY(std::abs(img.at(4, 4, 0) - float(st.backlight)) < 1e-6);
    // Through paint: backlight * T + front * R.
    const KmLayer l = Compositor::cellLayer({&s, pig, Medium::Watercolour, 1.0f, true}, 40, 4);
    for (int c = 0; c < 3; ++c)
        QVERIFY(std::abs(img.at(40, 4, c) - float(st.backlight * l.T[std::size_t(c)] + st.frontLight * l.R[std::size_t(c)])) <
                1e-5);
    st.withAlpha = true;
    const Image rgba = Compositor(1).composite({{&s, pig, Medium::Watercolour, 1.0f, true}}, glass, st);
    QCOMPARE(rgba.channels, 4);
    QCOMPARE(rgba.at(4, 4, 3), 0.0f);
    QVERIFY(rgba.at(40, 4, 3) > 0.3f);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             Compositor(1).composite({{&s, {}, Medium::Watercolour, 1.0f, true}}, glass));
}

// The tiled, four-cells-at-a-time compositor gives the same bits on 1, 2 or 3 threads, at a
// size whose edge tiles are partial and not a multiple of four wide, with impasto lighting
// (heights read across tile borders), partial opacity, paper and glass, with and without
// alpha; compositing into a reused image changes nothing either.
void TestSimKubelkaMunk::compositorIgnoresThreadCount()
{
    const CanvasGeometry g{333, 201, 66.6, 40.2};
    const std::vector<Pigment> pig = {curtis("Cadmium Yellow"), curtis("Phthalo Green"), curtis("Indian Red")};
    CanvasState a(333, 201, 3), b(333, 201, 3);
    fillDemoPaint(a, g, 7);
    fillDemoPaint(b, g, 8);
    for (int y = 0; y < 201; ++y)
        for (int x = 0; x < 333; ++x)
            if ((x / 20 + y / 15) % 3 == 0)
                b.grid().set(int(Channel::PaintVolume), x, y, 0.01f * float((x * 7 + y * 3) % 11));
    const std::vector<CompositeLayer> layers = {{&a, pig, Medium::Watercolour, 1.0f, true},
                                                {&b, pig, Medium::Impasto, 0.7f, true}};
    for (Substrate sub : {Substrate::ColdPress, Substrate::Glass})
        for (bool alpha : {false, true}) {
            const Paper paper(sub, 4, g);
            CompositeSettings st;
            st.withAlpha = alpha;
            const Image ref = Compositor(1).composite(layers, paper, st);
            QVERIFY(std::all_of(ref.pixels.begin(), ref.pixels.end(), [](float v) { return std::isfinite(v); }));
            for (int threads : {2, 3}) {
                const Image img = Compositor(threads).composite(layers, paper, st);
                QCOMPARE(img.pixels.size(), ref.pixels.size());
                QVERIFY(std::memcmp(img.pixels.data(), ref.pixels.data(), ref.pixels.size() * sizeof(float)) == 0);
            }
            CanvasState small(64, 64, 3);
            fillDemoPaint(small, {64, 64, 12.8, 12.8}, 9);
            Image reused = Compositor(2).composite({{&small, pig, Medium::Gouache, 1.0f, true}},
                                                   Paper(sub, 4, {64, 64, 12.8, 12.8}), st);
            Compositor(2).composite(layers, paper, st, reused);
            QCOMPARE(reused.width, 333);
            QVERIFY(std::memcmp(reused.pixels.data(), ref.pixels.data(), ref.pixels.size() * sizeof(float)) == 0);
        }
}

// A composite that reuses the unchanged tiles of the previous one gives the same bits as a
// fresh one through a sequence: a pigment changed in one tile, paint height changed at a tile
// border (its neighbours' lighting reads it), a channel the compositor does not read, then
// opacity, visibility, alpha and the paper changed, which reuse nothing.
void TestSimKubelkaMunk::compositorCacheMatchesFresh()
{
    const CanvasGeometry g{333, 201, 66.6, 40.2};
    const std::vector<Pigment> pig = {curtis("Cadmium Yellow"), curtis("Phthalo Green"), curtis("Indian Red")};
    CanvasState a(333, 201, 3), b(333, 201, 3);
    fillDemoPaint(a, g, 7);
    fillDemoPaint(b, g, 8);
    for (int y = 0; y < 201; ++y)
        for (int x = 0; x < 333; ++x)
            if ((x / 20 + y / 15) % 3 == 0)
                b.grid().set(int(Channel::PaintVolume), x, y, 0.01f * float((x * 7 + y * 3) % 11));
    const Paper cold(Substrate::ColdPress, 4, g), glass(Substrate::Glass, 4, g);
    const int tiles = cold.grid().tileCount();

    Compositor cachedComp(2);
    CompositeCache cache;
    Image cached;
    auto check = [&](const CanvasState& sa, const CanvasState& sb, float opacityB, bool visibleB, const Paper& paper,
                     bool alpha) {
        const std::vector<CompositeLayer> layers = {{&sa, pig, Medium::Watercolour, 1.0f, true},
                                                    {&sb, pig, Medium::Impasto, opacityB, visibleB}};
        CompositeSettings st;
        st.withAlpha = alpha;
        cachedComp.composite(layers, paper, st, cached, cache);
        const Image fresh = Compositor(1).composite(layers, paper, st);
        return cached.pixels.size() == fresh.pixels.size() &&
               std::memcmp(cached.pixels.data(), fresh.pixels.data(), fresh.pixels.size() * sizeof(float)) == 0;
    };

    QVERIFY(check(a, b, 0.7f, true, cold, false));
    QCOMPARE(cache.reusedTiles(), 0);
    QVERIFY(check(a, b, 0.7f, true, cold, false));
    QCOMPARE(cache.reusedTiles(), tiles);

    CanvasState a1 = a, b1 = b; // shares every plane
    a1.grid().set(CanvasState::suspendedChannel(1), 100, 100, 0.3f);
    b1.grid().set(int(Channel::PaintVolume), 64, 130, 0.2f); // left edge of a tile: lights its left neighbour too
    b1.grid().set(int(Channel::Water), 300, 10, 0.5f);        // not read by the compositor
    QVERIFY(check(a1, b1, 0.7f, true, cold, false));
    QVERIFY(cache.reusedTiles() > 0);
    QVERIFY(cache.reusedTiles() < tiles - 1);

    QVERIFY(check(a1, b1, 0.5f, true, cold, false));
    QCOMPARE(cache.reusedTiles(), 0);
    QVERIFY(check(a1, b1, 0.5f, false, cold, false));
    QVERIFY(check(a1, b1, 0.5f, true, cold, true));
    QVERIFY(check(a1, b1, 0.5f, true, glass, true));
    QCOMPARE(cache.reusedTiles(), 0);
    QVERIFY(check(a1, b1, 0.5f, true, glass, true));
    QCOMPARE(cache.reusedTiles(), tiles);
    QVERIFY(check(a, b, 0.5f, true, glass, true));

    cache.clear();
    QVERIFY(check(a, b, 0.5f, true, glass, true));
    QCOMPARE(cache.reusedTiles(), 0);
}

QTEST_GUILESS_MAIN(TestSimKubelkaMunk)
#include "test_sim_kubelkamunk.moc"
