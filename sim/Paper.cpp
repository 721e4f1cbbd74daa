#include "Paper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ug::sim {

namespace {

std::uint32_t hash3(std::int32_t x, std::int32_t y, std::uint32_t seed)
{
    std::uint32_t h = seed * 0x9E3779B9u ^ std::uint32_t(x) * 0x85EBCA6Bu ^ std::uint32_t(y) * 0xC2B2AE35u;
    h ^= h >> 16;
    h *= 0x7FEB352Du;
    h ^= h >> 15;
    h *= 0x846CA68Bu;
    h ^= h >> 16;
    return h;
}

double lattice(std::int32_t x, std::int32_t y, std::uint32_t seed)
{
    return double(hash3(x, y, seed) >> 8) * (1.0 / 16777216.0);
}

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// Value noise in [0, 1] with a feature every `cell` units.
double valueNoise(double x, double y, std::uint32_t seed)
{
    const double fx = std::floor(x), fy = std::floor(y);
    const auto ix = std::int32_t(fx), iy = std::int32_t(fy);
    const double tx = fade(x - fx), ty = fade(y - fy);
    const double a = lattice(ix, iy, seed), b = lattice(ix + 1, iy, seed);
    const double c = lattice(ix, iy + 1, seed), d = lattice(ix + 1, iy + 1, seed);
    return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

struct Texture
{
    double featureMm;  // size of the largest grain feature
    double contrast;   // spread of heights around 0.5
    double fibre;      // weight of stretched fibre noise
    double absorbency; // mean absorbency
    double absorbVar;  // its variation
};

Texture textureOf(Substrate s)
{
    switch (s) {
    case Substrate::Glass: return {1.0, 0.0, 0.0, 0.0, 0.0};
    case Substrate::HotPress: return {0.25, 0.35, 0.15, 0.6, 0.15};
    case Substrate::ColdPress: return {0.7, 0.9, 0.25, 0.8, 0.25};
    case Substrate::Rough: return {1.4, 1.1, 0.3, 0.9, 0.3};
    }
    return {1.0, 0.0, 0.0, 0.0, 0.0};
}

double fractal(double x, double y, std::uint32_t seed, int octaves)
{
    double sum = 0.0, amp = 0.5, norm = 0.0, f = 1.0;
    for (int o = 0; o < octaves; ++o) {
        sum += amp * valueNoise(x * f, y * f, seed + 101u * std::uint32_t(o));
        norm += amp;
        amp *= 0.5;
        f *= 2.03;
    }
    return sum / norm;
}

} // namespace

float Paper::sampleHeight(Substrate s, std::uint32_t seed, double xMm, double yMm)
{
    const Texture t = textureOf(s);
    if (t.contrast == 0.0)
        return 0.5f;
    const double u = xMm / t.featureMm, v = yMm / t.featureMm;
    double n = fractal(u, v, seed, 3);
    // Fibres: noise stretched along two directions, laid over the grain.
    const double fib = 0.5 * (valueNoise(u * 3.0, v * 0.4, seed ^ 0xA5A5u) + valueNoise(u * 0.4, v * 3.0, seed ^ 0x5A5Au));
    n = (1.0 - t.fibre) * n + t.fibre * fib;
    // Fractal value noise clusters around 0.5 with std ~0.12: stretch to the substrate's spread.
    const double h = 0.5 + (n - 0.5) * 3.2 * t.contrast;
    return float(std::clamp(h, 0.0, 1.0));
}

float Paper::sampleAbsorbency(Substrate s, std::uint32_t seed, double xMm, double yMm)
{
    const Texture t = textureOf(s);
    if (t.absorbency == 0.0)
        return 0.0f;
    const double n = fractal(xMm / (2.0 * t.featureMm), yMm / (2.0 * t.featureMm), seed ^ 0x1234567u, 2);
    return float(std::clamp(t.absorbency + (n - 0.5) * 2.0 * t.absorbVar, 0.0, 1.0));
}

double Paper::reliefMm() const
{
    switch (m_substrate) {
    case Substrate::Glass: return 0.0;
    case Substrate::HotPress: return 0.005;
    case Substrate::ColdPress: return 0.02;
    case Substrate::Rough: return 0.04;
    }
    return 0.0;
}

double Paper::whiteness() const
{
    return isGlass() ? 1.0 : 0.88;
}

Paper::Paper(Substrate substrate, std::uint32_t seed, const CanvasGeometry& geometry)
    : m_substrate(substrate), m_seed(seed), m_geometry(geometry)
{
    if (!geometry.isValid())
        throw std::invalid_argument(
            "paper geometry is invalid: " + std::to_string(geometry.width) + "x" +
            std::to_string(geometry.height) + " cells, " + std::to_string(geometry.widthMm) + "x" +
            std::to_string(geometry.heightMm) + " mm (1..65536 cells and at most 10000 mm a side)");
    if (int(substrate) < 0 || int(substrate) >= kSubstrateCount)
        throw std::invalid_argument("paper substrate is unknown: " + std::to_string(int(substrate)));
    m_grid = TiledGrid(geometry.width, geometry.height, ChannelCount);
    const double sx = geometry.widthMm / geometry.width, sy = geometry.heightMm / geometry.height;
    for (int tile = 0; tile < m_grid.tileCount(); ++tile) {
        const int x0 = (tile % m_grid.tilesX()) * kTileSize, y0 = (tile / m_grid.tilesX()) * kTileSize;
        const int w = m_grid.tileWidth(tile), h = m_grid.tileHeight(tile);
        float* hp = m_grid.mutablePlane(tile, Height);
        float* ap = isGlass() ? nullptr : m_grid.mutablePlane(tile, Absorbency);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double mx = (x0 + x + 0.5) * sx, my = (y0 + y + 0.5) * sy;
                hp[y * kTileSize + x] = sampleHeight(substrate, seed, mx, my);
                if (ap)
                    ap[y * kTileSize + x] = sampleAbsorbency(substrate, seed, mx, my);
            }
    }
    // In the order of the kernels' sums (left, right, up, down), neighbours outside the grid
    // left out as the kernels leave out closed cells. Row by row from the tiles' planes (a
    // lookup per cell cost 0.85 s at 2048^2).
    const int W = geometry.width, H = geometry.height;
    std::vector<float> rows[3];
    auto fetch = [&](int y, std::vector<float>& row) {
        row.resize(std::size_t(W));
        const int ty = y / kTileSize;
        for (int tx = 0; tx < m_grid.tilesX(); ++tx) {
            const int tile = m_grid.tileIndex(tx, ty);
            const float* src = m_grid.plane(tile, Height) + std::size_t(y % kTileSize) * kTileSize;
            std::copy(src, src + m_grid.tileWidth(tile), row.begin() + std::ptrdiff_t(tx) * kTileSize);
        }
    };
    float most = 0.0f;
    fetch(0, rows[1]);
    for (int y = 0; y < H; ++y) {
        if (y + 1 < H)
            fetch(y + 1, rows[2]);
        const std::vector<float>& up = rows[0];
        const std::vector<float>& row = rows[1];
        const std::vector<float>& dn = rows[2];
        for (int x = 0; x < W; ++x) {
            const float h = row[std::size_t(x)];
            const float l = x > 0 ? std::max(0.0f, h - row[std::size_t(x) - 1]) : 0.0f;
            const float r = x + 1 < W ? std::max(0.0f, h - row[std::size_t(x) + 1]) : 0.0f;
            const float u = y > 0 ? std::max(0.0f, h - up[std::size_t(x)]) : 0.0f;
            const float d = y + 1 < H ? std::max(0.0f, h - dn[std::size_t(x)]) : 0.0f;
            most = std::max(most, ((l + r) + u) + d);
        }
        std::swap(rows[0], rows[1]);
        std::swap(rows[1], rows[2]);
    }
    m_maxDownhillSum = most;
}

} // namespace ug::sim
