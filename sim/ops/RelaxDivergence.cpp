#include "RelaxDivergence.h"

#include <algorithm>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;
}

void relaxDivergenceTile(const RelaxParams& p, const RelaxIn& in, float* outU, float* outV)
{
    const int rs = kT + 2;
    float delta[(kT + 2) * (kT + 2)];
    for (int y = -1; y < kT + 1; ++y) {
        const float* u = in.u->row(y);
        const float* v = in.v->row(y);
        const float* vDn = in.v->row(y + 1);
        const float* m = in.wetMask->row(y);
        float* d = delta + (y + 1) * rs + 1;
        for (int x = -1; x < kT + 1; ++x)
            d[x] = m[x] > 0.0f ? p.xi * (u[x + 1] - u[x] + vDn[x] - v[x]) : 0.0f;
    }
    for (int y = 0; y < kT; ++y) {
        const float* u = in.u->row(y);
        const float* v = in.v->row(y);
        const float* m = in.wetMask->row(y);
        const float* mUp = in.wetMask->row(y - 1);
        const float* d = delta + (y + 1) * rs + 1;
        const float* dUp = delta + y * rs + 1;
        for (int x = 0; x < kT; ++x) {
            const bool openU = m[x] > 0.0f && m[x - 1] > 0.0f;
            const bool openV = m[x] > 0.0f && mUp[x] > 0.0f;
            outU[y * kT + x] = openU ? std::clamp(u[x] + d[x] - d[x - 1], -p.maxSpeed, p.maxSpeed) : 0.0f;
            outV[y * kT + x] = openV ? std::clamp(v[x] + d[x] - dUp[x], -p.maxSpeed, p.maxSpeed) : 0.0f;
        }
    }
}

} // namespace ug::sim::ops
