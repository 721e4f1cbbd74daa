#pragma once
// The GL 4.3 compute backend of the paint simulation: the Stepper interface of the CPU
// reference, with the canvas state held on the GPU (one storage buffer per channel, tiles
// side by side) and every stage run as the compute twin of its sim/ops kernel.
//
// Upload and download move only the planes that differ: a plane whose pointer is the one
// last uploaded (or downloaded) and that no kernel has written since stays where it is.
// state() downloads only planes written on the GPU, and keeps the old plane (shared with
// earlier snapshots) when the content came back unchanged. transferStats() counts it.
//
// Created and used on the GUI thread (Qt's offscreen surface needs it).
#include <sim/Stepper.h>

#include <memory>
#include <string>

namespace ug::sim::gl {

class GlContext;

class GlStepper final : public Stepper
{
public:
    // Throws std::runtime_error when GL 4.3 compute is unavailable (see glBackendAvailable),
    // std::invalid_argument for a bad setup.
    explicit GlStepper(const LayerSetup& setup, int threads = 0);
    ~GlStepper() override;

    const char* backendName() const override { return "gl"; }
    void setSetup(const LayerSetup& setup) override;
    const LayerSetup& setup() const override;
    void setDrying(const DryingSettings& drying) override;
    void setMask(std::shared_ptr<const TiledGrid> mask) override;
    void setParams(const SimParams& params) override;
    void setState(const CanvasState& state) override;
    CanvasState state() const override;
    ToolResult apply(const ToolOp& op) override;
    void step(double dt) override;
    void dryNow() override;
    const StepStats& lastStats() const override;
    const StepStats& totals() const override;
    void resetTotals() override;
    // The GPU is one device: the count is kept for the interface only.
    void setThreadCount(int threads) override;
    int threadCount() const override;
    std::vector<int> activeTiles() const override;

    // Host <-> GPU traffic of setState() and state() since the last reset.
    struct TransferStats
    {
        double bytesUploaded = 0.0;
        double bytesDownloaded = 0.0;
        int planesUploaded = 0;   // plane contents sent
        int planesCleared = 0;    // planes zeroed on the GPU (an empty plane: nothing sent)
        int planesDownloaded = 0; // plane contents read back
        int planesSkipped = 0;    // planes left in place because they were unchanged
    };
    const TransferStats& transferStats() const;
    void resetTransferStats();
    // GL_RENDERER of the device.
    std::string renderer() const;
    // Blocks until the GPU has finished the work queued so far (for timing).
    void finish() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace ug::sim::gl
