#pragma once
// Stage 1 of a wet substep (Curtis UpdateVelocities + FlowOutward): new face velocities of
// the shallow water layer from its free surface, the paper slope, viscosity and drag.
//
// Output WetMask holds M' (> 0, at least 1e-3) on wet cells and 0 on dry ones, so later
// stages test M > 0 for the mask and read how deep inside the wet area a cell lies.
// Wet mask M = open and (water > threshold or paper water above the join fraction of its
// capacity); faces are open only between two wet cells. Potential phi = G (w + slope h) -
// eta (1 - M') M with M' the Gaussian-blurred M; u' = (visc(u) + dt (-dphi/dx + tilt)) /
// (1 + drag dt), clamped to maxSpeed, where visc is the unconditionally stable convex
// Jacobi blend (u + a sum(nb)) / (1 + 4a), a = nu dt / dx^2.
#include "Window.h"

namespace ug::sim::ops {

struct WaterVelocityParams
{
    float dt = 0.0f, dx = 1.0f;
    float gravity = 0.0f, slope = 0.0f; // slope = slopeFactor * relief mm
    float tiltX = 0.0f, tiltY = 0.0f;
    float drag = 0.0f, viscA = 0.0f, maxSpeed = 0.0f;
    float edge = 0.0f;    // eta
    int blurRadius = 0;   // cells, <= kMaxHalo - 3
    float blurWeights[kMaxHalo] = {};
    float wetThreshold = 1e-4f, join = 0.6f;
    float capMin = 0.0f, capMax = 0.0f, capScale = 0.0f;
    // Window halos this stage needs.
    int haloScalar() const { return blurRadius + 1; } // M is needed on [-(R + 1), kT + R + 1)
    static constexpr int kHaloVelocity = 1;
};

// The edge blur of M (Curtis K): its radius in cells for edgeBlurMm on cells of dx mm, capped
// at kMaxHalo - 3, and its normalised Gaussian weights (sigma = radius / 2, at least 0.5) in
// weights[0..radius]. Every backend takes them from here.
int edgeBlurRadius(double edgeBlurMm, double dx);
void edgeBlurWeights(int radius, float* weights);

struct WaterVelocityIn
{
    const Window* water;    // halo >= haloScalar()
    const ByteWindow* wetClass; // what waterWetClassTile gives for the step; the water's halo and stride
    const Window* height;   // halo >= 1
    const Window* u;        // halo >= 1
    const Window* v;
};

struct WaterVelocityOut
{
    float* u;
    float* v;
    float* pressure;
    float* wetMask;
};

// Returns true when no cell within reach is wet: every output is then +0, and left unwritten
// with LeaveZeros::Yes (the caller knows them zero), written with LeaveZeros::No.
bool waterVelocityTile(const WaterVelocityParams& p, const WaterVelocityIn& in, const WaterVelocityOut& out,
                       LeaveZeros leave = LeaveZeros::No);

// The part of the wet mask M that does not change within a step, per cell of one tile (no
// halo): 0 where the cell is not open, 2 where it is open and its paper water is above the
// join fraction of its capacity (wet whatever its free water), 1 where it is open and wet only
// if its free water is above the threshold. M = Q == 2 or (Q == 1 and water > threshold),
// the same booleans as from the definition above. Paper water and height change only once per
// step (in the paper transfer) and the open cells not at all, so the stepper computes Q once
// per step, one byte per cell, instead of gathering three more wide float windows in every
// substep. `paperWater`, `height`, `open` and `out` are tile planes (kTileSize stride).
void waterWetClassTile(const WaterVelocityParams& p, const float* paperWater, const float* height,
                       const float* open, std::uint8_t* out);

} // namespace ug::sim::ops
