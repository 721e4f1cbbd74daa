#pragma once
// The CPU reference backend: each stage a pure tile kernel (sim/ops) run over the stepped
// tiles by a thread pool, double-buffered through recycled planes.
//
// Only active tiles are stepped: those holding water, paper water, velocities, wet paint or
// touched by a tool since the last step, plus (for wet media) a ring of neighbours that
// water may reach; dry tiles cost nothing. Every reduction is per tile and summed in tile
// order, so results are bit-identical for any thread count.
#include "Stepper.h"
#include "ThreadPool.h"

#include <functional>
#include <memory>

namespace ug::sim {

class CpuStepper final : public Stepper
{
public:
    explicit CpuStepper(const LayerSetup& setup, int threads = 0);
    ~CpuStepper() override;

    const char* backendName() const override { return "cpu"; }
    void setSetup(const LayerSetup& setup) override;
    const LayerSetup& setup() const override { return m_setup; }
    void setDrying(const DryingSettings& drying) override;
    void setMask(std::shared_ptr<const TiledGrid> mask) override;
    void setParams(const SimParams& params) override;
    void setState(const CanvasState& state) override;
    CanvasState state() const override { return m_state; }
    ToolResult apply(const ToolOp& op) override;
    void step(double dt) override;
    void dryNow() override;
    const StepStats& lastStats() const override { return m_last; }
    const StepStats& totals() const override { return m_totals; }
    void resetTotals() override { m_totals = StepStats(); }
    void setThreadCount(int threads) override;
    int threadCount() const override { return m_pool->threadCount(); }
    std::vector<int> activeTiles() const override;

private:
    // Writes every cell of the tile's output planes and returns false, or finds every output
    // all +0, may leave them unwritten and returns true.
    using TileKernel = std::function<bool(int tile, float* const* outs)>;
    // Runs `kernel` on `tiles`, each writing fresh planes for `outChannels`; a tile's new
    // planes replace its old in the state as soon as every kernel that reads them (its own and
    // its neighbours') is done (all-zero planes become empty). Kernels read the grid only within
    // their tile's 3 x 3 neighbourhood. `inputPlanes` counts the planes the kernel reads per
    // tile, for the bytes-moved figure.
    void runPass(const std::vector<int>& tiles, const std::vector<int>& outChannels, int inputPlanes,
                 const TileKernel& kernel);
    void resetFreePlanes();
    std::shared_ptr<Plane> takeFreePlane();
    void giveFreePlane(std::shared_ptr<Plane> plane);
    bool isActive(int tile) const;
    std::vector<int> dilate(const std::vector<int>& tiles) const;
    void setStepped(const std::vector<int>& tiles);
    std::vector<int> tilesInRect(double x0, double y0, double x1, double y1) const;
    void stepFluid(double dt, const std::vector<int>& tiles);
    void stepPaintClock(double dt, const std::vector<int>& tiles);
    ToolResult push(const ToolOp& op);
    ToolResult pointwise(const ToolOp& op);
    void compactTiles(const std::vector<int>& tiles);
    double cellMm() const { return m_setup.geometry.cellSizeMm(); }

    LayerSetup m_setup;
    CanvasState m_state;
    std::unique_ptr<ThreadPool> m_pool;
    std::vector<std::uint8_t> m_touched;
    std::vector<std::uint8_t> m_stepped;
    // Planes whose contents are dead, for the next kernels' outputs (runPass).
    // One per thread, each on its own cache lines (both threads take and give all the time).
    struct alignas(64) FreeList
    {
        std::vector<std::shared_ptr<Plane>> planes;
    };
    std::vector<FreeList> m_free; // [ThreadPool::threadIndex()]
    std::size_t m_freeCap = 0;
    std::vector<int> m_passIndex;         // the pass's index of each tile, -1 outside it (runPass)
    std::vector<std::uint8_t> m_wetClass; // the step's wet classes (waterWetClassTile), [tile][cell]
    StepStats m_last;
    StepStats m_totals;
};

} // namespace ug::sim
