#include "SimParams.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ug::sim {

SimParams SimParams::forMedium(Medium m)
{
    SimParams p;
    p.medium = m;
    switch (m) {
    case Medium::Watercolour:
        break;
    case Medium::Gouache:
        // Body: thicker, slower film; opaque by white filler; little flow, few dark edges.
        p.gravity = 100.0;
        p.drag = 150.0;
        p.viscosity = 2.0;
        p.maxSpeed = 10.0;
        p.edgeDarkening = 2.0;
        p.edgeEvaporation = 0.5;
        p.depositRate = 40.0;
        p.fullWater = 0.1;
        p.pigmentDiffusion = 0.05;
        p.evaporation = 0.003;
        p.depositMobility = 0.6;
        p.fillerScattering = 1.5;
        p.fillerAbsorption = 0.02;
        break;
    case Medium::Impasto:
        p.fluid = false;
        p.paintDryTime = 3600.0;
        p.depositMobility = 0.0; // dried pigment stays; the wet paint carries its own
        p.volumeMobility = 1.0;
        p.momentumTransfer = 0.0;
        p.fillerScattering = 0.5;
        p.fillerAbsorption = 0.01;
        p.absorption = 0.0;
        p.evaporation = 0.0;
        p.capillaryEvaporation = 0.0;
        break;
    case Medium::Pastel:
        p.fluid = false;
        p.dryMedium = true;
        p.depositMobility = 1.0;
        p.momentumTransfer = 0.0;
        p.dryAmount = 1.0;
        p.grainSoftness = 0.2;
        p.toothCapacity = 0.6;
        p.fillerScattering = 0.8;
        p.fillerAbsorption = 0.01;
        break;
    case Medium::Pencil:
        p.fluid = false;
        p.dryMedium = true;
        p.depositMobility = 0.5;
        p.momentumTransfer = 0.0;
        p.dryAmount = 0.3;
        p.grainSoftness = 0.08;
        p.toothCapacity = 0.25;
        break;
    }
    return p;
}

namespace {
struct Checker
{
    std::string error;
    void range(const char* name, double v, double lo, double hi)
    {
        if (!error.empty())
            return;
        if (!std::isfinite(v) || v < lo || v > hi) {
            std::ostringstream s;
            s << "parameter " << name << " must be in [" << lo << ", " << hi << "], got " << v;
            error = s.str();
        }
    }
    void irange(const char* name, int v, int lo, int hi)
    {
        if (!error.empty())
            return;
        if (v < lo || v > hi)
            error = std::string("parameter ") + name + " must be in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "], got " + std::to_string(v);
    }
};
} // namespace

std::string SimParams::validate() const
{
    Checker c;
    if (int(medium) < 0 || int(medium) >= kMediumCount)
        return "parameter medium is not a known medium: " + std::to_string(int(medium));
    const double big = 1e6;
    c.range("gravity", gravity, 0.0, big);
    c.range("drag", drag, 0.0, big);
    c.range("viscosity", viscosity, 0.0, 1e3);
    c.range("slopeFactor", slopeFactor, 0.0, 1.0);
    c.range("boardTiltX", boardTiltX, -1e4, 1e4);
    c.range("boardTiltY", boardTiltY, -1e4, 1e4);
    c.range("maxSpeed", maxSpeed, 0.0, 1e4);
    c.irange("relaxIterations", relaxIterations, 0, 200);
    c.range("relaxXi", relaxXi, 0.0, 0.24);
    c.range("edgeDarkening", edgeDarkening, 0.0, big);
    c.range("edgeBlurMm", edgeBlurMm, 0.0, 100.0);
    c.range("wetThreshold", wetThreshold, 1e-9, 1.0);
    c.range("depositRate", depositRate, 0.0, big);
    c.range("liftRate", liftRate, 0.0, big);
    c.range("fullWater", fullWater, 1e-6, 100.0);
    c.range("pigmentDiffusion", pigmentDiffusion, 0.0, 1e3);
    c.range("granulationDrift", granulationDrift, 0.0, 1e3);
    c.range("absorption", absorption, 0.0, 100.0);
    c.range("capacityMin", capacityMin, 0.0, 100.0);
    c.range("capacityMax", capacityMax, capacityMin, 100.0);
    c.range("capillaryDiffusion", capillaryDiffusion, 0.0, big);
    c.range("capillarySource", capillarySource, 0.0, 1.0);
    c.range("capillaryJoin", capillaryJoin, 0.0, 1.0);
    c.range("evaporation", evaporation, 0.0, 100.0);
    c.range("edgeEvaporation", edgeEvaporation, 0.0, 100.0);
    c.range("capillaryEvaporation", capillaryEvaporation, 0.0, 100.0);
    c.range("paintDryTime", paintDryTime, 0.0, 1e9);
    c.range("depositMobility", depositMobility, 0.0, 1.0);
    c.range("volumeMobility", volumeMobility, 0.0, 1.0);
    c.range("momentumTransfer", momentumTransfer, 0.0, 1.0);
    c.range("fillerScattering", fillerScattering, 0.0, 1e3);
    c.range("fillerAbsorption", fillerAbsorption, 0.0, 1e3);
    c.range("dryAmount", dryAmount, 0.0, 1e3);
    c.range("grainSoftness", grainSoftness, 1e-3, 1.0);
    c.range("toothCapacity", toothCapacity, 0.0, 1e3);
    c.irange("maxSubsteps", maxSubsteps, 1, 1024);
    c.irange("maxPushSubsteps", maxPushSubsteps, 1, 4096);
    c.range("courant", courant, 0.01, 1.0);
    if (c.error.empty() && fluid && dryMedium)
        c.error = "parameters fluid and dryMedium cannot both be set";
    return c.error;
}

void SimParams::validateOrThrow() const
{
    const std::string e = validate();
    if (!e.empty())
        throw std::invalid_argument(e);
}

} // namespace ug::sim
