#include "LayerSetup.h"

#include <cmath>

namespace ug::sim {

std::string LayerSetup::validate() const
{
    if (!geometry.isValid())
        return "layer geometry is invalid: " + std::to_string(geometry.width) + "x" +
               std::to_string(geometry.height) + " cells, " + std::to_string(geometry.widthMm) + "x" +
               std::to_string(geometry.heightMm) + " mm (1..65536 cells and at most 10000 mm a side)";
    const double ax = geometry.widthMm / geometry.width, ay = geometry.heightMm / geometry.height;
    if (std::abs(ax - ay) > 1e-6 * std::max(ax, ay))
        return "layer cells must be square: " + std::to_string(ax) + " x " + std::to_string(ay) + " mm";
    if (!paper)
        return "layer has no paper";
    if (!(paper->geometry() == geometry))
        return "layer paper geometry differs from the layer's";
    if (pigments.size() > std::size_t(kMaxPigmentSlots))
        return "layer has " + std::to_string(pigments.size()) + " pigments, at most " +
               std::to_string(kMaxPigmentSlots);
    for (std::size_t k = 0; k < pigments.size(); ++k) {
        const Pigment& p = pigments[k];
        for (int c = 0; c < 3; ++c)
            for (float v : {p.K[std::size_t(c)], p.S[std::size_t(c)]})
                if (!std::isfinite(v) || v < 0.0f || v > Pigment::kMaxKS)
                    return "pigment " + std::to_string(k) + " (" + p.name +
                           ") K and S must be in [0, 1e6], got " + std::to_string(v);
        if (!std::isfinite(p.density) || p.density < 0.0f || p.density > 1.0f)
            return "pigment " + std::to_string(k) + " (" + p.name + ") density must be in [0, 1], got " +
                   std::to_string(p.density);
        // Lifting divides by staining: below 0.01 the rate overflows float for long steps.
        if (!std::isfinite(p.staining) || p.staining < Pigment::kMinStaining ||
            p.staining > Pigment::kMaxStaining)
            return "pigment " + std::to_string(k) + " (" + p.name +
                   ") staining must be in [0.01, 100], got " + std::to_string(p.staining);
        if (!std::isfinite(p.granulation) || p.granulation < 0.0f || p.granulation > 1.0f)
            return "pigment " + std::to_string(k) + " (" + p.name + ") granulation must be in [0, 1], got " +
                   std::to_string(p.granulation);
    }
    if (mask && (mask->width() != geometry.width || mask->height() != geometry.height || mask->channels() < 1))
        return "layer mask size differs from the layer's";
    if (const std::string e = params.validate(); !e.empty())
        return e;
    return drying.validate();
}

LayerSetup LayerSetup::make(const CanvasGeometry& g, Medium m, Substrate s, std::uint32_t paperSeed,
                            std::vector<Pigment> pigments)
{
    LayerSetup l;
    l.geometry = g;
    l.paper = std::make_shared<Paper>(s, paperSeed, g);
    l.params = SimParams::forMedium(m);
    l.pigments = std::move(pigments);
    return l;
}

} // namespace ug::sim
