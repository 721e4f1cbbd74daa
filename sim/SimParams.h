#pragma once
// Every number of the paint model for one medium, in physical units (mm, s).
//
// The five media are presets of this one struct over the same canvas state, not separate
// engines. Values and the reasons for them are in docs/physics.md; validate() rejects a
// parameter set that would make the model meaningless or unstable, naming the field.
#include "Medium.h"

#include <string>

namespace ug::sim {

struct SimParams
{
    Medium medium = Medium::Watercolour;
    bool fluid = true;    // shallow-water layer active (watercolour, gouache)
    bool dryMedium = false; // pastel, pencil: no water, deposits on the grain

    // Shallow water (Curtis UpdateVelocities / RelaxDivergence / FlowOutward)
    double gravity = 500.0;       // mm/s^2, hydrostatic push of the free surface (water + paper relief)
    double drag = 25.0;           // 1/s, friction of the thin film on the support (Curtis kappa)
    double viscosity = 1.0;       // mm^2/s, kinematic viscosity of the film (Curtis mu)
    double slopeFactor = 1.0;     // how much the paper relief counts in the free surface (0..1)
    double boardTiltX = 0.0;      // mm/s^2, acceleration from a tilted board
    double boardTiltY = 0.0;
    double maxSpeed = 30.0;       // mm/s, clamp on face velocities
    int relaxIterations = 4;      // Jacobi iterations of divergence relaxation per substep (Curtis N)
    double relaxXi = 0.1;         // relaxation step (Curtis xi); Jacobi needs < 0.25
    double edgeDarkening = 10.0;  // mm^2/s^2, pressure drop near the wet-area edge (Curtis eta)
    double edgeBlurMm = 1.0;      // mm, radius of the blurred wet mask M' (Curtis K)
    double wetThreshold = 1e-4;   // mm of water below which a cell counts as dry

    // Pigment transfer (Curtis TransferPigment in the time-explicit form of Van Laerhoven)
    double depositRate = 20.0;    // 1/s, times density rho
    double liftRate = 10.0;       // 1/s, times rho / staining
    double fullWater = 0.2;       // mm: water depth at which deposition stops (w_frac = 1)
    // mm^2/s, suspended pigment mixing in the wet film (by concentration): soft wet-in-wet edges,
    // weak enough that the flow to a drying rim still darkens it
    double pigmentDiffusion = 0.1;
    // mm/s: downhill drift speed of suspended pigment of granulation 1 per unit slope of the
    // paper's real relief (mm of height per mm), so shallow grain draws pigment in less.
    double granulationDrift = 25.0;

    // Capillary layer
    double absorption = 0.01;      // mm/s of water taken by paper of absorbency 1
    double capacityMin = 0.03;     // mm of water the paper holds in its valleys
    double capacityMax = 0.05;     // mm on its peaks: c = h (cmax - cmin) + cmin
    double capillaryDiffusion = 0.05; // mm^2/s: the paper water's diffusivity (below its capacity)
    double capillarySource = 0.5;  // a cell feeds neighbours above this fraction of its capacity
    double capillaryJoin = 0.6;    // a cell joins the wet area above this fraction

    // Evaporation
    double evaporation = 0.004;          // mm/s from the water surface
    double edgeEvaporation = 20.0;       // extra factor times (1 - M') near the wet-area edge
    double capillaryEvaporation = 0.002; // mm/s from the paper where no surface water is left

    // Paint body
    double paintDryTime = 0.0;     // s for wet paint volume to dry (impasto); 0: no clock
    double depositMobility = 0.3;  // fraction of the push velocity that moves deposited pigment
    double volumeMobility = 1.0;   // same for paint volume
    double momentumTransfer = 0.5; // fraction of a push's velocity left in the water
    double fillerScattering = 0.0; // S of white filler per unit pigment thickness (gouache body)
    double fillerAbsorption = 0.0; // K of the filler

    // Dry media
    double dryAmount = 1.0;      // pigment thickness laid per unit load at full pressure
    double grainSoftness = 0.15; // width of the pressure-to-grain-height ramp
    double toothCapacity = 0.5;  // most pigment thickness the paper tooth holds

    // Numerics
    int maxSubsteps = 16;      // substeps per step of the shallow-water layer
    int maxPushSubsteps = 64;  // substeps of one push operation
    double courant = 0.5;      // target outflow fraction per substep

    static SimParams forMedium(Medium m);
    // Empty when valid, else a message naming the first bad field and its value.
    std::string validate() const;
    // Throws std::invalid_argument with validate()'s message.
    void validateOrThrow() const;
};

} // namespace ug::sim
