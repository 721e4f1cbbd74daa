#include "PaperTransfer.h"
#include "KernelDispatch.h"

#include <algorithm>
#include <cmath>

namespace ug::sim::ops {

namespace {
constexpr int kT = kTileSize;
}

// The cell rule, once per cell (the scalar definition this was written from):
//   closed cell: everything stays, wetness 0, nothing counted;
//   a = clamp(min(absorption ab S dt, c - s), 0, w); e = min(w - a, evaporation S dt (1 + edge (1 - M')));
//   water below the threshold evaporates at once; capillary in/out fluxes by Curtis's rule;
//   pigment diffusion and drift between wet cells, deposition / lifting where wet, settling
//   where dry. The loops below evaluate exactly these float expressions in the same order,
//   as branch-free selects over rows so that they vectorise; the sums are accumulated in
//   double (see the end).
UG_SIM_KERNEL_BODY PaperTransferSums paperTransferTileImpl(const PaperTransferParams& p,
                                                           const PaperTransferIn& in,
                                                           const PaperTransferOut& out)
{
    PaperTransferSums sums;
    const float capScale = p.capScale, capMin = p.capMin, capRange = p.capMax - p.capMin;
    const float capSource = p.capSource, capRate = p.capRate;
    const float absorption = p.absorption, speed = p.speed, dt = p.dt;
    const float evapStep = p.evaporation * p.speed * p.dt;
    const float edgeEvaporation = p.edgeEvaporation, wetThreshold = p.wetThreshold;
    const float capEvapStep = p.capEvaporation * p.speed * p.dt;
    const float fullWater = p.fullWater;
    const bool speedOn = p.speed > 0.0f;
    const float pd = p.pigmentDiffusion;
    // The diffused plane carries the granulation drift too, so either one makes it count.
    const bool diffuse = p.pigmentDiffusion > 0.0f || p.granulationDrift > 0.0f;
    const float settle = p.settleWhenDry ? 1.0f : 0.0f;
    auto capOf = [=](float h) { return capScale * (capMin + h * capRange); };
    // Capillary flux a -> b by Curtis's rule, the same float on both sides of a face.
    auto capFlux = [=](float sa, float ca, float oa, float sb, float cb, float ob) -> float {
        float f = capRate * maxSelect(0.0f, minSelect(sa - sb, cb - sb));
        f = sa <= sb ? 0.0f : f;
        f = sa <= capSource * ca ? 0.0f : f;
        f = ca <= 0.0f ? 0.0f : f;
        f = ob <= 0.0f ? 0.0f : f;
        return oa <= 0.0f ? 0.0f : f;
    };
    // Per-row scratch: the cell's new water, water fraction and conditions (0 or 1).
    alignas(64) float wnR[kT], snR[kT], inR[kT], gR[kT], wfR[kT], openR[kT], wetR[kT], dryR[kT], eR[kT],
        ceR[kT], aR[kT];
    alignas(64) float capC[kT + 2];
    // The inverse of the surface water a cell's suspended pigment is mixed into (at the start
    // of the pass; 0 where there is none), on the tile and a ring of one cell: the diffusion
    // evens out concentrations, not amounts. (The paper's own water holds no pigment.)
    constexpr int kRs = kT + 2;
    alignas(64) float waterInv[kRs * kRs];
    if (diffuse)
        for (int y = -1; y < kT + 1; ++y) {
            const float* __restrict w = in.water->row(y);
            float* __restrict inv = waterInv + (y + 1) * kRs + 1;
            for (int x = -1; x < kT + 1; ++x) {
                const float r = 1.0f / w[x];
                inv[x] = w[x] > 0.0f ? r : 0.0f;
            }
        }
    // The granulation drift's downhill sum of each cell on the tile and a ring of one: the
    // height it stands above its open neighbours, sum of max(0, h - h_n). A cell's drift leaves
    // by its downhill faces in proportion to their drops, all of them together at most half its
    // pigment per pass (the other half is the diffusion's, at most 4 x 1/8), so a cell with one
    // steep face is not held to the eighth a per-face cap would give it.
    bool anyDrift = false;
    for (int k = 0; k < p.slots; ++k)
        anyDrift = anyDrift || p.granulationDrift * p.granulation[std::size_t(k)] > 0.0f;
    alignas(64) float downInv[kRs * kRs]; // 1 / downhill sum (+inf on a cell with none)
    // 1 where the drift may carry pigment in or out: surface water at the pass's start and the
    // step's wet mask (a cell dried in an earlier pass, or wet only in its paper, is not).
    alignas(64) float carries[kRs * kRs];
    if (anyDrift)
        for (int y = -1; y < kT + 1; ++y) {
            const float* __restrict w = in.water->row(y);
            const float* __restrict m = in.wetMask->row(y);
            float* __restrict cr = carries + (y + 1) * kRs + 1;
            for (int x = -1; x < kT + 1; ++x)
                cr[x] = (w[x] > 0.0f) & (m[x] > 0.0f) ? 1.0f : 0.0f;
            const float* __restrict h = in.height->row(y);
            const float* __restrict hUp = in.height->row(y - 1);
            const float* __restrict hDn = in.height->row(y + 1);
            const float* __restrict o = in.open->row(y);
            const float* __restrict oUp = in.open->row(y - 1);
            const float* __restrict oDn = in.open->row(y + 1);
            float* __restrict ds = downInv + (y + 1) * kRs + 1;
            for (int x = -1; x < kT + 1; ++x) {
                const float hc = h[x];
                const float l = o[x - 1] > 0.0f ? maxSelect(0.0f, hc - h[x - 1]) : 0.0f;
                const float r = o[x + 1] > 0.0f ? maxSelect(0.0f, hc - h[x + 1]) : 0.0f;
                const float u = oUp[x] > 0.0f ? maxSelect(0.0f, hc - hUp[x]) : 0.0f;
                const float d = oDn[x] > 0.0f ? maxSelect(0.0f, hc - hDn[x]) : 0.0f;
                ds[x] = 1.0f / (((l + r) + u) + d);
            }
        }
    constexpr int kLanes = 8;
    static_assert(kT % kLanes == 0);
    alignas(64) double evapLanes[kLanes] = {}, capEvapLanes[kLanes] = {}, absorbedLanes[kLanes] = {};
    for (int y = 0; y < kT; ++y) {
        const float* __restrict w = in.water->row(y);
        const float* __restrict s = in.paperWater->row(y);
        const float* __restrict sUp = in.paperWater->row(y - 1);
        const float* __restrict sDn = in.paperWater->row(y + 1);
        const float* __restrict h = in.height->row(y);
        const float* __restrict hUp = in.height->row(y - 1);
        const float* __restrict hDn = in.height->row(y + 1);
        const float* __restrict ab = in.absorbency->row(y);
        const float* __restrict m = in.wetMask->row(y);
        const float* __restrict o = in.open->row(y);
        const float* __restrict oUp = in.open->row(y - 1);
        const float* __restrict oDn = in.open->row(y + 1);
        const int i0 = y * kT;
        float* __restrict cap = capC + 1;
        for (int x = -1; x < kT + 1; ++x)
            cap[x] = capOf(h[x]);
        float* __restrict outW = out.water + i0;
        float* __restrict outS = out.paperWater + i0;
        float* __restrict outWet = out.wetness + i0;
        // Absorption and evaporation.
        for (int x = 0; x < kT; ++x) {
            const float c = cap[x];
            // Absorption into the paper.
            const float a = clampSelect(minSelect(absorption * ab[x] * speed * dt, c - s[x]), 0.0f, w[x]);
            float wn = w[x] - a;
            // Evaporation, stronger towards the edge of the wet area (1 - M', WetMask).
            const float edge = m[x] > 0.0f ? 1.0f - m[x] : 0.0f;
            const float e0 = minSelect(wn, evapStep * (1.0f + edgeEvaporation * edge));
            wn -= e0;
            const bool gone = (wn < wetThreshold) & speedOn;
            const float eAll = e0 + wn;
            eR[x] = gone ? eAll : e0;
            wnR[x] = gone ? 0.0f : wn;
            aR[x] = a;
        }
        // Capillary diffusion from the old paper water: what flows in, then what flows out.
        for (int x = 0; x < kT; ++x) {
            const float c = cap[x], sc = s[x];
            inR[x] = capFlux(s[x - 1], cap[x - 1], o[x - 1], sc, c, 1.0f) +
                     capFlux(s[x + 1], cap[x + 1], o[x + 1], sc, c, 1.0f) +
                     capFlux(sUp[x], capOf(hUp[x]), oUp[x], sc, c, 1.0f) +
                     capFlux(sDn[x], capOf(hDn[x]), oDn[x], sc, c, 1.0f);
        }
        // Outflow: the source conditions of the centre cell are shared by its four faces (a
        // cell that is no source gives 0 + 0 + 0 + 0 = 0).
        auto outFlux = [=](float sa, float sb, float cb, float ob) -> float {
            const float f = capRate * maxSelect(0.0f, minSelect(sa - sb, cb - sb));
            const float g = sa <= sb ? 0.0f : f;
            return ob <= 0.0f ? 0.0f : g;
        };
        for (int x = 0; x < kT; ++x) {
            const float c = cap[x], sc = s[x];
            const float sum =
                outFlux(sc, s[x - 1], cap[x - 1], o[x - 1]) + outFlux(sc, s[x + 1], cap[x + 1], o[x + 1]) +
                outFlux(sc, sUp[x], capOf(hUp[x]), oUp[x]) + outFlux(sc, sDn[x], capOf(hDn[x]), oDn[x]);
            const bool source = !(c <= 0.0f) & !(sc <= capSource * c);
            const float out4 = source ? sum : 0.0f;
            snR[x] = maxSelect(0.0f, sc + aR[x] + inR[x] - out4);
        }
        for (int x = 0; x < kT; ++x) {
            const float wn = wnR[x];
            const float sn = snR[x];
            const bool noWater = wn <= 0.0f;
            const float ce0 = minSelect(sn, capEvapStep);
            const float snE = sn - ce0;
            ceR[x] = noWater ? ce0 : 0.0f;
            snR[x] = noWater ? snE : sn;
            wfR[x] = clampSelect(wn / fullWater, 0.0f, 1.0f);
            dryR[x] = noWater ? settle : 0.0f;
        }
        // A closed cell (masked, or padding): nothing arrives, nothing settles, nothing counted.
        for (int x = 0; x < kT; ++x) {
            const float wetness = minSelect(1.0f, (wnR[x] + 0.5f * snR[x]) / fullWater);
            outWet[x] = o[x] <= 0.0f ? 0.0f : wetness;
        }
        for (int x = 0; x < kT; ++x)
            outW[x] = blend(o[x] <= 0.0f, w[x], wnR[x]);
        for (int x = 0; x < kT; ++x)
            outS[x] = blend(o[x] <= 0.0f, s[x], snR[x]);
        for (int x = 0; x < kT; ++x) {
            openR[x] = o[x] <= 0.0f ? 0.0f : 1.0f;
            wetR[x] = m[x] > 0.0f ? 1.0f : (wnR[x] > 0.0f ? 1.0f : 0.0f);
        }
        for (int x = 0; x < kT; ++x)
            eR[x] = o[x] <= 0.0f ? 0.0f : eR[x];
        for (int x = 0; x < kT; ++x)
            ceR[x] = o[x] <= 0.0f ? 0.0f : ceR[x];
        for (int x = 0; x < kT; ++x)
            aR[x] = o[x] <= 0.0f ? 0.0f : aR[x];
        // Pigment: deposition and lifting where wet, settling when the water is gone.
        const float* __restrict mUp = in.wetMask->row(y - 1);
        const float* __restrict mDn = in.wetMask->row(y + 1);
        for (int k = 0; k < p.slots; ++k) {
            const Window& gw = *in.suspended[k];
            const float* __restrict gr = gw.row(y);
            const float* __restrict gUp = gw.row(y - 1);
            const float* __restrict gDn = gw.row(y + 1);
            const float* __restrict dep = in.deposited[k] + i0;
            float* __restrict oG = out.suspended[k] + i0;
            float* __restrict oD = out.deposited[k] + i0;
            // Granulating pigment drifts downhill: flux from the higher cell.
            const float drift = p.granulationDrift * p.granulation[k];
            // A donor's share of its drift that may leave this pass, min(1, (1/2) / (drift S)),
            // as min(1, c / S) with c = (1/2) / drift: the same float wherever the cell is a
            // donor (a cell with no downhill face, 1 / S = +inf, gives nothing anyway).
            const float driftCap = drift > 0.0f ? 0.5f / drift : 0.0f;
            const float gam = p.granulation[k];
            const float kDep = p.depositRate * p.density[k] * p.dt;
            const float kLift = p.liftRate * p.density[k] / p.staining[k] * p.dt;
            // Between two wet cells only, by the difference of concentrations through the
            // shallower water (so at most pd of the donor's pigment); the same float, negated,
            // on both sides of a face.
            auto face = [=](float ga, float ia, float ta, float gb, float ib, float tb, float ma) {
                const float q = pd * minSelect(ta, tb);
                const float f = q * (ga * ia - gb * ib);
                return ma > 0.0f ? f : 0.0f;
            };
            const float* __restrict tr = in.water->row(y);
            const float* __restrict tUp = in.water->row(y - 1);
            const float* __restrict tDn = in.water->row(y + 1);
            const float* __restrict ir = waterInv + (y + 1) * kRs + 1;
            const float* __restrict iUp = ir - kRs;
            const float* __restrict iDn = ir + kRs;
            // Each donor's pigment that may drift, min(1, c / S) g, on rows y - 1 .. y + 1 of the
            // tile and its ring. A face carries (drift dh) times the higher cell's: the same
            // float, negated, on both sides. Through the surface water only (`carries`): a face
            // with a dry side carries nothing, as the diffusion's min(t_a, t_b).
            alignas(64) float driftable[3][kRs];
            if (drift > 0.0f)
                for (int j = 0; j < 3; ++j) {
                    const float* __restrict g = gw.row(y - 1 + j);
                    const float* __restrict li = downInv + (y + j) * kRs + 1;
                    float* __restrict kr = driftable[j] + 1;
                    for (int x = -1; x < kT + 1; ++x)
                        kr[x] = minSelect(1.0f, driftCap * li[x]) * g[x];
                }
            const float* __restrict kUp = driftable[0] + 1;
            const float* __restrict kr = driftable[1] + 1;
            const float* __restrict kDn = driftable[2] + 1;
            const float* __restrict cr = carries + (y + 1) * kRs + 1;
            const float* __restrict cUp = cr - kRs;
            const float* __restrict cDn = cr + kRs;
            auto down = [=](float ha, float ka, float ca, float hc, float kc) {
                const float dh = ha - hc;
                const float k = dh > 0.0f ? ka : kc;
                const float f = drift * dh * k;
                return ca > 0.0f ? f : 0.0f;
            };
            if (diffuse)
                for (int x = 0; x < kT; ++x) {
                    const float g0 = gr[x], ic = ir[x], tc = tr[x];
                    gR[x] = g0 + (face(gr[x - 1], ir[x - 1], tr[x - 1], g0, ic, tc, m[x - 1]) +
                                  face(gr[x + 1], ir[x + 1], tr[x + 1], g0, ic, tc, m[x + 1]) +
                                  face(gUp[x], iUp[x], tUp[x], g0, ic, tc, mUp[x]) +
                                  face(gDn[x], iDn[x], tDn[x], g0, ic, tc, mDn[x]));
                }
            if (drift > 0.0f)
                for (int x = 0; x < kT; ++x) {
                    const float hc = h[x], kc = kr[x];
                    const float in4 = down(h[x - 1], kr[x - 1], cr[x - 1], hc, kc) +
                                      down(h[x + 1], kr[x + 1], cr[x + 1], hc, kc) +
                                      down(hUp[x], kUp[x], cUp[x], hc, kc) +
                                      down(hDn[x], kDn[x], cDn[x], hc, kc);
                    gR[x] += cr[x] > 0.0f ? in4 : 0.0f;
                }
            for (int x = 0; x < kT; ++x) {
                const float g0 = gr[x];
                const float hc = h[x];
                const bool diffused = (m[x] > 0.0f) & diffuse;
                float g = diffused ? gR[x] : g0;
                float d = dep[x];
                const float wf = wfR[x];
                const float dn = g * clampSelect(kDep * (1.0f - wf) * (1.0f - hc * gam), 0.0f, 1.0f);
                const float up = d * clampSelect(kLift * wf * (1.0f - (1.0f - hc) * gam), 0.0f, 1.0f);
                const float gW = g - dn + up, dW = d + dn - up;
                const bool wet = wetR[x] != 0.0f;
                g = wet ? gW : g;
                d = wet ? dW : d;
                const bool settles = dryR[x] != 0.0f;
                const float dS = d + g;
                d = settles ? dS : d;
                g = settles ? 0.0f : g;
                const bool open = openR[x] != 0.0f;
                const float gOut = maxSelect(0.0f, g), dOut = maxSelect(0.0f, d);
                oG[x] = open ? gOut : g0;
                oD[x] = open ? dOut : dep[x];
            }
        }
        // The sums in kLanes running double sums (cell x into lane x % kLanes, rows in order),
        // added up in lane order at the end: the same numbers every run and for any thread
        // count, and vector adds instead of one chain of dependent adds per sum.
        for (int x0 = 0; x0 < kT; x0 += kLanes)
            for (int l = 0; l < kLanes; ++l) {
                evapLanes[l] += double(eR[x0 + l]);
                capEvapLanes[l] += double(ceR[x0 + l]);
                absorbedLanes[l] += double(aR[x0 + l]);
            }
    }
    for (int l = 0; l < kLanes; ++l) {
        sums.evaporated += evapLanes[l];
        sums.capillaryEvaporated += capEvapLanes[l];
        sums.absorbed += absorbedLanes[l];
    }
    return sums;
}
UG_SIM_KERNEL(PaperTransferSums, paperTransferTile,
              (const PaperTransferParams& p, const PaperTransferIn& in, const PaperTransferOut& out),
              paperTransferTileImpl, (p, in, out))

int paperTransferPasses(double pigmentDiffusion, double capillaryDiffusion, double driftRate, double dt,
                        double dx)
{
    const double r = dt / (dx * dx);
    const double need =
        std::max({1.0, pigmentDiffusion * r / 0.125, capillaryDiffusion * r / 0.25, driftRate * r / 0.5});
    return int(std::min<double>(kMaxPaperPasses, std::ceil(need * (1.0 - 1e-9))));
}

double granulationDriftRate(double driftPerSlope, double reliefMm, double maxGranulation,
                            double maxDownhillSum)
{
    return driftPerSlope * reliefMm * std::max(0.0, maxGranulation) * maxDownhillSum;
}

int paperTransferPassesFor(const SimParams& params, const Paper& paper, const std::vector<Pigment>& pigments,
                           int slots, double dt, double dx)
{
    double maxGranulation = 0.0;
    for (int k = 0; k < slots && k < int(pigments.size()); ++k)
        maxGranulation = std::max(maxGranulation, double(pigments[std::size_t(k)].granulation));
    const double driftRate = granulationDriftRate(params.granulationDrift, paper.reliefMm(), maxGranulation,
                                                  paper.maxDownhillSum());
    return paperTransferPasses(params.pigmentDiffusion, params.capillaryDiffusion, driftRate, dt, dx);
}

} // namespace ug::sim::ops
