#include "OnionSkin.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace ug::core {

QString OnionSkinSettings::validate() const
{
    // `what`: the field's name, marked for translation where it is named.
    auto bad = [](const char* what, double v, const char* range) {
        return QCoreApplication::translate("ug::core::OnionSkin", "onion skin %1 %2 is outside %3")
            .arg(QCoreApplication::translate("ug::core::OnionSkin", what))
            .arg(v)
            .arg(QLatin1String(range));
    };
    if (before < 0 || before > 10)
        return bad(QT_TRANSLATE_NOOP("ug::core::OnionSkin", "frames before"), before, "0..10");
    if (after < 0 || after > 10)
        return bad(QT_TRANSLATE_NOOP("ug::core::OnionSkin", "frames after"), after, "0..10");
    if (!(opacity >= 0.f && opacity <= 1.f))
        return bad(QT_TRANSLATE_NOOP("ug::core::OnionSkin", "opacity"), opacity, "0..1");
    if (!(falloff >= 0.f && falloff <= 1.f))
        return bad(QT_TRANSLATE_NOOP("ug::core::OnionSkin", "falloff"), falloff, "0..1");
    if (step < 1 || step > 100)
        return bad(QT_TRANSLATE_NOOP("ug::core::OnionSkin", "step"), step, "1..100");
    for (const auto& t : {pastTint, futureTint})
        for (float c : t)
            if (!(c >= 0.f && c <= 1.f))
                return bad(QT_TRANSLATE_NOOP("ug::core::OnionSkin", "tint"), c, "0..1");
    return {};
}

std::vector<OnionFrame> OnionSkin::frames(const Shot& shot, int current, const OnionSkinSettings& s)
{
    std::vector<OnionFrame> out;
    if (!s.enabled)
        return out;
    const int n = int(shot.frames.size());
    for (int dir : {-1, 1}) {
        const int want = dir < 0 ? s.before : s.after;
        int found = 0;
        float opacity = s.opacity;
        int distance = 0;
        for (int i = current + dir; i >= 0 && i < n && found < want; i += dir) {
            ++distance;
            if (s.keysOnly ? !shot.frames[std::size_t(i)].isKey : distance % s.step != 0)
                continue;
            ++found;
            out.push_back({i, i - current, opacity, dir < 0 ? s.pastTint : s.futureTint});
            opacity *= s.falloff;
        }
    }
    return out;
}

void OnionSkin::compose(sim::Image& live, const std::vector<std::pair<const sim::Image*, OnionFrame>>& neighbours,
                        const OnionSkinSettings& s, std::array<float, 3> backdrop)
{
    const std::size_t cells = std::size_t(live.width) * std::size_t(live.height);
    const int lc = live.channels;
    // Over the live frame, each neighbour covers what was laid before it: the farthest go
    // first, so the nearest (the most opaque, the one an animator times against) lies on top,
    // however the list is ordered. (Under, the tinted glasses multiply: any order is the same.)
    std::vector<std::pair<const sim::Image*, OnionFrame>> order = neighbours;
    if (s.over)
        std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
            return std::abs(a.second.offset) > std::abs(b.second.offset);
        });
    for (const auto& [img, f] : order) {
        if (!img || img->width != live.width || img->height != live.height)
            continue;
        const int nc = img->channels;
        for (std::size_t i = 0; i < cells; ++i) {
            // How much paint the neighbour has here: its darkening of the backdrop, 0..1.
            float density = 0.f;
            for (int c = 0; c < 3; ++c)
                density += 1.f - std::clamp(img->pixels[i * std::size_t(nc) + std::size_t(c)] / std::max(1e-6f, backdrop[std::size_t(c)]), 0.f, 1.f);
            density = std::clamp(density / 3.f, 0.f, 1.f);
            const float a = f.opacity * density;
            for (int c = 0; c < 3; ++c) {
                float& px = live.pixels[i * std::size_t(lc) + std::size_t(c)];
                const float tinted = backdrop[std::size_t(c)] * f.tint[std::size_t(c)];
                if (s.over)
                    px = px * (1.f - a) + tinted * a; // blended on top of the live paint
                else
                    px *= 1.f - a + a * f.tint[std::size_t(c)]; // under: a tinted glass below
            }
        }
    }
}

void OnionSkin::overlayWet(sim::Image& image, const sim::CanvasState& state, const std::array<float, 3>& tint,
                           float opacity, float threshold)
{
    const int w = image.width, h = image.height, ch = image.channels;
    if (w != state.width() || h != state.height())
        return;
    auto wet = [&](int x, int y) { return state.at(sim::Channel::Water, x, y) > threshold; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!wet(x, y))
                continue;
            // The edge of the wet area: a wet cell with a dry 4-neighbour.
            const bool edge = (x == 0 || !wet(x - 1, y)) || (x == w - 1 || !wet(x + 1, y)) || (y == 0 || !wet(x, y - 1)) ||
                              (y == h - 1 || !wet(x, y + 1));
            if (!edge)
                continue;
            float* px = image.pixels.data() + (std::size_t(y) * std::size_t(w) + std::size_t(x)) * std::size_t(ch);
            for (int c = 0; c < 3; ++c)
                px[c] = px[c] * (1.f - opacity) + tint[std::size_t(c)] * opacity;
        }
}

bool layersComposeAlike(const std::vector<Layer>& a, const std::vector<Layer>& b)
{
    // The fields FrameSimulation::composite hands the compositor.
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Layer& x, const Layer& y) {
        return x.id == y.id && x.medium == y.medium && x.visible == y.visible && x.opacity == y.opacity &&
               x.pigmentSlots == y.pigmentSlots;
    });
}

} // namespace ug::core
