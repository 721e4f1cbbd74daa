#pragma once
// The simulation backend interface: one layer's paint, stepped in explicit time.
//
// The CPU stepper is the reference; a GL compute backend implements the same interface and
// must do the same arithmetic (a shared conformance suite checks it against the CPU within a
// stated tolerance). Input is (state, operations, dt, setup); the same input gives the same
// output bit for bit on one backend, whatever the thread count.
#include "CanvasState.h"
#include "LayerSetup.h"
#include "ToolOp.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ug::sim {

// What the last step did and what the drying accounts hold (sums over cells of per-area
// amounts, like CanvasState::total).
struct StepStats
{
    int steppedTiles = 0;
    int substeps = 0;
    int paperPasses = 0;              // passes of the paper transfer (see paperTransferPasses)
    double evaporated = 0.0;          // surface water gone to the air
    double capillaryEvaporated = 0.0; // paper water gone to the air
    double absorbed = 0.0;            // surface water taken into the paper
    double bytesMoved = 0.0;          // plane bytes read and written by the step's kernels
    StepStats& operator+=(const StepStats& o);
};

class Stepper
{
public:
    virtual ~Stepper();

    virtual const char* backendName() const = 0;
    // Throws std::invalid_argument (LayerSetup::validate's message) for a bad setup. Keeps
    // the state when its size and slot count still fit, else resets it to empty paint.
    virtual void setSetup(const LayerSetup& setup) = 0;
    virtual const LayerSetup& setup() const = 0;
    virtual void setDrying(const DryingSettings& drying) = 0;
    virtual void setMask(std::shared_ptr<const TiledGrid> mask) = 0;
    virtual void setParams(const SimParams& params) = 0;

    // Throws std::invalid_argument when the state does not fit the setup.
    virtual void setState(const CanvasState& state) = 0;
    // A copy-on-write snapshot (O(tiles)).
    virtual CanvasState state() const = 0;

    // Applies a tool operation now (ToolOp::validate throws for bad fields).
    virtual ToolResult apply(const ToolOp& op) = 0;
    // Advances the paint by dt seconds (0 <= dt <= 1e4; else std::invalid_argument).
    virtual void step(double dt) = 0;
    // Dries the whole layer at once: water gone, pigment settled, paint volume dried.
    virtual void dryNow() = 0;

    virtual const StepStats& lastStats() const = 0;
    virtual const StepStats& totals() const = 0;
    virtual void resetTotals() = 0;
    virtual void setThreadCount(int threads) = 0;
    virtual int threadCount() const = 0;
    // Tiles that the next step would compute.
    virtual std::vector<int> activeTiles() const = 0;
};

// Cpu: the reference (always there). Gl: GL 4.3 compute (ug::sim_gl), present only after
// that library registered itself (ug::sim::gl::registerGlBackend()), so ug::sim stays free of Qt.
enum class Backend { Cpu, Gl };

// "cpu", "gl".
const char* backendName(Backend backend);
// Parses backendName()'s text; false for an unknown name.
bool parseBackend(const std::string& name, Backend& out);

using StepperFactory = std::function<std::unique_ptr<Stepper>(const LayerSetup& setup, int threads)>;
// Installs (or, with an empty factory, removes) the factory of a backend that lives outside
// ug::sim. Backend::Cpu cannot be replaced (std::invalid_argument). Thread-safe.
void registerBackend(Backend backend, StepperFactory factory);
bool isBackendRegistered(Backend backend);

// threads <= 0: one per hardware thread. Throws std::runtime_error for a backend that is not
// registered (naming it), and whatever the backend throws (e.g. no GL 4.3 context).
std::unique_ptr<Stepper> createStepper(Backend backend, const LayerSetup& setup, int threads = 0);

} // namespace ug::sim
