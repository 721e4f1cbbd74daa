#include "WaterVelocity.h"
#include "KernelDispatch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;
}

UG_SIM_KERNEL_BODY bool waterVelocityTileImpl(const WaterVelocityParams& p, const WaterVelocityIn& in,
                                              const WaterVelocityOut& out, LeaveZeros leave)
{
    const int R = p.blurRadius;
    const int E = R + 1; // M is needed on [-E, kT + E)
    // M is laid out like the water and wet-class windows (one stride S), so its loop is a single
    // sweep over their memory from the region's first cell to its last: one vector loop with
    // one remainder instead of one per row of 66 to 76 cells. With the windows' halo E (what
    // the step gathers) the region is the whole window; with a wider halo the cells of the halo
    // columns in between are computed too, and nothing reads them.
    const std::ptrdiff_t S = in.water->stride;
    if (in.wetClass->stride != S || in.wetClass->halo != in.water->halo || in.water->halo < E ||
        in.height->halo < 1 || in.u->halo < 1 || in.v->halo < 1)
        throw std::logic_error("waterVelocityTile: the water and wet-class windows need one halo of at least "
                               "the blur radius + 1, the height and velocity windows a halo of at least 1");
    const int rs = kT + 2; // stride of the blur rows
    thread_local std::vector<float> mBuf, hBuf;
    // Every element of both buffers that is read below is written before.
    mBuf.resize(std::size_t(S) * std::size_t(S));
    hBuf.resize(std::size_t(rs) * std::size_t(kT + 2 * E));
    float* const M = mBuf.data() + std::ptrdiff_t(in.water->halo) * S + in.water->halo;
    auto Mrow = [&](int y) { return M + std::ptrdiff_t(y) * S; };

    // Loops are branch-free (selects), so they vectorise; each cell evaluates the same float
    // expressions in the same order as the scalar definition above.
    const float wetThreshold = p.wetThreshold;
    int wetCells = 0, sweptCells = 0;
    {
        const float* __restrict w = in.water->base;
        const std::uint8_t* __restrict q = in.wetClass->base;
        float* __restrict mr = M;
        const std::ptrdiff_t first = -E * S - E, end = (kT + E - 1) * S + kT + E;
        for (std::ptrdiff_t i = first; i < end; ++i) {
            const bool wetW = w[i] > wetThreshold;
            const bool wet = (q[i] > 1) | ((q[i] != 0) & wetW);
            mr[i] = wet ? 1.0f : 0.0f;
            wetCells += wet ? 1 : 0;
        }
        sweptCells = int(end - first);
    }
    // No wet cell within reach: every face is closed and M' and phi are 0 (what the selects
    // below give, +0.0f), so a dry tile costs only its mask. (The sweep covers the region
    // [-E, kT + E)^2 and, with a wider halo, cells of the halo columns nothing reads: a wet one
    // of those only sends the tile down the general path, which gives the same zeros.)
    if (wetCells == 0) {
        if (leave == LeaveZeros::No) {
            std::memset(out.u, 0, kPlaneBytes);
            std::memset(out.v, 0, kPlaneBytes);
            std::memset(out.pressure, 0, kPlaneBytes);
            std::memset(out.wetMask, 0, kPlaneBytes);
        }
        return true;
    }
    float bw[kMaxHalo] = {};
    for (int k = 0; k <= R && k < kMaxHalo; ++k)
        bw[k] = p.blurWeights[k];
    alignas(64) float blurred[kT + 2];
    // Every swept cell wet (with the step's halo E, every cell within reach: the inside of a
    // wash): the blur of M is the same number on every cell, the two sums below evaluated on
    // ones, in the same order (ug::sim is built with -ffp-contract=off and without -ffast-math,
    // so the vector loops round each operation as this does). The tile skips both blurs.
    const bool allWet = wetCells == sweptCells;
    if (allWet) {
        float hOne = bw[0] * 1.0f;
        for (int k = 1; k <= R; ++k)
            hOne += bw[k] * (1.0f + 1.0f);
        float bOne = bw[0] * hOne;
        for (int k = 1; k <= R; ++k)
            bOne += bw[k] * (hOne + hOne);
        for (int x = 0; x < kT + 2; ++x)
            blurred[x] = bOne;
    }
    // M' on the ring [-1, kT + 1): horizontal then vertical Gaussian.
    auto Hrow = [&](int y) { return hBuf.data() + std::size_t(y + E) * rs + 1; };
    if (!allWet)
        for (int y = -E; y < kT + E; ++y) {
            const float* __restrict mr = Mrow(y);
            float* __restrict hr = Hrow(y);
            for (int x = -1; x < kT + 1; ++x)
                hr[x] = bw[0] * mr[x];
            for (int k = 1; k <= R; ++k)
                for (int x = -1; x < kT + 1; ++x)
                    hr[x] += bw[k] * (mr[x - k] + mr[x + k]);
        }
    alignas(64) float phi[(kT + 2) * (kT + 2)];
    alignas(64) float mBlur[kT * kT];
    const float gravity = p.gravity, slope = p.slope, edge = p.edge;
    for (int y = -1; y < kT + 1; ++y) {
        const float* __restrict w = in.water->row(y);
        const float* __restrict h = in.height->row(y);
        const float* __restrict mr = Mrow(y);
        float* __restrict b = blurred + 1;
        if (!allWet) {
            {
                const float* __restrict h0 = Hrow(y);
                for (int x = -1; x < kT + 1; ++x)
                    b[x] = bw[0] * h0[x];
            }
            for (int k = 1; k <= R; ++k) {
                const float* __restrict ha = Hrow(y - k);
                const float* __restrict hb = Hrow(y + k);
                for (int x = -1; x < kT + 1; ++x)
                    b[x] += bw[k] * (ha[x] + hb[x]);
            }
        }
        float* __restrict ph = phi + (y + 1) * rs + 1;
        for (int x = -1; x < kT + 1; ++x) {
            const float v = gravity * (w[x] + slope * h[x]) - edge * (1.0f - b[x]);
            ph[x] = mr[x] > 0.0f ? v : 0.0f;
        }
        if (y >= 0 && y < kT)
            std::memcpy(mBlur + y * kT, b, sizeof(float) * kT);
    }
    // M' = max(blur, 1e-3) on wet cells (a loop of its own: inside the one above GCC keeps it
    // scalar).
    for (int y = 0; y < kT; ++y) {
        const float* __restrict mr = Mrow(y);
        float* __restrict mb = mBlur + y * kT;
        for (int x = 0; x < kT; ++x) {
            const float v = maxSelect(mb[x], 1e-3f);
            mb[x] = mr[x] > 0.0f ? v : 0.0f;
        }
    }
    const float invDx = 1.0f / p.dx;
    const float visc = 1.0f / (1.0f + 4.0f * p.viscA);
    const float damp = 1.0f / (1.0f + p.drag * p.dt);
    const float viscA = p.viscA, dt = p.dt, tiltX = p.tiltX, tiltY = p.tiltY, maxSpeed = p.maxSpeed;
    for (int y = 0; y < kT; ++y) {
        const float* __restrict u = in.u->row(y);
        const float* __restrict uUp = in.u->row(y - 1);
        const float* __restrict uDn = in.u->row(y + 1);
        const float* __restrict v = in.v->row(y);
        const float* __restrict vUp = in.v->row(y - 1);
        const float* __restrict vDn = in.v->row(y + 1);
        const float* __restrict mr = Mrow(y);
        const float* __restrict mUp = Mrow(y - 1);
        const float* __restrict ph = phi + (y + 1) * rs + 1;
        const float* __restrict phUp = phi + y * rs + 1;
        float* __restrict ou = out.u + y * kT;
        float* __restrict ov = out.v + y * kT;
        float* __restrict op = out.pressure + y * kT;
        float* __restrict om = out.wetMask + y * kT;
        const float* __restrict mb = mBlur + y * kT;
        std::memcpy(om, mb, sizeof(float) * kT);
        std::memcpy(op, ph, sizeof(float) * kT);
        // Face between x-1 and x.
        for (int x = 0; x < kT; ++x) {
            const float uv = (u[x] + viscA * (u[x - 1] + u[x + 1] + uUp[x] + uDn[x])) * visc;
            const float fu = -(ph[x] - ph[x - 1]) * invDx + tiltX;
            const float nu = clampSelect((uv + dt * fu) * damp, -maxSpeed, maxSpeed);
            ou[x] = minSelect(mr[x], mr[x - 1]) > 0.0f ? nu : 0.0f; // M holds 0 or 1
        }
        // Face between rows y-1 and y.
        for (int x = 0; x < kT; ++x) {
            const float vv = (v[x] + viscA * (v[x - 1] + v[x + 1] + vUp[x] + vDn[x])) * visc;
            const float fv = -(ph[x] - phUp[x]) * invDx + tiltY;
            const float nv = clampSelect((vv + dt * fv) * damp, -maxSpeed, maxSpeed);
            ov[x] = minSelect(mr[x], mUp[x]) > 0.0f ? nv : 0.0f;
        }
    }
    return false;
}
UG_SIM_KERNEL(bool, waterVelocityTile,
              (const WaterVelocityParams& p, const WaterVelocityIn& in, const WaterVelocityOut& out,
               LeaveZeros leave),
              waterVelocityTileImpl, (p, in, out, leave))

int edgeBlurRadius(double edgeBlurMm, double dx)
{
    return std::clamp(int(std::lround(edgeBlurMm / dx)), 0, kMaxHalo - 3);
}

void edgeBlurWeights(int radius, float* weights)
{
    const double sigma = std::max(0.5, radius / 2.0);
    double sum = 0.0;
    for (int k = 0; k <= radius; ++k) {
        const double w = std::exp(-0.5 * k * k / (sigma * sigma));
        weights[k] = float(w);
        sum += k == 0 ? w : 2.0 * w;
    }
    for (int k = 0; k <= radius; ++k)
        weights[k] = float(weights[k] / sum);
}

UG_SIM_KERNEL_BODY void waterWetClassTileImpl(const WaterVelocityParams& p, const float* __restrict s,
                                              const float* __restrict h, const float* __restrict o,
                                              std::uint8_t* __restrict q)
{
    const float join = p.join;
    const float capScale = p.capScale, capMin = p.capMin, capRange = p.capMax - p.capMin;
    for (int i = 0; i < kTileCells; ++i) {
        const float cap = capScale * (capMin + h[i] * capRange);
        const bool wetS = (cap > 0.0f) & (s[i] > join * cap);
        const std::uint8_t openClass = wetS ? 2 : 1;
        q[i] = o[i] > 0.5f ? openClass : std::uint8_t(0);
    }
}
UG_SIM_KERNEL(void, waterWetClassTile,
              (const WaterVelocityParams& p, const float* paperWater, const float* height, const float* open,
               std::uint8_t* out),
              waterWetClassTileImpl, (p, paperWater, height, open, out))

} // namespace ug::sim::ops
