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
// tools (Deposit, DryDeposit, RemovePigment) transfer per op, and Push moves by its velocity.
inline constexpr double kToolRateSeconds = 1.0 / 60.0;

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
    // The factor [0, 1] the transfer must be scaled by so that `result` (the op's sums, in
    // per-area amounts; cellAreaMm2 turns them into volumes) stays within the intake limit.
    double intakeScale(const ToolResult& result, double cellAreaMm2) const;
};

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
