#include "FrameRenderer.h"

#include <core/ColorConfig.h>
#include <core/FrameSimulation.h>

#include <algorithm>
#include <cmath>

namespace ug::ui {

namespace {
inline quint8 toByte(float v)
{
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    return quint8(v * 255.0f + 0.5f);
}

float srgbEncode(float v)
{
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}
} // namespace

FrameRenderer::FrameRenderer(int threads) : m_threads(threads) {}

FrameRenderer::~FrameRenderer() = default;

core::Shot FrameRenderer::oneFrameShot(const core::Shot& shot, int frame)
{
    core::Shot s;
    s.id = shot.id;
    s.name = shot.name;
    s.layers = shot.layers;
    s.frames.push_back(shot.frames[std::size_t(frame)]);
    return s;
}

sim::Image FrameRenderer::composite(const core::ProjectSettings& settings, const core::Shot& shot, int frame,
                                    int onlyLayer)
{
    core::Shot one = oneFrameShot(shot, frame);
    if (onlyLayer >= 0)
        for (std::size_t l = 0; l < one.layers.size(); ++l)
            one.layers[l].visible = int(l) == onlyLayer;
    if (!m_sim)
        m_sim = std::make_unique<core::FrameSimulation>(settings, one, 0, sim::Backend::Cpu, m_threads);
    else
        m_sim->load(settings, one, 0);
    return m_sim->composite(false);
}

sim::Image FrameRenderer::composite(const core::ProjectSettings& settings, const core::Shot& shot,
                                    const std::vector<sim::CanvasState>& canvases)
{
    core::Shot one;
    one.id = shot.id;
    one.layers = shot.layers;
    core::Frame f;
    f.id = 1;
    f.canvases = canvases;
    one.frames.push_back(std::move(f));
    return composite(settings, one, 0);
}

QImage FrameRenderer::toDisplay(const sim::Image& img, const core::ColorConfig* config, const QString& display,
                                const QString& view, int downscale)
{
    downscale = std::max(1, downscale);
    const int w = img.width / downscale, h = img.height / downscale, ch = img.channels;
    if (w <= 0 || h <= 0)
        return {};
    const std::size_t n = std::size_t(w) * std::size_t(h);
    std::vector<float> rgba(n * 4);
    const float norm = 1.0f / float(downscale * downscale);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* dst = rgba.data() + (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4;
            float acc[3] = {0, 0, 0};
            for (int sy = 0; sy < downscale; ++sy)
                for (int sx = 0; sx < downscale; ++sx) {
                    const float* src = img.pixels.data() +
                                       (std::size_t(y * downscale + sy) * std::size_t(img.width) +
                                        std::size_t(x * downscale + sx)) * std::size_t(ch);
                    acc[0] += src[0];
                    acc[1] += src[1];
                    acc[2] += src[2];
                }
            dst[0] = acc[0] * norm;
            dst[1] = acc[1] * norm;
            dst[2] = acc[2] * norm;
            dst[3] = 1.0f;
        }
    bool displayed = false;
    if (config && !display.isEmpty())
        displayed = config->applyDisplay(rgba.data(), w, h, display, view);
    if (!displayed)
        for (std::size_t i = 0; i < n * 4; ++i)
            if (i % 4 != 3)
                rgba[i] = srgbEncode(rgba[i]);
    QImage out(w, h, QImage::Format_RGBX8888); // opaque: views draw it without blending
    for (int y = 0; y < h; ++y) {
        uchar* line = out.scanLine(y);
        const float* src = rgba.data() + std::size_t(y) * std::size_t(w) * 4;
        for (int x = 0; x < w * 4; ++x)
            line[x] = toByte(src[x]);
    }
    return out;
}

} // namespace ug::ui
