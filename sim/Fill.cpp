#include "Fill.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ug::sim {

namespace {
std::uint32_t mix(std::uint32_t h)
{
    h ^= h >> 16;
    h *= 0x7FEB352Du;
    h ^= h >> 15;
    h *= 0x846CA68Bu;
    h ^= h >> 16;
    return h;
}
double unit(std::uint32_t seed, std::uint32_t i)
{
    return double(mix(seed * 0x9E3779B9u + i * 0x85EBCA6Bu + 0x1234u) >> 8) / 16777216.0;
}
struct Shape
{
    double x0, y0, x1, y1; // segment (a blob when both ends coincide), mm
    double radius;         // mm
    int slot;
    float pigment, water, volume, settled;
};
} // namespace

void fillDemoPaint(CanvasState& state, const CanvasGeometry& geometry, std::uint32_t seed)
{
    if (state.isNull() || state.width() != geometry.width || state.height() != geometry.height ||
        !geometry.isValid())
        throw std::invalid_argument("fillDemoPaint: state and geometry sizes differ");
    const double Wm = geometry.widthMm, Hm = geometry.heightMm, minDim = std::min(Wm, Hm);
    const int slots = state.pigmentSlots();
    std::vector<Shape> shapes;
    std::uint32_t n = 0;
    const int count = std::max(3, 2 * std::max(1, slots));
    for (int i = 0; i < count; ++i) {
        Shape s;
        s.x0 = Wm * (0.1 + 0.8 * unit(seed, n++));
        s.y0 = Hm * (0.1 + 0.8 * unit(seed, n++));
        const bool stroke = i % 2 == 1;
        const double ang = 6.2831853 * unit(seed, n++), len = stroke ? minDim * (0.2 + 0.3 * unit(seed, n++)) : 0.0;
        s.x1 = std::clamp(s.x0 + len * std::cos(ang), 0.0, Wm);
        s.y1 = std::clamp(s.y0 + len * std::sin(ang), 0.0, Hm);
        s.radius = minDim * (stroke ? 0.02 + 0.03 * unit(seed, n++) : 0.06 + 0.08 * unit(seed, n++));
        s.slot = slots > 0 ? i % slots : -1;
        s.pigment = float(0.3 + 0.7 * unit(seed, n++));
        s.water = float(0.1 + 0.2 * unit(seed, n++));
        s.volume = float(0.2 + 0.6 * unit(seed, n++));
        s.settled = float(0.5 * unit(seed, n++));
        shapes.push_back(s);
    }
    const double dx = geometry.cellSizeMm();
    TiledGrid& g = state.grid();
    for (const Shape& s : shapes) {
        const double ext = s.radius;
        const int cx0 = std::max(0, int((std::min(s.x0, s.x1) - ext) / dx));
        const int cx1 = std::min(geometry.width - 1, int((std::max(s.x0, s.x1) + ext) / dx) + 1);
        const int cy0 = std::max(0, int((std::min(s.y0, s.y1) - ext) / dx));
        const int cy1 = std::min(geometry.height - 1, int((std::max(s.y0, s.y1) + ext) / dx) + 1);
        const double sx = s.x1 - s.x0, sy = s.y1 - s.y0, sl = sx * sx + sy * sy;
        for (int ty = cy0 / kTileSize; ty <= cy1 / kTileSize; ++ty)
            for (int tx = cx0 / kTileSize; tx <= cx1 / kTileSize; ++tx) {
                const int tile = g.tileIndex(tx, ty);
                float* w = g.mutablePlane(tile, int(Channel::Water));
                float* pv = g.mutablePlane(tile, int(Channel::PaintVolume));
                float* wet = g.mutablePlane(tile, int(Channel::Wetness));
                float* gs = s.slot >= 0 ? g.mutablePlane(tile, CanvasState::suspendedChannel(s.slot)) : nullptr;
                float* gd = s.slot >= 0 ? g.mutablePlane(tile, CanvasState::depositedChannel(s.slot)) : nullptr;
                const int ly0 = std::max(0, cy0 - ty * kTileSize), ly1 = std::min(kTileSize - 1, cy1 - ty * kTileSize);
                const int lx0 = std::max(0, cx0 - tx * kTileSize), lx1 = std::min(kTileSize - 1, cx1 - tx * kTileSize);
                for (int ly = ly0; ly <= ly1; ++ly)
                    for (int lx = lx0; lx <= lx1; ++lx) {
                        const int gx = tx * kTileSize + lx, gy = ty * kTileSize + ly;
                        if (gx >= geometry.width || gy >= geometry.height)
                            continue;
                        const double px = (gx + 0.5) * dx, py = (gy + 0.5) * dx;
                        double t = sl > 0.0 ? ((px - s.x0) * sx + (py - s.y0) * sy) / sl : 0.0;
                        t = std::clamp(t, 0.0, 1.0);
                        const double ddx = px - (s.x0 + t * sx), ddy = py - (s.y0 + t * sy);
                        const double r = std::sqrt(ddx * ddx + ddy * ddy) / s.radius;
                        if (r >= 1.0)
                            continue;
                        const float f = float(1.0 - r * r * (3.0 - 2.0 * r)) ;
                        const int i = ly * kTileSize + lx;
                        w[i] = std::max(w[i], s.water * f);
                        pv[i] += s.volume * f * 0.2f;
                        wet[i] = std::max(wet[i], f > 0.05f ? 1.0f : 0.0f);
                        if (gs) {
                            gs[i] += s.pigment * f * (1.0f - s.settled);
                            gd[i] += s.pigment * f * s.settled;
                        }
                    }
            }
    }
    g.compact();
}

} // namespace ug::sim
