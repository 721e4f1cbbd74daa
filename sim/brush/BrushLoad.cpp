#include "BrushLoad.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ug::sim::brush {

namespace {
// A share of a full load: refused outside [0, 1] (it used to be clamped, NaN to 0).
double share(const char* what, double v)
{
    if (!(v >= 0.0 && v <= 1.0)) {
        std::ostringstream s;
        s << "brush " << what << " must be in [0, 1] of a full load, got " << v;
        throw std::invalid_argument(s.str());
    }
    return v;
}
// One op may hand over at most this share of what the brush holds (the stepper's bilinear
// resampling of the footprint can cover a little more area than the footprint's own sum).
constexpr double kMaxShare = 0.9;
} // namespace

BrushLoad::BrushLoad(double capacityMm3) : m_capacity(capacityMm3)
{
    if (!std::isfinite(capacityMm3) || capacityMm3 <= 0.0) {
        std::ostringstream s;
        s << "brush capacity must be positive and finite, got " << capacityMm3 << " mm^3";
        throw std::invalid_argument(s.str());
    }
}

double BrushLoad::capacityFor(const BrushPreset& p)
{
    // Elliptic bundle, width and thickness following the taper profile; at least a trace.
    const int n = 64;
    double volume = 0.0;
    for (int k = 0; k < n; ++k) {
        const double s = (k + 0.5) / n;
        const double prof = std::max(0.05, 1.0 - p.taper * std::pow(s, p.tipShape));
        const double thin = std::min(1.0, prof) * (1.0 - p.chisel * s);
        volume += 0.25 * 3.14159265358979323846 * p.widthMm * p.thicknessMm * prof * thin * p.lengthMm / n;
    }
    return std::max(1e-6, volume * p.capacity);
}

double BrushLoad::totalPigment() const
{
    double s = 0.0;
    for (double v : m_pigment)
        s += v;
    return s;
}

void BrushLoad::reload(int slot, double load, double water)
{
    share("water", water);
    share("pigment load", load);
    if (slot < -1 || slot >= kMaxPigmentSlots)
        addPigment(slot, load); // throws, naming the slot
    m_pigment.fill(0.0);
    m_water = water * m_capacity;
    addPigment(slot, load);
}

void BrushLoad::addPigment(int slot, double load)
{
    if (slot < -1 || slot >= kMaxPigmentSlots) {
        std::ostringstream s;
        s << "brush pigment slot must be -1 (none) or 0.." << kMaxPigmentSlots - 1 << ", got " << slot;
        throw std::invalid_argument(s.str());
    }
    share("pigment load", load);
    if (slot == -1)
        return;
    m_pigment[std::size_t(slot)] += load * pigmentCapacity();
}

void BrushLoad::clean(double water)
{
    share("water", water);
    m_pigment.fill(0.0);
    m_water = water * m_capacity;
}

BrushLoad BrushLoad::resized(double capacityMm3) const
{
    BrushLoad b(capacityMm3);
    // What runs off leaves the brush as the paint it holds: water and pigment in proportion.
    const double keepWater = m_water > b.m_capacity ? b.m_capacity / m_water : 1.0;
    const double total = totalPigment() * keepWater;
    const double keepPigment = keepWater * (total > b.pigmentCapacity() ? b.pigmentCapacity() / total : 1.0);
    b.m_water = m_water > b.m_capacity ? b.m_capacity : m_water;
    for (std::size_t k = 0; k < m_pigment.size(); ++k)
        b.m_pigment[k] = m_pigment[k] * keepPigment;
    return b;
}

bool BrushLoad::restore(double water, const std::array<double, kMaxPigmentSlots>& pigment)
{
    if (!std::isfinite(water) || water < 0.0 || water > m_capacity * (1.0 + 1e-9))
        return false;
    for (double p : pigment)
        if (!std::isfinite(p) || p < 0.0)
            return false;
    m_water = water;
    m_pigment = pigment;
    return true;
}

void BrushLoad::fill(ToolOp& op, double area) const
{
    if (!(area >= 0.0 && area <= 1e12)) {
        std::ostringstream s;
        s << "brush footprint area must be finite and non-negative, got " << area << " mm^2";
        throw std::invalid_argument(s.str());
    }
    const double wet = m_water / m_capacity;
    op.water = std::min(1e4, kFullWaterMm * wet);
    const double total = totalPigment();
    op.pigment = PigmentLoad{};
    if (total > 0.0) {
        for (int k = 0; k < kMaxPigmentSlots; ++k)
            op.pigment.weights[std::size_t(k)] = float(m_pigment[std::size_t(k)] / total);
        op.pigment.amount = float(std::min(1e4, total / pigmentCapacity()));
    }
    // The op gives at most target x weight over the footprint; both the water and each
    // pigment's target are proportional to what the brush holds, so one bound covers all.
    const double reach = kFullWaterMm * area * op.pressure * op.strength;
    if (reach > kMaxShare * m_capacity)
        op.strength *= kMaxShare * m_capacity / reach;
    // And it takes no more water than it has room for: the stepper leaves the rest.
    op.maxWaterIntake = std::max(0.0, m_capacity - m_water);
}

void BrushLoad::apply(const ToolResult& r, double cellArea)
{
    m_water = std::max(0.0, m_water + (r.waterTaken - r.waterGiven) * cellArea);
    for (int k = 0; k < kMaxPigmentSlots; ++k) {
        double& p = m_pigment[std::size_t(k)];
        p = std::max(0.0, p + (r.pigmentTaken[std::size_t(k)] - r.pigmentGiven[std::size_t(k)]) * cellArea);
    }
}

} // namespace ug::sim::brush
