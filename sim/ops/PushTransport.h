#pragma once
// Pushing (paper section 3.3): a contact's footprint and velocity become a velocity field
// v_cell = v * weight(cell); each face moves at the average of its two cells (Eq. 1) and
// every mobile amount is exchanged donor-cell with the limiter of FluxTransport.
//
// Calibration: the paper sums four neighbour exchanges and divides by four, which moves
// paint at a quarter of the finger's speed. Here each face carries |u| dt / dx of its donor
// and nothing is divided, so paint under the centre of the footprint moves at the
// contact's speed (tested). Substeps keep each face fraction at most `courant`.
#include "FluxTransport.h"
#include "FootprintSampler.h"
#include "SimParams.h"

#include <vector>

namespace ug::sim::ops {

struct PushParams
{
    float dx = 1.0f;
    float dt = 0.0f;        // this substep
    float vx = 0.0f, vy = 0.0f;
    float pressure = 1.0f;
    float x0Mm = 0.0f, y0Mm = 0.0f; // mm of cell (0, 0) centre of the tile
    const FootprintSampler* footprint = nullptr;
    static constexpr int kHaloOpen = 3;
    static constexpr int kHaloVelocity = 2;
};

// What a push moves, and how: mobility 0 moves with the push, 1 at the deposits' mobility,
// 2 at the paint volume's. One list for every backend, so they move the same channels in the
// same order (for impasto the paint volume comes first).
struct PushedChannel
{
    int channel;
    int mobility;
};
std::vector<PushedChannel> pushedChannels(const SimParams& params, int slots, bool impasto);

// Face velocity windows (halo 2) of the push field, zero on faces that touch a closed cell.
void pushVelocityWindows(const PushParams& p, const Window& open, Window& u, Window& v);

// Spatula flattening: paint volume flows from higher to lower cells under the footprint, as a
// diffusion of kFlattenDiffusion times strength, pressure and footprint weight: per pass a face
// carries k rate (V_a - V_b) of the higher cell's volume, k = clamp(strength * mean weight, 0,
// 1), rate = kFlattenDiffusion dt / (passes dx^2) <= kFlattenMaxRate (at most a fifth of a cell
// leaves through each of its four faces, so it stays positive); suspended pigment follows the
// volume. A time and a cell size, not a number of ops: a device sampling faster, or a finer
// canvas, flattens as much in the same time. In: volume and pigment windows (halo 1), mobility
// window (halo 1).
inline constexpr double kFlattenDiffusion = 0.48; // mm^2/s: a fifth per face per 1/60 s at 0.2 mm
inline constexpr double kFlattenMaxRate = 0.2;
inline constexpr int kMaxFlattenPasses = 64; // beyond (a long op on a fine canvas) it flattens less
// The passes of an op of dt s on cells of dx mm, and each pass's rate.
int flattenPasses(double dt, double dx);
double flattenRate(double dt, double dx, int passes);
struct FlattenParams
{
    float strength = 1.0f;
    float rate = 0.0f; // flattenRate()
    float dx = 1.0f;
    float x0Mm = 0.0f, y0Mm = 0.0f;
    const FootprintSampler* footprint = nullptr;
};
void flattenTile(const FlattenParams& p, const Window& open, const Window& volume, const Window& mobility,
                 const Window* const* pigments, int count, float* outVolume, float* const* outPigments);

} // namespace ug::sim::ops
