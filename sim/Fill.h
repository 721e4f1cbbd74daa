#pragma once
// Deterministic demonstration paint for `underglass-cli new --fill` and for benchmarks:
// a few soft blobs and strokes of every pigment slot with water, paint volume and settled
// pigment, from a seed. Fast (one pass over the cells the shapes cover).
#include "CanvasState.h"

#include <cstdint>

namespace ug::sim {

void fillDemoPaint(CanvasState& state, const CanvasGeometry& geometry, std::uint32_t seed);

} // namespace ug::sim
