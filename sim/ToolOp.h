#pragma once
// One tool contact turned into a simulation operation, in canvas millimetres.
//
// The tools and input layers fill this plain struct from a Contact and hand it to a
// Stepper; everything is explicit (position, velocity, elapsed time dt) so that a recorded
// session replays bit for bit. validate() throws std::invalid_argument naming the field.
#include "CanvasState.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace ug::sim {

struct ToolResult;

enum class ToolKind : int {
    Deposit = 0,   // brush: lays pigment and water, picks pigment up (bidirectional)
    Push,          // finger: moves everything under the footprint with the contact
    Absorb,        // tissue, sponge: takes water and suspended pigment, textured
    RemovePigment, // pigment eraser
    RemoveWater,   // water eraser
    Dry,           // dryer: evaporates locally, settles what was suspended
    Wet,           // spray: adds water in droplets
    Spatula,       // push that also flattens impasto paint volume
    DryDeposit,    // pastel, pencil: deposits on the paper grain by pressure
};
inline constexpr int kToolKindCount = 9;

// A sampled contact shape: width x height values (0..1), cellMm apart, centred on the
// contact position. Empty values: use the soft disc of ToolOp::radius and hardness.
struct Footprint
{
    int width = 0;
    int height = 0;
    double cellMm = 0.0;
    std::vector<float> values;
    bool isEmpty() const { return values.empty(); }
};

// Pigment carried by a brush (or taken by an eraser): a weight per slot and an amount in
// pigment thickness units at full footprint weight.
struct PigmentLoad
{
    std::array<float, kMaxPigmentSlots> weights{};
    float amount = 0.0f;
};

// The rate tools (Absorb, RemoveWater, Dry, Wet: tissue and sponge, water eraser, dryer,
// spray) act for the time an op covers: their strength is the fraction (or, for the spray,
// the share of its water) per this many seconds, so that a device sampling faster (a 240 Hz
// pen against a 60 Hz mouse) or a contact held still acts as long, not as often. The contact
// tools (Deposit, DryDeposit, RemovePigment) apply their strength at a rate too
// (contactExposure), and Push moves by its velocity.
inline constexpr double kToolRateSeconds = 1.0 / 60.0;
// How far a contact tool travels for one application of its strength, as a fraction of its
// reach (strokeSpacingMm).
inline constexpr double kStrokeSpacing = 0.3;

struct ToolOp
{
    ToolKind kind = ToolKind::Deposit;
    double x = 0.0, y = 0.0;   // mm, position at the start of the interval dt
    double vx = 0.0, vy = 0.0; // mm/s over the interval
    double radius = 1.0;       // mm
    double hardness = 0.5;     // 0 soft falloff from the centre .. 1 hard disc
    Footprint footprint;
    double pressure = 1.0;     // 0..1
    double tiltX = 0.0, tiltY = 0.0; // radians; stretches the disc along the tilt
    PigmentLoad pigment;
    double water = 0.0;        // mm of water at full weight (Deposit, Wet)
    double strength = 1.0;     // 0..1: transfer / removal fraction
    double dt = 1.0 / 60.0;    // s the contact covers
    double drybrush = 0.0;     // 0..1: cells with paper height below this get nothing
    std::uint32_t seed = 0;    // texture of tissue, sponge and spray
    // Deposit: the most water (mm^3) the tool may gain from the canvas (taken minus given):
    // what a brush still has room for. The stepper lowers the whole transfer (as a lower
    // strength would) so that the op stays within it; what is not taken stays on the canvas.
    // Infinity: no limit.
    double maxWaterIntake = std::numeric_limits<double>::infinity();

    // Throws std::invalid_argument naming the first bad field and its value.
    void validate(int pigmentSlots) const;
    // Whether the intake limit applies to this op (a Deposit with a finite limit).
    bool limitsIntake() const;
};

// The strength at which an op with an intake limit (ToolOp::limitsIntake) takes as much as
// the tool has room for and no more. The water an op gains grows with its strength, but not in
// proportion (a fraction f over e applications is 1 - (1 - f)^e), so the steppers search: run
// the op, hand its result to next(); while it returns true, put the canvas back and run again
// at `strength`. It settles on a strength whose gain is within the limit and, where the op would
// take more, at least 99.9% of it (regula falsi between the best run within and the least run
// over the limit; after kMaxRuns runs, or with no room at all, the best run within, which may be
// the op at strength 0).
class IntakeSearch
{
public:
    static constexpr int kMaxRuns = 10;
    // cellAreaMm2 turns the results' per-area sums into volumes.
    IntakeSearch(const ToolOp& op, double cellAreaMm2);
    // The result of the run at `strength` (the op's own first). True: run again at `strength`.
    bool next(const ToolResult& result, double& strength);

private:
    double m_limit;
    double m_cellArea;
    int m_runs = 0;
    bool m_final = false;
    int m_side = 0;                    // the end the last run replaced: -1 within, 1 over
    double m_lo = 0.0, m_loGain = 0.0; // strength and gain - target of the best run within the limit
    double m_hi = 0.0, m_hiGain = 0.0; // of the least run over it
};

// kStrokeSpacing of the op's reach (its radius, or half the larger side of its sampled
// footprint), at least one cell of cellMm: how far a contact tool moves for one application of
// its strength. The application splits a fast stroke's samples into pieces this far apart.
double strokeSpacingMm(const ToolOp& op, double cellMm);
// How many applications of its strength a contact tool (Deposit, DryDeposit, RemovePigment)
// makes over the op: dt times the faster of one per kToolRateSeconds (a tool held still or
// crawling keeps working as long as it is held) and one per spacing travelled (a fast stroke
// lays as much per distance). A rate, so that a device sampling faster, or a stroke split into
// pieces, gives the same: a fraction f per application becomes 1 - (1 - f)^e over the op, an
// amount f becomes e f. (With a 60 Hz mouse this is what one application per sample, or per
// piece of a fast stroke, gave before.)
double contactExposure(const ToolOp& op, double cellMm);

// What an operation moved between the tool and the canvas, summed over cells (per-area
// amounts times cell count, the same units as CanvasState::total).
struct ToolResult
{
    std::array<double, kMaxPigmentSlots> pigmentTaken{}; // canvas -> tool
    std::array<double, kMaxPigmentSlots> pigmentGiven{}; // tool -> canvas
    double waterTaken = 0.0;
    double waterGiven = 0.0;
    double volumeTaken = 0.0;
    double volumeGiven = 0.0;
    int cellsTouched = 0;
};

} // namespace ug::sim
