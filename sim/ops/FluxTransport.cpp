#include "FluxTransport.h"

#include <algorithm>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;
}

void faceFractionsFromVelocity(const Window& u, const Window& v, const Window& open, float dtOverDx, FaceFractions& f)
{
    // Limiter of each cell on [-1, kT]: sum of its outgoing face fractions.
    const int rs = kT + 2;
    float lim[(kT + 2) * (kT + 2)];
    auto L = [&](int x, int y) -> float& { return lim[(y + 1) * rs + (x + 1)]; };
    for (int y = -1; y < kT + 1; ++y) {
        const float* ur = u.row(y);
        const float* vr = v.row(y);
        const float* vd = v.row(y + 1);
        for (int x = -1; x < kT + 1; ++x) {
            const float out = (std::max(0.0f, -ur[x]) + std::max(0.0f, ur[x + 1]) + std::max(0.0f, -vr[x]) +
                               std::max(0.0f, vd[x])) *
                              dtOverDx;
            L(x, y) = out > 1.0f ? 1.0f / out : 1.0f;
        }
    }
    for (int y = 0; y < kT; ++y) {
        const float* ur = u.row(y);
        const float* o = open.row(y);
        for (int x = 0; x <= kT; ++x) {
            const float vel = ur[x];
            const float c = (o[x] > 0.0f && o[x - 1] > 0.0f) ? vel * dtOverDx : 0.0f;
            f.fu[y * kFaceStride + x] = c > 0.0f ? c * L(x - 1, y) : c * L(x, y);
        }
    }
    for (int y = 0; y <= kT; ++y) {
        const float* vr = v.row(y);
        const float* o = open.row(y);
        const float* oUp = open.row(y - 1);
        for (int x = 0; x < kT; ++x) {
            const float c = (o[x] > 0.0f && oUp[x] > 0.0f) ? vr[x] * dtOverDx : 0.0f;
            f.fv[y * kT + x] = c > 0.0f ? c * L(x, y - 1) : c * L(x, y);
        }
    }
}

void transportByFractions(const FaceFractions& f, const Window& q, const Window* mobility, float* out)
{
    float fluxU[kFaceStride];
    float fluxV[2][kT];
    auto faceV = [&](int y, float* dst) {
        const float* a = q.row(y - 1);
        const float* b = q.row(y);
        const float* ma = mobility ? mobility->row(y - 1) : nullptr;
        const float* mb = mobility ? mobility->row(y) : nullptr;
        const float* fr = f.fv + y * kT;
        for (int x = 0; x < kT; ++x) {
            const float c = fr[x];
            dst[x] = c > 0.0f ? c * (ma ? ma[x] * a[x] : a[x]) : c * (mb ? mb[x] * b[x] : b[x]);
        }
    };
    faceV(0, fluxV[0]);
    for (int y = 0; y < kT; ++y) {
        const float* r = q.row(y);
        const float* m = mobility ? mobility->row(y) : nullptr;
        const float* fr = f.fu + y * kFaceStride;
        for (int x = 0; x <= kT; ++x) {
            const float c = fr[x];
            fluxU[x] = c > 0.0f ? c * (m ? m[x - 1] * r[x - 1] : r[x - 1]) : c * (m ? m[x] * r[x] : r[x]);
        }
        float* below = fluxV[(y + 1) & 1];
        const float* above = fluxV[y & 1];
        faceV(y + 1, below);
        float* o = out + y * kT;
        for (int x = 0; x < kT; ++x)
            o[x] = std::max(0.0f, r[x] + fluxU[x] - fluxU[x + 1] + above[x] - below[x]);
    }
}

} // namespace ug::sim::ops
