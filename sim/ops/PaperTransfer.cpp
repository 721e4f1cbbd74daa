#include "PaperTransfer.h"

#include <algorithm>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;
}

PaperTransferSums paperTransferTile(const PaperTransferParams& p, const PaperTransferIn& in, const PaperTransferOut& out)
{
    PaperTransferSums sums;
    auto capOf = [&](float h) { return p.capScale * (p.capMin + h * (p.capMax - p.capMin)); };
    // Capillary flux a -> b by Curtis's rule, the same float on both sides of a face.
    auto capFlux = [&](float sa, float ca, float oa, float sb, float cb, float ob) -> float {
        if (oa <= 0.0f || ob <= 0.0f || ca <= 0.0f || sa <= p.capSource * ca || sa <= sb)
            return 0.0f;
        return p.capRate * std::max(0.0f, std::min(sa - sb, cb - sb)) * 0.25f;
    };
    for (int y = 0; y < kT; ++y) {
        const float* w = in.water->row(y);
        const float* s = in.paperWater->row(y);
        const float* sUp = in.paperWater->row(y - 1);
        const float* sDn = in.paperWater->row(y + 1);
        const float* h = in.height->row(y);
        const float* hUp = in.height->row(y - 1);
        const float* hDn = in.height->row(y + 1);
        const float* ab = in.absorbency->row(y);
        const float* m = in.wetMask->row(y);
        const float* o = in.open->row(y);
        const float* oUp = in.open->row(y - 1);
        const float* oDn = in.open->row(y + 1);
        double evap = 0.0, capEvap = 0.0, absorbed = 0.0;
        for (int x = 0; x < kT; ++x) {
            const int i = y * kT + x;
            if (o[x] <= 0.0f) {
                // Closed cell (masked, or padding): nothing arrives, nothing settles.
                out.water[i] = w[x];
                out.paperWater[i] = s[x];
                out.wetness[i] = 0.0f;
                for (int k = 0; k < p.slots; ++k) {
                    out.suspended[k][i] = in.suspended[k]->at(x, y);
                    out.deposited[k][i] = in.deposited[k][i];
                }
                continue;
            }
            float wn = w[x];
            const float c = capOf(h[x]);
            // Absorption into the paper.
            const float a = std::clamp(std::min(p.absorption * ab[x] * p.speed * p.dt, c - s[x]), 0.0f, wn);
            wn -= a;
            // Evaporation, stronger towards the edge of the wet area (1 - M', WetMask).
            const float edge = m[x] > 0.0f ? 1.0f - m[x] : 0.0f;
            float e = std::min(wn, p.evaporation * p.speed * p.dt * (1.0f + p.edgeEvaporation * edge));
            wn -= e;
            if (wn < p.wetThreshold && p.speed > 0.0f) {
                e += wn;
                wn = 0.0f;
            }
            // Capillary diffusion from the old paper water.
            const float cl = capOf(h[x - 1]), cr = capOf(h[x + 1]), cu = capOf(hUp[x]), cd = capOf(hDn[x]);
            const float sc = s[x];
            const float in4 = capFlux(s[x - 1], cl, o[x - 1], sc, c, 1.0f) + capFlux(s[x + 1], cr, o[x + 1], sc, c, 1.0f) +
                              capFlux(sUp[x], cu, oUp[x], sc, c, 1.0f) + capFlux(sDn[x], cd, oDn[x], sc, c, 1.0f);
            const float out4 = capFlux(sc, c, 1.0f, s[x - 1], cl, o[x - 1]) + capFlux(sc, c, 1.0f, s[x + 1], cr, o[x + 1]) +
                               capFlux(sc, c, 1.0f, sUp[x], cu, oUp[x]) + capFlux(sc, c, 1.0f, sDn[x], cd, oDn[x]);
            float sn = std::max(0.0f, sc + a + in4 - out4);
            float ce = 0.0f;
            if (wn <= 0.0f) {
                ce = std::min(sn, p.capEvaporation * p.speed * p.dt);
                sn -= ce;
            }
            // Pigment: deposition and lifting where wet, settling when the water is gone.
            const float wf = std::clamp(wn / p.fullWater, 0.0f, 1.0f);
            const bool wet = m[x] > 0.0f || wn > 0.0f;
            for (int k = 0; k < p.slots; ++k) {
                const Window& gw = *in.suspended[k];
                float g = gw.at(x, y);
                if (m[x] > 0.0f && p.pigmentDiffusion > 0.0f) {
                    // Between two wet cells only; same float on both sides of a face.
                    auto face = [&](float ga, float gb, float ma, float mb) {
                        return (ma > 0.0f && mb > 0.0f) ? p.pigmentDiffusion * (ga - gb) : 0.0f;
                    };
                    // Granulating pigment drifts downhill: flux from the higher cell.
                    const float drift = p.granulationDrift * p.granulation[k];
                    auto down = [&](float ga, float ha, float gb, float hb, float ma, float mb) {
                        if (ma <= 0.0f || mb <= 0.0f)
                            return 0.0f;
                        const float dh = ha - hb;
                        return dh > 0.0f ? std::min(0.125f, drift * dh) * ga : -std::min(0.125f, -drift * dh) * gb;
                    };
                    const float g0 = g;
                    const float hc = h[x];
                    g += face(gw.at(x - 1, y), g0, m[x - 1], 1.0f) + face(gw.at(x + 1, y), g0, m[x + 1], 1.0f) +
                         face(gw.at(x, y - 1), g0, in.wetMask->at(x, y - 1), 1.0f) +
                         face(gw.at(x, y + 1), g0, in.wetMask->at(x, y + 1), 1.0f);
                    if (drift > 0.0f)
                        g += down(gw.at(x - 1, y), h[x - 1], g0, hc, m[x - 1], 1.0f) +
                             down(gw.at(x + 1, y), h[x + 1], g0, hc, m[x + 1], 1.0f) +
                             down(gw.at(x, y - 1), hUp[x], g0, hc, in.wetMask->at(x, y - 1), 1.0f) +
                             down(gw.at(x, y + 1), hDn[x], g0, hc, in.wetMask->at(x, y + 1), 1.0f);
                }
                float d = in.deposited[k][i];
                if (wet) {
                    const float gam = p.granulation[k];
                    const float down = g * std::clamp(p.depositRate * p.density[k] * p.dt * (1.0f - wf) *
                                                          (1.0f - h[x] * gam),
                                                      0.0f, 1.0f);
                    const float up = d * std::clamp(p.liftRate * p.density[k] / p.staining[k] * p.dt * wf *
                                                        (1.0f - (1.0f - h[x]) * gam),
                                                    0.0f, 1.0f);
                    g = g - down + up;
                    d = d + down - up;
                }
                if (wn <= 0.0f && p.settleWhenDry) {
                    d += g;
                    g = 0.0f;
                }
                out.suspended[k][i] = std::max(0.0f, g);
                out.deposited[k][i] = std::max(0.0f, d);
            }
            out.water[i] = wn;
            out.paperWater[i] = sn;
            out.wetness[i] = std::min(1.0f, (wn + 0.5f * sn) / p.fullWater);
            evap += e;
            capEvap += ce;
            absorbed += a;
        }
        sums.evaporated += evap;
        sums.capillaryEvaporated += capEvap;
        sums.absorbed += absorbed;
    }
    return sums;
}

} // namespace ug::sim::ops
