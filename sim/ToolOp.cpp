#include "ToolOp.h"

#include <algorithm>
#include <cmath>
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

bool ToolOp::limitsIntake() const
{
    return kind == ToolKind::Deposit && std::isfinite(maxWaterIntake);
}

double ToolOp::intakeScale(const ToolResult& r, double cellArea) const
{
    if (!limitsIntake())
        return 1.0;
    // Every flow of a Deposit is proportional to strength; the margin covers the float
    // rounding of the cells' amounts when the op runs again scaled.
    const double gain = (r.waterTaken - r.waterGiven) * cellArea;
    if (!(gain > maxWaterIntake))
        return 1.0;
    return std::max(0.0, maxWaterIntake / gain * (1.0 - 1e-4));
}

} // namespace ug::sim
