#pragma once
// Small helpers shared by the sim test suites: setups, strokes and measurements.
#include <sim/CanvasState.h>
#include <sim/CurtisPalette.h>
#include <sim/LayerSetup.h>
#include <sim/Stepper.h>
#include <sim/ToolOp.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ug::sim::test {

inline Pigment curtis(const char* name)
{
    const Pigment* p = CurtisPalette::find(name);
    return p ? *p : Pigment{};
}

inline LayerSetup setup(int cells, double mm, Medium m, Substrate s, std::vector<Pigment> pigments,
                        std::uint32_t seed = 7)
{
    CanvasGeometry g{cells, cells, mm, mm};
    return LayerSetup::make(g, m, s, seed, std::move(pigments));
}

inline ToolOp deposit(double x, double y, double radius, double water, int slot, float amount)
{
    ToolOp op;
    op.kind = ToolKind::Deposit;
    op.x = x;
    op.y = y;
    op.radius = radius;
    op.hardness = 0.7;
    op.water = water;
    if (slot >= 0) {
        op.pigment.weights[std::size_t(slot)] = 1.0f;
        op.pigment.amount = amount;
    }
    op.dt = kToolRateSeconds; // held still: one application of its strength (contactExposure)
    return op;
}

inline ToolOp pushOp(double x, double y, double vx, double vy, double radius, double dt)
{
    ToolOp op;
    op.kind = ToolKind::Push;
    op.x = x;
    op.y = y;
    op.vx = vx;
    op.vy = vy;
    op.radius = radius;
    op.hardness = 0.6;
    op.dt = dt;
    return op;
}

inline double pigmentAt(const CanvasState& s, int slot, int x, int y)
{
    return double(s.grid().at(CanvasState::suspendedChannel(slot), x, y)) +
           double(s.grid().at(CanvasState::depositedChannel(slot), x, y));
}

// Sum of f(x, y) over cells whose centre lies within [r0, r1) mm of (cx, cy), and the count.
inline std::pair<double, int> ring(const CanvasState& s, double cellMm, double cx, double cy, double r0, double r1,
                                   const std::function<double(int, int)>& f)
{
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < s.height(); ++y)
        for (int x = 0; x < s.width(); ++x) {
            const double dx = (x + 0.5) * cellMm - cx, dy = (y + 0.5) * cellMm - cy;
            const double r = std::sqrt(dx * dx + dy * dy);
            if (r >= r0 && r < r1) {
                sum += f(x, y);
                ++n;
            }
        }
    return {sum, n};
}

// Radius (mm) holding `fraction` of the total of f around (cx, cy): a measure of spread.
inline double spreadRadius(const CanvasState& s, double cellMm, double cx, double cy,
                           const std::function<double(int, int)>& f)
{
    double m0 = 0.0, m2 = 0.0;
    for (int y = 0; y < s.height(); ++y)
        for (int x = 0; x < s.width(); ++x) {
            const double v = f(x, y);
            const double dx = (x + 0.5) * cellMm - cx, dy = (y + 0.5) * cellMm - cy;
            m0 += v;
            m2 += v * (dx * dx + dy * dy);
        }
    return m0 > 0.0 ? std::sqrt(m2 / m0) : 0.0;
}

inline bool allFinite(const CanvasState& s, double* minValue = nullptr)
{
    double mn = 0.0;
    bool ok = true;
    for (int c = 0; c < s.channelCount(); ++c) {
        const bool signedChannel = c == int(Channel::VelocityU) || c == int(Channel::VelocityV) ||
                                   c == int(Channel::Pressure);
        for (int t = 0; t < s.grid().tileCount(); ++t) {
            const float* p = s.grid().plane(t, c);
            for (int i = 0; i < kTileCells; ++i) {
                if (!std::isfinite(p[i]))
                    ok = false;
                if (!signedChannel)
                    mn = std::min(mn, double(p[i]));
            }
        }
    }
    if (minValue)
        *minValue = mn;
    return ok;
}

// Steps until the surface and paper water are gone (or maxSteps).
inline int stepUntilDry(Stepper& st, double dt, int maxSteps)
{
    for (int i = 0; i < maxSteps; ++i) {
        st.step(dt);
        const CanvasState s = st.state();
        if (s.total(Channel::Water) <= 0.0 && s.total(Channel::Capillary) <= 0.0)
            return i + 1;
    }
    return maxSteps;
}

} // namespace ug::sim::test
