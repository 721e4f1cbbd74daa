#include "WaterVelocity.h"

#include <algorithm>
#include <cmath>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;
}

void waterVelocityTile(const WaterVelocityParams& p, const WaterVelocityIn& in, const WaterVelocityOut& out)
{
    const int R = p.blurRadius;
    const int E = R + 1;           // M is needed on [-E, kT + E)
    const int ms = kT + 2 * E;     // stride of the local M arrays
    thread_local std::vector<float> mBuf, hBuf;
    mBuf.assign(std::size_t(ms) * ms, 0.0f);
    hBuf.assign(std::size_t(ms) * (kT + 2), 0.0f);
    auto M = [&](int x, int y) -> float& { return mBuf[std::size_t(y + E) * ms + (x + E)]; };

    for (int y = -E; y < kT + E; ++y) {
        const float* w = in.water->row(y);
        const float* s = in.paperWater->row(y);
        const float* h = in.height->row(y);
        const float* o = in.open->row(y);
        for (int x = -E; x < kT + E; ++x) {
            const float cap = p.capScale * (p.capMin + h[x] * (p.capMax - p.capMin));
            const bool wet = w[x] > p.wetThreshold || (cap > 0.0f && s[x] > p.join * cap);
            M(x, y) = (o[x] > 0.5f && wet) ? 1.0f : 0.0f;
        }
    }
    // M' on the ring [-1, kT + 1): horizontal then vertical Gaussian.
    const int rs = kT + 2;
    auto Hb = [&](int x, int y) -> float& { return hBuf[std::size_t(y + E) * rs + (x + 1)]; };
    for (int y = -E; y < kT + E; ++y)
        for (int x = -1; x < kT + 1; ++x) {
            float acc = p.blurWeights[0] * M(x, y);
            for (int k = 1; k <= R; ++k)
                acc += p.blurWeights[k] * (M(x - k, y) + M(x + k, y));
            Hb(x, y) = acc;
        }
    float phi[(kT + 2) * (kT + 2)];
    float mBlur[kT * kT];
    auto Phi = [&](int x, int y) -> float& { return phi[(y + 1) * rs + (x + 1)]; };
    for (int y = -1; y < kT + 1; ++y) {
        const float* w = in.water->row(y);
        const float* h = in.height->row(y);
        for (int x = -1; x < kT + 1; ++x) {
            float blurred = p.blurWeights[0] * Hb(x, y);
            for (int k = 1; k <= R; ++k)
                blurred += p.blurWeights[k] * (Hb(x, y - k) + Hb(x, y + k));
            const float m = M(x, y);
            Phi(x, y) = m > 0.0f ? p.gravity * (w[x] + p.slope * h[x]) - p.edge * (1.0f - blurred) : 0.0f;
            if (x >= 0 && y >= 0 && x < kT && y < kT)
                mBlur[y * kT + x] = m > 0.0f ? std::max(blurred, 1e-3f) : 0.0f;
        }
    }
    const float invDx = 1.0f / p.dx;
    const float visc = 1.0f / (1.0f + 4.0f * p.viscA);
    const float damp = 1.0f / (1.0f + p.drag * p.dt);
    for (int y = 0; y < kT; ++y) {
        const float* u = in.u->row(y);
        const float* uUp = in.u->row(y - 1);
        const float* uDn = in.u->row(y + 1);
        const float* v = in.v->row(y);
        const float* vUp = in.v->row(y - 1);
        const float* vDn = in.v->row(y + 1);
        float* ou = out.u + y * kT;
        float* ov = out.v + y * kT;
        float* op = out.pressure + y * kT;
        float* om = out.wetMask + y * kT;
        for (int x = 0; x < kT; ++x) {
            const float m = M(x, y);
            om[x] = mBlur[y * kT + x];
            op[x] = Phi(x, y);
            // Face between x-1 and x.
            if (m > 0.0f && M(x - 1, y) > 0.0f) {
                const float uv = (u[x] + p.viscA * (u[x - 1] + u[x + 1] + uUp[x] + uDn[x])) * visc;
                const float force = -(Phi(x, y) - Phi(x - 1, y)) * invDx + p.tiltX;
                ou[x] = std::clamp((uv + p.dt * force) * damp, -p.maxSpeed, p.maxSpeed);
            } else {
                ou[x] = 0.0f;
            }
            // Face between rows y-1 and y.
            if (m > 0.0f && M(x, y - 1) > 0.0f) {
                const float vv = (v[x] + p.viscA * (v[x - 1] + v[x + 1] + vUp[x] + vDn[x])) * visc;
                const float force = -(Phi(x, y) - Phi(x, y - 1)) * invDx + p.tiltY;
                ov[x] = std::clamp((vv + p.dt * force) * damp, -p.maxSpeed, p.maxSpeed);
            } else {
                ov[x] = 0.0f;
            }
        }
    }
}

} // namespace ug::sim::ops
