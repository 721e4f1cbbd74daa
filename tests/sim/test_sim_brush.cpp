// The virtual brush (sim/brush): the tuft deforms under the handle, its contact is the
// footprint, and its load exchanges pigment and water with the canvas in both directions.
#include "SimTestUtil.h"

#include <sim/brush/BrushLoad.h>
#include <sim/brush/BrushPreset.h>
#include <sim/brush/Tuft.h>

#include <QtTest/QtTest>

#include <cmath>
#include <limits>

using namespace ug::sim;
using namespace ug::sim::brush;
using namespace ug::sim::test;

namespace {
constexpr double kPi = 3.14159265358979323846;

BrushPreset preset(const char* name)
{
    const auto all = BrushPreset::defaults();
    const int i = BrushPreset::find(all, name);
    return i >= 0 ? all[std::size_t(i)] : BrushPreset{};
}

// Second moments of a footprint (mm, around its own centroid).
struct Shape
{
    double area = 0.0;  // mm^2 of weight
    double cx = 0.0, cy = 0.0; // centroid, relative to the footprint's centre
    double major = 0.0, minor = 0.0; // 4 sigma along the principal axes (mm)
    double angle = 0.0; // principal axis, degrees in (-90, 90]
    double ratio() const { return major / std::max(minor, 1e-9); }
};

Shape shapeOf(const Footprint& f)
{
    Shape s;
    double m = 0, mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;
    for (int j = 0; j < f.height; ++j)
        for (int i = 0; i < f.width; ++i) {
            const double v = f.values[std::size_t(j * f.width + i)];
            const double x = (i + 0.5 - 0.5 * f.width) * f.cellMm, y = (j + 0.5 - 0.5 * f.height) * f.cellMm;
            m += v;
            mx += v * x;
            my += v * y;
            mxx += v * x * x;
            myy += v * y * y;
            mxy += v * x * y;
        }
    if (m <= 0.0)
        return s;
    s.area = m * f.cellMm * f.cellMm;
    s.cx = mx / m;
    s.cy = my / m;
    const double a = mxx / m - s.cx * s.cx, b = myy / m - s.cy * s.cy, c = mxy / m - s.cx * s.cy;
    const double tr = 0.5 * (a + b), dis = std::sqrt(std::max(0.0, tr * tr - (a * b - c * c)));
    s.major = 4.0 * std::sqrt(std::max(0.0, tr + dis));
    s.minor = 4.0 * std::sqrt(std::max(0.0, tr - dis));
    s.angle = 0.5 * std::atan2(2.0 * c, a - b) * 180.0 / kPi;
    return s;
}

// Angle between two axis directions (degrees, 0..90).
double axisDiff(double a, double b)
{
    double d = std::fmod(std::abs(a - b), 180.0);
    return std::min(d, 180.0 - d);
}

// A tuft settled under a still pose.
Tuft pressed(const BrushPreset& p, double pressure, double tiltX, double tiltY, double rotation)
{
    Tuft t(p);
    const HandlePose pose = t.poseFor(0.0, 0.0, pressure, tiltX, tiltY, rotation);
    t.reset(pose);
    for (int k = 0; k < 10; ++k)
        t.update(pose, 0.005);
    return t;
}

// Extent (mm) of the footprint across the x axis (rows holding weight > 0.25).
double extentY(const Footprint& f)
{
    int j0 = f.height, j1 = -1;
    for (int j = 0; j < f.height; ++j)
        for (int i = 0; i < f.width; ++i)
            if (f.values[std::size_t(j * f.width + i)] > 0.25f) {
                j0 = std::min(j0, j);
                j1 = std::max(j1, j);
            }
    return j1 < j0 ? 0.0 : (j1 - j0 + 1) * f.cellMm;
}
} // namespace

class TestSimBrush : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    // Every preset lays something in the poses a mouse gives it (upright, or leaning into the
    // motion along x or y): a contact thinner than a sample (the knife's edge) is drawn a sample
    // wide at the weight of its area, wherever it falls between the samples (it used to fall
    // between two and lay nothing).
    void everyPresetTouchesTheGlass_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<double>("leanX");
        QTest::addColumn<double>("leanY");
        for (const BrushPreset& b : BrushPreset::defaults()) {
            const QByteArray n = QByteArray::fromStdString(b.name);
            QTest::newRow(QByteArray(n + " upright").constData())
                << QString::fromStdString(b.name) << 0.0 << 0.0;
            QTest::newRow(QByteArray(n + " leaning along x").constData())
                << QString::fromStdString(b.name) << 0.5 << 0.0;
            QTest::newRow(QByteArray(n + " leaning along y").constData())
                << QString::fromStdString(b.name) << 0.0 << 0.5;
        }
    }
    void everyPresetTouchesTheGlass()
    {
        QFETCH(QString, name);
        QFETCH(double, leanX);
        QFETCH(double, leanY);
        const BrushPreset b = preset(name.toUtf8().constData());
        // Moving along the lean, 1 mm per 1/60 s sample, at the mouse's pressure; the handle's
        // point a third of a sample off the sample grid, and then shifted by a quarter.
        const double ux = leanY != 0.0 ? 0.0 : 1.0, uy = 1.0 - ux;
        for (const double offset : {0.0667, 0.05 + 0.0667}) {
            Tuft t(b);
            double x = 10.0 + offset, y = 10.0 + offset;
            t.reset(t.poseFor(x, y, 0.75, leanX, leanY, 0.0));
            double least = 1e30, most = 0.0;
            for (int k = 0; k < 10; ++k) {
                x += ux;
                y += uy;
                t.update(t.poseFor(x, y, 0.75, leanX, leanY, 0.0), 1.0 / 60.0);
                const double area = shapeOf(t.footprint(0.2, x, y)).area;
                least = std::min(least, area);
                most = std::max(most, area);
            }
            QVERIFY2(least > 0.0,
                     qPrintable(
                         QStringLiteral("%1: a sample laid nothing (largest %2 mm^2)").arg(name).arg(most)));
        }
        // The knife's edge keeps its area on any sample grid: 0.2 against 0.1 mm samples, and
        // shifted by a fraction of a sample.
        if (name == QLatin1String("knife")) {
            auto area = [&](double cell, double shift) {
                Tuft t(b);
                const HandlePose pose = t.poseFor(10.0 + shift, 10.0 + shift, 0.75, 0.0, 0.0, 0.0);
                t.reset(pose);
                t.update(pose, 1.0 / 60.0);
                return shapeOf(t.footprint(cell, 10.0, 10.0)).area;
            };
            const double a = area(0.2, 0.0), b2 = area(0.2, 0.1), c = area(0.1, 0.0), d = area(0.1, 0.03);
            qInfo("knife edge: %.4f, %.4f mm^2 on 0.2 mm samples (shifted by half of one), %.4f, %.4f on 0.1 "
                  "mm",
                  a, b2, c, d);
            for (const double v : {b2, c, d})
                QVERIFY2(std::abs(v - a) <= 0.05 * a,
                         qPrintable(QStringLiteral("%1 against %2 mm^2").arg(v).arg(a)));
        }
    }

    // A quick handle is followed in substeps: a round dragged at 2 m/s, sampled at 60 Hz
    // (33 mm a sample, nearly three brush lengths), keeps the glass at every sample (one solve
    // per sample left it in the air at half of them), and its substeps' footprints lie along
    // the way, each touching.
    void fastHandleKeepsTheGlass()
    {
        Tuft t(preset("round"));
        double x = 10.0;
        t.reset(t.poseFor(x, 10.0, 0.75, 0.3, 0.0, 0.0));
        int lost = 0;
        for (int k = 0; k < 12; ++k) {
            x += 2000.0 / 60.0;
            t.update(t.poseFor(x, 10.0, 0.75, 0.3, 0.0, 0.0), 1.0 / 60.0);
            lost += t.inContact() ? 0 : 1;
            QVERIFY(t.substeps() > 1);
            double first = 0.0, last = 0.0, bx0, by0, bx1, by1;
            for (int i = 0; i < t.substeps(); ++i) {
                QVERIFY2(t.substepBounds(i, bx0, by0, bx1, by1),
                         qPrintable(QStringLiteral("substep %1 in the air").arg(i)));
                (i == 0 ? first : last) = 0.5 * (bx0 + bx1);
            }
            QVERIFY(last > first + 20.0); // the substeps' contacts move along with the handle
        }
        QCOMPARE(lost, 0);
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, t.substepFootprint(t.substeps(), 0.2, x, 10.0));
    }

    // The tuft trails as far whatever the sample rate: its damping is viscous (per time), not
    // per sample (a rigger dragged at 100 mm/s trailed 12.8 mm at 60 Hz and 8.4 mm at 1 kHz).
    void trailFollowsTimeNotSamples_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("round") << QStringLiteral("round");
        QTest::newRow("rigger") << QStringLiteral("rigger");
        QTest::newRow("mop") << QStringLiteral("mop");
    }
    void trailFollowsTimeNotSamples()
    {
        QFETCH(QString, name);
        const BrushPreset b = preset(name.toUtf8().constData());
        auto lag = [&](double hz) {
            Tuft t(b);
            double x = 0.0;
            t.reset(t.poseFor(x, 0.0, 0.6, 0.0, 0.0, 0.0));
            const int n = int(std::lround(0.3 * hz));
            for (int k = 0; k < n; ++k) {
                x += 100.0 / hz;
                t.update(t.poseFor(x, 0.0, 0.6, 0.0, 0.0, 0.0), 1.0 / hz);
            }
            return x - t.nodes().back().x;
        };
        const double l60 = lag(60.0), l240 = lag(240.0), l1000 = lag(1000.0);
        qInfo("%s dragged at 100 mm/s: the tip %.2f / %.2f / %.2f mm behind at 60 / 240 / 1000 Hz",
              qPrintable(name), l60, l240, l1000);
        QVERIFY(l60 > 0.1 * b.lengthMm);
        QVERIFY2(std::abs(l240 - l60) <= 0.03 * l60,
                 qPrintable(QStringLiteral("%1 against %2 mm").arg(l240).arg(l60)));
        QVERIFY2(std::abs(l1000 - l60) <= 0.03 * l60,
                 qPrintable(QStringLiteral("%1 against %2 mm").arg(l1000).arg(l60)));
    }

    // At another size a brush keeps what it holds as far as it can hold it: nothing is created
    // (a round's load carried into a mop came out with 33 times the pigment).
    void resizedLoadCreatesNothing()
    {
        BrushLoad small(40.0);
        small.reload(0, 1.0, 0.5);
        const BrushLoad big = small.resized(1400.0);
        QCOMPARE(big.capacity(), 1400.0);
        QCOMPARE(big.water(), small.water());
        QCOMPARE(big.totalPigment(), small.totalPigment());
        // Smaller than its water: the excess runs off with its share of the pigment.
        BrushLoad thin(40.0);
        thin.reload(0, 0.2, 0.5);
        const BrushLoad tiny = thin.resized(10.0);
        QCOMPARE(tiny.water(), 10.0);
        QVERIFY(std::abs(tiny.totalPigment() / tiny.water() - thin.totalPigment() / thin.water()) <=
                1e-12 * thin.totalPigment());
        // And pigment beyond what the smaller one holds goes too.
        const BrushLoad full = small.resized(10.0);
        QVERIFY(full.totalPigment() <= full.pigmentCapacity() * (1.0 + 1e-12));
        QVERIFY(full.totalPigment() < small.totalPigment());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, small.resized(0.0));
    }

    void presetsAreValidAndBadValuesNamed()
    {
        const auto all = BrushPreset::defaults();
        QCOMPARE(int(all.size()), 7);
        const char* names[] = {"round", "flat", "filbert", "fan", "rigger", "mop", "knife"};
        for (int i = 0; i < 7; ++i) {
            QCOMPARE(QString::fromStdString(all[std::size_t(i)].name), QString::fromLatin1(names[i]));
            all[std::size_t(i)].validate();
            Tuft t(all[std::size_t(i)]); // every preset builds a tuft and touches when pressed
            const HandlePose pose = t.poseFor(0, 0, 0.8, 0.5, 0.0, kPi / 2);
            t.reset(pose);
            t.update(pose, 0.01);
            QVERIFY2(t.inContact(), names[i]);
        }
        QVERIFY(preset("knife").rigid);
        BrushPreset bad = preset("flat");
        bad.lengthMm = std::nan("");
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, bad.validate());
        try {
            bad.validate();
        } catch (const std::invalid_argument& e) {
            QCOMPARE(QString::fromLatin1(e.what()), QStringLiteral("brush preset 'flat' lengthMm must be in [0.1, 200], got nan"));
        }
        bad = preset("round");
        bad.segments = 1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Tuft{bad});
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Tuft(preset("round"), 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, BrushLoad(-1.0));
        // Loads outside [0, 1] and slots that do not exist are refused, not clamped or ignored,
        // and leave the reservoir as it was.
        BrushLoad load(10.0);
        load.reload(0, 0.5, 0.5);
        const double water = load.water(), pigment = load.pigment(0);
        for (double v : {1.5, -0.1, std::nan("")}) {
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, load.reload(0, v, 0.5));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, load.reload(0, 0.5, v));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, load.addPigment(1, v));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, load.clean(v));
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, load.reload(kMaxPigmentSlots, 0.5, 0.5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, load.addPigment(-2, 0.5));
        QCOMPARE(load.water(), water);
        QCOMPARE(load.pigment(0), pigment);
        load.reload(-1, 0.5, 0.25); // no pigment: water only
        QCOMPARE(load.totalPigment(), 0.0);
        // A pose or centre that is not a number is refused before it reaches the solver (a NaN
        // pose gave a contact with an empty footprint).
        Tuft t(preset("round"));
        HandlePose pose;
        pose.height = 2.0;
        t.reset(pose);
        for (auto set : std::initializer_list<void (*)(HandlePose&)>{
                 [](HandlePose& p) { p.x = std::nan(""); }, [](HandlePose& p) { p.y = 1e300; },
                 [](HandlePose& p) { p.height = -1.0; }, [](HandlePose& p) { p.tiltX = std::nan(""); },
                 [](HandlePose& p) { p.rotation = std::numeric_limits<double>::infinity(); }}) {
            HandlePose bad = pose;
            set(bad);
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, t.reset(bad));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, t.update(bad, 0.01));
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, t.update(pose, std::nan("")));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, t.update(pose, -1.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, t.footprint(0.1, std::nan(""), 0.0));
        t.update(pose, 0.0); // two samples at one instant are fine
    }

    void pressedRoundIsWiderThanLight()
    {
        const BrushPreset round = preset("round");
        const Tuft light = pressed(round, 0.15, 0.3, 0.0, 0.0);
        const Tuft hard = pressed(round, 0.9, 0.3, 0.0, 0.0);
        const Shape l = shapeOf(light.footprint(0.05, 0, 0));
        const Shape h = shapeOf(hard.footprint(0.05, 0, 0));
        qInfo("round 4 mm: light (p 0.15) area %.2f mm^2 width %.2f mm; pressed (p 0.9) area %.2f mm^2 width %.2f mm",
              l.area, l.minor, h.area, h.minor);
        QVERIFY(l.area > 0.0);
        QVERIFY(h.area > 4.0 * l.area);
        QVERIFY(h.minor > 1.5 * l.minor); // wider across the stroke, not only longer
        QVERIFY(hard.compression() > light.compression());
        // Pressing bends the tuft more: more elastic energy.
        QVERIFY(hard.energy() > light.energy());
    }

    void tiltedFlatIsElongatedAlongItsWideSide()
    {
        const BrushPreset flat = preset("flat");
        // Handle leaning towards +x, wide side along y.
        const Shape a = shapeOf(pressed(flat, 0.4, 0.6, 0.0, kPi / 2).footprint(0.05, 0, 0));
        // The same pose turned by 90 degrees: leaning towards +y, wide side along x.
        const Shape b = shapeOf(pressed(flat, 0.4, 0.0, 0.6, 0.0).footprint(0.05, 0, 0));
        qInfo("flat 8 mm tilted 34 deg: %.2f x %.2f mm (ratio %.1f) at %.1f deg; turned: %.2f x %.2f mm at %.1f deg",
              a.major, a.minor, a.ratio(), a.angle, b.major, b.minor, b.angle);
        QVERIFY(a.ratio() > 4.0);
        QVERIFY(axisDiff(a.angle, 90.0) < 5.0);
        QVERIFY(b.ratio() > 4.0);
        QVERIFY(axisDiff(b.angle, 0.0) < 5.0);
        QVERIFY(std::abs(a.area - b.area) < 0.05 * a.area); // the same contact, turned
        QVERIFY(a.major > 0.8 * flat.widthMm);
        // A tilted round brush lies down along its tilt instead.
        const Shape r = shapeOf(pressed(preset("round"), 0.5, 0.6, 0.0, 0.0).footprint(0.05, 0, 0));
        qInfo("round tilted towards +x: %.2f x %.2f mm at %.1f deg", r.major, r.minor, r.angle);
        QVERIFY(r.ratio() > 1.5);
        QVERIFY(axisDiff(r.angle, 0.0) < 10.0);
    }

    void dragTrailsAndTapersAtLiftOff()
    {
        const BrushPreset round = preset("round");
        Tuft t(round);
        double x = 0.0;
        HandlePose pose = t.poseFor(x, 0.0, 0.6, 0.0, 0.0, 0.0);
        t.reset(pose);
        double midArea = 0.0, midWidth = 0.0;
        for (int k = 0; k < 60; ++k) { // 100 mm/s at 200 Hz
            x += 0.5;
            pose = t.poseFor(x, 0.0, 0.6, 0.0, 0.0, 0.0);
            t.update(pose, 0.005);
            const Footprint f = t.footprint(0.05, x, 0.0);
            if (k == 59) {
                midArea = shapeOf(f).area;
                midWidth = extentY(f);
                const Shape s = shapeOf(f);
                qInfo("dragging: tip %.2f mm behind the handle, footprint centroid %.2f mm behind, %.2f mm wide",
                      x - t.nodes().back().x, -s.cx, midWidth);
                QVERIFY(x - t.nodes().back().x > 0.3 * round.lengthMm); // the tuft trails
                QVERIFY(s.cx < -0.2 * round.lengthMm);                  // and so does its contact
                QVERIFY(std::abs(t.nodes().back().y) < 0.5);            // straight behind
            }
        }
        // Lifting while moving: the contact narrows to the tip, then leaves the glass.
        const double tipBefore = t.nodes().back().x, handleBefore = x;
        double lastArea = midArea, lastWidth = midWidth, prevArea = midArea;
        int shrinking = 0, samples = 0;
        for (int k = 1; k <= 12; ++k) {
            x += 0.5;
            pose = t.poseFor(x, 0.0, 0.6 * (1.0 - k / 12.0), 0.0, 0.0, 0.0);
            t.update(pose, 0.005);
            const Footprint f = t.footprint(0.05, x, 0.0);
            const double area = shapeOf(f).area;
            if (area > 0.0) {
                lastArea = area;
                lastWidth = extentY(f);
                ++samples;
                shrinking += area < prevArea ? 1 : 0;
            }
            prevArea = area;
        }
        qInfo("lift-off: area %.2f -> %.2f mm^2, width %.2f -> %.2f mm over %d samples; tip moved %.2f mm, handle %.2f mm",
              midArea, lastArea, midWidth, lastWidth, samples, t.nodes().back().x - tipBefore, x - handleBefore);
        QVERIFY(lastArea < 0.4 * midArea);
        QVERIFY(lastWidth < 0.6 * midWidth);
        QVERIFY(shrinking >= samples - 3); // the taper is (nearly) monotone
        // Released, the trailing tip springs forward: it travels further than the handle (the flick).
        QVERIFY(t.nodes().back().x - tipBefore > 1.2 * (x - handleBefore));
        // Lifted clear: nothing touches.
        pose.height += round.lengthMm;
        t.update(pose, 0.005);
        QVERIFY(!t.inContact());
        QVERIFY(t.footprint(0.05, x, 0.0).isEmpty());
    }

    void energyNeverRisesWhenStill()
    {
        for (const char* name : {"round", "flat", "rigger", "mop", "fan"}) {
            Tuft t(preset(name));
            double x = 0.0;
            HandlePose pose = t.poseFor(x, 0.0, 0.7, 0.4, -0.2, 0.3);
            t.reset(pose);
            for (int k = 0; k < 20; ++k) {
                x += 0.7;
                pose = t.poseFor(x, 0.3 * k, 0.7, 0.4, -0.2, 0.3);
                t.update(pose, 0.005);
            }
            // Press harder and stop: the deformed tuft relaxes, never gaining energy.
            pose = t.poseFor(x, 6.0, 0.9, 0.2, 0.1, 0.3);
            t.update(pose, 0.005);
            double e = t.energy();
            const double e0 = e;
            for (int k = 0; k < 200; ++k) {
                t.update(pose, k % 2 ? 0.005 : 0.02);
                const double now = t.energy();
                QVERIFY2(now <= e, qPrintable(QStringLiteral("%1: step %2 energy %3 -> %4").arg(QLatin1String(name)).arg(k).arg(e, 0, 'g', 17).arg(now, 0, 'g', 17)));
                e = now;
            }
            qInfo("%s: energy %.6g -> %.6g over 200 still samples", name, e0, e);
        }
    }

    void sameSamplesSameTuft()
    {
        auto run = [](Tuft& t, int from, int to) {
            for (int k = from; k < to; ++k) {
                const double p = 0.5 + 0.4 * std::sin(k * 0.1);
                const HandlePose pose = t.poseFor(0.3 * k, 2.0 * std::sin(k * 0.05), p, 0.5 * std::cos(k * 0.03), 0.2, k * 0.01);
                t.update(pose, 0.004 + 0.001 * (k % 3));
            }
        };
        Tuft a(preset("filbert"), 1.3), b(preset("filbert"), 1.3);
        const HandlePose start = a.poseFor(0, 0, 0.5, 0.5, 0.2, 0.0);
        a.reset(start);
        b.reset(start);
        run(a, 0, 100);
        run(b, 0, 100);
        Tuft c = a; // a copy carries on exactly like the original
        run(a, 100, 200);
        run(b, 100, 200);
        run(c, 100, 200);
        for (std::size_t i = 0; i < a.nodes().size(); ++i) {
            QVERIFY(a.nodes()[i] == b.nodes()[i]);
            QVERIFY(a.nodes()[i] == c.nodes()[i]);
        }
        const Footprint fa = a.footprint(0.1, 60, 0), fb = b.footprint(0.1, 60, 0);
        QCOMPARE(fa.width, fb.width);
        QCOMPARE(fa.height, fb.height);
        QVERIFY(fa.values == fb.values);
        QCOMPARE(a.energy(), b.energy());
    }

    void brushRunsDryAndKeepsItsAccount()
    {
        // A loaded round brush along 60 mm of clean glass: the load leaves the brush and every
        // bit of it is on the canvas (what the ToolResults report is what moved).
        const double cell = 0.1;
        auto st = createStepper(Backend::Cpu, setup(800, 80.0, Medium::Watercolour, Substrate::Glass, {curtis("Quinacridone Rose"), curtis("Cerulean Blue")}), 1);
        Tuft t(preset("round"));
        BrushLoad load(BrushLoad::capacityFor(t.preset()));
        load.reload(0, 0.8, 0.8);
        const double pigment0 = load.totalPigment(), water0 = load.water();
        double x = 10.0;
        HandlePose pose = t.poseFor(x, 40.0, 0.7, 0.0, 0.0, 0.0);
        t.reset(pose);
        std::vector<double> onBrush;
        for (int k = 0; k < 120; ++k) {
            const double x0 = x;
            x += 0.5;
            pose = t.poseFor(x, 40.0, 0.7, 0.0, 0.0, 0.0);
            t.update(pose, 0.005);
            ToolOp op;
            op.kind = ToolKind::Deposit;
            op.x = x0;
            op.y = 40.0;
            op.vx = (x - x0) / 0.005;
            op.dt = 0.005;
            op.footprint = t.footprint(cell, x0 + 0.5 * (x - x0), 40.0);
            double area = 0.0;
            for (float v : op.footprint.values)
                area += v;
            load.fill(op, area * cell * cell);
            if (op.footprint.isEmpty())
                continue;
            load.apply(st->apply(op), cell * cell);
            onBrush.push_back(load.totalPigment());
        }
        const CanvasState s = st->state();
        const double canvasPigment = (s.totalSuspended(0) + s.totalDeposited(0)) * cell * cell;
        const double canvasWater = s.total(Channel::Water) * cell * cell;
        qInfo("brush pigment %.3f -> %.3f (canvas %.3f), water %.2f -> %.2f mm^3 (canvas %.2f)", pigment0,
              load.totalPigment(), canvasPigment, water0, load.water(), canvasWater);
        QCOMPARE(int(onBrush.size()), 120);
        for (int q = 1; q < 4; ++q) // lower at every quarter of the stroke
            QVERIFY(onBrush[std::size_t(30 * q + 29)] < onBrush[std::size_t(30 * q - 1)]);
        QVERIFY(load.totalPigment() < 0.7 * pigment0);
        QVERIFY(load.water() < 0.7 * water0);
        QVERIFY(std::abs(load.totalPigment() + canvasPigment - pigment0) < 1e-4 * pigment0);
        QVERIFY(std::abs(load.water() + canvasWater - water0) < 1e-4 * water0);
        QCOMPARE(load.pigment(1), 0.0);
        // The deposit weakens as the brush empties: the last quarter lays less than the first.
        auto laid = [&](double xa, double xb) {
            double sum = 0.0;
            for (int y = 0; y < s.height(); ++y)
                for (int xc = int(xa / cell); xc < int(xb / cell); ++xc)
                    sum += pigmentAt(s, 0, xc, y);
            return sum;
        };
        QVERIFY(laid(55.0, 65.0) < 0.8 * laid(15.0, 25.0));
    }

    void brushPicksUpFromARicherCanvas()
    {
        const double cell = 0.1;
        auto st = createStepper(Backend::Cpu, setup(400, 40.0, Medium::Watercolour, Substrate::Glass, {curtis("Quinacridone Rose"), curtis("Cerulean Blue")}), 1);
        // A wet blue wash where the brush will pass.
        ToolOp wash = deposit(20.0, 20.0, 8.0, 0.4, 1, 2.0f);
        wash.hardness = 1.0;
        st->apply(wash);
        const CanvasState before = st->state();
        Tuft t(preset("round"));
        BrushLoad load(BrushLoad::capacityFor(t.preset()));
        load.reload(0, 0.3, 0.3); // a little rose, a damp brush
        double x = 8.0;
        HandlePose pose = t.poseFor(x, 20.0, 0.8, 0.0, 0.0, 0.0);
        t.reset(pose);
        for (int k = 0; k < 48; ++k) {
            const double x0 = x;
            x += 0.5;
            pose = t.poseFor(x, 20.0, 0.8, 0.0, 0.0, 0.0);
            t.update(pose, 0.005);
            ToolOp op;
            op.kind = ToolKind::Deposit;
            op.x = x0;
            op.y = 20.0;
            op.vx = 100.0;
            op.dt = 0.005;
            op.footprint = t.footprint(cell, x0 + 0.25, 20.0);
            double area = 0.0;
            for (float v : op.footprint.values)
                area += v;
            load.fill(op, area * cell * cell);
            if (!op.footprint.isEmpty())
                load.apply(st->apply(op), cell * cell);
        }
        const CanvasState after = st->state();
        const double blueLost = (before.totalSuspended(1) + before.totalDeposited(1) - after.totalSuspended(1) -
                                 after.totalDeposited(1)) * cell * cell;
        qInfo("picked up blue %.4f (canvas lost %.4f); rose left on the brush %.4f; brush water %.2f mm^3", load.pigment(1),
              blueLost, load.pigment(0), load.water());
        QVERIFY(load.pigment(1) > 0.0);             // a dirty brush now
        QVERIFY(std::abs(load.pigment(1) - blueLost) < 1e-4 * std::max(blueLost, 1e-9) + 1e-9);
        QVERIFY(load.water() > 0.3 * load.capacity()); // the thirsty brush drank from the wash
        // Cleaning empties it.
        load.clean(1.0);
        QCOMPARE(load.totalPigment(), 0.0);
        QCOMPARE(load.water(), load.capacity());
    }

    // On a flooded canvas the brush fills up to its capacity and no further: the water it has
    // no room for stays on the canvas (water is conserved), and the load it ends with is one
    // a recording can restore.
    void brushHoldsNoMoreThanItsCapacity_data()
    {
        QTest::addColumn<double>("washMm");
        QTest::newRow("1 mm") << 1.0;
        QTest::newRow("3 mm") << 3.0;
    }
    void brushHoldsNoMoreThanItsCapacity()
    {
        QFETCH(double, washMm);
        const double cell = 0.1;
        auto st = createStepper(Backend::Cpu,
                                setup(400, 40.0, Medium::Watercolour, Substrate::Glass,
                                      {curtis("Quinacridone Rose"), curtis("Cerulean Blue")}),
                                1);
        ToolOp wash = deposit(20.0, 20.0, 8.0, washMm, 1, 2.0f);
        wash.hardness = 1.0;
        st->apply(wash);
        const double canvas0 = st->state().total(Channel::Water) * cell * cell;
        Tuft t(preset("round"));
        BrushLoad load(BrushLoad::capacityFor(t.preset()));
        load.reload(0, 0.3, 0.9);
        const double brush0 = load.water();
        double x = 8.0, most = 0.0;
        HandlePose pose = t.poseFor(x, 20.0, 0.8, 0.0, 0.0, 0.0);
        t.reset(pose);
        int limited = 0;
        for (int k = 0; k < 48; ++k) {
            const double x0 = x;
            x += 0.5;
            pose = t.poseFor(x, 20.0, 0.8, 0.0, 0.0, 0.0);
            t.update(pose, 0.005);
            ToolOp op;
            op.kind = ToolKind::Deposit;
            op.x = x0;
            op.y = 20.0;
            op.vx = 100.0;
            op.dt = 0.005;
            op.footprint = t.footprint(cell, x0 + 0.25, 20.0);
            double area = 0.0;
            for (float v : op.footprint.values)
                area += v;
            load.fill(op, area * cell * cell);
            QCOMPARE(op.maxWaterIntake, load.capacity() - load.water());
            if (op.footprint.isEmpty())
                continue;
            const ToolResult r = st->apply(op);
            limited += (r.waterTaken - r.waterGiven) * cell * cell > 0.99 * op.maxWaterIntake ? 1 : 0;
            load.apply(r, cell * cell);
            most = std::max(most, load.water());
        }
        const double canvas1 = st->state().total(Channel::Water) * cell * cell;
        qInfo("wash %.1f mm: brush water %.3f (most %.3f) of %.3f mm^3; %d ops limited; water balance %.3g "
              "mm^3",
              washMm, load.water(), most, load.capacity(), limited,
              canvas1 + load.water() - canvas0 - brush0);
        QVERIFY(limited > 0); // the brush did fill up
        QVERIFY(most <= load.capacity());
        QVERIFY(load.water() > 0.99 * load.capacity());
        QVERIFY(std::abs(canvas1 + load.water() - canvas0 - brush0) <= 1e-5 * canvas0); // nothing dropped
        QVERIFY(canvas1 > 0.5 * canvas0);                                               // the rest stayed
        BrushLoad copy(load.capacity());
        QVERIFY(copy.restore(load.water(), load.pigments()));
        QCOMPARE(copy.water(), load.water());
    }

    // The intake search settles on a strength whose gain is within the limit and at least 99.9%
    // of it, although the gain is not proportional to the strength (a fraction over several
    // applications, 1 - (1 - s f)^e: convex for e < 1, concave for e > 1, and a mix of cells
    // that give and take); with no room left it settles on strength 0.
    void intakeSearchSettlesWithinTheLimit_data()
    {
        QTest::addColumn<double>("exposure");
        QTest::addColumn<double>("limit"); // of the gain at full strength
        QTest::newRow("a quarter application, half the gain") << 0.25 << 0.5;
        QTest::newRow("three applications, a tenth") << 3.0 << 0.1;
        QTest::newRow("one application, 99%") << 1.0 << 0.99;
        QTest::newRow("a twentieth application, 1e-4") << 0.05 << 1e-4;
        QTest::newRow("no room") << 0.5 << 0.0;
        QTest::newRow("room enough") << 0.5 << 1.5;
    }
    void intakeSearchSettlesWithinTheLimit()
    {
        QFETCH(double, exposure);
        QFETCH(double, limit);
        // Two cells take (fractions 0.9 and 0.3 of what they hold), one gives.
        auto gain = [&](double s) {
            auto frac = [&](double f) { return 1.0 - std::pow(1.0 - s * f, exposure); };
            return 10.0 * frac(0.9) + 6.0 * frac(0.3) - 3.0 * frac(0.6);
        };
        ToolOp op;
        op.kind = ToolKind::Deposit;
        op.strength = 1.0;
        op.maxWaterIntake = limit * gain(1.0);
        const double cellArea = 0.01;
        IntakeSearch search(op, cellArea);
        double s = op.strength, g = gain(s);
        int runs = 1;
        auto result = [&](double v) {
            ToolResult r;
            r.waterTaken = v / cellArea;
            return r;
        };
        while (search.next(result(g), s)) {
            g = gain(s);
            ++runs;
        }
        qInfo("exposure %.2f, limit %.4g: strength %.6f gains %.6g of %.6g in %d runs", exposure, limit, s, g,
              op.maxWaterIntake, runs);
        QVERIFY(runs <= IntakeSearch::kMaxRuns + 1);
        QVERIFY(g <= op.maxWaterIntake);
        if (limit >= 1.0)
            QCOMPARE(runs, 1);
        else if (limit == 0.0)
            QCOMPARE(s, 0.0);
        else
            QVERIFY(g >= 0.999 * op.maxWaterIntake);
    }

    // fill() refuses a footprint area that is not a number or negative; poseFor a NaN pressure.
    void badFootprintAreaAndPressureRefused()
    {
        BrushLoad b(1.0);
        b.reload(0, 1.0, 1.0);
        for (double a : {std::nan(""), -5.0, std::numeric_limits<double>::infinity()}) {
            ToolOp op;
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, b.fill(op, a));
        }
        try {
            ToolOp op;
            b.fill(op, -5.0);
        } catch (const std::invalid_argument& e) {
            QCOMPARE(QString::fromLatin1(e.what()),
                     QStringLiteral("brush footprint area must be finite and non-negative, got -5 mm^2"));
        }
        ToolOp ok;
        b.fill(ok, 0.0);
        Tuft t(preset("round"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, t.poseFor(0, 0, std::nan(""), 0, 0, 0));
        try {
            (void)t.poseFor(0, 0, std::nan(""), 0, 0, 0);
        } catch (const std::invalid_argument& e) {
            QCOMPARE(QString::fromLatin1(e.what()),
                     QStringLiteral("brush pose pressure must be finite, got nan"));
        }
        // Out of range is still clamped: 2 presses like 1.
        QCOMPARE(t.poseFor(0, 0, 2.0, 0, 0, 0).height, t.poseFor(0, 0, 1.0, 0, 0, 0).height);
        // A negative intake limit is a bad op.
        ToolOp neg = deposit(1, 1, 1, 0.1, 0, 0.1f);
        neg.maxWaterIntake = -1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, neg.validate(1));
    }
};

QTEST_GUILESS_MAIN(TestSimBrush)
#include "test_sim_brush.moc"
