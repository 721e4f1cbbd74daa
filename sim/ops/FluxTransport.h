#pragma once
// Donor-cell (upwind, flux-form) transport of cell amounts by face velocities, shared by
// the water substeps (Curtis MoveWater / MovePigment) and by pushing.
//
// Each face moves the fraction phi = |u| dt / dx of its donor cell, scaled down by the
// donor's limiter min(1, 1 / total outflow fraction) so no cell gives more than it holds;
// the receiver adds exactly the float the donor subtracts, computed from the same inputs
// on both sides of a tile border, so totals are conserved to rounding and never negative.
#include "Window.h"

namespace ug::sim::ops {

inline constexpr int kFaceStride = kTileSize + 1;

// Signed face fractions of one tile: fu[y * kFaceStride + x] is the face left of cell x
// (x in [0, kTileSize]); > 0 moves that fraction of cell x-1 to x, < 0 of cell x to x-1.
// fv likewise for the face above row y.
struct FaceFractions
{
    float fu[kTileSize * kFaceStride];
    float fv[kFaceStride * kTileSize]; // fv[y * kTileSize + x], y in [0, kTileSize]
    // Every velocity in reach was zero, so every fraction is zero (fu, fv then hold +0).
    bool still = false;
};

// From staggered face velocities (windows of halo 2) and an open window (halo 2): faces
// between two open cells only.
void faceFractionsFromVelocity(const Window& u, const Window& v, const Window& open, float dtOverDx, FaceFractions& f);

// Moves `q` (window, halo 1) by the fractions, times a per-donor mobility (window halo 1,
// may be null for 1), into out (a tile plane).
void transportByFractions(const FaceFractions& f, const Window& q, const Window* mobility, float* out);

} // namespace ug::sim::ops
