// Export: pixels against OCIO's own ocioconvert, metadata as oiiotool reads it, AOVs,
// alpha, frame ranges, cancellation, re-simulation, and clear errors for bad arguments.
#include <core/ColorConfig.h>
#include <core/Exporter.h>
#include <core/FrameSimulation.h>
#include <core/Palette.h>
#include <core/Project.h>
#include <core/ProjectFill.h>
#include <core/ProjectStore.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <QtTest>

#include <csignal>

#include <signal.h>
#include <sys/resource.h>

using namespace ug;
using namespace ug::core;

namespace {
struct Pixels
{
    OIIO::ImageSpec spec;
    std::vector<float> data;
    int channel(const char* name) const
    {
        for (int i = 0; i < spec.nchannels; ++i)
            if (spec.channelnames[std::size_t(i)] == name)
                return i;
        return -1;
    }
    float at(int x, int y, int c) const { return data[(std::size_t(y) * spec.width + x) * spec.nchannels + c]; }
};

// `stored`: the values as the file stores them (PNG's straight colour is not premultiplied
// on reading).
Pixels readImage(const QString& path, bool stored = false)
{
    Pixels p;
    OIIO::ImageSpec hints;
    if (stored)
        hints.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.toStdString(), &hints);
    if (!in)
        return p;
    p.spec = in->spec();
    p.data.resize(std::size_t(p.spec.width) * p.spec.height * p.spec.nchannels);
    in->read_image(0, 0, 0, p.spec.nchannels, OIIO::TypeDesc::FLOAT, p.data.data());
    return p;
}

QString run(const QString& program, const QStringList& args, int* rc, QString* err = nullptr, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(program, args);
    p.waitForFinished(300000);
    *rc = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    if (err)
        *err = QString::fromUtf8(p.readAllStandardError());
    return QString::fromUtf8(p.readAllStandardOutput());
}

const QString kCli = QStringLiteral(UG_CLI);
const QString kConfig = QStringLiteral(UG_SOURCE_DIR "/resources/ocio/config.ocio");

// The environment without $OCIO: the built-in config.
QProcessEnvironment builtinConfigEnv()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("OCIO"));
    return env;
}

// A copy of the built-in config with one edit, e.g. another scene_linear.
QString editedConfig(const QString& file, const QString& pattern, const QString& replacement)
{
    QFile in(kConfig);
    if (!in.open(QIODevice::ReadOnly))
        return {};
    const QString text =
        QString::fromUtf8(in.readAll())
            .replace(QRegularExpression(pattern, QRegularExpression::MultilineOption), replacement);
    QFile out(file);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return {};
    out.write(text.toUtf8());
    return file;
}
} // namespace

class TestExport : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_project;
    QString path(const QString& n) const { return m_dir.filePath(n); }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        ProjectSettings s;
        s.name = QStringLiteral("export");
        s.geometry = {160, 96, 40.0, 24.0};
        s.palette = Palette::defaultPalette();
        auto p = Project::create(s, 1, 1, 3, 2);
        // Real paint through the tools: pigment in slots, water, impasto height.
        const Shot& shot = p->scenes()[0].shots[0];
        for (int f = 0; f < 3; ++f) {
            FrameSimulation sim(p->settings(), shot, f, sim::Backend::Cpu, 1);
            for (int layer = 0; layer < 2; ++layer) {
                sim.setActiveLayer(layer);
                ToolSettings b = sim.tools().settings(ToolId::Brush);
                b.pigment = layer == 0 ? 4 : 2;
                b.sizeMm = 6;
                sim.tools().setSettings(ToolId::Brush, b);
                input::Contact c;
                c.capabilities = 0;
                for (int i = 0; i <= 10; ++i) {
                    c.phase = i == 0 ? input::ContactPhase::Down : input::ContactPhase::Move;
                    c.positionMm = {5.0 + 2.5 * i + f, 6.0 + layer * 8.0};
                    c.timeUs = i * 10000;
                    sim.applyContact(c);
                }
                c.phase = input::ContactPhase::Up;
                sim.applyContact(c);
                pushStroke(*p, shot.id, shot.frames[std::size_t(f)].id, sim.takeStroke());
            }
        }
        Layer l = p->scenes()[0].shots[0].layers[1];
        l.medium = sim::Medium::Impasto;
        p->setLayer(shot.id, l);
        p->setFrameMeta(shot.id, shot.frames[1].id, 2, true, QStringLiteral("hold")); // timeline frames 1, 2-3, 4
        m_project = path(QStringLiteral("export.ugproj"));
        QVERIFY(ProjectStore::save(*p, m_project).ok);
    }

    void pixelsMatchOcioconvert_data()
    {
        QTest::addColumn<QString>("format");
        QTest::addColumn<QString>("space");
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("exr float ACEScg") << QStringLiteral("exr") << QStringLiteral("ACEScg") << QStringList{QStringLiteral("--float")} << 1e-3;
        QTest::newRow("exr half ACES2065-1") << QStringLiteral("exr") << QStringLiteral("ACES2065-1") << QStringList{} << 1e-3;
        QTest::newRow("png 8 sRGB") << QStringLiteral("png") << QStringLiteral("sRGB Encoded Rec.709") << QStringList{} << 1.0 / 255.0;
        QTest::newRow("png 16 sRGB") << QStringLiteral("png") << QStringLiteral("sRGB Encoded Rec.709") << QStringList{QStringLiteral("--bits"), QStringLiteral("16")} << 1.0 / 65535.0;
        QTest::newRow("tiff 16 gamma 2.4") << QStringLiteral("tiff") << QStringLiteral("Gamma 2.4 Rec.709") << QStringList{} << 1.0 / 65535.0;
        QTest::newRow("dpx 10 sRGB") << QStringLiteral("dpx") << QStringLiteral("sRGB Encoded Rec.709") << QStringList{} << 1.0 / 1023.0;
    }
    void pixelsMatchOcioconvert()
    {
        QFETCH(QString, format);
        QFETCH(QString, space);
        QFETCH(QStringList, extra);
        QFETCH(double, tolerance);
        int rc = 0;
        QString err;
        // The linear data, exported without conversion, as float.
        const QString lin = path(QStringLiteral("lin_####.exr"));
        run(kCli,
            {QStringLiteral("export"), m_project, QStringLiteral("--format"), QStringLiteral("exr"),
             QStringLiteral("--float"), QStringLiteral("--colorspace"),
             QStringLiteral("Linear Rec.709 (sRGB)"), QStringLiteral("--frames"), QStringLiteral("2"),
             QStringLiteral("--out"), lin, QStringLiteral("--force")},
            &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        const QString ext = format == QLatin1String("tiff") ? QStringLiteral("tif") : format;
        const QString outPattern = path(QStringLiteral("out_####.") + ext);
        run(kCli,
            QStringList{QStringLiteral("export"), m_project, QStringLiteral("--format"), format,
                        QStringLiteral("--colorspace"), space, QStringLiteral("--frames"),
                        QStringLiteral("2"), QStringLiteral("--out"), outPattern, QStringLiteral("--force")} +
                extra,
            &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        // OCIO's own tool on the same linear data.
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("OCIO"), kConfig);
        const QString ref = path(QStringLiteral("ref.exr"));
        run(QStringLiteral("ocioconvert"), {path(QStringLiteral("lin_0002.exr")), QStringLiteral("Linear Rec.709 (sRGB)"), ref, space}, &rc, &err, env);
        QVERIFY2(rc == 0, qPrintable(err));
        const Pixels a = readImage(path(QStringLiteral("out_0002.") + ext));
        const Pixels b = readImage(ref);
        QCOMPARE(a.spec.width, 160);
        QCOMPARE(b.spec.width, 160);
        double worst = 0.0;
        int nonFinite = 0; // std::max(worst, NaN) is worst: counted instead, and none may be
        const bool integer = format != QLatin1String("exr");
        const bool half = format == QLatin1String("exr") && !extra.contains(QStringLiteral("--float"));
        for (int y = 0; y < a.spec.height; ++y)
            for (int x = 0; x < a.spec.width; ++x)
                for (const char* c : {"R", "G", "B"}) {
                    double expect = b.at(x, y, b.channel(c));
                    if (integer)
                        expect = std::clamp(expect, 0.0, 1.0);
                    double d = std::abs(a.at(x, y, a.channel(c)) - expect);
                    if (half)
                        d /= std::max(1.0, std::abs(expect)); // half: relative precision
                    if (!std::isfinite(d))
                        ++nonFinite;
                    else
                        worst = std::max(worst, d);
                }
        qInfo("worst difference %.3g (tolerance %.3g), %d values not finite", worst, tolerance, nonFinite);
        QCOMPARE(nonFinite, 0);
        QVERIFY(worst <= tolerance + 1e-7);
    }

    void metadataAsOiiotoolReadsIt_data()
    {
        QTest::addColumn<QString>("format");
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QStringList>("expected");
        QTest::newRow("exr") << QStringLiteral("exr") << QStringList{QStringLiteral("--compression"), QStringLiteral("piz")}
                             << QStringList{QStringLiteral("half"), QStringLiteral("compression: \"piz\""), QStringLiteral("underglass:colorspace: \"Linear Rec.709 (sRGB)\""),
                                            QStringLiteral("chromaticities: 0.64, 0.33, 0.3, 0.6, 0.15, 0.06, 0.3127, 0.329"),
                                            QStringLiteral("underglass:frame: 3"), QStringLiteral("underglass:shot: \"Shot 1\""), QStringLiteral("FramesPerSecond: 24000/1000")};
        QTest::newRow("tiff") << QStringLiteral("tiff") << QStringList{} << QStringList{QStringLiteral("uint16"), QStringLiteral("ImageDescription: \"Underglass scene 'Scene 1', shot 'Shot 1', frame 3, colour space 'sRGB Encoded Rec.709'\"")};
        QTest::newRow("png8") << QStringLiteral("png") << QStringList{} << QStringList{QStringLiteral("uint8"), QStringLiteral("underglass:frame: \"3\""), QStringLiteral("oiio:ColorSpace: \"sRGB Encoded Rec.709\"")};
        QTest::newRow("png16") << QStringLiteral("png") << QStringList{QStringLiteral("--bits"), QStringLiteral("16")} << QStringList{QStringLiteral("uint16")};
        QTest::newRow("dpx") << QStringLiteral("dpx") << QStringList{} << QStringList{QStringLiteral("oiio:BitsPerSample: 10")};
    }
    void metadataAsOiiotoolReadsIt()
    {
        QFETCH(QString, format);
        QFETCH(QStringList, extra);
        QFETCH(QStringList, expected);
        int rc = 0;
        QString err;
        const QString ext = format == QLatin1String("tiff") ? QStringLiteral("tif") : format;
        const QString out = path(QStringLiteral("meta_") + format + QStringLiteral("_####.") + ext);
        run(kCli,
            QStringList{QStringLiteral("export"), m_project, QStringLiteral("--format"), format,
                        QStringLiteral("--frames"), QStringLiteral("3"), QStringLiteral("--out"), out,
                        QStringLiteral("--force")} +
                extra,
            &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        const QString info = run(QStringLiteral("oiiotool"), {QStringLiteral("--info"), QStringLiteral("-v"), ExportOptions{ExportOptions::Format::Png, out}.fileName(3)}, &rc);
        QCOMPARE(rc, 0);
        for (const QString& e : expected)
            QVERIFY2(info.contains(e), qPrintable(QStringLiteral("'%1' not in:\n%2").arg(e, info)));
        QVERIFY(info.contains(QRegularExpression(QStringLiteral("160 x +96, 3 channel"))));
    }

    void exportIsDeterministic()
    {
        // Same project, same options: the same bytes (what a farm split relies on).
        for (const QString& format : {QStringLiteral("exr"), QStringLiteral("tiff"), QStringLiteral("png"), QStringLiteral("dpx")}) {
            const QString ext = format == QLatin1String("tiff") ? QStringLiteral("tif") : format;
            QByteArray first;
            for (int run_ = 0; run_ < 2; ++run_) {
                int rc = 0;
                QString err;
                QDir().mkpath(path(QStringLiteral("det%1").arg(run_)));
                const QString out = path(QStringLiteral("det%1/d_####.").arg(run_) + ext);
                run(kCli, {QStringLiteral("export"), m_project, QStringLiteral("--format"), format, QStringLiteral("--frames"), QStringLiteral("4"),
                           QStringLiteral("--out"), out}, &rc, &err);
                QVERIFY2(rc == 0, qPrintable(err));
                QFile f(path(QStringLiteral("det%1/d_0004.").arg(run_) + ext));
                QVERIFY(f.open(QIODevice::ReadOnly));
                const QByteArray bytes = f.readAll();
                if (run_ == 0)
                    first = bytes;
                else
                    QVERIFY2(bytes == first, qPrintable(format));
            }
            if (format == QLatin1String("tiff"))
                QTest::qWait(1100); // a time stamp would now differ
        }
    }

    void aovsArePresentAndRight()
    {
        int rc = 0;
        QString err;
        run(kCli, {QStringLiteral("export"), m_project, QStringLiteral("--format"), QStringLiteral("exr"), QStringLiteral("--float"), QStringLiteral("--aovs"),
                   QStringLiteral("--frames"), QStringLiteral("1"), QStringLiteral("--out"), path(QStringLiteral("aov_####.exr"))}, &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        const Pixels px = readImage(path(QStringLiteral("aov_0001.exr")));
        for (const char* c : {"R", "G", "B", "water", "height", "wetness", "density.Cerulean_Blue", "density.Cadmium_Yellow"})
            QVERIFY2(px.channel(c) >= 0, c);
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        const Shot& shot = p->scenes()[0].shots[0];
        double worst = 0.0, total = 0.0;
        for (int y = 0; y < 96; y += 3)
            for (int x = 0; x < 160; x += 3) {
                const auto& c0 = shot.frames[0].canvases[0];
                const auto& c1 = shot.frames[0].canvases[1];
                const double water = c0.at(sim::Channel::Water, x, y) + c1.at(sim::Channel::Water, x, y);
                const double cer = c0.grid().at(sim::CanvasState::suspendedChannel(0), x, y) + c0.grid().at(sim::CanvasState::depositedChannel(0), x, y);
                worst = std::max({worst, std::abs(px.at(x, y, px.channel("water")) - water),
                                  std::abs(px.at(x, y, px.channel("density.Cerulean_Blue")) - cer),
                                  std::abs(double(px.at(x, y, px.channel("height"))) - (double(c0.at(sim::Channel::PaintVolume, x, y)) + c1.at(sim::Channel::PaintVolume, x, y)))});
                total += water;
            }
        QVERIFY(total > 0.0);
        QVERIFY(worst < 1e-6);
    }

    void alphaOverTransparentSubstrate()
    {
        int rc = 0;
        QString err;
        run(kCli, {QStringLiteral("export"), m_project, QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--alpha"),
                   QStringLiteral("--frames"), QStringLiteral("1"), QStringLiteral("--out"), path(QStringLiteral("alpha_####.png"))}, &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        const Pixels px = readImage(path(QStringLiteral("alpha_0001.png")));
        QCOMPARE(px.spec.nchannels, 4);
        const int a = px.channel("A");
        QVERIFY(a >= 0);
        QCOMPARE(px.at(150, 90, a), 0.0f); // no paint there
        float most = 0.0f;
        for (int x = 0; x < 160; ++x)
            most = std::max(most, px.at(x, 6 * 4, a));
        QVERIFY(most > 0.05f);
    }

    // Alpha: the colour of a semi-transparent pixel is the straight colour converted, not the
    // premultiplied one: PNG stores it straight, TIFF (associated alpha) multiplied by alpha
    // after the conversion. The reference is OCIO's ocioconvert on the linear EXR's straight colour.
    void alphaIsConvertedAsStraightColour_data()
    {
        QTest::addColumn<QString>("format");
        QTest::addColumn<QStringList>("convert");
        QTest::addColumn<bool>("straight");
        QTest::newRow("png 16 sRGB") << QStringLiteral("png")
                                     << QStringList{QStringLiteral("--colorspace"),
                                                    QStringLiteral("sRGB Encoded Rec.709")}
                                     << true;
        QTest::newRow("png 16 display/view")
            << QStringLiteral("png")
            << QStringList{QStringLiteral("--display"), QStringLiteral("sRGB"), QStringLiteral("--view"),
                           QStringLiteral("Standard")}
            << true;
        QTest::newRow("tiff 16 sRGB")
            << QStringLiteral("tiff")
            << QStringList{QStringLiteral("--colorspace"), QStringLiteral("sRGB Encoded Rec.709")} << false;
    }
    void alphaIsConvertedAsStraightColour()
    {
        QFETCH(QString, format);
        QFETCH(QStringList, convert);
        QFETCH(bool, straight);
        int rc = 0;
        QString err;
        const QString tag = QString::fromLatin1(QTest::currentDataTag())
                                .replace(QLatin1Char(' '), QLatin1Char('_'))
                                .replace(QLatin1Char('/'), QLatin1Char('_'));
        const QString lin = path(QStringLiteral("alin_%1_####.exr").arg(tag));
        run(kCli,
            {QStringLiteral("export"), m_project, QStringLiteral("--format"), QStringLiteral("exr"),
             QStringLiteral("--float"), QStringLiteral("--alpha"), QStringLiteral("--frames"),
             QStringLiteral("1"), QStringLiteral("--out"), lin},
            &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        const QString ext = format == QLatin1String("tiff") ? QStringLiteral("tif") : format;
        const QString out = path(QStringLiteral("aout_%1_####.").arg(tag) + ext);
        run(kCli,
            QStringList{QStringLiteral("export"), m_project, QStringLiteral("--format"), format,
                        QStringLiteral("--bits"), QStringLiteral("16"), QStringLiteral("--alpha"),
                        QStringLiteral("--frames"), QStringLiteral("1"), QStringLiteral("--out"), out} +
                convert,
            &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        // The straight linear colour, through ocioconvert.
        const Pixels linear = readImage(ExportOptions{ExportOptions::Format::Exr, lin}.fileName(1));
        QCOMPARE(linear.spec.nchannels, 4);
        const int w = linear.spec.width, h = linear.spec.height;
        std::vector<float> straightRgb(std::size_t(w) * h * 3, 0.0f);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float a = linear.at(x, y, 3);
                for (int c = 0; c < 3; ++c)
                    straightRgb[(std::size_t(y) * w + x) * 3 + c] = a > 0.0f ? linear.at(x, y, c) / a : 0.0f;
            }
        const QString straightFile = path(QStringLiteral("astraight_%1.exr").arg(tag));
        {
            auto o = OIIO::ImageOutput::create(straightFile.toStdString());
            QVERIFY(o);
            QVERIFY(o->open(straightFile.toStdString(), OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT)));
            QVERIFY(o->write_image(OIIO::TypeDesc::FLOAT, straightRgb.data()));
            QVERIFY(o->close());
        }
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("OCIO"), kConfig);
        const QString ref = path(QStringLiteral("aref_%1.exr").arg(tag));
        const bool view = convert.first() == QLatin1String("--display");
        run(QStringLiteral("ocioconvert"),
            view ? QStringList{QStringLiteral("--view"), straightFile,
                               QStringLiteral("Linear Rec.709 (sRGB)"), ref, convert[1], convert[3]}
                 : QStringList{straightFile, QStringLiteral("Linear Rec.709 (sRGB)"), ref, convert[1]},
            &rc, &err, env);
        QVERIFY2(rc == 0, qPrintable(err));
        const Pixels expected = readImage(ref);
        const Pixels got = readImage(ExportOptions{ExportOptions::Format::Png, out}.fileName(1), true);
        QCOMPARE(got.spec.nchannels, 4);
        QCOMPARE(got.spec.width, w);
        int semi = 0, nonFinite = 0;
        double worst = 0.0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float a = linear.at(x, y, 3);
                QVERIFY(std::abs(got.at(x, y, 3) - a) <= 1.0 / 65535.0 + 1e-7);
                if (!(a >= 0.2f && a <= 0.9f))
                    continue;
                ++semi;
                for (int c = 0; c < 3; ++c) {
                    const double want = std::clamp(double(expected.at(x, y, c)), 0.0, 1.0);
                    const double have = straight ? got.at(x, y, c) : got.at(x, y, c) / got.at(x, y, 3);
                    const double d = std::abs(have - want);
                    if (!std::isfinite(d))
                        ++nonFinite;
                    else
                        worst = std::max(worst, d);
                }
            }
        qInfo("%d semi-transparent pixels, worst difference %.3g", semi, worst);
        QVERIFY(semi > 20);
        QCOMPARE(nonFinite, 0);
        // 16 bits, and for associated alpha the division by an alpha of at least 0.2.
        QVERIFY(worst <= (straight ? 1.0 : 5.0) / 65535.0 + 1e-6);
    }

    // The pixels are linear Rec.709 whatever the config calls scene_linear: a studio config
    // whose scene_linear is ACEScg gives the same files as the built-in config (it reaches them
    // through aces_interchange), and one without aces_interchange is refused, naming it.
    void sourceIsLinearRec709WhateverTheConfig_data()
    {
        QTest::addColumn<QString>("format");
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("png 16 default")
            << QStringLiteral("png") << QStringList{QStringLiteral("--bits"), QStringLiteral("16")}
            << 1.0 / 65535.0;
        QTest::newRow("exr float linear Rec.709")
            << QStringLiteral("exr")
            << QStringList{QStringLiteral("--float"), QStringLiteral("--colorspace"),
                           QStringLiteral("Linear Rec.709 (sRGB)")}
            << 1e-5;
        QTest::newRow("exr float ACEScg")
            << QStringLiteral("exr")
            << QStringList{QStringLiteral("--float"), QStringLiteral("--colorspace"),
                           QStringLiteral("ACEScg")}
            << 1e-5;
        QTest::newRow("png 16 display/view")
            << QStringLiteral("png")
            << QStringList{QStringLiteral("--bits"),    QStringLiteral("16"),
                           QStringLiteral("--display"), QStringLiteral("sRGB"),
                           QStringLiteral("--view"),    QStringLiteral("ACES 1.0 - SDR Video")}
            << 1.0 / 65535.0;
    }
    void sourceIsLinearRec709WhateverTheConfig()
    {
        QFETCH(QString, format);
        QFETCH(QStringList, extra);
        QFETCH(double, tolerance);
        const QString studio =
            editedConfig(path(QStringLiteral("acescg-scene-linear.ocio")),
                         QStringLiteral("^  scene_linear: .*$"), QStringLiteral("  scene_linear: ACEScg"));
        QVERIFY(!studio.isEmpty());
        QProcessEnvironment studioEnv = QProcessEnvironment::systemEnvironment();
        studioEnv.insert(QStringLiteral("OCIO"), studio);
        const QString tag = QString::number(qHash(QString::fromLatin1(QTest::currentDataTag())));
        Pixels images[2];
        for (int i = 0; i < 2; ++i) {
            const QString out = path(QStringLiteral("src%1_%2_####.").arg(tag).arg(i) + format);
            int rc = 0;
            QString err;
            run(kCli,
                QStringList{QStringLiteral("export"), m_project, QStringLiteral("--format"), format,
                            QStringLiteral("--frames"), QStringLiteral("2"), QStringLiteral("--out"), out} +
                    extra,
                &rc, &err, i == 0 ? builtinConfigEnv() : studioEnv);
            QVERIFY2(rc == 0, qPrintable(err));
            images[i] = readImage(ExportOptions{ExportOptions::Format::Png, out}.fileName(2));
        }
        QCOMPARE(images[1].spec.width, images[0].spec.width);
        QCOMPARE(images[1].data.size(), images[0].data.size());
        QVERIFY(!images[0].data.empty());
        double worst = 0.0;
        int nonFinite = 0;
        for (std::size_t i = 0; i < images[0].data.size(); ++i) {
            const double d = std::abs(double(images[0].data[i]) - images[1].data[i]) /
                             std::max(1.0, std::abs(double(images[0].data[i])));
            if (!std::isfinite(d))
                ++nonFinite;
            else
                worst = std::max(worst, d);
        }
        qInfo("worst difference %.3g (tolerance %.3g)", worst, tolerance);
        QCOMPARE(nonFinite, 0);
        QVERIFY(worst <= tolerance + 1e-7);
    }
    void configWithoutInterchangeIsRefused()
    {
        const QString noRole = editedConfig(path(QStringLiteral("no-interchange.ocio")),
                                            QStringLiteral("^  aces_interchange: .*\\n"), QString());
        QVERIFY(!noRole.isEmpty());
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("OCIO"), noRole);
        int rc = 0;
        QString err;
        run(kCli,
            {QStringLiteral("export"), m_project, QStringLiteral("--format"), QStringLiteral("png"),
             QStringLiteral("--frames"), QStringLiteral("1"), QStringLiteral("--out"),
             path(QStringLiteral("norole/n_####.png"))},
            &rc, &err, env);
        QVERIFY2(rc != 0, qPrintable(err));
        QVERIFY2(
            err.contains(
                QStringLiteral("%1: the colour configuration has no role 'aces_interchange'").arg(noRole)),
            qPrintable(err));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("norole/n_0001.png"))));
    }

    // The staging folder is this export's own: a folder of the old name (.underglass-partial-
    // and a process id, which another container's task shares) is left as it is.
    void stagingFolderIsThisExportsOwn()
    {
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        const QString dir = path(QStringLiteral("staging"));
        const QString other =
            dir + QStringLiteral("/.underglass-partial-%1").arg(QCoreApplication::applicationPid());
        QVERIFY(QDir().mkpath(other));
        QFile f(other + QStringLiteral("/s_0001.exr"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("another task's frame");
        f.close();
        ExportOptions o;
        o.format = ExportOptions::Format::Exr;
        o.pattern = dir + QStringLiteral("/s_####.exr");
        o.first = o.last = 1;
        const auto r = Exporter::exportShot(*p, p->scenes()[0].shots[0].id, o, ColorConfig::builtin());
        QVERIFY2(r.ok, qPrintable(r.error));
        QVERIFY(QFileInfo::exists(other + QStringLiteral("/s_0001.exr")));
        QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Dirs | QDir::Hidden | QDir::NoDotAndDotDot),
                 (QStringList{QFileInfo(other).fileName(), QStringLiteral("s_0001.exr")}));
    }

    // AOV channel names are unique and the same on every export: names that only differ in a
    // space and '_', or not at all, get their palette index; a slot holding an index beyond
    // the palette is named by it (and does not read past the palette).
    void aovNamesAreUnique()
    {
        std::unique_ptr<Project> base;
        QVERIFY(ProjectStore::load(m_project, base).ok);
        ProjectSettings s = base->settings();
        s.palette.resize(4);
        s.palette[0].name = "Burnt Umber";
        s.palette[1].name = "Burnt_Umber";
        s.palette[2].name = "Burnt Umber";
        s.palette[3].name = "Sepia";
        s.pigmentSlotsPerLayer = 4;
        auto p = Project::create(s, 1, 1, 1, 1);
        Layer l = p->scenes()[0].shots[0].layers[0];
        l.pigmentSlots = {0, 1, 2, 3};
        p->setLayer(p->scenes()[0].shots[0].id, l);
        const QString file = path(QStringLiteral("aovnames.ugproj"));
        QVERIFY(ProjectStore::save(*p, file).ok);
        int rc = 0;
        QString err;
        run(kCli,
            {QStringLiteral("export"), file, QStringLiteral("--format"), QStringLiteral("exr"),
             QStringLiteral("--aovs"), QStringLiteral("--out"), path(QStringLiteral("aovnames/n_####.exr"))},
            &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        const Pixels px = readImage(path(QStringLiteral("aovnames/n_0001.exr")));
        QStringList names;
        for (const std::string& n : px.spec.channelnames)
            if (QString::fromStdString(n).startsWith(QStringLiteral("density.")))
                names << QString::fromStdString(n);
        names.sort();
        QCOMPARE(names,
                 (QStringList{QStringLiteral("density.Burnt_Umber"), QStringLiteral("density.Burnt_Umber_1"),
                              QStringLiteral("density.Burnt_Umber_2"), QStringLiteral("density.Sepia")}));
    }

    // The frame field is found and replaced in the file name as the pattern has it, before
    // {shot}: a '#' in a shot's name or a %d in a folder stays; two fields are refused.
    void frameFieldIsTheFileNames_data()
    {
        QTest::addColumn<QString>("shot");
        QTest::addColumn<QString>("pattern");
        QTest::addColumn<QString>("expected"); // the file of frame 1, or the error
        QTest::newRow("# in the shot's name")
            << QStringLiteral("a#b") << QStringLiteral("ff1/{shot}_####.png")
            << QStringLiteral("ff1/a#b_0001.png");
        QTest::newRow("%d in a folder") << QStringLiteral("s") << QStringLiteral("ff2/v%03d/f.%04d.png")
                                        << QStringLiteral("ff2/v%03d/f.0001.png");
        QTest::newRow("# in a folder")
            << QStringLiteral("s") << QStringLiteral("ff3/x##/f_#.png") << QStringLiteral("ff3/x##/f_1.png");
        // As in printf, %% is a percent sign, not the start of a field.
        QTest::newRow("%% is a percent sign") << QStringLiteral("s") << QStringLiteral("ff5/f_%%_%04d.png")
                                              << QStringLiteral("ff5/f_%_0001.png");
        QTest::newRow("%%04d is no field") << QStringLiteral("s") << QStringLiteral("ff6/f_%%04d.png")
                                           << QStringLiteral("has no frame number field (# or %04d)");
        QTest::newRow("two fields")
            << QStringLiteral("s") << QStringLiteral("ff4/sh_##_v####.png")
            << QStringLiteral(
                   "has 2 frame number fields (# runs or %04d) in its file name: it may have only one");
    }
    void frameFieldIsTheFileNames()
    {
        QFETCH(QString, shot);
        QFETCH(QString, pattern);
        QFETCH(QString, expected);
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        p->setShotName(p->scenes()[0].shots[0].id, shot);
        const QString file = path(QStringLiteral("named.ugproj"));
        QVERIFY(ProjectStore::save(*p, file).ok);
        int rc = 0;
        QString err;
        run(kCli,
            {QStringLiteral("export"), file, QStringLiteral("--format"), QStringLiteral("png"),
             QStringLiteral("--frames"), QStringLiteral("1"), QStringLiteral("--out"), path(pattern)},
            &rc, &err);
        if (expected.startsWith(QStringLiteral("has "))) {
            QCOMPARE(rc, 2);
            QVERIFY2(err.contains(QStringLiteral("--out '%1' ").arg(path(pattern)) + expected),
                     qPrintable(err));
            return;
        }
        QVERIFY2(rc == 0, qPrintable(err));
        QVERIFY2(QFileInfo::exists(path(expected)), qPrintable(err));
    }

    // Frames already there are not replaced without --force.
    void existingFramesNeedForce()
    {
        const QStringList args{QStringLiteral("export"),   m_project,
                               QStringLiteral("--format"), QStringLiteral("png"),
                               QStringLiteral("--frames"), QStringLiteral("2-3"),
                               QStringLiteral("--out"),    path(QStringLiteral("force/f_####.png"))};
        QVERIFY(QDir().mkpath(path(QStringLiteral("force"))));
        QFile f(path(QStringLiteral("force/f_0003.png")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a frame");
        f.close();
        int rc = 0;
        QString err;
        run(kCli, args, &rc, &err);
        QCOMPARE(rc, 1);
        QVERIFY2(err.trimmed().endsWith(
                     QStringLiteral("\nunderglass-cli: %1: the frame exists (use --force to overwrite)")
                         .arg(path(QStringLiteral("force/f_0003.png")))),
                 qPrintable(err));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("force/f_0002.png"))));
        run(kCli, args + QStringList{QStringLiteral("--force")}, &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        QCOMPARE(readImage(path(QStringLiteral("force/f_0003.png"))).spec.width, 160);
    }

    // A frame with a value that is not a finite number is refused, naming the frame and the
    // first such pixel, and no file is written for it.
    void nonFiniteFramesAreRefused()
    {
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        const Shot& shot = p->scenes()[0].shots[0];
        sim::CanvasState c = shot.frames[0].canvases[0];
        c.set(sim::Channel::Water, 7, 5, std::numeric_limits<float>::quiet_NaN());
        c.grid().set(sim::CanvasState::suspendedChannel(0), 7, 5, std::numeric_limits<float>::quiet_NaN());
        p->setCanvas(shot.id, shot.frames[0].id, shot.layers[0].id, c);
        ExportOptions o;
        o.format = ExportOptions::Format::Exr;
        o.aovs = true;
        o.pattern = path(QStringLiteral("nan/n_####.exr"));
        const auto r = Exporter::exportShot(*p, shot.id, o, ColorConfig::builtin());
        QVERIFY(!r.ok);
        QVERIFY2(r.error.startsWith(QStringLiteral("frame 1: ")) &&
                     r.error.contains(QStringLiteral("not a finite number")) &&
                     r.error.contains(QStringLiteral(" at pixel (")),
                 qPrintable(r.error));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("nan/n_0001.exr"))));
    }

    void framesFollowTheTimelineAndScale()
    {
        int rc = 0;
        QString err;
        // The output folder does not exist yet: the export makes it.
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("tl"))));
        run(kCli, {QStringLiteral("export"), m_project, QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--scale"), QStringLiteral("0.5"),
                   QStringLiteral("--out"), path(QStringLiteral("tl/f_%04d.png"))}, &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        const QStringList files = QDir(path(QStringLiteral("tl"))).entryList(QDir::Files, QDir::Name);
        QCOMPARE(files, (QStringList{QStringLiteral("f_0001.png"), QStringLiteral("f_0002.png"), QStringLiteral("f_0003.png"), QStringLiteral("f_0004.png")}));
        QCOMPARE(readImage(path(QStringLiteral("tl/f_0002.png"))).spec.width, 80);
        // A held drawing is the same image on each frame it is exposed.
        QCOMPARE(readImage(path(QStringLiteral("tl/f_0002.png"))).data, readImage(path(QStringLiteral("tl/f_0003.png"))).data);
    }

    // --scale resamples the scene-linear composite and converts after: across a sharp edge
    // between a dark and a light region, the pixel that straddles it is the encoding of the
    // mean light (0.735 for black and white in sRGB), not the mean of the encodings (0.5).
    // With alpha the mean is of premultiplied colour; every format, and EXR with AOVs in a
    // non-linear space, go the same way.
    void scaleResamplesInLinearLight_data()
    {
        QTest::addColumn<int>("format");
        QTest::addColumn<int>("bits");
        QTest::addColumn<bool>("alpha");
        QTest::addColumn<bool>("aovs");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("png 16") << int(ExportOptions::Format::Png) << 16 << false << false << 2e-4;
        QTest::newRow("png 8") << int(ExportOptions::Format::Png) << 8 << false << false << 1.0 / 255.0;
        QTest::newRow("tiff 16") << int(ExportOptions::Format::Tiff) << 16 << false << false << 2e-4;
        QTest::newRow("dpx 10") << int(ExportOptions::Format::Dpx) << 10 << false << false << 1.0 / 1023.0;
        QTest::newRow("exr float aovs") << int(ExportOptions::Format::Exr) << 32 << false << true << 2e-4;
        QTest::newRow("png 16 alpha") << int(ExportOptions::Format::Png) << 16 << true << false << 5e-4;
        QTest::newRow("tiff 16 alpha") << int(ExportOptions::Format::Tiff) << 16 << true << false << 5e-4;
    }
    void scaleResamplesInLinearLight()
    {
        QFETCH(int, format);
        QFETCH(int, bits);
        QFETCH(bool, alpha);
        QFETCH(bool, aovs);
        QFETCH(double, tolerance);
        // 32 x 16 cells of gouache on glass: one pigment in columns 0-16, another from 17 on.
        // At half size, output pixel 8 is centred on the edge.
        ProjectSettings s;
        s.name = QStringLiteral("edge");
        s.geometry = {32, 16, 32.0, 16.0};
        s.palette = Palette::defaultPalette();
        auto p = Project::create(s, 1, 1, 1, 1);
        const Shot& shot = p->scenes()[0].shots[0];
        Layer layer = shot.layers[0];
        layer.pigmentSlots.assign(std::size_t(p->settings().pigmentSlotsPerLayer), -1);
        layer.pigmentSlots[0] = 2;
        layer.pigmentSlots[1] = 4;
        layer.medium = sim::Medium::Gouache;
        p->setLayer(shot.id, layer);
        sim::CanvasState c = shot.frames[0].canvases[0];
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 32; ++x)
                c.grid().set(sim::CanvasState::depositedChannel(x <= 16 ? 0 : 1), x, y, 2.0f);
        p->setCanvas(shot.id, shot.frames[0].id, layer.id, c);
        const auto config = ColorConfig::builtin();
        const QString tag =
            QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_'));

        // The reference: the linear composite at full size.
        ExportOptions lin;
        lin.format = ExportOptions::Format::Exr;
        lin.exrHalf = false;
        lin.bits = 32;
        lin.alpha = alpha;
        lin.pattern = path(QStringLiteral("edge_%1/lin_####.exr").arg(tag));
        const auto rl = Exporter::exportShot(*p, shot.id, lin, config);
        QVERIFY2(rl.ok, qPrintable(rl.error));
        const Pixels full = readImage(lin.fileName(1));
        QCOMPARE(full.spec.width, 32);
        const int nc = alpha ? 4 : 3;
        // Each side is one value (glass has no grain), so the straddling pixel's mean is theirs.
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 32; ++x)
                for (int ch = 0; ch < nc; ++ch)
                    QCOMPARE(full.at(x, y, ch), full.at(x <= 16 ? 0 : 31, 0, ch));

        ExportOptions o;
        o.format = ExportOptions::Format(format);
        o.bits = bits;
        o.exrHalf = bits != 32;
        o.alpha = alpha;
        o.aovs = aovs;
        o.scale = 0.5;
        o.colorSpace = QStringLiteral("sRGB Encoded Rec.709");
        o.pattern = path(QStringLiteral("edge_%1/out_####.").arg(tag)) + ExportOptions::extension(o.format);
        const auto r = Exporter::exportShot(*p, shot.id, o, config);
        QVERIFY2(r.ok, qPrintable(r.error));
        const bool straightInFile = o.format == ExportOptions::Format::Png;
        const Pixels got = readImage(o.fileName(1), straightInFile);
        QCOMPARE(got.spec.width, 16);
        QCOMPARE(got.spec.height, 8);
        if (aovs)
            QVERIFY(got.channel("water") >= 0);
        auto encode = [](double v) {
            v = std::clamp(v, 0.0, 1.0);
            return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
        };
        const double aL = alpha ? full.at(0, 0, 3) : 1.0, aR = alpha ? full.at(31, 0, 3) : 1.0;
        if (alpha) {
            QVERIFY(aL > 0.3 && aR > 0.02);
            QVERIFY(std::abs(got.at(8, 4, 3) - (aL + aR) / 2.0) <= tolerance);
        }
        double contrast = 0.0;
        for (int ch = 0; ch < 3; ++ch) {
            // Premultiplied linear light averaged, then made straight and encoded.
            const double pL = full.at(0, 0, ch), pR = full.at(31, 0, ch);
            const double want = encode((pL + pR) / (aL + aR));
            const double wrong = (encode(pL / aL) * aL + encode(pR / aR) * aR) / (aL + aR);
            const double have =
                straightInFile || !alpha ? got.at(8, 4, ch) : got.at(8, 4, ch) / got.at(8, 4, 3);
            qInfo("channel %d: linear %.4f | %.4f, got %.5f, want %.5f (encoded, then averaged: %.5f)", ch,
                  pL, pR, have, want, wrong);
            QVERIFY2(std::abs(have - want) <= tolerance,
                     qPrintable(QStringLiteral("channel %1: %2, not %3").arg(ch).arg(have).arg(want)));
            contrast = std::max(contrast, std::abs(want - wrong));
            // Away from the edge, each side is its own colour.
            const double far =
                straightInFile || !alpha ? got.at(2, 4, ch) : got.at(2, 4, ch) / got.at(2, 4, 3);
            QVERIFY(std::abs(far - encode(pL / aL)) <= tolerance);
        }
        QVERIFY2(contrast > 0.02, "the edge is too soft to tell the two orders apart");
    }

    // DPX's header says what was written: its transfer and colorimetric codes follow the
    // colour space (DPX has no code for the sRGB curve or a 2.4 power: "User defined", and the
    // description names it), read back with OIIO.
    void dpxTransferMatchesTheColourSpace_data()
    {
        QTest::addColumn<QString>("space");
        QTest::addColumn<QString>("transfer");
        QTest::addColumn<QString>("colorimetric");
        QTest::newRow("default sRGB")
            << QString() << QStringLiteral("User defined") << QStringLiteral("ITU-R 709-4");
        QTest::newRow("linear Rec.709") << QStringLiteral("Linear Rec.709 (sRGB)") << QStringLiteral("Linear")
                                        << QStringLiteral("ITU-R 709-4");
        QTest::newRow("gamma 2.4") << QStringLiteral("Gamma 2.4 Rec.709") << QStringLiteral("User defined")
                                   << QStringLiteral("ITU-R 709-4");
        QTest::newRow("ACEScg") << QStringLiteral("ACEScg") << QStringLiteral("Linear")
                                << QStringLiteral("User defined");
        QTest::newRow("display sRGB")
            << QStringLiteral("display") << QStringLiteral("User defined") << QStringLiteral("ITU-R 709-4");
    }
    void dpxTransferMatchesTheColourSpace()
    {
        QFETCH(QString, space);
        QFETCH(QString, transfer);
        QFETCH(QString, colorimetric);
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        ExportOptions o;
        o.format = ExportOptions::Format::Dpx;
        o.first = o.last = 1;
        if (space == QLatin1String("display")) {
            o.display = QStringLiteral("sRGB");
            o.view = QStringLiteral("Standard");
        } else {
            o.colorSpace = space;
        }
        const QString tag =
            QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_'));
        o.pattern = path(QStringLiteral("dpxtags/%1_####.dpx").arg(tag));
        const auto r = Exporter::exportShot(*p, p->scenes()[0].shots[0].id, o, ColorConfig::builtin());
        QVERIFY2(r.ok, qPrintable(r.error));
        auto in = OIIO::ImageInput::open(o.fileName(1).toStdString());
        QVERIFY(in);
        QCOMPARE(QString::fromStdString(in->spec().get_string_attribute("dpx:Transfer")), transfer);
        QCOMPARE(QString::fromStdString(in->spec().get_string_attribute("dpx:Colorimetric")), colorimetric);
    }

    // Each command's --help names the program as it is called, not the path it was started
    // from (a build folder's, say).
    void commandHelpNamesTheProgram_data()
    {
        QTest::addColumn<QString>("command");
        for (const char* c : {"new", "info", "validate", "track", "replay", "export"})
            QTest::newRow(c) << QString::fromLatin1(c);
    }
    void commandHelpNamesTheProgram()
    {
        QFETCH(QString, command);
        int rc = 0;
        const QString out = run(kCli, {command, QStringLiteral("--help")}, &rc);
        QCOMPARE(rc, 0);
        const QString usage = out.section(QLatin1Char('\n'), 0, 0);
        QVERIFY2(usage.startsWith(QStringLiteral("Usage: underglass-cli %1 [options]").arg(command)),
                 qPrintable(usage));
        QVERIFY2(!out.contains(kCli), qPrintable(out));
    }

    // Without overwrite (the CLI without --force, which checked before it started that no
    // frame exists), a file that appears under a frame's name while the export runs is kept and
    // the export stops there, naming it; the frames before are whole, no staging is left.
    void aFrameThatAppearsMeanwhileIsKept()
    {
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        QDir().mkpath(path(QStringLiteral("appears")));
        QFile f(path(QStringLiteral("appears/a_0002.png")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("hand-fixed");
        f.close();
        ExportOptions o;
        o.format = ExportOptions::Format::Png;
        o.pattern = path(QStringLiteral("appears/a_####.png"));
        o.overwrite = false;
        const auto r = Exporter::exportShot(*p, p->scenes()[0].shots[0].id, o, ColorConfig::builtin());
        QVERIFY(!r.ok && !r.cancelled);
        QVERIFY2(r.error.startsWith(path(QStringLiteral("appears/a_0002.png")) +
                                    QStringLiteral(": a file of this name appeared while exporting")),
                 qPrintable(r.error));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("hand-fixed"));
        f.close();
        QCOMPARE(QDir(path(QStringLiteral("appears")))
                     .entryList(QDir::Files | QDir::Dirs | QDir::Hidden | QDir::NoDotAndDotDot),
                 (QStringList{QStringLiteral("a_0001.png"), QStringLiteral("a_0002.png")}));
        QCOMPARE(readImage(path(QStringLiteral("appears/a_0001.png"))).spec.width, 160);
        o.overwrite = true; // what --force asks for
        QVERIFY(Exporter::exportShot(*p, p->scenes()[0].shots[0].id, o, ColorConfig::builtin()).ok);
        QCOMPARE(readImage(path(QStringLiteral("appears/a_0002.png"))).spec.width, 160);
    }

    void cancelLeavesOnlyWholeFrames()
    {
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        QDir().mkpath(path(QStringLiteral("cancel")));
        ExportOptions o;
        o.format = ExportOptions::Format::Exr;
        o.pattern = path(QStringLiteral("cancel/c_####.exr"));
        const auto r = Exporter::exportShot(*p, p->scenes()[0].shots[0].id, o, ColorConfig::builtin(), [](int done, int) { return done < 2; });
        QVERIFY(r.cancelled);
        // Only whole frames under their names, and no staging folder left behind.
        QCOMPARE(QDir(path(QStringLiteral("cancel"))).entryList(QDir::Files | QDir::Dirs | QDir::Hidden | QDir::NoDotAndDotDot),
                 (QStringList{QStringLiteral("c_0001.exr"), QStringLiteral("c_0002.exr")}));
    }

    // A write that fails part way (here the file size limit, as a full disk does) is an error
    // naming the frame, and leaves neither a cut-off frame nor the staging folder behind: not
    // every writer reports the failure when it closes the file (PNG did not).
    void aWriteThatFailsIsAnError_data()
    {
        QTest::addColumn<int>("format");
        QTest::newRow("png") << int(ExportOptions::Format::Png);
        QTest::newRow("exr") << int(ExportOptions::Format::Exr);
        QTest::newRow("tiff") << int(ExportOptions::Format::Tiff);
        QTest::newRow("dpx") << int(ExportOptions::Format::Dpx);
    }
    void aWriteThatFailsIsAnError()
    {
        QFETCH(int, format);
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        const QString dir = path(QStringLiteral("limit%1").arg(format));
        QDir().mkpath(dir);
        ExportOptions o;
        o.format = ExportOptions::Format(format);
        o.pattern = dir + QStringLiteral("/l_####.") + ExportOptions::extension(o.format);
        rlimit before{};
        QCOMPARE(getrlimit(RLIMIT_FSIZE, &before), 0);
        rlimit small = before;
        small.rlim_cur = 4096; // every frame is larger
        auto* const previous = std::signal(SIGXFSZ, SIG_IGN);
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
        const auto r = Exporter::exportShot(*p, p->scenes()[0].shots[0].id, o, ColorConfig::builtin());
        setrlimit(RLIMIT_FSIZE, &before);
        std::signal(SIGXFSZ, previous);
        QVERIFY(!r.ok);
        QVERIFY2(r.error.startsWith(o.fileName(1) + QStringLiteral(": cannot write")), qPrintable(r.error));
        QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Dirs | QDir::Hidden | QDir::NoDotAndDotDot),
                 QStringList{});
    }

    // A config without the display-referred formats' default colour space is an error naming
    // it, not a silent export in the config's working space.
    void missingDefaultColourSpaceIsAnError()
    {
        const QString file = path(QStringLiteral("minimal.ocio"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("ocio_profile_version: 2\nroles:\n  aces_interchange: lin\n  default: raw\n  scene_linear: "
                "lin\ndisplays:\n  sRGB:\n"
                "    - !<View> {name: Raw, colorspace: raw}\ncolorspaces:\n  - !<ColorSpace>\n    name: raw\n"
                "    isdata: true\n  - !<ColorSpace>\n    name: lin\n");
        f.close();
        QString err;
        const auto config = ColorConfig::fromFile(file, &err);
        QVERIFY2(config, qPrintable(err));
        ExportOptions o;
        o.format = ExportOptions::Format::Png;
        o.pattern = path(QStringLiteral("min/m_####.png"));
        QCOMPARE(
            o.validate(*config),
            QStringLiteral("the colour configuration has no colour space 'sRGB Encoded Rec.709', the "
                           "default for PNG files: name one with --colorspace (the config has: raw, lin)"));
        o.colorSpace = QStringLiteral("lin");
        QCOMPARE(o.validate(*config), QString());
        o.colorSpace.clear();
        o.format = ExportOptions::Format::Exr; // scene-referred: the working space
        o.pattern = path(QStringLiteral("min/m_####.exr"));
        QCOMPARE(o.validate(*config), QString());
    }

    // --all-shots refuses shots whose names give the same file names, before writing anything.
    void allShotsRefusesSharedNames()
    {
        std::unique_ptr<Project> p;
        QVERIFY(ProjectStore::load(m_project, p).ok);
        ProjectSettings s = p->settings();
        auto two = Project::create(s, 1, 2, 1, 1);
        const auto& shots = two->scenes()[0].shots;
        two->setShotName(shots[0].id, QStringLiteral("a/b"));
        two->setShotName(shots[1].id, QStringLiteral("a_b"));
        const QString file = path(QStringLiteral("twoshots.ugproj"));
        QVERIFY(ProjectStore::save(*two, file).ok);
        int rc = 0;
        QString err;
        run(kCli,
            {QStringLiteral("export"), file, QStringLiteral("--all-shots"), QStringLiteral("--format"),
             QStringLiteral("png"), QStringLiteral("--out"), path(QStringLiteral("shots/{shot}/f_####.png"))},
            &rc, &err);
        QCOMPARE(rc, 1);
        QVERIFY2(err.contains(QStringLiteral("shots 'a/b' and 'a_b' would write the same files")),
                 qPrintable(err));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("shots"))));
    }

    // new and replay say what is wrong with the output before they work (replay only found a
    // missing folder after the whole simulation, naming its temporary file); a missing folder
    // is made, as export makes its own.
    void newAndReplayCheckTheOutputFirst_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        // A file where the folder should be: unwritable for anyone, root included.
        const QString notDir = path(QStringLiteral("a-file"));
        QFile f(notDir);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        const QString inFile = notDir + QStringLiteral("/sub/p.ugproj");
        QTest::newRow("new, folder cannot be made")
            << QStringList{QStringLiteral("new"), inFile, QStringLiteral("--size"), QStringLiteral("64x64")}
            << QStringLiteral("%1: cannot create the folder %2").arg(inFile, notDir + QStringLiteral("/sub"));
        QTest::newRow("replay, folder cannot be made")
            << QStringList{QStringLiteral("replay"), QStringLiteral(UG_TEST_SESSION), QStringLiteral("--out"),
                           inFile}
            << QStringLiteral("%1: cannot create the folder %2").arg(inFile, notDir + QStringLiteral("/sub"));
        QTest::newRow("replay, a folder")
            << QStringList{QStringLiteral("replay"), QStringLiteral(UG_TEST_SESSION), QStringLiteral("--out"),
                           m_dir.path()}
            << QStringLiteral("%1 is a folder, not a project file").arg(m_dir.path());
    }
    void newAndReplayCheckTheOutputFirst()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        int rc = 0;
        QString err;
        run(kCli, args, &rc, &err);
        QCOMPARE(rc, 1);
        QCOMPARE(err.trimmed(), QStringLiteral("underglass-cli: ") + message);
    }
    // Outputs that cannot be a project file, or that are the command's own input, and projects
    // too large to make, are usage errors before anything is read or written.
    void outputsAndSizesAreCheckedFirst_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString session = path(QStringLiteral("take.ugsession"));
        QFile::remove(session);
        QVERIFY(QFile::copy(QStringLiteral(UG_TEST_SESSION), session));
        QTest::newRow("replay over its own session")
            << QStringList{QStringLiteral("replay"), session, QStringLiteral("--out"), session,
                           QStringLiteral("--force")}
            << QStringLiteral("--out %1 is the session being replayed: it would be replaced by the project")
                   .arg(session);
        QTest::newRow("replay to an empty name")
            << QStringList{QStringLiteral("replay"), session, QStringLiteral("--out"), QString()}
            << QStringLiteral("--out is empty: name the project file to write");
        const QString folder = path(QStringLiteral("not-yet/"));
        QTest::newRow("replay to a folder name")
            << QStringList{QStringLiteral("replay"), session, QStringLiteral("--out"), folder,
                           QStringLiteral("--force")}
            << QStringLiteral("--out '%1' names a folder: name the project file to write in it").arg(folder);
        QTest::newRow("new to a folder name")
            << QStringList{QStringLiteral("new"), folder}
            << QStringLiteral("FILE '%1' names a folder: name the project file to write in it").arg(folder);
        QTest::newRow("replay at a scale with cells not square")
            << QStringList{QStringLiteral("replay"),  session,
                           QStringLiteral("--scale"), QStringLiteral("1.01"),
                           QStringLiteral("--out"),   path(QStringLiteral("scaled.ugproj"))}
            << QStringLiteral(
                   "--scale 1.01: scale 1.01 makes the 480x320-cell canvas 485x323 cells, whose cells "
                   "are not square (0.247423 x 0.247678 mm); the nearest scale that keeps them square is "
                   "1.0125");
        // 10^8 shots are each within their limits; together they took the whole machine.
        QTest::newRow("new, too large together")
            << QStringList{QStringLiteral("new"),      path(QStringLiteral("huge.ugproj")),
                           QStringLiteral("--size"),   QStringLiteral("64x64"),
                           QStringLiteral("--scenes"), QStringLiteral("10000"),
                           QStringLiteral("--shots"),  QStringLiteral("10000")}
            << QStringLiteral(
                   "10000 scene(s) x 10000 shot(s) x 1 frame(s) x 1 layer(s) of 64x64 cells would take "
                   "about ");
        QTest::newRow("new, cell size out of range")
            << QStringList{QStringLiteral("new"),    path(QStringLiteral("wide.ugproj")),
                           QStringLiteral("--size"), QStringLiteral("10x10"),
                           QStringLiteral("--mm"),   QStringLiteral("1000000x1000000")}
            << QStringLiteral("canvas size in mm (more than 0 and at most 10000 a side) 1000000");
    }
    void outputsAndSizesAreCheckedFirst()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const QByteArray sessionBefore = [&] {
            QFile f(path(QStringLiteral("take.ugsession")));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        const QStringList before =
            QDir(m_dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
        int rc = 0;
        QString err;
        run(kCli, args, &rc, &err);
        QCOMPARE(rc, 2);
        QVERIFY2(err.contains(QStringLiteral(": ") + message), qPrintable(err));
        QCOMPARE(QDir(m_dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
                 before);
        QFile f(path(QStringLiteral("take.ugsession")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), sessionBefore);
    }

    // A hang-up (a closed terminal or ssh session) stops a save as Ctrl-C does, leaving no
    // temporary file; a reader of the progress that goes away (`2>&1 | head`) does not stop it,
    // and the project is written whole.
    void hangUpAndClosedPipesLeaveNoPartialFiles()
    {
        const QString folder = path(QStringLiteral("hup"));
        QVERIFY(QDir().mkpath(folder));
        const QString file = folder + QStringLiteral("/big.ugproj");
        const QStringList args{QStringLiteral("new"),      file,
                               QStringLiteral("--size"),   QStringLiteral("2048x2048"),
                               QStringLiteral("--mm"),     QStringLiteral("200x200"),
                               QStringLiteral("--frames"), QStringLiteral("40"),
                               QStringLiteral("--layers"), QStringLiteral("2"),
                               QStringLiteral("--fill")};
        auto startSaving = [&](QProcess& p) {
            p.setReadChannel(QProcess::StandardError);
            p.start(kCli, args);
            if (!p.waitForStarted())
                return false;
            QString err;
            while (!err.contains(QStringLiteral("saving: ")) && p.state() == QProcess::Running) {
                p.waitForReadyRead(10000);
                err += QString::fromUtf8(p.readAllStandardError());
            }
            return p.state() == QProcess::Running;
        };
        {
            QProcess p;
            QVERIFY2(startSaving(p), "the save ended before it could be hung up");
            QCOMPARE(::kill(pid_t(p.processId()), SIGHUP), 0);
            QVERIFY(p.waitForFinished(300000));
            QCOMPARE(p.exitStatus(), QProcess::NormalExit);
            QCOMPARE(p.exitCode(), 1);
            QVERIFY(QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
        }
        {
            // Its progress read by `head -c 1`, which goes away after the first byte: the
            // command's own exit status (a SIGPIPE would make it 141).
            QProcess p;
            p.start(QStringLiteral("bash"),
                    QStringList{QStringLiteral("-c"),
                                QStringLiteral("\"$0\" \"$@\" 2>&1 | head -c 1 >/dev/null; exit ${PIPESTATUS[0]}"),
                                kCli} +
                        args);
            QVERIFY(p.waitForFinished(300000));
            QCOMPARE(p.exitStatus(), QProcess::NormalExit);
            QCOMPARE(p.exitCode(), 0);
            QCOMPARE(QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
                     QStringList{QStringLiteral("big.ugproj")});
            QVERIFY(ProjectStore::validate(file).ok);
        }
    }

    // A file name in another encoding than UTF-8 (how Qt reads arguments) is a usage error that
    // shows its bytes, not "no such file" for a name that is there.
    void fileNamesThatAreNotUtf8AreNamed()
    {
        QProcess p;
        p.setWorkingDirectory(m_dir.path());
        p.start(QStringLiteral("bash"),
                {QStringLiteral("-c"),
                 QStringLiteral("f=$(printf 'bad\\xe9name.ugproj'); cp \"$1\" \"$f\" && \"$0\" info \"$f\""),
                 kCli, m_project});
        QVERIFY(p.waitForFinished(60000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 2);
        QVERIFY2(
            err.contains(QStringLiteral("underglass-cli info: argument 'bad\\xe9name.ugproj' is not valid "
                                        "UTF-8, which is how file names and options are read: rename the "
                                        "file")),
            qPrintable(err));
    }

    void newMakesAMissingFolder()
    {
        const QString file = path(QStringLiteral("made/for/it/p.ugproj"));
        int rc = 0;
        QString err;
        run(kCli, {QStringLiteral("new"), file, QStringLiteral("--size"), QStringLiteral("64x64")}, &rc,
            &err);
        QCOMPARE(rc, 0);
        QVERIFY(ProjectStore::validate(file).ok);
    }

    // Only an image format's extension after the frame field is checked against --format: a
    // pattern with none, or with a dot in its name, exports as before.
    void patternsWithoutAnExtensionExport()
    {
        for (const QString& pattern :
             {QStringLiteral("noext/shot.####"), QStringLiteral("noext/v1.2_####")}) {
            int rc = 0;
            QString err;
            run(kCli,
                {QStringLiteral("export"), m_project, QStringLiteral("--format"), QStringLiteral("png"),
                 QStringLiteral("--frames"), QStringLiteral("1"), QStringLiteral("--out"), path(pattern)},
                &rc, &err);
            QCOMPARE(rc, 0);
            QVERIFY(QFileInfo::exists(
                path(QString(pattern).replace(QStringLiteral("####"), QStringLiteral("0001")))));
        }
    }

    void badArgumentsGiveOneClearError_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown colour space") << QStringList{QStringLiteral("--format"), QStringLiteral("exr"), QStringLiteral("--colorspace"), QStringLiteral("Rec.2999")}
                                              << 2 << QStringLiteral("unknown colour space 'Rec.2999'");
        QTest::newRow("bad range") << QStringList{QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--frames"), QStringLiteral("3-1")} << 2
                                   << QStringLiteral("--frames 3-1 is empty or starts before frame 1");
        QTest::newRow("range outside") << QStringList{QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--frames"), QStringLiteral("2-9")} << 1
                                       << QStringLiteral("frame range 2-9 is outside the shot's frames 1-4");
        QTest::newRow("unknown format") << QStringList{QStringLiteral("--format"), QStringLiteral("gif")} << 2 << QStringLiteral("unknown format 'gif' (exr, tiff, png, dpx)");
        QTest::newRow("aovs not exr") << QStringList{QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--aovs")} << 2
                                      << QStringLiteral("AOVs need EXR (they are extra channels of the same file)");
        QTest::newRow("no such shot") << QStringList{QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--shot"), QStringLiteral("7")} << 1
                                      << QStringLiteral("has no shot '7'");
        QTest::newRow("float and bits")
            << QStringList{QStringLiteral("--format"), QStringLiteral("exr"), QStringLiteral("--float"),
                           QStringLiteral("--bits"), QStringLiteral("16")}
            << 2 << QStringLiteral("--float and --bits exclude each other (--float is --bits 32)");
        QTest::newRow("compression not exr")
            << QStringList{QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--compression"),
                           QStringLiteral("zip")}
            << 2 << QStringLiteral("--compression is for EXR (the other formats have one each)");
        QTest::newRow("empty colour space")
            << QStringList{QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--colorspace"),
                           QString()}
            << 2 << QStringLiteral("--colorspace needs the name of a colour space");
        // 160x96 cells at 1.01 would be 162x97: not square.
        QTest::newRow("resimulation scale with cells not square")
            << QStringList{QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--resimulate"),
                           QStringLiteral("--scale"), QStringLiteral("1.01")}
            << 2
            << QStringLiteral(
                   "--scale 1.01: scale 1.01 makes the 160x96-cell canvas 162x97 cells, whose cells are "
                   "not square (0.246914 x 0.247423 mm); the nearest scale that keeps them square is 1");
        QTest::newRow("extension of another format")
            << QStringList{QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--out"),
                           path(QStringLiteral("ext_####.exr"))}
            << 2 << QStringLiteral("ends in .exr, but --format png writes .png files");
    }
    void badArgumentsGiveOneClearError()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, message);
        int rc = 0;
        QString err;
        // An output named for the format, unless the row names its own.
        const qsizetype f = args.indexOf(QStringLiteral("--format"));
        QString ext = f >= 0 && f + 1 < args.size() ? args[f + 1] : QStringLiteral("exr");
        if (ext == QLatin1String("tiff"))
            ext = QStringLiteral("tif");
        const QStringList out =
            args.contains(QStringLiteral("--out"))
                ? QStringList{}
                : QStringList{QStringLiteral("--out"), path(QStringLiteral("bad_####.") + ext)};
        run(kCli, QStringList{QStringLiteral("export"), m_project} + args + out, &rc, &err);
        QCOMPARE(rc, exitCode);
        QVERIFY2(err.contains(message), qPrintable(err));
        // One error line (progress lines aside), and for usage errors the --help hint.
        QCOMPARE(err.count(QStringLiteral("underglass-cli")), exitCode == 2 ? 2 : 1);
    }

    void unwritableFolderIsAClearError()
    {
        // A file where the folder should be: unwritable for anyone, root included.
        const QString notDir = path(QStringLiteral("notadir"));
        QFile f(notDir);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        int rc = 0;
        QString err;
        run(kCli, {QStringLiteral("export"), m_project, QStringLiteral("--format"), QStringLiteral("png"), QStringLiteral("--out"), notDir + QStringLiteral("/x_####.png")}, &rc, &err);
        QCOMPARE(rc, 1);
        QVERIFY2(err.contains(QStringLiteral("the output folder %1 is not a writable folder").arg(notDir)), qPrintable(err));
    }

    // replay names the line a bad command is on (line 1 for the header's settings), its value
    // as the file has it, and writes nothing.
    void replayNamesTheBadLine_data()
    {
        QTest::addColumn<QString>("settings");
        QTest::addColumn<QString>("line3");
        QTest::addColumn<QString>("message");
        QTest::newRow("command")
            << QStringLiteral("{}")
            << QStringLiteral(
                   R"({"event":"command","t":2000,"type":"paper.set","args":{"substrate":"glass","seed":-1}})")
            << QStringLiteral("3: command 'paper.set' at 0.002 s: argument 'seed' is -1, not a whole "
                              "number in 0..4294967295");
        QTest::newRow("header setting")
            << QStringLiteral(R"({"layers":2,"media":["watercolour","gouache","bogus"]})")
            << QStringLiteral(R"({"event":"command","t":2000,"type":"sim.step","args":{"dt":0.01}})")
            << QStringLiteral("1: the session's setting 'media' has length 3, not the 2 of 'layers'");
    }
    void replayNamesTheBadLine()
    {
        QFETCH(QString, settings);
        QFETCH(QString, line3);
        QFETCH(QString, message);
        const QString session = path(QStringLiteral("bad-line.ugsession"));
        QFile f(session);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QStringLiteral(
                    R"({"format":"underglass-session","version":1,"canvas":{"widthMm":100,"heightMm":100,)"
                    R"("widthCells":100,"heightCells":100},"settings":%1})"
                    "\n"
                    R"({"event":"command","t":1000,"type":"sim.step","args":{"dt":0.01}})"
                    "\n%2\n")
                    .arg(settings, line3)
                    .toUtf8());
        f.close();
        const QString out = path(QStringLiteral("bad-line.ugproj"));
        QFile::remove(out);
        int rc = 0;
        QString err;
        run(kCli, {QStringLiteral("replay"), session, QStringLiteral("--out"), out}, &rc, &err);
        QCOMPARE(rc, 1);
        QVERIFY2(err.trimmed().endsWith(QStringLiteral("underglass-cli: %1:%2").arg(session, message)),
                 qPrintable(err));
        QVERIFY(!QFileInfo::exists(out));
    }

    // A session path is the file it names: a missing one is not swapped for the installed demo
    // of the same name. Only a bare name missing from the working folder may be an installed
    // session, and replay says which file it reads.
    void replayReadsTheSessionItIsGiven()
    {
        int rc = 0;
        QString err;
        const QString missing = path(QStringLiteral("nowhere/demo.ugsession"));
        const QString out = path(QStringLiteral("nowhere.ugproj"));
        run(kCli, {QStringLiteral("replay"), missing, QStringLiteral("--out"), out}, &rc, &err);
        QCOMPARE(rc, 1);
        QCOMPARE(err.trimmed(), QStringLiteral("underglass-cli: %1: no such file").arg(missing));
        QVERIFY(!QFileInfo::exists(out));

        auto replayHere = [&](const QString& name, const QString& project) {
            QProcess p;
            p.setWorkingDirectory(m_dir.path());
            p.start(kCli, {QStringLiteral("replay"), name, QStringLiteral("--out"), project});
            p.waitForFinished(300000);
            rc = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
            err = QString::fromUtf8(p.readAllStandardError());
        };
        // A bare name in the working folder is that file.
        QVERIFY(QFile::copy(QStringLiteral(UG_TEST_DATA "/sessions/brush-stroke.ugsession"),
                            path(QStringLiteral("here.ugsession"))));
        replayHere(QStringLiteral("here.ugsession"), QStringLiteral("here.ugproj"));
        QCOMPARE(rc, 0);
        QVERIFY2(!err.contains(QStringLiteral("installed")), qPrintable(err));
        QVERIFY(ProjectStore::validate(path(QStringLiteral("here.ugproj"))).ok);
        // A bare name that is not here: the installed session of that name, said so, or none.
        const QString installed = QDir::cleanPath(QFileInfo(kCli).absolutePath() +
                                                  QStringLiteral("/../share/underglass/demo/demo.ugsession"));
        replayHere(QStringLiteral("demo.ugsession"), QStringLiteral("demo.ugproj"));
        if (QFileInfo::exists(installed)) {
            QCOMPARE(rc, 0);
            QVERIFY2(err.contains(
                         QStringLiteral("demo.ugsession is not in this folder; replaying the installed %1")
                             .arg(installed)),
                     qPrintable(err));
        } else {
            QCOMPARE(rc, 1);
            QCOMPARE(err.trimmed(), QStringLiteral("underglass-cli: demo.ugsession: no such file"));
        }
    }

    // What info prints is checked as written: a full disk is failed work, naming stdout.
    void infoFailsWhenStdoutDoes()
    {
        if (!QFileInfo::exists(QStringLiteral("/dev/full")))
            QSKIP("no /dev/full here");
        for (const QStringList& extra : {QStringList{QStringLiteral("--json")}, QStringList{}}) {
            QProcess p;
            p.setStandardOutputFile(QStringLiteral("/dev/full"));
            p.start(kCli, QStringList{QStringLiteral("info"), m_project} + extra);
            QVERIFY(p.waitForFinished(300000));
            const QString err = QString::fromUtf8(p.readAllStandardError());
            QCOMPARE(p.exitStatus(), QProcess::NormalExit);
            QCOMPARE(p.exitCode(), 1);
            QVERIFY2(err.contains(QStringLiteral("underglass-cli: stdout: cannot write: ")), qPrintable(err));
        }
    }

    // track's output is checked as written, and a Ctrl+C is failed work (as in replay), though the
    // contacts so far are a complete stream.
    void trackFailsWhenStoppedOrItsOutputDoes()
    {
#ifndef UG_FTIR_SYNTH
        QSKIP("this build has no ug_ftir_synth");
#else
        const QString video = path(QStringLiteral("track.mkv"));
        int rc = 0;
        run(QStringLiteral(UG_FTIR_SYNTH),
            {video, path(QStringLiteral("track.json")), QStringLiteral("--frames"), QStringLiteral("240")},
            &rc);
        QCOMPARE(rc, 0);
        if (QFileInfo::exists(QStringLiteral("/dev/full"))) {
            QProcess full;
            full.setStandardOutputFile(QStringLiteral("/dev/full"));
            full.start(kCli, {QStringLiteral("track"), video});
            QVERIFY(full.waitForFinished(300000));
            const QString err = QString::fromUtf8(full.readAllStandardError());
            QCOMPARE(full.exitStatus(), QProcess::NormalExit);
            QCOMPARE(full.exitCode(), 1);
            QVERIFY2(err.contains(QStringLiteral("underglass-cli: stdout: cannot write: ")), qPrintable(err));
        }
        QProcess p;
        const QString jsonl = path(QStringLiteral("track.jsonl"));
        p.setStandardOutputFile(jsonl);
        p.setReadChannel(QProcess::StandardError);
        p.start(kCli, {QStringLiteral("track"), video});
        QVERIFY(p.waitForStarted());
        // The first progress line comes once the signal handlers are in place.
        QString err;
        while (!err.contains(QStringLiteral("track: frame")) && p.state() == QProcess::Running) {
            p.waitForReadyRead(10000);
            err += QString::fromUtf8(p.readAllStandardError());
        }
        QVERIFY2(p.state() == QProcess::Running, "track ended before it could be interrupted");
        QCOMPARE(::kill(pid_t(p.processId()), SIGINT), 0);
        QVERIFY(p.waitForFinished(300000));
        err += QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 1);
        QVERIFY2(err.contains(
                     QStringLiteral("underglass-cli: interrupted; stdout has the contacts of the first ")),
                 qPrintable(err));
        QFile out(jsonl);
        QVERIFY(out.open(QIODevice::ReadOnly));
        const QByteArray lines = out.readAll();
        QVERIFY(lines.isEmpty() || lines.endsWith('\n'));
#endif
    }
};

QTEST_MAIN(TestExport)
#include "tst_export.moc"
