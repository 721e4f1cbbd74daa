// The OCIO display transform on the GPU (sim_gl's OcioDisplayPass fed with the GLSL that
// core::ColorConfig generates) against OCIO's CPU processor, for every display/view of the
// built-in config, on ramps, negative, huge, NaN and infinite input.
//
// Links ug::core for the shader text and the CPU reference: an integration test of the two
// (sim_gl itself never sees OCIO). Tolerance: |gpu - cpu| <= 1e-4 + 1e-4 |cpu| for finite
// CPU results (the GPU's pow/exp/log differ by a few ulps); the GPU must stay finite where
// the CPU is finite.
#include <core/ColorConfig.h>
#include <sim/gl/GlBackend.h>
#include <sim/gl/OcioDisplayPass.h>

#include <QtTest/QtTest>

#include <cmath>
#include <limits>

using namespace ug;

class TestGlOcio : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void matchesCpuForEveryView();
    void fragmentShaderWraps();
    void badShaderReported();
};

void TestGlOcio::initTestCase()
{
    std::string why;
    if (!sim::gl::glBackendAvailable(&why))
        QFAIL(("GL unavailable: " + why).c_str());
}

void TestGlOcio::matchesCpuForEveryView()
{
    const auto cfg = core::ColorConfig::builtin();
    std::vector<float> src;
    const int w = 64, h = 8;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float t = float(x) / (w - 1);
            const float v = y == 0 ? t : y == 1 ? t * 16.0f : y == 2 ? -t : y == 3 ? t * t * 1e4f : 0.18f * float(y);
            src.insert(src.end(), {v, 0.5f * v, 0.25f + v, 0.7f});
        }
    src[4 * (7 * w + 1)] = std::numeric_limits<float>::quiet_NaN();
    src[4 * (7 * w + 2) + 1] = std::numeric_limits<float>::infinity();
    src[4 * (7 * w + 3) + 2] = -std::numeric_limits<float>::infinity();
    int checked = 0;
    for (const QString& display : cfg->displays())
        for (const QString& view : cfg->views(display)) {
            core::ColorConfig::GpuShader sh;
            QString err;
            QVERIFY2(cfg->displayShader(display, view, sh, &err), qPrintable(err));
            QCOMPARE(sh.textureCount + sh.texture3DCount, 0);
            std::vector<float> cpu = src, gpu = src;
            QVERIFY2(cfg->applyDisplay(cpu.data(), w, h, display, view, &err), qPrintable(err));
            sim::gl::OcioDisplayPass pass(sh.source.toStdString(), sh.functionName.toStdString());
            pass.apply(gpu.data(), w, h);
            double worst = 0.0;
            for (std::size_t i = 0; i < cpu.size(); ++i) {
                if (!std::isfinite(src[i - i % 4]) || !std::isfinite(src[i - i % 4 + 1]) ||
                    !std::isfinite(src[i - i % 4 + 2]))
                    continue; // the pixel holds NaN/inf: no colour to compare (checked below for no crash)
                if (!std::isfinite(cpu[i]))
                    continue;
                QVERIFY2(std::isfinite(gpu[i]), qPrintable(display + QLatin1Char('/') + view));
                worst = std::max(worst, std::abs(double(gpu[i]) - cpu[i]) / (1e-4 + 1e-4 * std::abs(cpu[i])));
            }
            qInfo("%s / %s: worst %.3g of tolerance", qPrintable(display), qPrintable(view), worst);
            QVERIFY2(worst <= 1.0, qPrintable(display + QLatin1Char('/') + view));
            // Alpha untouched.
            for (std::size_t i = 3; i < gpu.size(); i += 4)
                QCOMPARE(gpu[i], src[i]);
            ++checked;
        }
    QVERIFY(checked > 0);
}

void TestGlOcio::fragmentShaderWraps()
{
    const auto cfg = core::ColorConfig::builtin();
    core::ColorConfig::GpuShader sh;
    const QString d = cfg->defaultDisplay();
    QVERIFY(cfg->displayShader(d, cfg->defaultView(d), sh));
    const std::string fs = sim::gl::OcioDisplayPass::fragmentShader(sh.source.toStdString(), sh.functionName.toStdString());
    QVERIFY(fs.rfind("#version 410 core", 0) == 0);
    QVERIFY(fs.find(sh.functionName.toStdString() + "(c)") != std::string::npos);
}

void TestGlOcio::badShaderReported()
{
    bool threw = false;
    try {
        sim::gl::OcioDisplayPass pass("vec4 f(vec4 c) { return c +; }", "f");
    } catch (const std::runtime_error& e) {
        threw = std::string(e.what()).find("does not compile") != std::string::npos;
    }
    QVERIFY(threw);
}

QTEST_MAIN(TestGlOcio)
#include "test_gl_ocio.moc"
