#include "RelaxDivergence.h"
#include "KernelDispatch.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;

// One iteration on the square [-r, kT + r) of cells: reads u, v on [-r - 1, kT + r] and the
// wet mask on [-r - 1, kT + r), writes the new faces through (ou, ov) (cell (0, 0), stride).
// Written as branch-free row loops (selects, not branches) so the compiler vectorises them;
// every cell evaluates the same float expression in the same order.
UG_SIM_KERNEL_HELPER void relaxRegion(const RelaxParams& p, const Window& uw, const Window& vw,
                                      const Window& mw, int r, float* outU, float* outV, int stride)
{
    const int lo = -r - 1, hi = kT + r; // delta is needed on [lo, hi)
    const int rs = hi - lo;
    const float xi = p.xi, vmax = p.maxSpeed;
    alignas(64) float delta[(kT + 2 * RelaxParams::kMaxFused + 2) * (kT + 2 * RelaxParams::kMaxFused + 2)];
    for (int y = lo; y < hi; ++y) {
        const float* __restrict u = uw.row(y);
        const float* __restrict v = vw.row(y);
        const float* __restrict vDn = vw.row(y + 1);
        const float* __restrict m = mw.row(y);
        float* __restrict d = delta + (y - lo) * rs - lo;
        for (int x = lo; x < hi; ++x) {
            const float div = xi * (u[x + 1] - u[x] + vDn[x] - v[x]);
            d[x] = m[x] > 0.0f ? div : 0.0f;
        }
    }
    for (int y = -r; y < kT + r; ++y) {
        const float* __restrict u = uw.row(y);
        const float* __restrict v = vw.row(y);
        const float* __restrict m = mw.row(y);
        const float* __restrict mUp = mw.row(y - 1);
        const float* __restrict d = delta + (y - lo) * rs - lo;
        const float* __restrict dUp = d - rs;
        float* __restrict ou = outU + std::ptrdiff_t(y) * stride;
        float* __restrict ov = outV + std::ptrdiff_t(y) * stride;
        for (int x = -r; x < kT + r; ++x) {
            const bool openU = (m[x] > 0.0f) & (m[x - 1] > 0.0f);
            const bool openV = (m[x] > 0.0f) & (mUp[x] > 0.0f);
            const float nu = clampSelect(u[x] + d[x] - d[x - 1], -vmax, vmax);
            const float nv = clampSelect(v[x] + d[x] - dUp[x], -vmax, vmax);
            ou[x] = openU ? nu : 0.0f;
            ov[x] = openV ? nv : 0.0f;
        }
    }
}
} // namespace

UG_SIM_KERNEL_BODY void relaxDivergenceTileImpl(const RelaxParams& p, const RelaxIn& in, float* outU,
                                                float* outV)
{
    relaxRegion(p, *in.u, *in.v, *in.wetMask, 0, outU, outV, kT);
}
UG_SIM_KERNEL(void, relaxDivergenceTile, (const RelaxParams& p, const RelaxIn& in, float* outU, float* outV),
              relaxDivergenceTileImpl, (p, in, outU, outV))

UG_SIM_KERNEL_BODY void relaxDivergenceTilesImpl(const RelaxParams& p, const RelaxIn& in, int iterations,
                                                 float* outU, float* outV)
{
    // No wet cell in the window: every face is closed, so every iteration writes +0.0f.
    {
        const Window& mw = *in.wetMask;
        const int H = std::max(1, iterations);
        bool any = false;
        for (int y = -H; y < kT + H && !any; ++y)
            any = anyPositive(mw.row(y), -H, kT + H);
        if (!any) {
            if (iterations >= 1) {
                std::memset(outU, 0, kPlaneBytes);
                std::memset(outV, 0, kPlaneBytes);
            }
            return;
        }
    }
    if (iterations <= 1) {
        if (iterations == 1)
            relaxDivergenceTileImpl(p, in, outU, outV);
        return;
    }
    // Iteration k (1-based) updates the cells within n - k of the tile: what the neighbouring
    // tiles' own passes would have produced there, from the same inputs by the same
    // arithmetic. Closed and unstepped cells have no wet mask, so they stay 0 here as they do
    // in their own (unstepped) planes.
    const int n = iterations;
    // Scratch of our own: the caller's arena holds the input windows.
    const int stride = kT + 2 * (n - 1);
    thread_local std::vector<float> scratch;
    scratch.resize(std::size_t(4) * std::size_t(stride) * std::size_t(stride));
    auto window = [&](int i) {
        Window w;
        w.halo = n - 1;
        w.stride = stride;
        w.base = scratch.data() + std::size_t(i) * std::size_t(stride) * std::size_t(stride) +
                 std::size_t(n - 1) * std::size_t(stride) + std::size_t(n - 1);
        return w;
    };
    Window buf[2] = {window(0), window(1)};
    Window bu[2] = {window(2), window(3)};
    const Window* u = in.u;
    const Window* v = in.v;
    for (int k = 1; k <= n; ++k) {
        const int r = n - k;
        if (k == n) {
            relaxRegion(p, *u, *v, *in.wetMask, 0, outU, outV, kT);
            break;
        }
        Window& ou = buf[k & 1];
        Window& ov = bu[k & 1];
        relaxRegion(p, *u, *v, *in.wetMask, r, ou.base, ov.base, ou.stride);
        u = &ou;
        v = &ov;
    }
}
UG_SIM_KERNEL(void, relaxDivergenceTiles,
              (const RelaxParams& p, const RelaxIn& in, int iterations, float* outU, float* outV),
              relaxDivergenceTilesImpl, (p, in, iterations, outU, outV))

} // namespace ug::sim::ops
