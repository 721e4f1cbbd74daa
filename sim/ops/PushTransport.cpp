#include "PushTransport.h"

#include <algorithm>
#include <cmath>

namespace ug::sim::ops {

std::vector<PushedChannel> pushedChannels(const SimParams& params, int slots, bool impasto)
{
    std::vector<PushedChannel> moved;
    if (params.fluid)
        moved.push_back({int(Channel::Water), 0});
    if (impasto)
        moved.push_back({int(Channel::PaintVolume), 2});
    for (int k = 0; k < slots; ++k) {
        moved.push_back({CanvasState::suspendedChannel(k), impasto ? 2 : 0});
        if (params.depositMobility > 0.0)
            moved.push_back({CanvasState::depositedChannel(k), 1});
    }
    return moved;
}

namespace {
constexpr int kT = kTileSize;
}

void pushVelocityWindows(const PushParams& p, const Window& open, Window& u, Window& v)
{
    constexpr int C = kT + 6; // cells [-3, kT + 3)
    thread_local std::vector<float> wBuf;
    wBuf.assign(std::size_t(C) * C, 0.0f);
    auto W = [&](int x, int y) -> float& { return wBuf[std::size_t(y + 3) * C + (x + 3)]; };
    // Cells whose row or column lies beyond the footprint's support weigh exactly +0: their W
    // is pressure * +0 (which is -0 for a pressure of -0), without evaluating the weight.
    const double support = p.footprint->supportMm();
    auto within = [&](float mm, double centre) { return std::abs(double(mm) - centre) <= support; };
    const float beyond = p.pressure * 0.0f;
    bool colIn[C];
    for (int x = -3; x < kT + 3; ++x)
        colIn[x + 3] = within(p.x0Mm + x * p.dx, p.footprint->centreX());
    for (int y = -3; y < kT + 3; ++y) {
        const bool rowIn = within(p.y0Mm + y * p.dx, p.footprint->centreY());
        for (int x = -3; x < kT + 3; ++x) {
            const bool in = rowIn && colIn[x + 3];
            W(x, y) =
                open.at(x, y) > 0.0f
                    ? (in ? p.pressure * p.footprint->weight(p.x0Mm + x * p.dx, p.y0Mm + y * p.dx) : beyond)
                    : 0.0f;
        }
    }
    for (int y = -2; y < kT + 2; ++y)
        for (int x = -2; x < kT + 2; ++x) {
            const bool ou = open.at(x, y) > 0.0f && open.at(x - 1, y) > 0.0f;
            const bool ov = open.at(x, y) > 0.0f && open.at(x, y - 1) > 0.0f;
            u.row(y)[x] = ou ? p.vx * 0.5f * (W(x - 1, y) + W(x, y)) : 0.0f;
            v.row(y)[x] = ov ? p.vy * 0.5f * (W(x, y - 1) + W(x, y)) : 0.0f;
        }
}

int flattenPasses(double dt, double dx)
{
    const double need = kFlattenDiffusion * dt / (dx * dx) / kFlattenMaxRate;
    // A need within 1e-9 of a whole number takes that number (0.2 mm at 1/60 s is one pass).
    return int(std::clamp(std::ceil(need * (1.0 - 1e-9)), 1.0, double(kMaxFlattenPasses)));
}

double flattenRate(double dt, double dx, int passes)
{
    return std::min(kFlattenMaxRate, kFlattenDiffusion * dt / (double(passes) * dx * dx));
}

void flattenTile(const FlattenParams& p, const Window& open, const Window& volume, const Window& mobility,
                 const Window* const* pigments, int count, float* outVolume, float* const* outPigments)
{
    constexpr int C = kT + 2;
    float wgt[C * C];
    auto Wt = [&](int x, int y) -> float& { return wgt[(y + 1) * C + (x + 1)]; };
    for (int y = -1; y < kT + 1; ++y)
        for (int x = -1; x < kT + 1; ++x)
            Wt(x, y) = p.footprint->weight(p.x0Mm + x * p.dx, p.y0Mm + y * p.dx);
    // Volume flux a -> b (>= 0), identical on both sides of a tile border.
    auto flux = [&](int ax, int ay, int bx, int by) -> float {
        if (open.at(ax, ay) <= 0.0f || open.at(bx, by) <= 0.0f)
            return 0.0f;
        const float va = volume.at(ax, ay), vb = volume.at(bx, by);
        if (va <= vb)
            return 0.0f;
        const float k = std::clamp(p.strength * 0.5f * (Wt(ax, ay) + Wt(bx, by)), 0.0f, 1.0f);
        return k * (va - vb) * mobility.at(ax, ay) * p.rate;
    };
    for (int y = 0; y < kT; ++y)
        for (int x = 0; x < kT; ++x) {
            const int i = y * kT + x;
            const int nx[4] = {x - 1, x + 1, x, x};
            const int ny[4] = {y, y, y - 1, y + 1};
            const float vc = volume.at(x, y);
            float dv = 0.0f;
            float dg[16] = {};
            for (int n = 0; n < 4; ++n) {
                const float in = flux(nx[n], ny[n], x, y);
                const float out = flux(x, y, nx[n], ny[n]);
                dv += in - out;
                if (in > 0.0f) {
                    const float frac = in / volume.at(nx[n], ny[n]);
                    for (int k = 0; k < count; ++k)
                        dg[k] += frac * pigments[k]->at(nx[n], ny[n]);
                }
                if (out > 0.0f) {
                    const float frac = out / vc;
                    for (int k = 0; k < count; ++k)
                        dg[k] -= frac * pigments[k]->at(x, y);
                }
            }
            outVolume[i] = std::max(0.0f, vc + dv);
            for (int k = 0; k < count; ++k)
                outPigments[k][i] = std::max(0.0f, pigments[k]->at(x, y) + dg[k]);
        }
}

} // namespace ug::sim::ops
