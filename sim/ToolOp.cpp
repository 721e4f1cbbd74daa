#include "ToolOp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ug::sim {

namespace {
[[noreturn]] void fail(const char* field, double value, const char* want)
{
    std::ostringstream s;
    s << "tool operation " << field << " must be " << want << ", got " << value;
    throw std::invalid_argument(s.str());
}
void finite(const char* f, double v)
{
    if (!std::isfinite(v))
        fail(f, v, "finite");
}
void range(const char* f, double v, double lo, double hi, const char* want)
{
    if (!std::isfinite(v) || v < lo || v > hi)
        fail(f, v, want);
}
} // namespace

void ToolOp::validate(int pigmentSlots) const
{
    if (int(kind) < 0 || int(kind) >= kToolKindCount)
        fail("kind", double(int(kind)), "a known tool kind");
    finite("x", x);
    finite("y", y);
    range("vx", vx, -1e5, 1e5, "finite, |v| <= 1e5 mm/s");
    range("vy", vy, -1e5, 1e5, "finite, |v| <= 1e5 mm/s");
    range("radius", radius, 1e-6, 1e4, "in (0, 1e4] mm");
    range("hardness", hardness, 0.0, 1.0, "in [0, 1]");
    range("pressure", pressure, 0.0, 1.0, "in [0, 1]");
    range("tiltX", tiltX, -1.5, 1.5, "in [-1.5, 1.5] rad");
    range("tiltY", tiltY, -1.5, 1.5, "in [-1.5, 1.5] rad");
    range("pigment.amount", pigment.amount, 0.0, 1e4, "in [0, 1e4]");
    for (int k = 0; k < kMaxPigmentSlots; ++k) {
        const double w = pigment.weights[std::size_t(k)];
        // Relative weights: bounded so that their sum and amount * weight stay far from the
        // float range (3e38 in one slot gave Inf pigment, two such slots NaN).
        if (!std::isfinite(w) || w < 0.0 || w > 1e4)
            fail("pigment.weights", w, "in [0, 1e4]");
        if (w > 0.0 && k >= pigmentSlots && pigment.amount > 0.0) {
            std::ostringstream s;
            s << "tool operation pigment.weights names slot " << k << " but the layer has " << pigmentSlots
              << " slots";
            throw std::invalid_argument(s.str());
        }
    }
    range("water", water, 0.0, 1e4, "in [0, 1e4] mm");
    range("strength", strength, 0.0, 1.0, "in [0, 1]");
    range("dt", dt, 0.0, 1e4, "in [0, 1e4] s");
    range("drybrush", drybrush, 0.0, 1.0, "in [0, 1]");
    if (!(maxWaterIntake >= 0.0))
        fail("maxWaterIntake", maxWaterIntake, "non-negative (infinity: no limit)");
    if (!footprint.isEmpty() || footprint.width != 0 || footprint.height != 0) {
        if (footprint.width <= 0 || footprint.height <= 0 ||
            std::size_t(footprint.width) * std::size_t(footprint.height) != footprint.values.size())
            fail("footprint.values size", double(footprint.values.size()), "width * height");
        range("footprint.cellMm", footprint.cellMm, 1e-6, 1e4, "in (0, 1e4] mm");
        if (double(footprint.width) * double(footprint.height) > 4.0e6)
            fail("footprint size", double(footprint.width) * double(footprint.height), "at most 4e6 samples");
        for (float v : footprint.values)
            if (!std::isfinite(v) || v < 0.0f || v > 1.0f)
                fail("footprint value", v, "in [0, 1]");
    }
}

double strokeSpacingMm(const ToolOp& op, double cellMm)
{
    const double reach = op.footprint.isEmpty()
                             ? op.radius
                             : 0.5 * std::max(op.footprint.width, op.footprint.height) * op.footprint.cellMm;
    return std::max(cellMm, kStrokeSpacing * reach);
}

double contactExposure(const ToolOp& op, double cellMm)
{
    const double speed = std::hypot(op.vx, op.vy);
    return op.dt * std::max(1.0 / kToolRateSeconds, speed / strokeSpacingMm(op, cellMm));
}

bool ToolOp::limitsIntake() const
{
    return kind == ToolKind::Deposit && std::isfinite(maxWaterIntake);
}

IntakeSearch::IntakeSearch(const ToolOp& op, double cellAreaMm2)
    : m_limit(op.limitsIntake() ? op.maxWaterIntake : std::numeric_limits<double>::infinity()),
      m_cellArea(cellAreaMm2)
{
}

bool IntakeSearch::next(const ToolResult& r, double& strength)
{
    ++m_runs;
    const double gain = (r.waterTaken - r.waterGiven) * m_cellArea;
    const bool within = !(gain > m_limit);
    if (m_final || (within && m_runs == 1))
        return false; // the op within its limit as it is, or the search's fallback
    if (within && gain >= m_limit * (1.0 - 1e-3))
        return false;
    if (!(m_limit > 0.0) || m_runs >= kMaxRuns) {
        if (within)
            return false;
        strength = m_lo; // no room at all, or out of runs: the best run within the limit
        m_final = true;
        return true;
    }
    // Illinois regula falsi on gain - target, aimed a little inside the limit so that the float
    // rounding of a run cannot tip it over: when one end is kept twice in a row, its value is
    // halved (a cell's fraction 1 - (1 - s f)^e is convex in the strength s for e < 1 and concave
    // for e > 1, so plain regula falsi creeps from one side).
    const double target = m_limit * (1.0 - 5e-4);
    if (m_runs == 1)
        m_loGain = -target; // strength 0 gains nothing
    if (within) {
        m_lo = strength;
        m_loGain = gain - target;
        if (m_side < 0)
            m_hiGain *= 0.5;
        m_side = -1;
    } else {
        m_hi = strength;
        m_hiGain = gain - target;
        if (m_side > 0)
            m_loGain *= 0.5;
        m_side = 1;
    }
    const double t = -m_loGain / (m_hiGain - m_loGain);
    strength = m_lo + (m_hi - m_lo) * std::clamp(std::isfinite(t) ? t : 0.5, 0.0, 1.0);
    return true;
}

} // namespace ug::sim
