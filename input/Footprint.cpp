#include "Footprint.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ug::input {

Footprint::Footprint(QPointF originMm, double cellMm, int width, int height)
    : m_originMm(originMm)
    , m_cellMm(cellMm)
    , m_width(std::max(0, width))
    , m_height(std::max(0, height))
    , m_weights(qsizetype(m_width) * m_height, '\0')
{
}

quint8 Footprint::weight(int x, int y) const
{
    if (x < 0 || y < 0 || x >= m_width || y >= m_height)
        return 0;
    return quint8(m_weights.at(qsizetype(y) * m_width + x));
}

void Footprint::setWeight(int x, int y, quint8 weight)
{
    if (x < 0 || y < 0 || x >= m_width || y >= m_height)
        return;
    m_weights[qsizetype(y) * m_width + x] = char(weight);
}

bool Footprint::setWeights(const QByteArray& weights)
{
    if (weights.size() != qsizetype(m_width) * m_height)
        return false;
    m_weights = weights;
    return true;
}

double Footprint::areaMm2() const
{
    double sum = 0.0;
    for (char c : m_weights)
        sum += quint8(c);
    return sum / 255.0 * m_cellMm * m_cellMm;
}

int Footprint::coveredCells() const
{
    return int(std::count_if(m_weights.cbegin(), m_weights.cend(), [](char c) { return c != 0; }));
}

Footprint Footprint::ellipse(QPointF centreMm, double diameterXMm, double diameterYMm, double rotationDeg,
                             double cellMm)
{
    if (!(cellMm > 0.0) || !(diameterXMm > 0.0) || !(diameterYMm > 0.0))
        return {};
    const double rx = diameterXMm / 2.0;
    const double ry = diameterYMm / 2.0;
    // A mask holds at most 255 cells a side: a large ellipse on a fine grid gets coarser
    // cells rather than being cut to a square in its middle.
    cellMm = std::max(cellMm, 2.0 * std::max(rx, ry) / 253.0);
    const double reach = std::max(rx, ry) + cellMm;
    const int cells = std::min(255, int(std::ceil(2.0 * reach / cellMm)));
    const QPointF origin(centreMm.x() - cells * cellMm / 2.0, centreMm.y() - cells * cellMm / 2.0);
    Footprint f(origin, cellMm, cells, cells);
    const double a = rotationDeg * std::numbers::pi / 180.0;
    const double ca = std::cos(a);
    const double sa = std::sin(a);
    for (int y = 0; y < cells; ++y) {
        for (int x = 0; x < cells; ++x) {
            const double px = origin.x() + (x + 0.5) * cellMm - centreMm.x();
            const double py = origin.y() + (y + 0.5) * cellMm - centreMm.y();
            const double u = (px * ca + py * sa) / rx;
            const double v = (-px * sa + py * ca) / ry;
            // Signed distance to the edge in mm, approximately; a one-cell ramp antialiases it.
            const double r = std::sqrt(u * u + v * v);
            const double edgeMm = (1.0 - r) * std::min(rx, ry);
            const double w = std::clamp(edgeMm / cellMm + 0.5, 0.0, 1.0);
            f.setWeight(x, y, quint8(std::lround(w * 255.0)));
        }
    }
    return f;
}

bool operator==(const Footprint& a, const Footprint& b)
{
    // Exact comparison (QPointF's == is fuzzy): replay must be bit-identical.
    return a.m_originMm.x() == b.m_originMm.x() && a.m_originMm.y() == b.m_originMm.y() && a.m_cellMm == b.m_cellMm && a.m_width == b.m_width
        && a.m_height == b.m_height && a.m_weights == b.m_weights;
}

} // namespace ug::input
