#include "RelaxDivergence.h"
#include "KernelDispatch.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;

// One iteration on the square [-r, kT + r) of cells: its new faces, written through (ou, ov)
// (cell (0, 0), stride), depend on u, v on [-r - 1, kT + r] and the wet mask on [-r - 1, kT + r)
// only. The three windows and `delta` (scratch laid out like them) share one stride S, so each
// loop is a single sweep over the memory from the region's first cell to its last: the cells of
// the halo columns in between are computed too, from whatever those columns hold, and no cell of
// any square depends on them. One vector loop with one remainder per region, instead of one per
// row of 66 to 72 cells. Outputs of another stride (the tile's plane) are written row by row. The
// selects (not branches) vectorise; every cell evaluates the same float expression in the same
// order.
UG_SIM_KERNEL_HELPER void relaxRegion(const RelaxParams& p, const Window& uw, const Window& vw,
                                      const Window& mw, float* __restrict delta, int r, float* outU,
                                      float* outV, int stride)
{
    const std::ptrdiff_t S = uw.stride;
    const int lo = -r - 1, hi = kT + r; // delta is needed on [lo, hi)
    const float xi = p.xi, vmax = p.maxSpeed;
    {
        const float* __restrict u = uw.base;
        const float* __restrict v = vw.base;
        const float* __restrict m = mw.base;
        const std::ptrdiff_t first = lo * S + lo, end = (hi - 1) * S + hi;
        for (std::ptrdiff_t i = first; i < end; ++i) {
            const float div = xi * (u[i + 1] - u[i] + v[i + S] - v[i]);
            delta[i] = m[i] > 0.0f ? div : 0.0f;
        }
    }
    auto update = [&](const float* __restrict u, const float* __restrict v, const float* __restrict m,
                      const float* __restrict d, float* __restrict ou, float* __restrict ov,
                      std::ptrdiff_t first, std::ptrdiff_t end) {
        for (std::ptrdiff_t i = first; i < end; ++i) {
            const bool openU = (m[i] > 0.0f) & (m[i - 1] > 0.0f);
            const bool openV = (m[i] > 0.0f) & (m[i - S] > 0.0f);
            const float nu = clampSelect(u[i] + d[i] - d[i - 1], -vmax, vmax);
            const float nv = clampSelect(v[i] + d[i] - d[i - S], -vmax, vmax);
            ou[i] = openU ? nu : 0.0f;
            ov[i] = openV ? nv : 0.0f;
        }
    };
    if (stride == S) {
        update(uw.base, vw.base, mw.base, delta, outU, outV, -r * S - r, (kT + r - 1) * S + kT + r);
        return;
    }
    for (int y = -r; y < kT + r; ++y)
        update(uw.row(y), vw.row(y), mw.row(y), delta + y * S, outU + std::ptrdiff_t(y) * stride,
               outV + std::ptrdiff_t(y) * stride, -r, kT + r);
}

// The sweeps index all three windows with u's stride and reach r + 1 <= halo cells out (a
// caller's mistake, not a data error: the one caller allocates them so).
UG_SIM_KERNEL_HELPER void checkWindows(const RelaxIn& in, int iterations)
{
    if (in.v->stride != in.u->stride || in.wetMask->stride != in.u->stride ||
        in.u->halo < std::max(1, iterations) || iterations > RelaxParams::kMaxFused)
        throw std::logic_error("relaxDivergenceTiles: the u, v and wet-mask windows need one halo of at "
                               "least the iteration count (and at most kMaxFused iterations)");
}

// Scratch laid out like window `like`: `count` planes, the first `count - 1` as windows.
struct RelaxScratch
{
    std::vector<float> data;
    float* base(const Window& like, int i)
    {
        const std::size_t n = std::size_t(like.stride) * std::size_t(like.stride);
        return data.data() + std::size_t(i) * n + std::size_t(like.halo) * std::size_t(like.stride) +
               std::size_t(like.halo);
    }
};
UG_SIM_KERNEL_HELPER RelaxScratch& relaxScratch(const Window& like, int count)
{
    thread_local RelaxScratch s;
    s.data.resize(std::size_t(count) * std::size_t(like.stride) * std::size_t(like.stride));
    return s;
}
} // namespace

UG_SIM_KERNEL_BODY void relaxDivergenceTileImpl(const RelaxParams& p, const RelaxIn& in, float* outU,
                                                float* outV)
{
    checkWindows(in, 1);
    RelaxScratch& s = relaxScratch(*in.u, 1);
    relaxRegion(p, *in.u, *in.v, *in.wetMask, s.base(*in.u, 0), 0, outU, outV, kT);
}
UG_SIM_KERNEL(void, relaxDivergenceTile, (const RelaxParams& p, const RelaxIn& in, float* outU, float* outV),
              relaxDivergenceTileImpl, (p, in, outU, outV))

UG_SIM_KERNEL_BODY bool relaxDivergenceTilesImpl(const RelaxParams& p, const RelaxIn& in, int iterations,
                                                 float* outU, float* outV, LeaveZeros leave)
{
    checkWindows(in, iterations);
    // No wet cell in the window: every face is closed, so every iteration writes +0.0f.
    {
        const Window& mw = *in.wetMask;
        const int H = std::max(1, iterations);
        bool any = false;
        for (int y = -H; y < kT + H && !any; ++y)
            any = anyPositive(mw.row(y), -H, kT + H);
        if (!any) {
            if (iterations >= 1 && leave == LeaveZeros::No) {
                std::memset(outU, 0, kPlaneBytes);
                std::memset(outV, 0, kPlaneBytes);
            }
            return iterations >= 1;
        }
    }
    if (iterations <= 1) {
        if (iterations == 1)
            relaxDivergenceTileImpl(p, in, outU, outV);
        return false;
    }
    // Iteration k (1-based) updates the cells within n - k of the tile: what the neighbouring
    // tiles' own passes would have produced there, from the same inputs by the same
    // arithmetic. Closed and unstepped cells have no wet mask, so they stay 0 here as they do
    // in their own (unstepped) planes.
    const int n = iterations;
    // Scratch of our own (the caller's arena holds the input windows), laid out like the
    // input windows: two ping-pong pairs for u and v, and delta.
    const Window& like = *in.u;
    RelaxScratch& s = relaxScratch(like, 5);
    auto window = [&](int i) {
        Window w;
        w.halo = like.halo;
        w.stride = like.stride;
        w.base = s.base(like, i);
        return w;
    };
    Window buf[2] = {window(0), window(1)};
    Window bu[2] = {window(2), window(3)};
    float* delta = s.base(like, 4);
    const Window* u = in.u;
    const Window* v = in.v;
    for (int k = 1; k <= n; ++k) {
        const int r = n - k;
        if (k == n) {
            relaxRegion(p, *u, *v, *in.wetMask, delta, 0, outU, outV, kT);
            break;
        }
        Window& ou = buf[k & 1];
        Window& ov = bu[k & 1];
        relaxRegion(p, *u, *v, *in.wetMask, delta, r, ou.base, ov.base, ou.stride);
        u = &ou;
        v = &ov;
    }
    return false;
}
UG_SIM_KERNEL(bool, relaxDivergenceTiles,
              (const RelaxParams& p, const RelaxIn& in, int iterations, float* outU, float* outV,
               LeaveZeros leave),
              relaxDivergenceTilesImpl, (p, in, iterations, outU, outV, leave))

} // namespace ug::sim::ops
