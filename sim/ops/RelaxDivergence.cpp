#include "RelaxDivergence.h"

#include <algorithm>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;
}

// Written as branch-free row loops (selects, not branches) so the compiler vectorises them;
// every cell still evaluates the same float expression in the same order.
void relaxDivergenceTile(const RelaxParams& p, const RelaxIn& in, float* outU, float* outV)
{
    const int rs = kT + 2;
    const float xi = p.xi, vmax = p.maxSpeed;
    alignas(64) float delta[(kT + 2) * (kT + 2)];
    for (int y = -1; y < kT + 1; ++y) {
        const float* __restrict u = in.u->row(y);
        const float* __restrict v = in.v->row(y);
        const float* __restrict vDn = in.v->row(y + 1);
        const float* __restrict m = in.wetMask->row(y);
        float* __restrict d = delta + (y + 1) * rs + 1;
        for (int x = -1; x < kT + 1; ++x) {
            const float div = xi * (u[x + 1] - u[x] + vDn[x] - v[x]);
            d[x] = m[x] > 0.0f ? div : 0.0f;
        }
    }
    for (int y = 0; y < kT; ++y) {
        const float* __restrict u = in.u->row(y);
        const float* __restrict v = in.v->row(y);
        const float* __restrict m = in.wetMask->row(y);
        const float* __restrict mUp = in.wetMask->row(y - 1);
        const float* __restrict d = delta + (y + 1) * rs + 1;
        const float* __restrict dUp = delta + y * rs + 1;
        float* __restrict ou = outU + y * kT;
        float* __restrict ov = outV + y * kT;
        for (int x = 0; x < kT; ++x) {
            const bool openU = (m[x] > 0.0f) & (m[x - 1] > 0.0f);
            const bool openV = (m[x] > 0.0f) & (mUp[x] > 0.0f);
            const float nu = clampSelect(u[x] + d[x] - d[x - 1], -vmax, vmax);
            const float nv = clampSelect(v[x] + d[x] - dUp[x], -vmax, vmax);
            ou[x] = openU ? nu : 0.0f;
            ov[x] = openV ? nv : 0.0f;
        }
    }
}

} // namespace ug::sim::ops
