#pragma once
// Stage 2 of a wet substep (Curtis RelaxDivergence), one Jacobi iteration per call.
//
// delta = xi * div(u) per wet cell; each face between two wet cells moves by
// delta(right or lower cell) - delta(left or upper cell). This is gradient descent on the
// squared divergence: a contraction for xi < 0.25, so it can never destabilise the film.
// It removes divergence at the scale of a few cells (checkerboards, the splash of a brush
// or a push) and leaves the smooth spreading of a wash, whose divergence per cell is tiny,
// nearly alone. A fixed iteration count (not a tolerance) keeps the work the same for every
// tile and every backend.
#include "Window.h"

namespace ug::sim::ops {

struct RelaxParams
{
    float xi = 0.1f;
    float maxSpeed = 0.0f;
    static constexpr int kHalo = 2;
    // Most iterations relaxDivergenceTiles runs in one pass (its windows need that halo).
    static constexpr int kMaxFused = 4;
};

struct RelaxIn
{
    const Window* u; // halo >= 1; u, v and wetMask all have the same halo
    const Window* v;
    const Window* wetMask;
};

void relaxDivergenceTile(const RelaxParams& p, const RelaxIn& in, float* outU, float* outV);

// `iterations` (<= kMaxFused) iterations in one pass, bit-identical to as many passes of
// relaxDivergenceTile over the stepped tiles: the tile's halo is relaxed along with it, one
// cell less per iteration. Windows need halo >= iterations (and >= 1), the same for all three.
// Returns true when it iterates (iterations >= 1) and the window holds no wet cell: every output
// is then +0, and left unwritten with LeaveZeros::Yes, written with LeaveZeros::No. (0
// iterations write nothing and return false.)
bool relaxDivergenceTiles(const RelaxParams& p, const RelaxIn& in, int iterations, float* outU, float* outV,
                          LeaveZeros leave = LeaveZeros::No);

} // namespace ug::sim::ops
