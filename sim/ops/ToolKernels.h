#pragma once
// The pointwise tool operations on one tile, in place: brush deposit with bidirectional
// pigment transfer, dry deposit on the grain, absorb, remove pigment or water, dry, wet.
//
// Each reads and writes only its own cells (no halo), so tiles run in parallel and the
// result is the same whatever the thread count. Masked cells are left untouched.
#include "FootprintSampler.h"
#include "SimParams.h"
#include "ToolOp.h"

namespace ug::sim::ops {

// Planes of one tile (mutable), paper and mask; null where a channel is not used.
struct ToolTile
{
    float* water = nullptr;
    float* paperWater = nullptr;
    float* volume = nullptr;
    float* wetness = nullptr;
    float* dryVolume = nullptr;
    float* suspended[16] = {};
    float* deposited[16] = {};
    float staining[16] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}; // per slot, > 0
    const float* height = nullptr;
    bool flatPaper = false;      // no relief (glass): dry media lay by pressure, not by grain
    const float* mask = nullptr; // may be null
    int slots = 0;
    int w = 0, h = 0;            // cells inside the grid
    double x0Mm = 0.0, y0Mm = 0.0; // centre of cell (0, 0), mm
    double dx = 1.0;
};

// 1 - (1 - f)^e: what a fraction f per application does over e applications (the rate tools'
// exposure, the contact tools' contactExposure), f in [0, 1], e >= 0; 0 at e = 0 or f = 0,
// exactly f at e = 1, 1 at f = 1 (e > 0). In float +, -, *, floor, frexp, ldexp and two
// divisions by data only, each rounded as written (ug::sim is built with -ffp-contract=off), so
// the GL backend's shader, which spells out the same operations, gets the same bits where its
// division is IEEE (llvmpipe; std::pow and GLSL's pow differ in their last bits). Within
// 4e-7 (relative) of the exact value.
float fractionOver(float f, float e);

// Sums over the tile's cells (ToolResult without cellsTouched's meaning changed).
void applyToolTile(const ToolOp& op, const SimParams& params, const FootprintSampler& fp, const ToolTile& t,
                   ToolResult& result);

} // namespace ug::sim::ops
