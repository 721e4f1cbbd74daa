#include "PaintDrying.h"

#include "TiledGrid.h"

#include <algorithm>

namespace ug::sim::ops {

void paintDryingTile(const PaintDryingParams& p, const PaintDryingTile& t)
{
    for (int i = 0; i < kTileCells; ++i) {
        const float w = t.wetness[i];
        if (w <= 0.0f)
            continue;
        const float wn = std::max(0.0f, w - p.decrement);
        t.wetness[i] = wn;
        if (wn > 0.0f)
            continue;
        t.dryVolume[i] += t.volume[i];
        t.volume[i] = 0.0f;
        for (int k = 0; k < p.slots; ++k) {
            t.deposited[k][i] += t.suspended[k][i];
            t.suspended[k][i] = 0.0f;
        }
    }
}

} // namespace ug::sim::ops
