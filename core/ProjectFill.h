#pragma once
// Deterministic, non-trivial paint for tests, benchmarks and `underglass-cli new --fill`:
// the first frame of each shot gets strokes of several pigments with water, deposits and
// paint volume; each later frame is its predecessor (copy-on-write) with about 5% of its
// tiles changed, as pushing paint from frame to frame does.
#include <cstdint>

namespace ug::core {

class Project;

void fillProject(Project& project, std::uint32_t seed, double changedTileFraction = 0.05);

} // namespace ug::core
