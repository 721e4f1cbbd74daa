#include "CpuStepper.h"

#include "ops/FluxTransport.h"
#include "ops/FootprintSampler.h"
#include "ops/PaintDrying.h"
#include "ops/PaperTransfer.h"
#include "ops/PushTransport.h"
#include "ops/RelaxDivergence.h"
#include "ops/ToolKernels.h"
#include "ops/WaterVelocity.h"
#include "ops/Window.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

namespace ug::sim {

using namespace ops;

namespace {

constexpr int chW = int(Channel::Water);
constexpr int chU = int(Channel::VelocityU);
constexpr int chV = int(Channel::VelocityV);
constexpr int chP = int(Channel::Pressure);
constexpr int chS = int(Channel::Capillary);
constexpr int chPV = int(Channel::PaintVolume);
constexpr int chWet = int(Channel::Wetness);
constexpr int chM = int(Channel::WetMask);
constexpr int chDV = int(Channel::DryVolume);

bool isImpasto(const SimParams& p) { return !p.fluid && !p.dryMedium; }

} // namespace

StepStats& StepStats::operator+=(const StepStats& o)
{
    steppedTiles += o.steppedTiles;
    substeps += o.substeps;
    paperPasses += o.paperPasses;
    evaporated += o.evaporated;
    capillaryEvaporated += o.capillaryEvaporated;
    absorbed += o.absorbed;
    bytesMoved += o.bytesMoved;
    return *this;
}

Stepper::~Stepper() = default;

namespace {
struct BackendRegistry
{
    std::mutex mutex;
    std::map<int, StepperFactory> factories;
    static BackendRegistry& instance()
    {
        static BackendRegistry r;
        return r;
    }
};
} // namespace

const char* backendName(Backend backend)
{
    switch (backend) {
    case Backend::Cpu: return "cpu";
    case Backend::Gl: return "gl";
    }
    return "unknown";
}

bool parseBackend(const std::string& name, Backend& out)
{
    for (Backend b : {Backend::Cpu, Backend::Gl})
        if (name == backendName(b)) {
            out = b;
            return true;
        }
    return false;
}

void registerBackend(Backend backend, StepperFactory factory)
{
    if (backend == Backend::Cpu)
        throw std::invalid_argument("the cpu simulation backend is built in and cannot be replaced");
    BackendRegistry& r = BackendRegistry::instance();
    std::lock_guard<std::mutex> lock(r.mutex);
    if (factory)
        r.factories[int(backend)] = std::move(factory);
    else
        r.factories.erase(int(backend));
}

bool isBackendRegistered(Backend backend)
{
    if (backend == Backend::Cpu)
        return true;
    BackendRegistry& r = BackendRegistry::instance();
    std::lock_guard<std::mutex> lock(r.mutex);
    return r.factories.count(int(backend)) > 0;
}

std::unique_ptr<Stepper> createStepper(Backend backend, const LayerSetup& setup, int threads)
{
    if (backend == Backend::Cpu)
        return std::make_unique<CpuStepper>(setup, threads);
    StepperFactory f;
    {
        BackendRegistry& r = BackendRegistry::instance();
        std::lock_guard<std::mutex> lock(r.mutex);
        const auto it = r.factories.find(int(backend));
        if (it != r.factories.end())
            f = it->second;
    }
    if (!f)
        throw std::runtime_error(std::string("simulation backend ") + backendName(backend) +
                                 " is not available in this program (ug::sim_gl registers it)");
    return f(setup, threads);
}

CpuStepper::CpuStepper(const LayerSetup& setup, int threads) : m_pool(std::make_unique<ThreadPool>(threads))
{
    resetFreePlanes();
    setSetup(setup);
}

CpuStepper::~CpuStepper() = default;

void CpuStepper::setSetup(const LayerSetup& setup)
{
    if (const std::string e = setup.validate(); !e.empty())
        throw std::invalid_argument(e);
    const bool keep = !m_state.isNull() && m_state.width() == setup.geometry.width &&
                      m_state.height() == setup.geometry.height &&
                      m_state.pigmentSlots() <= int(setup.pigments.size());
    m_setup = setup;
    if (!keep)
        setState(CanvasState(setup.geometry.width, setup.geometry.height, int(setup.pigments.size())));
}

void CpuStepper::setDrying(const DryingSettings& drying)
{
    if (const std::string e = drying.validate(); !e.empty())
        throw std::invalid_argument(e);
    m_setup.drying = drying;
}

void CpuStepper::setMask(std::shared_ptr<const TiledGrid> mask)
{
    LayerSetup s = m_setup;
    s.mask = std::move(mask);
    if (const std::string e = s.validate(); !e.empty())
        throw std::invalid_argument(e);
    m_setup = std::move(s);
}

void CpuStepper::setParams(const SimParams& params)
{
    params.validateOrThrow();
    m_setup.params = params;
}

void CpuStepper::setState(const CanvasState& state)
{
    if (state.isNull() || state.width() != m_setup.geometry.width || state.height() != m_setup.geometry.height)
        throw std::invalid_argument("canvas state size " + std::to_string(state.width()) + "x" +
                                    std::to_string(state.height()) + " differs from the layer's " +
                                    std::to_string(m_setup.geometry.width) + "x" +
                                    std::to_string(m_setup.geometry.height));
    if (state.pigmentSlots() > int(m_setup.pigments.size()))
        throw std::invalid_argument("canvas state has " + std::to_string(state.pigmentSlots()) +
                                    " pigment slots but the layer names " + std::to_string(m_setup.pigments.size()) +
                                    " pigments");
    m_state = state;
    const int tiles = m_state.grid().tileCount();
    m_touched.assign(std::size_t(tiles), 0);
    m_stepped.assign(std::size_t(tiles), 0);
    resetFreePlanes();
}

void CpuStepper::setThreadCount(int threads)
{
    m_pool = std::make_unique<ThreadPool>(threads);
    resetFreePlanes();
}

void CpuStepper::resetFreePlanes()
{
    m_free.assign(std::size_t(m_pool->threadCount()), {});
    m_freeCap = 0;
}

std::shared_ptr<Plane> CpuStepper::takeFreePlane()
{
    std::vector<std::shared_ptr<Plane>>& list = m_free[std::size_t(ThreadPool::threadIndex())].planes;
    if (list.empty())
        return std::make_shared<Plane>();
    std::shared_ptr<Plane> p = std::move(list.back());
    list.pop_back();
    return p;
}

void CpuStepper::giveFreePlane(std::shared_ptr<Plane> plane)
{
    m_free[std::size_t(ThreadPool::threadIndex())].planes.push_back(std::move(plane));
}

// A window's halo reaches into the eight neighbouring tiles at most (runPass relies on it).
static_assert(kMaxHalo < kTileSize);

void CpuStepper::runPass(const std::vector<int>& tiles, const std::vector<int>& outs, int inputPlanes,
                         const TileKernel& kernel)
{
    const std::size_t n = outs.size();
    const std::size_t T = tiles.size();
    const TiledGrid& grid = m_state.grid();
    // The pass's tiles by grid index, and for each the number of kernels that read its planes:
    // its own and those of its neighbours in the pass.
    m_passIndex.resize(std::size_t(grid.tileCount()), -1);
    for (std::size_t i = 0; i < T; ++i)
        m_passIndex[std::size_t(tiles[i])] = int(i);
    auto forNeighbours = [&](int tile, auto&& fn) {
        const int tx = tile % grid.tilesX(), ty = tile / grid.tilesX();
        for (int y = std::max(0, ty - 1); y <= std::min(grid.tilesY() - 1, ty + 1); ++y)
            for (int x = std::max(0, tx - 1); x <= std::min(grid.tilesX() - 1, tx + 1); ++x)
                if (const int k = m_passIndex[std::size_t(grid.tileIndex(x, y))]; k >= 0)
                    fn(std::size_t(k));
    };
    std::unique_ptr<std::atomic<int>[]> readers(new std::atomic<int>[T]);
    for (std::size_t i = 0; i < T; ++i) {
        int count = 0;
        forNeighbours(tiles[i], [&](std::size_t) { ++count; });
        readers[i].store(count, std::memory_order_relaxed);
    }
    std::vector<std::uint8_t> zero(T * n, 0);
    std::vector<std::shared_ptr<Plane>> fresh(T * n);
    m_pool->parallelFor(int(T), [&](int i) {
        const int tile = tiles[std::size_t(i)];
        float* ptrs[2 * kMaxPigmentSlots + kFixedChannels];
        for (std::size_t j = 0; j < n; ++j) {
            std::shared_ptr<Plane>& p = fresh[std::size_t(i) * n + j];
            p = takeFreePlane();
            p->invalidateKey();
            ptrs[j] = p->data();
        }
        // A kernel that finds every output +0 (a dry tile) may leave them unwritten and say so.
        const bool allZero = kernel(tile, ptrs);
        for (std::size_t j = 0; j < n; ++j)
            zero[std::size_t(i) * n + j] = allZero || planeIsZero(ptrs[j]) ? 1 : 0;
        // Once the last kernel that reads a tile's planes (its own or a neighbour's) is done, the
        // tile's new planes replace the old in the state, and the old go to this thread's free
        // list, where the kernels of tiles a row further on take them while they are still in
        // cache: their contents are dead, and a kernel writes every cell of the planes it is
        // given or reports them all +0 (then they go back unused, never into the state). A
        // plane someone else also holds (use_count > 1: a snapshot for undo or the frame cache,
        // a loaded project's shared planes) is left to them. Only this tile's neighbourhood reads
        // its slots during the pass, so replacing them here races with nothing, and no barrier is
        // needed after the kernels. (Before, each output slot kept a spare plane of its own,
        // which doubled the memory of the stepped channels and came back cold, and a burst of
        // prefetches asked for it before the gathers: with the free list's warm planes that
        // burst cost 1-5%, 2-core Xeon 12-17. The swap ran as a loop of its own after the
        // kernels: 1-2% slower for the watercolour push.)
        forNeighbours(tile, [&](std::size_t k) {
            if (readers[k].fetch_sub(1, std::memory_order_acq_rel) != 1)
                return;
            TiledGrid& g = m_state.grid();
            for (std::size_t j = 0; j < n; ++j) {
                std::shared_ptr<Plane>& p = fresh[k * n + j];
                PlanePtr old = g.planePtr(tiles[k], outs[j]);
                if (zero[k * n + j]) {
                    g.clearPlane(tiles[k], outs[j]);
                    giveFreePlane(std::move(p));
                } else {
                    g.setPlane(tiles[k], outs[j], std::move(p));
                }
                if (old && old.use_count() == 1)
                    giveFreePlane(std::const_pointer_cast<Plane>(std::move(old)));
            }
        });
    });
    for (int t : tiles)
        m_passIndex[std::size_t(t)] = -1;
    // Each thread keeps enough free planes for the next pass to start on (its first tiles give
    // nothing back until their neighbours are done: about one row of tiles for the first
    // thread's band, two for the others'), for the widest pass so far; what one thread has too
    // many goes to another that has too few, and the rest is memory. (So the planes kept grow
    // with the thread count: with bands shorter than two rows of tiles, a pass recycles little
    // and they approach one pass's outputs.)
    m_freeCap = std::max(m_freeCap, std::size_t(2 * grid.tilesX() + 4) * n);
    std::size_t total = 0;
    for (const FreeList& list : m_free)
        total += list.planes.size();
    const std::size_t each = std::min(m_freeCap, (total + m_free.size() - 1) / m_free.size());
    std::vector<std::shared_ptr<Plane>> surplus;
    for (FreeList& list : m_free)
        while (list.planes.size() > each) {
            surplus.push_back(std::move(list.planes.back()));
            list.planes.pop_back();
        }
    for (FreeList& list : m_free)
        while (list.planes.size() < each && !surplus.empty()) {
            list.planes.push_back(std::move(surplus.back()));
            surplus.pop_back();
        }
    m_last.bytesMoved += double(T) * double(inputPlanes + int(n)) * double(kPlaneBytes);
}

bool CpuStepper::isActive(int tile) const
{
    const TiledGrid& g = m_state.grid();
    if (m_touched[std::size_t(tile)])
        return true;
    const SimParams& p = m_setup.params;
    if (p.fluid) {
        for (int ch : {chW, chS, chU, chV, chM})
            if (!g.isEmpty(tile, ch))
                return true;
        for (int k = 0; k < m_state.pigmentSlots(); ++k)
            if (!g.isEmpty(tile, CanvasState::suspendedChannel(k)))
                return true;
        return false;
    }
    if (isImpasto(p))
        return p.paintDryTime > 0.0 && !g.isEmpty(tile, chWet);
    return false;
}

std::vector<int> CpuStepper::activeTiles() const
{
    std::vector<int> a;
    for (int t = 0; t < m_state.grid().tileCount(); ++t)
        if (isActive(t))
            a.push_back(t);
    return m_setup.params.fluid ? dilate(a) : a;
}

std::vector<int> CpuStepper::dilate(const std::vector<int>& tiles) const
{
    const TiledGrid& g = m_state.grid();
    std::vector<std::uint8_t> mark(std::size_t(g.tileCount()), 0);
    for (int t : tiles) {
        const int tx = t % g.tilesX(), ty = t / g.tilesX();
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int x = tx + dx, y = ty + dy;
                if (x >= 0 && y >= 0 && x < g.tilesX() && y < g.tilesY())
                    mark[std::size_t(g.tileIndex(x, y))] = 1;
            }
    }
    std::vector<int> out;
    for (int t = 0; t < g.tileCount(); ++t)
        if (mark[std::size_t(t)])
            out.push_back(t);
    return out;
}

void CpuStepper::setStepped(const std::vector<int>& tiles)
{
    std::fill(m_stepped.begin(), m_stepped.end(), 0);
    for (int t : tiles)
        m_stepped[std::size_t(t)] = 1;
}

std::vector<int> CpuStepper::tilesInRect(double x0, double y0, double x1, double y1) const
{
    const TiledGrid& g = m_state.grid();
    const double d = cellMm();
    auto tileOf = [&](double mm, int tiles) {
        // Clamped as a double: a footprint far past the canvas gives a tile index no int holds.
        return int(std::clamp(std::floor(mm / d / kTileSize), 0.0, double(tiles - 1)));
    };
    std::vector<int> out;
    if (x1 < 0.0 || y1 < 0.0 || x0 > m_setup.geometry.widthMm || y0 > m_setup.geometry.heightMm)
        return out;
    const int tx0 = tileOf(x0, g.tilesX()), tx1 = tileOf(x1, g.tilesX());
    const int ty0 = tileOf(y0, g.tilesY()), ty1 = tileOf(y1, g.tilesY());
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx)
            out.push_back(g.tileIndex(tx, ty));
    return out;
}

void CpuStepper::compactTiles(const std::vector<int>& tiles)
{
    TiledGrid& g = m_state.grid();
    for (int t : tiles)
        for (int c = 0; c < g.channels(); ++c)
            if (!g.isEmpty(t, c) && g.planePtr(t, c)->isZero())
                g.clearPlane(t, c);
}

void CpuStepper::step(double dt)
{
    if (!std::isfinite(dt) || dt < 0.0 || dt > 1e4)
        throw std::invalid_argument("step dt must be in [0, 10000] s, got " + std::to_string(dt));
    m_last = StepStats();
    std::vector<int> active;
    for (int t = 0; t < m_state.grid().tileCount(); ++t)
        if (isActive(t))
            active.push_back(t);
    std::fill(m_touched.begin(), m_touched.end(), 0);
    if (dt > 0.0 && !active.empty()) {
        const SimParams& p = m_setup.params;
        if (p.fluid)
            stepFluid(dt, dilate(active));
        else if (isImpasto(p))
            stepPaintClock(dt, active);
    }
    m_totals += m_last;
}

// The transfer pass gathers five windows and one per pigment slot in one set.
static_assert(5 + kMaxPigmentSlots <= kMaxGatherSet);

void CpuStepper::stepFluid(double dt, const std::vector<int>& tiles)
{
    const SimParams& sp = m_setup.params;
    const Paper& paper = *m_setup.paper;
    const TiledGrid* mask = m_setup.mask.get();
    const int slots = m_state.pigmentSlots();
    const double dx = cellMm();
    const double speed = m_setup.drying.effectiveSpeed();
    setStepped(tiles);
    m_last.steppedTiles = int(tiles.size());

    // Substeps from the state at the start of the step (no hidden history): the fastest
    // face, the gravity wave speed and the film's diffusion number over the stepped tiles.
    WaterVelocityParams vp;
    vp.wetThreshold = float(sp.wetThreshold);
    vp.join = float(sp.capillaryJoin);
    vp.capMin = float(sp.capacityMin);
    vp.capMax = float(sp.capacityMax);
    vp.capScale = paper.capacityScale();
    const TiledGrid& pg = paper.grid();
    // The step's wet classes (see waterWetClassTile) in the same pass, for the stepped tiles
    // (the velocity pass's gather reads the others as closed).
    m_wetClass.resize(std::size_t(m_state.grid().tileCount()) * kTileCells);
    std::vector<float> maxW(tiles.size(), 0.0f), maxUV(tiles.size(), 0.0f);
    m_pool->parallelFor(int(tiles.size()), [&](int i) {
        const TiledGrid& g = m_state.grid();
        const int t = tiles[std::size_t(i)];
        {
            WindowArena& A = WindowArena::local();
            Window ow = A.alloc(0);
            gatherOpen(ow, g, t, m_stepped.data(), mask);
            waterWetClassTile(vp, g.plane(t, chS), pg.plane(t, Paper::Height), ow.base,
                              m_wetClass.data() + std::size_t(t) * kTileCells);
        }
        const float* w = g.plane(t, chW);
        const float* u = g.plane(t, chU);
        const float* v = g.plane(t, chV);
        // Running maxima in 16 lanes (cell c into lane c % 16), then over the lanes: the same
        // number as one running std::max from +0, in vector selects instead of one chain of
        // dependent ones. The order does not matter here: every lane starts at +0 as the
        // running max does (so a -0 never wins), NaN is never picked, and equal values other
        // than the two zeros have the same bits.
        constexpr int kLanes = 16;
        static_assert(kTileCells % kLanes == 0);
        float mwL[kLanes] = {}, muvL[kLanes] = {};
        for (int c0 = 0; c0 < kTileCells; c0 += kLanes)
            for (int l = 0; l < kLanes; ++l) {
                const int c = c0 + l;
                mwL[l] = maxSelect(mwL[l], w[c]);
                muvL[l] = maxSelect(muvL[l], std::abs(u[c]) + std::abs(v[c]));
            }
        float mw = 0.0f, muv = 0.0f;
        for (int l = 0; l < kLanes; ++l) {
            mw = std::max(mw, mwL[l]);
            muv = std::max(muv, muvL[l]);
        }
        maxW[std::size_t(i)] = mw;
        maxUV[std::size_t(i)] = muv;
    });
    const double wMax = tiles.empty() ? 0.0 : *std::max_element(maxW.begin(), maxW.end());
    const double uvMax = tiles.empty() ? 0.0 : *std::max_element(maxUV.begin(), maxUV.end());
    m_last.bytesMoved += double(tiles.size()) * (5.0 * double(kPlaneBytes) + double(kTileCells)); // + wet classes
    // Symplectic Euler of the damped film is stable for 8 c^2 h^2 / dx^2 <= 4 + 2 drag h
    // (c^2 = G w): solve for the largest h, keep 70% of it.
    const double c2 = sp.gravity * wMax;
    double hStable = dt;
    if (c2 > 0.0) {
        const double a = 8.0 * c2 / (dx * dx), b = 2.0 * sp.drag;
        hStable = 0.7 * (b + std::sqrt(b * b + 16.0 * a)) / (2.0 * a);
    }
    const double need = std::max({2.0 * uvMax * dt / dx / sp.courant, dt / hStable, 1.0});
    const int substeps = int(std::min<double>(sp.maxSubsteps, std::ceil(need)));
    const double h = dt / substeps;
    m_last.substeps = substeps;

    vp.dt = float(h);
    vp.dx = float(dx);
    vp.gravity = float(sp.gravity);
    vp.slope = float(sp.slopeFactor * paper.reliefMm());
    vp.tiltX = float(sp.boardTiltX);
    vp.tiltY = float(sp.boardTiltY);
    vp.drag = float(sp.drag);
    vp.viscA = float(sp.viscosity * h / (dx * dx));
    vp.maxSpeed = float(sp.maxSpeed);
    vp.edge = float(sp.edgeDarkening);
    vp.blurRadius = edgeBlurRadius(sp.edgeBlurMm, dx);
    edgeBlurWeights(vp.blurRadius, vp.blurWeights);

    RelaxParams rp;
    rp.xi = float(sp.relaxXi);
    rp.maxSpeed = float(sp.maxSpeed);

    std::vector<int> transportOuts = {chW};
    for (int k = 0; k < slots; ++k)
        transportOuts.push_back(CanvasState::suspendedChannel(k));

    for (int s = 0; s < substeps; ++s) {
        m_last.bytesMoved += double(tiles.size()) * double(kTileCells); // the wet-class bytes it reads
        runPass(tiles, {chU, chV, chP, chM}, 4, [&](int tile, float* const* o) {
            const TiledGrid& g = m_state.grid();
            WindowArena& A = WindowArena::local();
            const int hs = vp.haloScalar();
            Window w = A.alloc(hs), hw = A.alloc(1), uw = A.alloc(1), vw = A.alloc(1);
            thread_local std::vector<std::uint8_t> qBuf;
            qBuf.resize(std::size_t(w.stride) * std::size_t(w.stride));
            ByteWindow qw{hs, w.stride, qBuf.data() + std::ptrdiff_t(hs) * w.stride + hs};
            const GatherSource src[] = {{&w, &g, chW}, {&hw, &pg, Paper::Height}, {&uw, &g, chU}, {&vw, &g, chV}};
            gatherSet(src, 4, tile);
            gatherBytes(qw, g, m_wetClass.data(), m_stepped.data(), tile);
            return waterVelocityTile(vp, {&w, &qw, &hw, &uw, &vw}, {o[0], o[1], o[2], o[3]}, LeaveZeros::Yes);
        });
        // Up to kMaxFused relaxation iterations per pass (bit-identical to one pass each).
        for (int done = 0; done < sp.relaxIterations;) {
            const int n = std::min(RelaxParams::kMaxFused, sp.relaxIterations - done);
            runPass(tiles, {chU, chV}, 3, [&](int tile, float* const* o) {
                const TiledGrid& g = m_state.grid();
                WindowArena& A = WindowArena::local();
                const int halo = std::max(n, RelaxParams::kHalo);
                Window uw = A.alloc(halo), vw = A.alloc(halo), mw = A.alloc(halo);
                const GatherSource src[] = {{&uw, &g, chU}, {&vw, &g, chV}, {&mw, &g, chM}};
                gatherSet(src, 3, tile);
                return relaxDivergenceTiles(rp, {&uw, &vw, &mw}, n, o[0], o[1], LeaveZeros::Yes);
            });
            done += n;
        }
        runPass(tiles, transportOuts, 3 + slots, [&](int tile, float* const* o) {
            const TiledGrid& g = m_state.grid();
            WindowArena& A = WindowArena::local();
            // The water's window in the velocities' set; each pigment's in turn into one more
            // window, which stays in the nearest cache however many pigments there are.
            Window uw = A.alloc(2), vw = A.alloc(2), ow = A.alloc(2), ww = A.alloc(1), qw = A.alloc(1);
            const GatherSource src[] = {{&uw, &g, chU}, {&vw, &g, chV}, {&ww, &g, transportOuts[0]}};
            gatherSet(src, 3, tile);
            gatherOpen(ow, g, tile, m_stepped.data(), mask);
            thread_local FaceFractions f;
            faceFractionsFromVelocity(uw, vw, ow, float(h / dx), f);
            transportByFractions(f, ww, nullptr, o[0]);
            for (std::size_t j = 1; j < transportOuts.size(); ++j) {
                gather(qw, g, transportOuts[j], tile);
                transportByFractions(f, qw, nullptr, o[j]);
            }
            return false;
        });
    }

    // Transfer, capillary flow, evaporation: once per step, in as many passes as the explicit
    // diffusions need to stay below their caps.
    const int paperPasses = paperTransferPassesFor(sp, paper, m_setup.pigments, slots, dt, dx);
    const double pdt = dt / paperPasses;
    m_last.paperPasses = paperPasses;
    PaperTransferParams tp;
    tp.dt = float(pdt);
    tp.speed = float(speed);
    tp.absorption = float(sp.absorption);
    tp.evaporation = float(sp.evaporation);
    tp.edgeEvaporation = float(sp.edgeEvaporation);
    tp.capEvaporation = float(sp.capillaryEvaporation);
    tp.capRate = float(std::min(0.25, sp.capillaryDiffusion * pdt / (dx * dx)));
    tp.capSource = float(sp.capillarySource);
    tp.capMin = vp.capMin;
    tp.capMax = vp.capMax;
    tp.capScale = vp.capScale;
    tp.wetThreshold = vp.wetThreshold;
    tp.fullWater = float(sp.fullWater);
    tp.depositRate = float(sp.depositRate);
    tp.liftRate = float(sp.liftRate);
    tp.pigmentDiffusion = float(std::min(0.125, sp.pigmentDiffusion * pdt / (dx * dx)));
    // Speed k * gamma * slope, slope = (h_a - h_b) * relief / dx: a face moves that times dt / dx.
    tp.granulationDrift = float(sp.granulationDrift * paper.reliefMm() * pdt / (dx * dx));
    tp.settleWhenDry = !m_setup.drying.permanentlyWet;
    tp.slots = slots;
    for (int k = 0; k < slots; ++k) {
        const Pigment& pig = m_setup.pigments[std::size_t(k)];
        tp.density[std::size_t(k)] = pig.density;
        tp.staining[std::size_t(k)] = pig.staining;
        tp.granulation[std::size_t(k)] = pig.granulation;
    }
    std::vector<int> outs = {chW, chS, chWet};
    for (int k = 0; k < slots; ++k)
        outs.push_back(CanvasState::suspendedChannel(k));
    for (int k = 0; k < slots; ++k)
        outs.push_back(CanvasState::depositedChannel(k));
    std::vector<PaperTransferSums> sums(tiles.size());
    std::vector<int> index(std::size_t(m_state.grid().tileCount()), -1);
    for (std::size_t i = 0; i < tiles.size(); ++i)
        index[std::size_t(tiles[i])] = int(i);
    for (int pass = 0; pass < paperPasses; ++pass) {
        runPass(tiles, outs, 6 + 2 * slots, [&](int tile, float* const* o) {
            const TiledGrid& g = m_state.grid();
            WindowArena& A = WindowArena::local();
            // The height and open windows at halo 2: the drift's downhill sums on the tile's ring.
            Window w = A.alloc(1), sw = A.alloc(1), hw = A.alloc(2), aw = A.alloc(0), mw = A.alloc(1),
                   ow = A.alloc(2);
            Window gw[kMaxPigmentSlots];
            GatherSource src[5 + kMaxPigmentSlots] = {{&w, &g, chW},
                                                      {&sw, &g, chS},
                                                      {&hw, &pg, Paper::Height},
                                                      {&aw, &pg, Paper::Absorbency},
                                                      {&mw, &g, chM}};
            for (int k = 0; k < slots; ++k) {
                gw[k] = A.alloc(1);
                src[5 + k] = {&gw[k], &g, CanvasState::suspendedChannel(k)};
            }
            gatherSet(src, 5 + slots, tile);
            gatherOpen(ow, g, tile, m_stepped.data(), mask);
            PaperTransferIn in{&w, &sw, &hw, &aw, &mw, &ow, {}, {}};
            PaperTransferOut out{o[0], o[1], o[2], {}, {}};
            for (int k = 0; k < slots; ++k) {
                in.suspended[k] = &gw[k];
                in.deposited[k] = g.plane(tile, CanvasState::depositedChannel(k));
                out.suspended[k] = o[3 + k];
                out.deposited[k] = o[3 + slots + k];
            }
            sums[std::size_t(index[std::size_t(tile)])] = paperTransferTile(tp, in, out);
            return false;
        });
        for (const PaperTransferSums& s : sums) {
            m_last.evaporated += s.evaporated;
            m_last.capillaryEvaporated += s.capillaryEvaporated;
            m_last.absorbed += s.absorbed;
        }
    }
}

void CpuStepper::stepPaintClock(double dt, const std::vector<int>& tiles)
{
    const SimParams& sp = m_setup.params;
    const double speed = m_setup.drying.effectiveSpeed();
    m_last.steppedTiles = int(tiles.size());
    if (speed <= 0.0 || sp.paintDryTime <= 0.0)
        return;
    PaintDryingParams pp;
    pp.decrement = float(speed * dt / sp.paintDryTime);
    pp.slots = m_state.pigmentSlots();
    TiledGrid& g = m_state.grid();
    // Make every plane writable first (serially: detaching touches shared state).
    for (int t : tiles) {
        g.mutablePlane(t, chWet);
        g.mutablePlane(t, chPV);
        g.mutablePlane(t, chDV);
        for (int k = 0; k < pp.slots; ++k) {
            g.mutablePlane(t, CanvasState::suspendedChannel(k));
            g.mutablePlane(t, CanvasState::depositedChannel(k));
        }
    }
    m_pool->parallelFor(int(tiles.size()), [&](int i) {
        const int t = tiles[std::size_t(i)];
        PaintDryingTile pt{};
        pt.wetness = g.mutablePlane(t, chWet);
        pt.volume = g.mutablePlane(t, chPV);
        pt.dryVolume = g.mutablePlane(t, chDV);
        for (int k = 0; k < pp.slots; ++k) {
            pt.suspended[k] = g.mutablePlane(t, CanvasState::suspendedChannel(k));
            pt.deposited[k] = g.mutablePlane(t, CanvasState::depositedChannel(k));
        }
        paintDryingTile(pp, pt);
    });
    m_last.bytesMoved += double(tiles.size()) * 2.0 * (3.0 + 2.0 * pp.slots) * double(kPlaneBytes);
    compactTiles(tiles);
}

ToolResult CpuStepper::apply(const ToolOp& opIn)
{
    opIn.validate(m_state.pigmentSlots());
    ToolOp op = opIn;
    if (m_setup.params.dryMedium && op.kind == ToolKind::Deposit)
        op.kind = ToolKind::DryDeposit;
    if (op.kind == ToolKind::Push || op.kind == ToolKind::Spatula)
        return push(op);
    if (!op.limitsIntake())
        return pointwise(op);
    // A tool that may gain only so much (a brush near full): when the op would take more, the
    // canvas goes back to before it and the op runs again at a lower strength, so that what
    // the tool could not hold stays on the canvas.
    const double cx = op.x + 0.5 * op.vx * op.dt, cy = op.y + 0.5 * op.vy * op.dt;
    const double e = FootprintSampler(op, cx, cy).supportMm();
    const std::vector<int> tiles = tilesInRect(cx - e, cy - e, cx + e, cy + e);
    TiledGrid& g = m_state.grid();
    std::vector<PlanePtr> before;
    for (int t : tiles)
        for (int c = 0; c < g.channels(); ++c)
            before.push_back(g.planePtr(t, c));
    ToolResult r = pointwise(op);
    IntakeSearch search(op, cellMm() * cellMm());
    double strength = op.strength;
    while (search.next(r, strength)) {
        std::size_t i = 0;
        for (int t : tiles)
            for (int c = 0; c < g.channels(); ++c)
                g.setPlane(t, c, before[i++]);
        op.strength = strength;
        r = pointwise(op);
    }
    return r;
}

ToolResult CpuStepper::pointwise(const ToolOp& op)
{
    const double cx = op.x + 0.5 * op.vx * op.dt, cy = op.y + 0.5 * op.vy * op.dt;
    const FootprintSampler fp(op, cx, cy);
    const double e = fp.supportMm(); // the bilinear edge reaches past extentMm()
    const std::vector<int> tiles = tilesInRect(cx - e, cy - e, cx + e, cy + e);
    if (tiles.empty())
        return {};
    const SimParams& sp = m_setup.params;
    const int slots = m_state.pigmentSlots();
    const bool impasto = isImpasto(sp);
    TiledGrid& g = m_state.grid();
    const TiledGrid& pg = m_setup.paper->grid();
    const TiledGrid* mask = m_setup.mask.get();
    std::vector<int> chans;
    if (sp.fluid)
        chans.insert(chans.end(), {chW, chS, chWet});
    if (impasto)
        chans.insert(chans.end(), {chPV, chWet, chDV});
    for (int k = 0; k < slots; ++k) {
        chans.push_back(CanvasState::suspendedChannel(k));
        chans.push_back(CanvasState::depositedChannel(k));
    }
    for (int t : tiles)
        for (int c : chans)
            g.mutablePlane(t, c);
    std::vector<ToolResult> results(tiles.size());
    const double dx = cellMm();
    m_pool->parallelFor(int(tiles.size()), [&](int i) {
        const int t = tiles[std::size_t(i)];
        const TileInfo ti = tileInfo(g, t);
        ToolTile tt;
        auto mp = [&](int c) { return g.mutablePlane(t, c); };
        if (sp.fluid) {
            tt.water = mp(chW);
            tt.paperWater = mp(chS);
            tt.wetness = mp(chWet);
        }
        if (impasto) {
            tt.volume = mp(chPV);
            tt.wetness = mp(chWet);
            tt.dryVolume = mp(chDV);
        }
        for (int k = 0; k < slots; ++k) {
            tt.suspended[k] = mp(CanvasState::suspendedChannel(k));
            tt.deposited[k] = mp(CanvasState::depositedChannel(k));
            tt.staining[k] = m_setup.pigments[std::size_t(k)].staining;
        }
        tt.height = pg.plane(t, Paper::Height);
        tt.flatPaper = m_setup.paper->reliefMm() == 0.0;
        tt.mask = (mask && !mask->isEmpty(t, 0)) ? mask->plane(t, 0) : nullptr;
        tt.slots = slots;
        tt.w = ti.w;
        tt.h = ti.h;
        tt.x0Mm = (ti.x0 + 0.5) * dx;
        tt.y0Mm = (ti.y0 + 0.5) * dx;
        tt.dx = dx;
        applyToolTile(op, sp, fp, tt, results[std::size_t(i)]);
    });
    ToolResult r;
    for (const ToolResult& p : results) {
        for (int k = 0; k < kMaxPigmentSlots; ++k) {
            r.pigmentTaken[std::size_t(k)] += p.pigmentTaken[std::size_t(k)];
            r.pigmentGiven[std::size_t(k)] += p.pigmentGiven[std::size_t(k)];
        }
        r.waterTaken += p.waterTaken;
        r.waterGiven += p.waterGiven;
        r.volumeTaken += p.volumeTaken;
        r.volumeGiven += p.volumeGiven;
        r.cellsTouched += p.cellsTouched;
    }
    compactTiles(tiles);
    for (int t : tiles)
        m_touched[std::size_t(t)] = 1;
    return r;
}

ToolResult CpuStepper::push(const ToolOp& op)
{
    const SimParams& sp = m_setup.params;
    const double dx = cellMm();
    const int slots = m_state.pigmentSlots();
    const bool impasto = isImpasto(sp);
    const TiledGrid* mask = m_setup.mask.get();
    const double travel = (std::abs(op.vx) + std::abs(op.vy)) * op.dt / dx;
    const int n = int(std::clamp(std::ceil(travel / sp.courant), 1.0, double(sp.maxPushSubsteps)));
    const double ex = ops::FootprintSampler(op, op.x, op.y).supportMm();
    const double xEnd = op.x + op.vx * op.dt, yEnd = op.y + op.vy * op.dt;
    const std::vector<int> touched = tilesInRect(std::min(op.x, xEnd) - ex, std::min(op.y, yEnd) - ex,
                                                 std::max(op.x, xEnd) + ex, std::max(op.y, yEnd) + ex);
    ToolResult result;
    if (touched.empty())
        return result;
    const std::vector<int> tiles = dilate(touched);
    setStepped(tiles);

    const std::vector<ops::PushedChannel> moved = ops::pushedChannels(sp, slots, impasto);
    std::vector<int> outs;
    for (const ops::PushedChannel& m : moved)
        outs.push_back(m.channel);
    // Impasto: the drying clock travels with the paint (as wetness * volume).
    if (impasto)
        outs.push_back(chWet);
    const float depMob = float(sp.depositMobility);
    const float volMob = float(sp.volumeMobility);
    const bool dry = sp.dryMedium;
    auto fillMobility = [&](Window& mob, const Window& wet, int kind) {
        for (int y = -1; y < kTileSize + 1; ++y)
            for (int x = -1; x < kTileSize + 1; ++x) {
                const float w = wet.at(x, y);
                // Wet paint volume is wet by definition (dried paint lives in DryVolume).
                mob.row(y)[x] = kind == 1 ? depMob * (dry ? 1.0f : w) : volMob;
            }
    };

    const double h = op.dt / n;
    for (int s = 0; s < n; ++s) {
        const double cx = op.x + op.vx * h * (s + 0.5), cy = op.y + op.vy * h * (s + 0.5);
        const FootprintSampler fp(op, cx, cy);
        const double reach = fp.supportMm() + 4.0 * dx;
        // A tile the footprint does not reach (with the halo) keeps its content, so the pass
        // runs on the others only; of a tile left out, an all-zero plane becomes empty, as the
        // pass would have made it.
        std::vector<int> reached;
        for (int tile : tiles) {
            const TileInfo ti = tileInfo(m_state.grid(), tile);
            const double tx0 = ti.x0 * dx, ty0 = ti.y0 * dx, tx1 = tx0 + kTileSize * dx, ty1 = ty0 + kTileSize * dx;
            if (!(cx + reach < tx0 || cx - reach > tx1 || cy + reach < ty0 || cy - reach > ty1)) {
                reached.push_back(tile);
                continue;
            }
            TiledGrid& g = m_state.grid();
            for (int ch : outs)
                if (!g.isEmpty(tile, ch) && g.planePtr(tile, ch)->isZero())
                    g.clearPlane(tile, ch);
        }
        if (reached.empty())
            continue;
        runPass(reached, outs, int(outs.size()) + 1, [&](int tile, float* const* o) {
            const TiledGrid& g = m_state.grid();
            const TileInfo ti = tileInfo(g, tile);
            WindowArena& A = WindowArena::local();
            Window ow = A.alloc(PushParams::kHaloOpen), uw = A.alloc(2), vw = A.alloc(2);
            Window qw = A.alloc(1), wet = A.alloc(1), mobD = A.alloc(1), mobV = A.alloc(1);
            gatherOpen(ow, g, tile, m_stepped.data(), mask);
            PushParams pp;
            pp.dx = float(dx);
            pp.dt = float(h);
            pp.vx = float(op.vx);
            pp.vy = float(op.vy);
            pp.pressure = float(op.pressure);
            pp.x0Mm = float((ti.x0 + 0.5) * dx);
            pp.y0Mm = float((ti.y0 + 0.5) * dx);
            pp.footprint = &fp;
            pushVelocityWindows(pp, ow, uw, vw);
            thread_local FaceFractions f;
            faceFractionsFromVelocity(uw, vw, ow, float(h / dx), f);
            gather(wet, g, chWet, tile);
            fillMobility(mobD, wet, 1);
            fillMobility(mobV, wet, 2);
            for (std::size_t j = 0; j < moved.size(); ++j) {
                gather(qw, g, moved[j].channel, tile);
                const Window* mob = moved[j].mobility == 1 ? &mobD : moved[j].mobility == 2 ? &mobV : nullptr;
                transportByFractions(f, qw, mob, o[j]);
            }
            if (impasto) {
                // moved[0] is the volume: o[0] holds its new value.
                gather(qw, g, chPV, tile);
                for (int y = -1; y < kTileSize + 1; ++y)
                    for (int x = -1; x < kTileSize + 1; ++x)
                        qw.row(y)[x] *= wet.at(x, y);
                float* clock = o[moved.size()];
                transportByFractions(f, qw, &mobV, clock);
                for (int i = 0; i < kTileCells; ++i)
                    clock[i] = o[0][i] > 0.0f ? std::clamp(clock[i] / o[0][i], 0.0f, 1.0f) : 0.0f;
            }
            return false;
        });
    }
    // The water film under the contact is dragged towards momentumTransfer times the push's
    // velocity (wet media): each face by the fraction fractionOver(W, dt / kToolRateSeconds),
    // W its footprint weight times the pressure, so that a device sampling faster or a contact
    // held longer drags it as far in the same time and never beyond that velocity. (It added
    // momentumTransfer v W per op: four times as much at 240 Hz, and the film could outrun the
    // finger.) From rest, one op of kToolRateSeconds leaves momentumTransfer v W, as before.
    if (sp.fluid && sp.momentumTransfer > 0.0) {
        const double cx = xEnd, cy = yEnd;
        const FootprintSampler fp(op, cx, cy);
        const float mt = float(sp.momentumTransfer);
        const float targetU = mt * float(op.vx), targetV = mt * float(op.vy);
        const float exposure = float(op.dt / kToolRateSeconds);
        runPass(tiles, {chU, chV}, 4, [&](int tile, float* const* o) {
            const TiledGrid& g = m_state.grid();
            const TileInfo ti = tileInfo(g, tile);
            WindowArena& A = WindowArena::local();
            Window ow = A.alloc(PushParams::kHaloOpen), uw = A.alloc(2), vw = A.alloc(2), ww = A.alloc(1);
            Window u0 = A.alloc(0), v0 = A.alloc(0);
            gatherOpen(ow, g, tile, m_stepped.data(), mask);
            // The push field of a unit velocity: each face's weight W (0 on closed faces).
            PushParams pp;
            pp.dx = float(dx);
            pp.vx = 1.0f;
            pp.vy = 1.0f;
            pp.pressure = float(op.pressure);
            pp.x0Mm = float((ti.x0 + 0.5) * dx);
            pp.y0Mm = float((ti.y0 + 0.5) * dx);
            pp.footprint = &fp;
            pushVelocityWindows(pp, ow, uw, vw);
            gather(ww, g, chW, tile);
            gather(u0, g, chU, tile);
            gather(v0, g, chV, tile);
            const float thr = float(sp.wetThreshold), vmax = float(sp.maxSpeed);
            for (int y = 0; y < kTileSize; ++y)
                for (int x = 0; x < kTileSize; ++x) {
                    const bool wu = ww.at(x, y) > thr && ww.at(x - 1, y) > thr;
                    const bool wv = ww.at(x, y) > thr && ww.at(x, y - 1) > thr;
                    const float u = u0.at(x, y), v = v0.at(x, y);
                    const float nu = u + (targetU - u) * fractionOver(uw.at(x, y), exposure);
                    const float nv = v + (targetV - v) * fractionOver(vw.at(x, y), exposure);
                    o[0][y * kTileSize + x] = wu ? std::clamp(nu, -vmax, vmax) : u;
                    o[1][y * kTileSize + x] = wv ? std::clamp(nv, -vmax, vmax) : v;
                }
            return false;
        });
    }
    if (op.kind == ToolKind::Spatula && impasto) {
        const FootprintSampler fp(op, xEnd, yEnd);
        std::vector<int> fouts = {chPV};
        for (int k = 0; k < slots; ++k)
            fouts.push_back(CanvasState::suspendedChannel(k));
        const int passes = flattenPasses(op.dt, dx);
        const float rate = float(flattenRate(op.dt, dx, passes));
        const auto flatten = [&](int tile, float* const* o) {
            const TiledGrid& g = m_state.grid();
            const TileInfo ti = tileInfo(g, tile);
            WindowArena& A = WindowArena::local();
            Window ow = A.alloc(1), vol = A.alloc(1), wet = A.alloc(1), mob = A.alloc(1);
            gatherOpen(ow, g, tile, m_stepped.data(), mask);
            gather(vol, g, chPV, tile);
            gather(wet, g, chWet, tile);
            fillMobility(mob, wet, 2);
            Window pw[kMaxPigmentSlots];
            const Window* pp[kMaxPigmentSlots];
            for (int k = 0; k < slots; ++k) {
                pw[k] = A.alloc(1);
                gather(pw[k], g, CanvasState::suspendedChannel(k), tile);
                pp[k] = &pw[k];
            }
            FlattenParams fpar;
            fpar.strength = float(op.strength * op.pressure);
            fpar.rate = rate;
            fpar.dx = float(dx);
            fpar.x0Mm = float((ti.x0 + 0.5) * dx);
            fpar.y0Mm = float((ti.y0 + 0.5) * dx);
            fpar.footprint = &fp;
            flattenTile(fpar, ow, vol, mob, pp, slots, o[0], o + 1);
            return false;
        };
        for (int pass = 0; pass < passes; ++pass)
            runPass(tiles, fouts, int(fouts.size()) + 2, flatten);
    }
    for (int t : touched)
        m_touched[std::size_t(t)] = 1;
    for (int t : tiles)
        m_touched[std::size_t(t)] = 1;
    return result;
}

void CpuStepper::dryNow()
{
    TiledGrid& g = m_state.grid();
    const int slots = m_state.pigmentSlots();
    double evaporated = 0.0, capEvaporated = 0.0;
    for (int t = 0; t < g.tileCount(); ++t) {
        if (g.isTileEmpty(t))
            continue;
        evaporated += [&] {
            double s = 0.0;
            const float* w = g.plane(t, chW);
            for (int i = 0; i < kTileCells; ++i)
                s += w[i];
            return s;
        }();
        capEvaporated += [&] {
            double s = 0.0;
            const float* w = g.plane(t, chS);
            for (int i = 0; i < kTileCells; ++i)
                s += w[i];
            return s;
        }();
        for (int k = 0; k < slots; ++k) {
            const int gs = CanvasState::suspendedChannel(k), gd = CanvasState::depositedChannel(k);
            if (g.isEmpty(t, gs))
                continue;
            const float* src = g.plane(t, gs);
            float* dst = g.mutablePlane(t, gd);
            for (int i = 0; i < kTileCells; ++i)
                dst[i] += src[i];
            g.clearPlane(t, gs);
        }
        if (!g.isEmpty(t, chPV)) {
            const float* src = g.plane(t, chPV);
            float* dst = g.mutablePlane(t, chDV);
            for (int i = 0; i < kTileCells; ++i)
                dst[i] += src[i];
            g.clearPlane(t, chPV);
        }
        for (int c : {chW, chS, chU, chV, chP, chM, chWet})
            g.clearPlane(t, c);
    }
    m_totals.evaporated += evaporated;
    m_totals.capillaryEvaporated += capEvaporated;
}

} // namespace ug::sim
