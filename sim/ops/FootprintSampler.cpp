#include "FootprintSampler.h"

#include <algorithm>
#include <cmath>

namespace ug::sim::ops {

FootprintSampler::FootprintSampler(const ToolOp& op, double centreX, double centreY)
    : m_op(op), m_cx(centreX), m_cy(centreY)
{
    if (!op.footprint.isEmpty()) {
        const double hw = 0.5 * op.footprint.width * op.footprint.cellMm;
        const double hh = 0.5 * op.footprint.height * op.footprint.cellMm;
        m_extent = std::sqrt(hw * hw + hh * hh);
        // Bilinear samples reach half a footprint cell past the mask's edge.
        m_support = std::sqrt((hw + op.footprint.cellMm) * (hw + op.footprint.cellMm) +
                              (hh + op.footprint.cellMm) * (hh + op.footprint.cellMm));
        return;
    }
    const double tilt = std::sqrt(op.tiltX * op.tiltX + op.tiltY * op.tiltY);
    if (tilt > 1e-6) {
        m_tiltCos = op.tiltX / tilt;
        m_tiltSin = op.tiltY / tilt;
        m_stretch = 1.0 / std::cos(std::min(tilt, 1.3));
    }
    m_extent = op.radius * m_stretch;
    // The disc's weight is 0 from r >= 1, |(dx, dy)| >= radius * stretch; 1% for rounding.
    m_support = 1.01 * m_extent;
}

float FootprintSampler::weight(double xMm, double yMm) const
{
    const double dx = xMm - m_cx, dy = yMm - m_cy;
    const Footprint& f = m_op.footprint;
    if (!f.isEmpty()) {
        // Bilinear, sample (i, j) at centre offset ((i + 0.5) - width/2) * cellMm.
        const double u = dx / f.cellMm + 0.5 * f.width - 0.5;
        const double v = dy / f.cellMm + 0.5 * f.height - 0.5;
        // Past the samples' bilinear reach the weight is 0 (and fu, fv might not fit an int).
        if (!(u > -1.0 && v > -1.0 && u < double(f.width) && v < double(f.height)))
            return 0.0f;
        const double fu = std::floor(u), fv = std::floor(v);
        const int i = int(fu), j = int(fv);
        const double tu = u - fu, tv = v - fv;
        auto s = [&](int a, int b) -> double {
            if (a < 0 || b < 0 || a >= f.width || b >= f.height)
                return 0.0;
            return f.values[std::size_t(b) * std::size_t(f.width) + std::size_t(a)];
        };
        const double top = s(i, j) + (s(i + 1, j) - s(i, j)) * tu;
        const double bot = s(i, j + 1) + (s(i + 1, j + 1) - s(i, j + 1)) * tu;
        return float(std::clamp(top + (bot - top) * tv, 0.0, 1.0));
    }
    // Along the tilt direction the disc is stretched by 1 / cos(tilt).
    const double along = (dx * m_tiltCos + dy * m_tiltSin) / m_stretch;
    const double across = -dx * m_tiltSin + dy * m_tiltCos;
    const double r = std::sqrt(along * along + across * across) / m_op.radius;
    if (r >= 1.0)
        return 0.0f;
    const double hard = std::min(m_op.hardness, 0.999);
    if (r <= hard)
        return 1.0f;
    const double t = (r - hard) / (1.0 - hard);
    return float(1.0 - t * t * (3.0 - 2.0 * t));
}

float toolTexture(std::uint32_t seed, double xMm, double yMm, double featureMm)
{
    auto hash = [](std::int32_t x, std::int32_t y, std::uint32_t s) {
        std::uint32_t h = s * 0x9E3779B9u ^ std::uint32_t(x) * 0x85EBCA6Bu ^ std::uint32_t(y) * 0xC2B2AE35u;
        h ^= h >> 16;
        h *= 0x7FEB352Du;
        h ^= h >> 15;
        h *= 0x846CA68Bu;
        h ^= h >> 16;
        return double(h >> 8) * (1.0 / 16777216.0);
    };
    const double u = xMm / featureMm, v = yMm / featureMm;
    const double fu = std::floor(u), fv = std::floor(v);
    const auto i = std::int32_t(fu), j = std::int32_t(fv);
    double tu = u - fu, tv = v - fv;
    tu = tu * tu * (3.0 - 2.0 * tu);
    tv = tv * tv * (3.0 - 2.0 * tv);
    const double a = hash(i, j, seed), b = hash(i + 1, j, seed), c = hash(i, j + 1, seed), d = hash(i + 1, j + 1, seed);
    return float((a + (b - a) * tu) + ((c + (d - c) * tu) - (a + (b - a) * tu)) * tv);
}

} // namespace ug::sim::ops
