#pragma once
// The once-per-step wet stage after transport: absorption into the paper, evaporation
// (stronger towards the edge of the wet area, by 1 - M'), capillary diffusion in the paper (Curtis's
// rule, as conservative face fluxes), pigment deposition and lifting (Curtis
// TransferPigment in Van Laerhoven's time-explicit form, with granulation by paper height),
// the drift of granulating pigment down the paper relief into its valleys through the surface
// water (fraction k gamma dt (h_a - h_b) relief / dx^2 of the higher cell's suspended pigment,
// all of a donor's downhill faces together at most half of it), the
// diffusion of suspended pigment between wet cells (what makes wet-on-wet bloom softly): it
// evens out concentrations in the water, face flux r min(t_a, t_b) (g_a / t_a - g_b / t_b)
// with t the cell's surface water at the start of the pass (the paper's holds no pigment; a
// cell wet by its paper water alone exchanges nothing), so pigment stays with
// deep water instead of spreading onto the thin film over the grain's peaks; r <= 1/8, so it
// is conservative and positive, and it is r (g_a - g_b) where the water is even. Then the
// settling of what is suspended when the water is gone.
#include "Paper.h"
#include "Pigment.h"
#include "SimParams.h"
#include "Window.h"

#include <array>
#include <vector>

namespace ug::sim::ops {

struct PaperTransferParams
{
    float dt = 0.0f;
    float speed = 1.0f;         // drying speed (0 paused or permanently wet)
    float absorption = 0.0f;    // mm/s
    float evaporation = 0.0f;   // mm/s
    float edgeEvaporation = 0.0f;
    float capEvaporation = 0.0f;
    float capRate = 0.0f;       // min(1/4, D dt / dx^2) per face
    float capSource = 0.5f;
    float capMin = 0.0f, capMax = 0.0f, capScale = 0.0f;
    float wetThreshold = 1e-4f;
    float fullWater = 0.2f;
    float depositRate = 0.0f, liftRate = 0.0f;
    float pigmentDiffusion = 0.0f; // per-face rate, min(1/8, D dt / dx^2)
    // k relief dt / dx^2: fraction per unit (normalised) height drop, times gamma.
    float granulationDrift = 0.0f;
    bool settleWhenDry = true; // false while permanently wet
    int slots = 0;
    std::array<float, 16> density{}, staining{}, granulation{};
    static constexpr int kHalo = 1;
};

struct PaperTransferIn
{
    const Window* water;      // halo >= 1 (the pigment diffusion reads its neighbours)
    const Window* paperWater; // halo 1
    const Window* height;     // halo 1
    const Window* absorbency; // halo 0
    const Window* wetMask;    // halo 1
    const Window* open;       // halo 1
    const Window* suspended[16]; // halo 1
    const float* deposited[16];
};

struct PaperTransferOut
{
    float* water;
    float* paperWater;
    float* wetness;
    float* suspended[16];
    float* deposited[16];
};

struct PaperTransferSums
{
    double evaporated = 0.0;          // surface water, mm summed over cells
    double capillaryEvaporated = 0.0; // paper water
    double absorbed = 0.0;            // surface -> paper
};

// The explicit diffusions and the granulation drift are capped per pass (pigment diffusion
// r <= 1/8 per face; the drift at most 1/2 of a donor over all its downhill faces together; so
// a cell never gives more than it holds; capillary r <= 1/4 per face): a step of dt whose rate times
// dt / dx^2 exceeds a cap runs the paper transfer as this many passes of dt / n, so that all
// three move as far as their coefficients say at any cell size and step. `driftRate` is the
// steepest donor's drift, granulationDriftRate(). A need within 1e-9 of a whole number takes
// that number (a rate that rounds a hair above its cap is capped, not given a pass more). At
// most kMaxPaperPasses (beyond that the rates are capped and move slower).
inline constexpr int kMaxPaperPasses = 16;
int paperTransferPasses(double pigmentDiffusion, double capillaryDiffusion, double driftRate, double dt,
                        double dx);
// The granulation drift of the steepest donor, as a rate like a diffusion coefficient (mm^2/s):
// per pass a face moves k gamma (h_a - h_b) relief dt / dx^2 of the higher cell's pigment, so a
// cell's downhill faces together k gamma S relief dt / dx^2, S its downhill sum (how far it
// stands above its lower neighbours, summed); this is k * relief * (the largest gamma) * (the
// paper's largest S, Paper::maxDownhillSum).
double granulationDriftRate(double driftPerSlope, double reliefMm, double maxGranulation,
                            double maxDownhillSum);
// The pass count of a layer's step of dt: its diffusions and its drift, from the paper's
// steepest donor and the most granulating of the layer's first `slots` pigments. What both
// backends run.
int paperTransferPassesFor(const SimParams& params, const Paper& paper, const std::vector<Pigment>& pigments,
                           int slots, double dt, double dx);

PaperTransferSums paperTransferTile(const PaperTransferParams& p, const PaperTransferIn& in, const PaperTransferOut& out);

} // namespace ug::sim::ops
