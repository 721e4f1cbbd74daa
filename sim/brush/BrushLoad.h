#pragma once
// The paint a virtual brush carries: water and several pigments at once (a dirty brush),
// exchanged with the canvas in both directions through Deposit operations.
//
// Amounts are physical: water in mm^3, pigment in thickness x mm^2 (the stepper's per-area
// amounts times the area they cover), so a stroke behaves the same at any canvas resolution.
// The brush presents its load to the canvas as concentrations proportional to what it holds
// (fill()); the stepper's ToolResult then says what really moved, and apply() books it, so the
// reservoir stays consistent: it runs dry as it deposits and gains what it picks up.
#include "BrushPreset.h"

#include "../ToolOp.h"

#include <array>

namespace ug::sim::brush {

class BrushLoad
{
public:
    // Water film (mm) a full brush lays where it touches: ToolOp::water at full load.
    static constexpr double kFullWaterMm = 0.3;

    BrushLoad() = default;
    // capacity: mm^3 of water the brush holds when full (> 0 and finite, else invalid_argument).
    explicit BrushLoad(double capacityMm3);
    // What a tuft of this (scaled) preset holds: its bundle volume x preset.capacity.
    static double capacityFor(const BrushPreset& scaledPreset);

    double capacity() const { return m_capacity; }
    double water() const { return m_water; }
    double pigment(int slot) const { return m_pigment[std::size_t(slot)]; }
    double totalPigment() const;
    // Pigment a full load of one pigment means (thickness x mm^2).
    double pigmentCapacity() const { return m_capacity / kFullWaterMm; }

    // Dips the brush in pigment `slot` (-1: none) to `load` (0..1 of a full load) and water to
    // `water` (0..1); whatever it carried is gone. These three throw std::invalid_argument for
    // a share outside [0, 1] or a slot outside -1..kMaxPigmentSlots - 1, and then change nothing.
    void reload(int slot, double load, double water);
    // Picks up a second pigment from the palette on top of what is there (0..1 of a full load).
    void addPigment(int slot, double load);
    // Rinsed: no pigment left, water at `water` (0..1) of the capacity.
    void clean(double water = 1.0);
    // The same brush at another size (capacity `capacityMm3`, > 0 and finite, else
    // std::invalid_argument): it keeps what it holds, except what a smaller one cannot: water
    // over the new capacity runs off with its share of the pigment (the concentration stays),
    // and pigment over the new pigment capacity goes with it. Nothing is created.
    BrushLoad resized(double capacityMm3) const;
    // A reservoir as a recording stored it; false (and unchanged) when an amount is negative,
    // not finite, or the water exceeds the capacity.
    bool restore(double water, const std::array<double, kMaxPigmentSlots>& pigment);
    const std::array<double, kMaxPigmentSlots>& pigments() const { return m_pigment; }

    // Sets op.water and op.pigment from the load, lowers op.strength so that the op cannot
    // give more than the brush holds, and sets op.maxWaterIntake to the room left, so that it
    // cannot take more water than it holds either. footprintAreaMm2: sum of footprint weights
    // x sample area (finite, >= 0, else std::invalid_argument).
    void fill(ToolOp& op, double footprintAreaMm2) const;
    // Books what the stepper moved: ToolResult sums (per-cell amounts) x the cell area (mm^2).
    // An op filled by fill() keeps the water within the capacity.
    void apply(const ToolResult& result, double cellAreaMm2);

private:
    double m_capacity = 1.0;
    double m_water = 0.0;
    std::array<double, kMaxPigmentSlots> m_pigment{};
};

} // namespace ug::sim::brush
