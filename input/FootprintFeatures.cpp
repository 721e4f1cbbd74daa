#include "FootprintFeatures.h"

#include "Footprint.h"

#include <algorithm>
#include <numbers>

namespace ug::input {

FootprintFeatures FootprintFeatures::fromFootprint(const Footprint& f)
{
    FootprintFeatures out;
    if (f.isEmpty())
        return out;
    // Cells at least half covered form the shape; its perimeter counts exposed cell edges,
    // corrected by pi/4 for the staircase of a grid outline.
    int cells = 0;
    int edges = 0;
    double weightSum = 0.0;
    int covered = 0;
    const auto inside = [&f](int x, int y) { return f.weight(x, y) >= 128; };
    for (int y = 0; y < f.height(); ++y) {
        for (int x = 0; x < f.width(); ++x) {
            const int w = f.weight(x, y);
            if (w > 0) {
                weightSum += w;
                ++covered;
            }
            if (!inside(x, y))
                continue;
            ++cells;
            edges += !inside(x - 1, y) + !inside(x + 1, y) + !inside(x, y - 1) + !inside(x, y + 1);
        }
    }
    out.areaMm2 = cells * f.cellMm() * f.cellMm();
    if (edges > 0) {
        const double perimeter = edges * f.cellMm() * std::numbers::pi / 4.0;
        out.roundness = std::min(1.0, 4.0 * std::numbers::pi * out.areaMm2 / (perimeter * perimeter));
    }
    out.softness = covered > 0 ? 1.0 - weightSum / (255.0 * covered) : 0.0;
    return out;
}

} // namespace ug::input
