#include "FluxTransport.h"
#include "KernelDispatch.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;

// Flux of face fractions `fr` between donor rows a (fraction > 0) and b (< 0), times the
// donors' mobility when there is one. A select, not a branch, so the row loop vectorises.
template <bool Mobile>
UG_SIM_KERNEL_HELPER void faceFlux(const float* __restrict fr, const float* __restrict a,
                                   const float* __restrict b, const float* __restrict ma,
                                   const float* __restrict mb, float* __restrict dst, int n)
{
    for (int x = 0; x < n; ++x) {
        const float c = fr[x];
        const float qa = Mobile ? ma[x] * a[x] : a[x];
        const float qb = Mobile ? mb[x] * b[x] : b[x];
        const float fa = c * qa, fb = c * qb;
        dst[x] = c > 0.0f ? fa : fb;
    }
}

template <bool Mobile>
UG_SIM_KERNEL_HELPER void transport(const FaceFractions& f, const Window& q, const Window* mobility,
                                    float* out)
{
    alignas(64) float fluxU[kFaceStride + 3];
    alignas(64) float fluxV[2][kT];
    auto faceV = [&](int y, float* dst) {
        faceFlux<Mobile>(f.fv + y * kT, q.row(y - 1), q.row(y), Mobile ? mobility->row(y - 1) : nullptr,
                         Mobile ? mobility->row(y) : nullptr, dst, kT);
    };
    faceV(0, fluxV[0]);
    for (int y = 0; y < kT; ++y) {
        const float* r = q.row(y);
        const float* m = Mobile ? mobility->row(y) : nullptr;
        // Face x lies between donor cells x-1 (fraction > 0) and x (< 0).
        faceFlux<Mobile>(f.fu + y * kFaceStride, r - 1, r, Mobile ? m - 1 : nullptr, m, fluxU, kT + 1);
        float* below = fluxV[(y + 1) & 1];
        const float* above = fluxV[y & 1];
        faceV(y + 1, below);
        float* __restrict o = out + y * kT;
        for (int x = 0; x < kT; ++x)
            o[x] = maxSelect(0.0f, r[x] + fluxU[x] - fluxU[x + 1] + above[x] - below[x]);
    }
}
} // namespace

namespace {
// Every cell of the window, halo included, is +0 or -0: one sweep over the window's memory (a
// window is (kT + 2 halo)^2 contiguous floats), a block at a time.
UG_SIM_KERNEL_HELPER bool windowIsZero(const Window& w)
{
    const std::ptrdiff_t S = w.stride;
    const float* p = w.base - w.halo * S - w.halo;
    const std::ptrdiff_t n = S * (kT + 2 * w.halo);
    constexpr std::ptrdiff_t kBlock = 256;
    for (std::ptrdiff_t b = 0; b < n; b += kBlock) {
        const std::ptrdiff_t e = std::min(n, b + kBlock);
        std::uint32_t acc = 0;
        for (std::ptrdiff_t i = b; i < e; ++i) {
            std::uint32_t bits;
            std::memcpy(&bits, p + i, sizeof bits);
            acc |= bits & 0x7fffffffu;
        }
        if (acc != 0)
            return false;
    }
    return true;
}

// No infinity or NaN among the cells whose amounts can cross the tile's faces.
UG_SIM_KERNEL_HELPER bool fluxInputsFinite(const Window& q)
{
    for (int y = -1; y < kT + 1; ++y) {
        const float* r = q.row(y);
        std::uint32_t bad = 0;
        for (int x = -1; x < kT + 1; ++x) {
            std::uint32_t bits;
            std::memcpy(&bits, r + x, sizeof bits);
            bad |= (bits & 0x7f800000u) == 0x7f800000u ? 1u : 0u;
        }
        if (bad)
            return false;
    }
    return true;
}
} // namespace

UG_SIM_KERNEL_BODY void faceFractionsFromVelocityImpl(const Window& u, const Window& v, const Window& open,
                                                      float dtOverDx, FaceFractions& f)
{
    constexpr int kHalo = 2, kS = kT + 2 * kHalo;
    if (u.halo != kHalo || v.halo != kHalo)
        throw std::logic_error("faceFractionsFromVelocity: the u and v windows need a halo of 2");
    // Still water (a dry tile, or one at rest): every fraction is c = (+-0) dtOverDx times a
    // finite limiter, a zero, and transport leaves max(0, q) (see transportByFractions).
    f.still = windowIsZero(u) && windowIsZero(v);
    if (f.still) {
        std::memset(f.fu, 0, sizeof f.fu);
        std::memset(f.fv, 0, sizeof f.fv);
        return;
    }
    // Limiter of each cell on [-1, kT]: sum of its outgoing face fractions. lim is laid out like
    // the velocity windows (which share one stride S), so its loop is one sweep over their
    // memory from (-1, -1) to (kT, kT): the cells of the halo columns in between are computed
    // too, and nothing reads them. (A fixed stride: the loop's offsets are constants.)
    constexpr std::ptrdiff_t S = kS;
    alignas(64) float limBuf[kS * kS];
    float* const lim = limBuf + kHalo * S + kHalo;
    {
        const float* __restrict ur = u.base;
        const float* __restrict vr = v.base;
        float* __restrict L = lim;
        const std::ptrdiff_t first = -S - 1, end = kT * S + kT + 1;
        for (std::ptrdiff_t x = first; x < end; ++x) {
            const float out = (maxSelect(0.0f, -ur[x]) + maxSelect(0.0f, ur[x + 1]) +
                               maxSelect(0.0f, -vr[x]) + maxSelect(0.0f, vr[x + S])) *
                              dtOverDx;
            const float inv = 1.0f / out;
            L[x] = out > 1.0f ? inv : 1.0f;
        }
    }
    for (int y = 0; y < kT; ++y) {
        const float* __restrict ur = u.row(y);
        const float* __restrict o = open.row(y);
        const float* __restrict L = lim + y * S;
        float* __restrict fu = f.fu + y * kFaceStride;
        for (int x = 0; x <= kT; ++x) {
            const float cv = ur[x] * dtOverDx;
            // A closed face carries +0 (what c = 0 times the finite limiter gives).
            const float fp = cv * L[x - 1], fn = cv * L[x];
            const float fr = cv > 0.0f ? fp : fn;
            fu[x] = minSelect(o[x], o[x - 1]) > 0.0f ? fr : 0.0f; // open holds 0 or 1
        }
    }
    for (int y = 0; y <= kT; ++y) {
        const float* __restrict vr = v.row(y);
        const float* __restrict o = open.row(y);
        const float* __restrict oUp = open.row(y - 1);
        const float* __restrict L = lim + y * S;
        const float* __restrict LUp = lim + (y - 1) * S;
        float* __restrict fv = f.fv + y * kT;
        for (int x = 0; x < kT; ++x) {
            const float cv = vr[x] * dtOverDx;
            const float fp = cv * LUp[x], fn = cv * L[x];
            const float fr = cv > 0.0f ? fp : fn;
            fv[x] = minSelect(o[x], oUp[x]) > 0.0f ? fr : 0.0f;
        }
    }
}
UG_SIM_KERNEL(void, faceFractionsFromVelocity,
              (const Window& u, const Window& v, const Window& open, float dtOverDx, FaceFractions& f),
              faceFractionsFromVelocityImpl, (u, v, open, dtOverDx, f))

UG_SIM_KERNEL_BODY void transportByFractionsImpl(const FaceFractions& f, const Window& q,
                                                 const Window* mobility, float* out)
{
    // With zero fractions every flux is c q = +-0 for finite q, and r + (+-0) - (+-0) ... is
    // r, or a zero when r is one: the result is max(0, r), bit for bit.
    if (f.still && !mobility && fluxInputsFinite(q)) {
        for (int y = 0; y < kT; ++y) {
            const float* __restrict r = q.row(y);
            float* __restrict o = out + y * kT;
            for (int x = 0; x < kT; ++x)
                o[x] = maxSelect(0.0f, r[x]);
        }
        return;
    }
    if (mobility)
        transport<true>(f, q, mobility, out);
    else
        transport<false>(f, q, mobility, out);
}
UG_SIM_KERNEL(void, transportByFractions,
              (const FaceFractions& f, const Window& q, const Window* mobility, float* out),
              transportByFractionsImpl, (f, q, mobility, out))

} // namespace ug::sim::ops
