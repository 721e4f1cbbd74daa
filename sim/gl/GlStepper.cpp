#include "GlStepper.h"

#include "GlContext.h"
#include "ops/Common.glsl.h"
#include "ops/FluxTransport.glsl.h"
#include "ops/Occupancy.glsl.h"
#include "ops/PaintDrying.glsl.h"
#include "ops/PaperTransfer.glsl.h"
#include "ops/PushTransport.glsl.h"
#include "ops/RelaxDivergence.glsl.h"
#include "ops/ToolKernels.glsl.h"
#include "ops/WaterVelocity.glsl.h"
#include "ops/WaterVelocity.h"

#include "ops/FootprintSampler.h"
#include "ops/PaperTransfer.h"
#include "ops/PushTransport.h"
#include "ops/Window.h"

#include <QOpenGLFunctions_4_3_Core>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ug::sim::gl {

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

constexpr unsigned kSsbo = 0x90D2;      // GL_SHADER_STORAGE_BUFFER
constexpr unsigned kCopyRead = 0x8F36;  // GL_COPY_READ_BUFFER
constexpr unsigned kCopyWrite = 0x8F37; // GL_COPY_WRITE_BUFFER
constexpr std::size_t kPB = kPlaneBytes;
constexpr int kFpBinding = 15;

bool isImpasto(const SimParams& p) { return !p.fluid && !p.dryMedium; }

constexpr const char* kPushFacesDefine = "#define PUSH_FACES 1\n";

const char* fpDefine() { return "#define FP_BINDING 15\n"; }

// Occupancy queries per tile the buffers hold: active() asks 3 + one per pigment pair,
// dryNow() one per channel pair (every channel of kMaxPigmentSlots pigments).
constexpr int kOccupancyQueries = std::max(3 + (kMaxPigmentSlots + 1) / 2,
                                           (kFixedChannels + kChannelsPerPigment * kMaxPigmentSlots + 1) / 2);

} // namespace

struct GlStepper::Impl
{
    std::shared_ptr<GlContext> ctx;
    QOpenGLFunctions_4_3_Core* f = nullptr;
    LayerSetup setup;
    int threads = 1;

    int W = 0, H = 0, tilesX = 0, tilesY = 0, tiles = 0, slots = 0, C = 0;
    std::vector<GLuint> cur, nxt;
    GLuint paperH = 0, paperA = 0, mask = 0, flags = 0, dummy = 0;
    bool hasMask = false;
    GLuint listAll = 0, listA = 0, listB = 0;
    GLuint mscr = 0, hb = 0, fu = 0, fv = 0, e = 0, ce = 0, a = 0;
    GLuint occMax = 0, occNz = 0;
    GLuint sums = 0; // tool results, dryNow sums (read back at once)
    std::size_t sumsCap = 0;
    GLuint paperSums = 0; // drying accounts of the last step, read back lazily
    std::size_t paperSumsCap = 0;
    GLuint pushW = 0, pushU = 0, pushV = 0, pushFU = 0, pushFV = 0, origins = 0;
    int pushCap = 0;
    GLuint work = 0, res = 0;
    std::size_t workCap = 0, resCap = 0;
    GLuint fp = 0;
    std::size_t fpCap = 0;

    CanvasState resident;
    // dirty: written on the GPU since the last download. forced: handed over as a plane (the
    // CPU counts a present plane as paint even when it holds zeros). maybe: may hold non-zero
    // values on the GPU (occupancy queries look only there).
    std::vector<std::uint8_t> dirty, forced, maybe, touched, stepped;
    std::vector<float> maxW, maxUV;
    StepStats last, totals;
    int pendingSums = 0;
    TransferStats transfer;

    // --- buffers -----------------------------------------------------------------------
    std::size_t gridBytes() const { return std::size_t(tiles) * kPB; }
    void freeChannels()
    {
        for (GLuint& b : cur)
            ctx->deleteBuffer(b);
        for (GLuint& b : nxt)
            ctx->deleteBuffer(b);
        for (GLuint* b : {&paperH, &paperA, &mask, &flags, &listAll, &listA, &listB, &mscr, &hb, &fu, &fv, &e, &ce,
                          &a, &occMax, &occNz})
            ctx->deleteBuffer(*b);
        cur.clear();
        nxt.clear();
    }
    void allocate(int width, int height, int pigmentSlots)
    {
        ctx->makeCurrent();
        freeChannels();
        resident = CanvasState(width, height, pigmentSlots);
        W = width;
        H = height;
        tilesX = resident.grid().tilesX();
        tilesY = resident.grid().tilesY();
        tiles = resident.grid().tileCount();
        slots = pigmentSlots;
        C = resident.channelCount();
        if (gridBytes() > std::size_t(1) << 31)
            throw std::runtime_error("GL backend: a channel of " + std::to_string(W) + "x" + std::to_string(H) +
                                     " cells is larger than 2 GiB");
        cur.assign(std::size_t(C), 0);
        nxt.assign(std::size_t(C), 0);
        for (int c = 0; c < C; ++c) {
            cur[std::size_t(c)] = ctx->createBuffer(gridBytes());
            nxt[std::size_t(c)] = ctx->createBuffer(gridBytes());
        }
        for (GLuint* b : {&paperH, &paperA, &mask, &mscr, &hb, &fu, &fv, &e, &ce, &a})
            *b = ctx->createBuffer(gridBytes());
        flags = ctx->createBuffer(std::size_t(tiles) * 4);
        listA = ctx->createBuffer(std::size_t(tiles) * 4);
        listB = ctx->createBuffer(std::size_t(tiles) * 4);
        std::vector<int> all(static_cast<std::size_t>(tiles));
        for (int t = 0; t < tiles; ++t)
            all[std::size_t(t)] = t;
        listAll = ctx->createBuffer(std::size_t(tiles) * 4, all.data());
        occMax = ctx->createBuffer(std::size_t(tiles) * 4 * kOccupancyQueries);
        occNz = ctx->createBuffer(std::size_t(tiles) * 4 * kOccupancyQueries);
        if (!dummy)
            dummy = ctx->createBuffer(64);
        const std::size_t n = std::size_t(tiles) * std::size_t(C);
        dirty.assign(n, 0);
        forced.assign(n, 0);
        maybe.assign(n, 0);
        touched.assign(std::size_t(tiles), 0);
        stepped.assign(std::size_t(tiles), 0);
        maxW.assign(std::size_t(tiles), 0.0f);
        maxUV.assign(std::size_t(tiles), 0.0f);
        uploadPaper();
        uploadMask();
    }
    void ensure(GLuint& b, std::size_t& cap, std::size_t bytes)
    {
        if (cap >= bytes && b)
            return;
        ctx->deleteBuffer(b);
        cap = std::max(bytes, cap * 2);
        b = ctx->createBuffer(cap);
    }
    void upload(GLuint b, std::size_t offset, std::size_t bytes, const void* data)
    {
        f->glBindBuffer(kSsbo, b);
        f->glBufferSubData(kSsbo, GLintptr(offset), GLsizeiptr(bytes), data);
        f->glBindBuffer(kSsbo, 0);
    }
    void download(GLuint b, std::size_t offset, std::size_t bytes, void* data) const
    {
        f->glBindBuffer(kSsbo, b);
        f->glGetBufferSubData(kSsbo, GLintptr(offset), GLsizeiptr(bytes), data);
        f->glBindBuffer(kSsbo, 0);
        ctx->check("reading back " + std::to_string(bytes) + " bytes at " + std::to_string(offset));
    }
    void uploadGridChannel(GLuint b, const TiledGrid& g, int channel)
    {
        std::vector<float> dense(std::size_t(tiles) * kTileCells, 0.0f);
        for (int t = 0; t < tiles; ++t)
            std::memcpy(dense.data() + std::size_t(t) * kTileCells, g.plane(t, channel), kPB);
        upload(b, 0, gridBytes(), dense.data());
    }
    void uploadPaper()
    {
        const TiledGrid& pg = setup.paper->grid();
        uploadGridChannel(paperH, pg, Paper::Height);
        uploadGridChannel(paperA, pg, Paper::Absorbency);
    }
    void uploadMask()
    {
        hasMask = bool(setup.mask);
        if (hasMask)
            uploadGridChannel(mask, *setup.mask, 0);
    }
    void setList(GLuint b, const std::vector<int>& list) { upload(b, 0, list.size() * 4, list.data()); }
    void setFlags(const std::vector<int>& steppedTiles, const std::vector<int>& ring)
    {
        std::vector<unsigned> fl(std::size_t(tiles), 0u);
        for (int t : steppedTiles)
            fl[std::size_t(t)] |= 1u;
        for (int t : ring)
            fl[std::size_t(t)] |= 2u;
        upload(flags, 0, fl.size() * 4, fl.data());
    }

    // --- programs ------------------------------------------------------------------------
    GlProgram& prog(const std::string& name, const char* body, const std::string& defines = {})
    {
        GlProgram& p = ctx->program(name, {glsl::kPrelude, glsl::kFootprint, glsl::kFractionOver, body}, 16,
                                    16, std::string(fpDefine()) + defines);
        p.set("uTilesX", tilesX);
        p.set("uTilesY", tilesY);
        p.set("uWidth", W);
        p.set("uHeight", H);
        p.set("uHasMask", hasMask ? 1 : 0);
        return p;
    }
    // A plain (non-tile-list) program: the prelude is still there for the list binding.
    GlProgram& linear(const std::string& name, const char* body, int localX = 64)
    {
        GlProgram& p = ctx->program(name, {glsl::kPrelude, body}, localX, 1);
        p.set("uTilesX", tilesX);
        p.set("uTilesY", tilesY);
        p.set("uWidth", W);
        p.set("uHeight", H);
        p.set("uHasMask", hasMask ? 1 : 0);
        return p;
    }
    // Builds every program the stepper runs, so that a driver that rejects one fails the
    // construction (and the caller can fall back) rather than the first step.
    void buildPrograms()
    {
        for (const auto& [name, body] : std::initializer_list<std::pair<const char*, const char*>>{
                 {"wetMask", glsl::kWetMask},
                 {"blurH", glsl::kBlurH},
                 {"blurV", glsl::kBlurV},
                 {"velocity", glsl::kVelocity},
                 {"relax", glsl::kRelax},
                 {"faces", glsl::kFaces},
                 {"transport", glsl::kTransport},
                 {"paperWater", glsl::kPaperWater},
                 {"paperPigment", glsl::kPaperPigment},
                 {"paintDryPigment", glsl::kPaintDryPigment},
                 {"paintDryVolume", glsl::kPaintDryVolume},
                 {"tool", glsl::kTool},
                 {"pushWeights", glsl::kPushWeights},
                 {"pushVelocity", glsl::kPushVelocity},
                 {"pushFractions", glsl::kPushFractions},
                 {"pushMomentum", glsl::kPushMomentum},
                 {"flatten", glsl::kFlatten},
                 {"settleAll", glsl::kSettleAll}})
            prog(name, body);
        prog("pushTransport", glsl::kTransport, kPushFacesDefine);
        linear("paperSums", glsl::kPaperSums);
        linear("toolSums", glsl::kToolSums);
        linear("planeSum", glsl::kPlaneSum);
        linear("occupancy", glsl::kOccupancy, 256);
    }
    void bindCommon(GLuint list)
    {
        ctx->bind(0, list);
        ctx->bind(1, flags);
        ctx->bind(2, hasMask ? mask : dummy);
        ctx->bind(kFpBinding, fp ? fp : dummy);
    }
    void bindN(std::initializer_list<GLuint> bufs)
    {
        int b = 3;
        for (GLuint id : bufs)
            ctx->bind(b++, id ? id : dummy);
    }
    void run(GlProgram& p, GLuint list, int n)
    {
        bindCommon(list);
        ctx->dispatch(p, 4, 4, n);
    }

    // Outputs of a pass (in nxt) become the state for `list`: swap when the pass covered
    // every tile, else copy the listed tiles back.
    void commit(const std::vector<int>& list, const std::vector<int>& outs)
    {
        if (int(list.size()) == tiles) {
            for (int ch : outs)
                std::swap(cur[std::size_t(ch)], nxt[std::size_t(ch)]);
        } else {
            for (int ch : outs) {
                f->glBindBuffer(kCopyRead, nxt[std::size_t(ch)]);
                f->glBindBuffer(kCopyWrite, cur[std::size_t(ch)]);
                for (std::size_t i = 0; i < list.size();) {
                    std::size_t j = i + 1;
                    while (j < list.size() && list[j] == list[j - 1] + 1)
                        ++j;
                    const std::size_t off = std::size_t(list[i]) * kPB, len = (j - i) * kPB;
                    f->glCopyBufferSubData(kCopyRead, kCopyWrite, GLintptr(off), GLintptr(off), GLsizeiptr(len));
                    i = j;
                }
            }
            f->glBindBuffer(kCopyRead, 0);
            f->glBindBuffer(kCopyWrite, 0);
        }
        markWritten(list, outs);
    }
    void markWritten(const std::vector<int>& list, const std::vector<int>& outs)
    {
        for (int t : list)
            for (int ch : outs) {
                dirty[std::size_t(t) * std::size_t(C) + std::size_t(ch)] = 1;
                forced[std::size_t(t) * std::size_t(C) + std::size_t(ch)] = 0;
                maybe[std::size_t(t) * std::size_t(C) + std::size_t(ch)] = 1;
            }
    }
    void compacted(const std::vector<int>& list)
    {
        for (int t : list)
            for (int ch = 0; ch < C; ++ch)
                forced[std::size_t(t) * std::size_t(C) + std::size_t(ch)] = 0;
    }
    void copyTile(GLuint src, std::size_t srcOff, GLuint dst, std::size_t dstOff)
    {
        f->glBindBuffer(kCopyRead, src);
        f->glBindBuffer(kCopyWrite, dst);
        f->glCopyBufferSubData(kCopyRead, kCopyWrite, GLintptr(srcOff), GLintptr(dstOff), GLsizeiptr(kPB));
        f->glBindBuffer(kCopyRead, 0);
        f->glBindBuffer(kCopyWrite, 0);
    }

    // --- bookkeeping (CpuStepper's, from GPU occupancy) --------------------------------------
    struct Query
    {
        int mode;
        int a, b;
    };
    // Runs occupancy queries over the tiles that may hold something in the queried channels;
    // returns nonzero flags [query][tile] and the maxima of query 0 / 1 in maxW / maxUV.
    std::vector<unsigned> occupancy(const std::vector<Query>& qs, bool maxima)
    {
        if (qs.size() > std::size_t(kOccupancyQueries))
            throw std::logic_error("GL backend: " + std::to_string(qs.size()) +
                                   " occupancy queries per tile exceed the buffers' " +
                                   std::to_string(kOccupancyQueries));
        std::vector<int> list;
        for (int t = 0; t < tiles; ++t) {
            bool any = false;
            for (const Query& q : qs)
                any = any || maybe[std::size_t(t) * std::size_t(C) + std::size_t(q.a)] ||
                      maybe[std::size_t(t) * std::size_t(C) + std::size_t(q.b)];
            if (any)
                list.push_back(t);
        }
        std::vector<unsigned> nz(qs.size() * std::size_t(tiles), 0u);
        if (maxima) {
            std::fill(maxW.begin(), maxW.end(), 0.0f);
            std::fill(maxUV.begin(), maxUV.end(), 0.0f);
        }
        const int n = int(list.size());
        if (n == 0)
            return nz;
        setList(listB, list);
        GlProgram& p = linear("occupancy", glsl::kOccupancy, 256);
        for (std::size_t q = 0; q < qs.size(); ++q) {
            p.set("uMode", qs[q].mode);
            p.set("uOffset", int(q) * n);
            bindCommon(listB);
            bindN({cur[std::size_t(qs[q].a)], cur[std::size_t(qs[q].b)], occMax, occNz});
            ctx->dispatch(p, 1, 1, n);
        }
        std::vector<unsigned> got(qs.size() * std::size_t(n));
        download(occNz, 0, got.size() * 4, got.data());
        std::vector<float> mx;
        if (maxima) {
            mx.resize(std::size_t(2 * n));
            download(occMax, 0, mx.size() * 4, mx.data());
        }
        for (int i = 0; i < n; ++i) {
            const int t = list[std::size_t(i)];
            for (std::size_t q = 0; q < qs.size(); ++q) {
                const unsigned v = got[q * std::size_t(n) + std::size_t(i)];
                nz[q * std::size_t(tiles) + std::size_t(t)] = v;
                if (!v) {
                    maybe[std::size_t(t) * std::size_t(C) + std::size_t(qs[q].a)] = 0;
                    maybe[std::size_t(t) * std::size_t(C) + std::size_t(qs[q].b)] = 0;
                }
            }
            if (maxima) {
                maxW[std::size_t(t)] = mx[std::size_t(i)];
                maxUV[std::size_t(t)] = mx[std::size_t(n + i)];
            }
        }
        return nz;
    }
    bool forcedAny(int t, std::initializer_list<int> chans) const
    {
        for (int ch : chans)
            if (forced[std::size_t(t) * std::size_t(C) + std::size_t(ch)])
                return true;
        return false;
    }
    std::vector<int> active(bool withMaxima)
    {
        const SimParams& p = setup.params;
        std::vector<std::uint8_t> act(touched);
        if (p.fluid) {
            std::vector<Query> qs = {{0, chW, chW}, {1, chU, chV}, {2, chS, chM}};
            for (int k = 0; k < slots; k += 2)
                qs.push_back({2, CanvasState::suspendedChannel(k),
                              CanvasState::suspendedChannel(std::min(k + 1, slots - 1))});
            const std::vector<unsigned> nz = occupancy(qs, withMaxima);
            for (int t = 0; t < tiles; ++t) {
                for (std::size_t q = 0; q < qs.size(); ++q)
                    if (nz[q * std::size_t(tiles) + std::size_t(t)])
                        act[std::size_t(t)] = 1;
                if (forcedAny(t, {chW, chS, chU, chV, chM}))
                    act[std::size_t(t)] = 1;
                for (int k = 0; k < slots; ++k)
                    if (forced[std::size_t(t) * std::size_t(C) + std::size_t(CanvasState::suspendedChannel(k))])
                        act[std::size_t(t)] = 1;
            }
        } else if (isImpasto(p) && p.paintDryTime > 0.0) {
            const std::vector<unsigned> nz = occupancy({{0, chWet, chWet}}, false);
            for (int t = 0; t < tiles; ++t)
                if (nz[std::size_t(t)] || forcedAny(t, {chWet}))
                    act[std::size_t(t)] = 1;
        }
        std::vector<int> out;
        for (int t = 0; t < tiles; ++t)
            if (act[std::size_t(t)])
                out.push_back(t);
        return out;
    }
    std::vector<int> dilate(const std::vector<int>& list) const
    {
        std::vector<std::uint8_t> mark(std::size_t(tiles), 0);
        for (int t : list) {
            const int tx = t % tilesX, ty = t / tilesX;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int x = tx + dx, y = ty + dy;
                    if (x >= 0 && y >= 0 && x < tilesX && y < tilesY)
                        mark[std::size_t(y * tilesX + x)] = 1;
                }
        }
        std::vector<int> out;
        for (int t = 0; t < tiles; ++t)
            if (mark[std::size_t(t)])
                out.push_back(t);
        return out;
    }
    double cellMm() const { return setup.geometry.cellSizeMm(); }
    std::vector<int> tilesInRect(double x0, double y0, double x1, double y1) const
    {
        const double dd = cellMm();
        auto tileOf = [&](double mm, int n) { return std::clamp(int(std::floor(mm / dd / kTileSize)), 0, n - 1); };
        std::vector<int> out;
        if (x1 < 0.0 || y1 < 0.0 || x0 > setup.geometry.widthMm || y0 > setup.geometry.heightMm)
            return out;
        const int tx0 = tileOf(x0, tilesX), tx1 = tileOf(x1, tilesX);
        const int ty0 = tileOf(y0, tilesY), ty1 = tileOf(y1, tilesY);
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx)
                out.push_back(ty * tilesX + tx);
        return out;
    }
    void setFootprint(GlProgram& p, const ToolOp& op, const ops::FootprintSampler& s)
    {
        const bool sampled = !op.footprint.isEmpty();
        p.set("uFpSampled", sampled ? 1 : 0);
        p.set("uFpCx", s.centreX());
        p.set("uFpCy", s.centreY());
        p.set("uFpRadius", op.radius);
        p.set("uFpHard", std::min(op.hardness, 0.999));
        p.set("uFpCos", s.tiltCos());
        p.set("uFpSin", s.tiltSin());
        p.set("uFpStretch", s.stretch());
        p.set("uFpCell", op.footprint.cellMm);
        p.set("uFpW", op.footprint.width);
        p.set("uFpH", op.footprint.height);
    }
    void uploadFootprint(const ToolOp& op)
    {
        if (op.footprint.isEmpty())
            return;
        const std::size_t bytes = op.footprint.values.size() * sizeof(float);
        ensure(fp, fpCap, bytes);
        upload(fp, 0, bytes, op.footprint.values.data());
    }
    void ensureSums(std::size_t doubles) { ensure(sums, sumsCap, doubles * sizeof(double)); }

    void flushPending()
    {
        if (!pendingSums)
            return;
        std::vector<double> s(std::size_t(pendingSums) * 3);
        download(paperSums, 0, s.size() * sizeof(double), s.data());
        double ev = 0.0, cev = 0.0, ab = 0.0;
        for (int i = 0; i < pendingSums; ++i) {
            ev += s[std::size_t(i) * 3];
            cev += s[std::size_t(i) * 3 + 1];
            ab += s[std::size_t(i) * 3 + 2];
        }
        last.evaporated += ev;
        last.capillaryEvaporated += cev;
        last.absorbed += ab;
        totals.evaporated += ev;
        totals.capillaryEvaporated += cev;
        totals.absorbed += ab;
        pendingSums = 0;
    }

    void stepFluid(double dt, const std::vector<int>& list);
    void stepPaintClock(double dt, const std::vector<int>& list);
    ToolResult pointwise(const ToolOp& op);
    ToolResult push(const ToolOp& op);
    void dryNow();
    void setState(const CanvasState& state);
    void syncDown();
};

// ------------------------------------------------------------------------------------------

void GlStepper::Impl::stepFluid(double dt, const std::vector<int>& list)
{
    const SimParams& sp = setup.params;
    const Paper& paper = *setup.paper;
    const double dx = cellMm();
    const double speed = setup.drying.effectiveSpeed();
    const int n = int(list.size());
    std::fill(stepped.begin(), stepped.end(), 0);
    for (int t : list)
        stepped[std::size_t(t)] = 1;
    const std::vector<int> ring = dilate(list);
    setFlags(list, ring);
    setList(listA, list);
    setList(listB, ring);
    last.steppedTiles = n;

    float wMaxF = 0.0f, uvMaxF = 0.0f;
    for (int t : list) {
        wMaxF = std::max(wMaxF, maxW[std::size_t(t)]);
        uvMaxF = std::max(uvMaxF, maxUV[std::size_t(t)]);
    }
    const double wMax = wMaxF, uvMax = uvMaxF;
    last.bytesMoved += double(n) * 3.0 * double(kPB);
    const double c2 = sp.gravity * wMax;
    double hStable = dt;
    if (c2 > 0.0) {
        const double aa = 8.0 * c2 / (dx * dx), b = 2.0 * sp.drag;
        hStable = 0.7 * (b + std::sqrt(b * b + 16.0 * aa)) / (2.0 * aa);
    }
    const double need = std::max({2.0 * uvMax * dt / dx / sp.courant, dt / hStable, 1.0});
    const int substeps = int(std::min<double>(sp.maxSubsteps, std::ceil(need)));
    const double h = dt / substeps;
    last.substeps = substeps;

    const float vDt = float(h), vDx = float(dx);
    const float viscA = float(sp.viscosity * h / (dx * dx));
    const int R = ops::edgeBlurRadius(sp.edgeBlurMm, dx);
    float blurW[ops::kMaxHalo] = {};
    ops::edgeBlurWeights(R, blurW);
    const float thr = float(sp.wetThreshold), capMin = float(sp.capacityMin), capMax = float(sp.capacityMax);
    const float capScale = paper.capacityScale();
    const float maxSpeed = float(sp.maxSpeed);

    GlProgram& pm = prog("wetMask", glsl::kWetMask);
    pm.set("uThr", thr);
    pm.set("uJoin", float(sp.capillaryJoin));
    pm.set("uCapMin", capMin);
    pm.set("uCapMax", capMax);
    pm.set("uCapScale", capScale);
    GlProgram& ph = prog("blurH", glsl::kBlurH);
    ph.set("uR", R);
    ph.set("uBlurW", blurW, ops::kMaxHalo);
    GlProgram& pvb = prog("blurV", glsl::kBlurV);
    pvb.set("uR", R);
    pvb.set("uBlurW", blurW, ops::kMaxHalo);
    pvb.set("uGravity", float(sp.gravity));
    pvb.set("uSlope", float(sp.slopeFactor * paper.reliefMm()));
    pvb.set("uEdge", float(sp.edgeDarkening));
    GlProgram& pv = prog("velocity", glsl::kVelocity);
    pv.set("uViscA", viscA);
    pv.set("uVisc", 1.0f / (1.0f + 4.0f * viscA));
    pv.set("uInvDx", 1.0f / vDx);
    pv.set("uTiltX", float(sp.boardTiltX));
    pv.set("uTiltY", float(sp.boardTiltY));
    pv.set("uDt", vDt);
    pv.set("uDamp", 1.0f / (1.0f + float(sp.drag) * vDt));
    pv.set("uMaxSpeed", maxSpeed);
    GlProgram& pr = prog("relax", glsl::kRelax);
    pr.set("uXi", float(sp.relaxXi));
    pr.set("uMaxSpeed", maxSpeed);
    GlProgram& pf = prog("faces", glsl::kFaces);
    pf.set("uDtDx", float(h / dx));
    GlProgram& pt = prog("transport", glsl::kTransport);
    pt.set("uMob", 0);
    pt.set("uQTimesWet", 0);
    pt.set("uDivNew", 0);

    auto ch = [&](int c) { return cur[std::size_t(c)]; };
    auto nx = [&](int c) { return nxt[std::size_t(c)]; };
    std::vector<int> transportOuts = {chW};
    for (int k = 0; k < slots; ++k)
        transportOuts.push_back(CanvasState::suspendedChannel(k));
    const int ringN = int(ring.size());
    for (int s = 0; s < substeps; ++s) {
        bindN({ch(chW), ch(chS), paperH, mscr});
        run(pm, listB, ringN);
        bindN({mscr, hb});
        run(ph, listB, ringN);
        bindN({hb, mscr, ch(chW), paperH, nx(chP), nx(chM)});
        run(pvb, listA, n);
        bindN({ch(chU), ch(chV), nx(chP), mscr, nx(chU), nx(chV)});
        run(pv, listA, n);
        commit(list, {chU, chV, chP, chM});
        last.bytesMoved += double(n) * 10.0 * double(kPB);
        for (int it = 0; it < sp.relaxIterations; ++it) {
            bindN({ch(chU), ch(chV), ch(chM), nx(chU), nx(chV)});
            run(pr, listA, n);
            commit(list, {chU, chV});
            last.bytesMoved += double(n) * 5.0 * double(kPB);
        }
        bindN({ch(chU), ch(chV), fu, fv});
        run(pf, listA, n);
        for (int c : transportOuts) {
            bindN({ch(c), nx(c), fu, fv, ch(chWet), dummy});
            run(pt, listA, n);
        }
        commit(list, transportOuts);
        last.bytesMoved += double(n) * double(3 + slots + int(transportOuts.size())) * double(kPB);
    }

    // Once per step, in as many passes of dt / n as the explicit diffusions need (the CPU's rule).
    const int paperPasses = ops::paperTransferPassesFor(sp, paper, setup.pigments, slots, dt, dx);
    const double pdt = dt / paperPasses;
    last.paperPasses = paperPasses;
    std::vector<int> outs = {chW, chS, chWet};
    for (int k = 0; k < slots; ++k)
        outs.push_back(CanvasState::suspendedChannel(k));
    for (int k = 0; k < slots; ++k)
        outs.push_back(CanvasState::depositedChannel(k));
    ensure(paperSums, paperSumsCap, std::size_t(n) * 3 * std::size_t(paperPasses) * sizeof(double));
    for (int pass = 0; pass < paperPasses; ++pass) {
        GlProgram& pw = prog("paperWater", glsl::kPaperWater);
        pw.set("uDt", float(pdt));
        pw.set("uSpeed", float(speed));
        pw.set("uAbsorption", float(sp.absorption));
        pw.set("uEvaporation", float(sp.evaporation));
        pw.set("uEdgeEvaporation", float(sp.edgeEvaporation));
        pw.set("uCapEvaporation", float(sp.capillaryEvaporation));
        pw.set("uCapRate", float(std::min(0.25, sp.capillaryDiffusion * pdt / (dx * dx))));
        pw.set("uCapSource", float(sp.capillarySource));
        pw.set("uCapMin", capMin);
        pw.set("uCapMax", capMax);
        pw.set("uCapScale", capScale);
        pw.set("uWetThreshold", thr);
        pw.set("uFullWater", float(sp.fullWater));
        bindN({ch(chW), ch(chS), paperH, paperA, ch(chM), nx(chW), nx(chS), nx(chWet), e, ce, a});
        run(pw, listA, n);
        GlProgram& pp = prog("paperPigment", glsl::kPaperPigment);
        pp.set("uDt", float(pdt));
        pp.set("uFullWater", float(sp.fullWater));
        pp.set("uDepositRate", float(sp.depositRate));
        pp.set("uLiftRate", float(sp.liftRate));
        pp.set("uPigmentDiffusion", float(std::min(0.125, sp.pigmentDiffusion * pdt / (dx * dx))));
        pp.set("uGranulationDrift", float(sp.granulationDrift * paper.reliefMm() * pdt / (dx * dx)));
        pp.set("uSettleWhenDry", setup.drying.permanentlyWet ? 0 : 1);
        for (int k = 0; k < slots; ++k) {
            const Pigment& pig = setup.pigments[std::size_t(k)];
            pp.set("uDensity", pig.density);
            pp.set("uStaining", pig.staining);
            pp.set("uGranulation", pig.granulation);
            // The CPU kernel's float (1/2) / drift, not the shader's division.
            const float drift =
                float(sp.granulationDrift * paper.reliefMm() * pdt / (dx * dx)) * pig.granulation;
            pp.set("uDriftCap", drift > 0.0f ? 0.5f / drift : 0.0f);
            const int gs = CanvasState::suspendedChannel(k), gd = CanvasState::depositedChannel(k);
            bindN({ch(gs), ch(gd), ch(chM), paperH, nx(chW), nx(gs), nx(gd), ch(chW)});
            run(pp, listA, n);
        }
        GlProgram& psum = linear("paperSums", glsl::kPaperSums);
        psum.set("uCount", n);
        psum.set("uOffset", 3 * n * pass);
        bindCommon(listA);
        bindN({e, ce, a, paperSums});
        ctx->dispatch(psum, (3 * n + 63) / 64, 1, 1);
        commit(list, outs);
        last.bytesMoved += double(n) * double(6 + 2 * slots + int(outs.size())) * double(kPB);
    }
    pendingSums = n * paperPasses;
}

void GlStepper::Impl::stepPaintClock(double dt, const std::vector<int>& list)
{
    const SimParams& sp = setup.params;
    const double speed = setup.drying.effectiveSpeed();
    last.steppedTiles = int(list.size());
    if (speed <= 0.0 || sp.paintDryTime <= 0.0)
        return;
    const float dec = float(speed * dt / sp.paintDryTime);
    setList(listA, list);
    const int n = int(list.size());
    GlProgram& pg = prog("paintDryPigment", glsl::kPaintDryPigment);
    pg.set("uDecrement", dec);
    std::vector<int> outs = {chWet, chPV, chDV};
    for (int k = 0; k < slots; ++k) {
        const int gs = CanvasState::suspendedChannel(k), gd = CanvasState::depositedChannel(k);
        bindN({cur[std::size_t(chWet)], cur[std::size_t(gs)], cur[std::size_t(gd)]});
        run(pg, listA, n);
        outs.push_back(gs);
        outs.push_back(gd);
    }
    GlProgram& pv = prog("paintDryVolume", glsl::kPaintDryVolume);
    pv.set("uDecrement", dec);
    bindN({cur[std::size_t(chWet)], cur[std::size_t(chPV)], cur[std::size_t(chDV)]});
    run(pv, listA, n);
    markWritten(list, outs);
    compacted(list);
    last.bytesMoved += double(n) * 2.0 * (3.0 + 2.0 * slots) * double(kPB);
}

ToolResult GlStepper::Impl::pointwise(const ToolOp& op)
{
    const double cx = op.x + 0.5 * op.vx * op.dt, cy = op.y + 0.5 * op.vy * op.dt;
    const ops::FootprintSampler fps(op, cx, cy);
    const double ex = fps.supportMm();
    const std::vector<int> list = tilesInRect(cx - ex, cy - ex, cx + ex, cy + ex);
    if (list.empty())
        return {};
    const SimParams& sp = setup.params;
    const bool impasto = isImpasto(sp);
    const int n = int(list.size());
    const int nch = 5 + 2 * slots, nv = 7 + 3 * slots, nAcc = 5 + 2 * slots;
    // Work channel j -> state channel.
    std::vector<int> workCh = {chW, chS, chPV, chWet, chDV};
    for (int k = 0; k < slots; ++k)
        workCh.push_back(CanvasState::suspendedChannel(k));
    for (int k = 0; k < slots; ++k)
        workCh.push_back(CanvasState::depositedChannel(k));
    std::vector<int> changed; // the CPU's mutable planes
    if (sp.fluid)
        changed.insert(changed.end(), {0, 1, 3});
    if (impasto)
        changed.insert(changed.end(), {2, 3, 4});
    for (int j = 5; j < nch; ++j)
        changed.push_back(j);
    ensure(work, workCap, std::size_t(n) * std::size_t(nch) * kPB);
    ensure(res, resCap, std::size_t(n) * std::size_t(nv) * kPB);
    auto copyIn = [&] {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < nch; ++j)
                copyTile(cur[std::size_t(workCh[std::size_t(j)])], std::size_t(list[std::size_t(i)]) * kPB,
                         work, (std::size_t(i) * std::size_t(nch) + std::size_t(j)) * kPB);
    };
    copyIn();
    uploadFootprint(op);
    setList(listA, list);
    GlProgram& p = prog("tool", glsl::kTool);
    setFootprint(p, op, fps);
    p.set("uKind", int(op.kind));
    p.set("uSlots", slots);
    p.set("uFluid", sp.fluid ? 1 : 0);
    p.set("uImpasto", impasto ? 1 : 0);
    p.set("uStrength", float(op.strength));
    p.set("uPressure", float(op.pressure));
    p.set("uWater", float(op.water));
    p.set("uDrybrush", float(op.drybrush));
    p.set("uAmount", op.pigment.amount);
    float wsum = 0.0f;
    for (int k = 0; k < slots; ++k)
        wsum += op.pigment.weights[std::size_t(k)];
    p.set("uWsum", wsum);
    p.set("uWeights", op.pigment.weights.data(), kMaxPigmentSlots);
    std::array<float, kMaxPigmentSlots> staining;
    staining.fill(1.0f);
    for (int k = 0; k < slots; ++k)
        staining[std::size_t(k)] = setup.pigments[std::size_t(k)].staining;
    p.set("uStaining", staining.data(), kMaxPigmentSlots);
    p.set("uExposure", float(op.dt / kToolRateSeconds));
    p.set("uContactExposure", float(contactExposure(op, cellMm())));
    p.set("uFullWater", float(sp.fullWater));
    p.set("uWetThreshold", float(sp.wetThreshold));
    p.set("uGrainSoftness", float(sp.grainSoftness));
    p.set("uFlatPaper", setup.paper->reliefMm() == 0.0 ? 1 : 0);
    p.set("uDryAmount", float(sp.dryAmount));
    p.set("uToothCapacity", float(sp.toothCapacity));
    p.set("uSeed", unsigned(op.seed));
    p.set("uDx", cellMm());
    ensureSums(std::size_t(n) * std::size_t(nAcc));
    GlProgram& ps = linear("toolSums", glsl::kToolSums);
    ps.set("uCount", n);
    ps.set("uSlots", slots);
    // Runs the op on the work copy of the tiles and reads its sums back.
    auto runOnce = [&] {
        bindN({work, paperH, res});
        run(p, listA, n);
        bindCommon(listA);
        bindN({res, sums});
        ctx->dispatch(ps, (n * nAcc + 63) / 64, 1, 1);
        std::vector<double> s(std::size_t(n) * std::size_t(nAcc));
        download(sums, 0, s.size() * sizeof(double), s.data());
        ToolResult r;
        for (int i = 0; i < n; ++i) {
            const double* v = s.data() + std::size_t(i) * std::size_t(nAcc);
            r.waterTaken += v[0];
            r.waterGiven += v[1];
            r.volumeTaken += v[2];
            r.volumeGiven += v[3];
            r.cellsTouched += int(std::lround(v[4]));
            for (int k = 0; k < slots; ++k) {
                r.pigmentGiven[std::size_t(k)] += v[5 + k];
                r.pigmentTaken[std::size_t(k)] += v[5 + slots + k];
            }
        }
        return r;
    };
    ToolResult r = runOnce();
    // A tool that may gain only so much (CpuStepper::apply): run again at a lower strength on
    // a fresh copy of the tiles (the state itself is not written yet).
    IntakeSearch search(op, cellMm() * cellMm());
    double strength = op.strength;
    while (op.limitsIntake() && search.next(r, strength)) {
        p.set("uStrength", float(strength));
        copyIn();
        r = runOnce();
    }
    std::vector<int> outs;
    for (int j : changed) {
        outs.push_back(workCh[std::size_t(j)]);
        for (int i = 0; i < n; ++i)
            copyTile(work, (std::size_t(i) * std::size_t(nch) + std::size_t(j)) * kPB,
                     cur[std::size_t(workCh[std::size_t(j)])], std::size_t(list[std::size_t(i)]) * kPB);
    }
    markWritten(list, outs);
    compacted(list);
    for (int t : list)
        touched[std::size_t(t)] = 1;
    return r;
}

ToolResult GlStepper::Impl::push(const ToolOp& op)
{
    const SimParams& sp = setup.params;
    const double dx = cellMm();
    const bool impasto = isImpasto(sp);
    const double travel = (std::abs(op.vx) + std::abs(op.vy)) * op.dt / dx;
    const int nsub = int(std::clamp(std::ceil(travel / sp.courant), 1.0, double(sp.maxPushSubsteps)));
    const double ex = ops::FootprintSampler(op, op.x, op.y).supportMm();
    const double xEnd = op.x + op.vx * op.dt, yEnd = op.y + op.vy * op.dt;
    const std::vector<int> touchedList = tilesInRect(std::min(op.x, xEnd) - ex, std::min(op.y, yEnd) - ex,
                                                     std::max(op.x, xEnd) + ex, std::max(op.y, yEnd) + ex);
    ToolResult result;
    if (touchedList.empty())
        return result;
    const std::vector<int> list = dilate(touchedList);
    std::fill(stepped.begin(), stepped.end(), 0);
    for (int t : list)
        stepped[std::size_t(t)] = 1;
    setFlags(list, {});
    uploadFootprint(op);

    const std::vector<ops::PushedChannel> moved = ops::pushedChannels(sp, slots, impasto);
    std::vector<int> outs;
    for (const ops::PushedChannel& m : moved)
        outs.push_back(m.channel);
    if (impasto)
        outs.push_back(chWet);

    const int cap = int(list.size());
    if (pushCap < cap) {
        for (GLuint* b : {&pushW, &pushU, &pushV, &pushFU, &pushFV, &origins})
            ctx->deleteBuffer(*b);
        pushCap = cap;
        pushW = ctx->createBuffer(std::size_t(cap) * 70 * 70 * 4);
        pushU = ctx->createBuffer(std::size_t(cap) * 68 * 68 * 4);
        pushV = ctx->createBuffer(std::size_t(cap) * 68 * 68 * 4);
        pushFU = ctx->createBuffer(std::size_t(cap) * 64 * 65 * 4);
        pushFV = ctx->createBuffer(std::size_t(cap) * 65 * 64 * 4);
        origins = ctx->createBuffer(std::size_t(cap) * 8);
    }
    auto originsOf = [&](const std::vector<int>& l) {
        std::vector<float> o;
        for (int t : l) {
            o.push_back(float(((t % tilesX) * kTileSize + 0.5) * dx));
            o.push_back(float(((t / tilesX) * kTileSize + 0.5) * dx));
        }
        upload(origins, 0, o.size() * 4, o.data());
    };
    auto ch = [&](int c) { return cur[std::size_t(c)]; };
    auto nx = [&](int c) { return nxt[std::size_t(c)]; };

    GlProgram& pw = prog("pushWeights", glsl::kPushWeights);
    GlProgram& pu = prog("pushVelocity", glsl::kPushVelocity);
    GlProgram& pf = prog("pushFractions", glsl::kPushFractions);
    GlProgram& pt = prog("pushTransport", glsl::kTransport, kPushFacesDefine);
    pw.set("uPressure", float(op.pressure));
    pw.set("uDxF", float(dx));
    pu.set("uVx", float(op.vx));
    pu.set("uVy", float(op.vy));
    const double hs = op.dt / nsub;
    pf.set("uDtDx", float(hs / dx));
    pt.set("uDepMob", float(sp.depositMobility));
    pt.set("uVolMob", float(sp.volumeMobility));
    pt.set("uDry", sp.dryMedium ? 1 : 0);
    for (int s = 0; s < nsub; ++s) {
        const double cx = op.x + op.vx * hs * (s + 0.5), cy = op.y + op.vy * hs * (s + 0.5);
        const ops::FootprintSampler fps(op, cx, cy);
        const double reach = fps.supportMm() + 4.0 * dx;
        std::vector<int> reached;
        for (int t : list) {
            const double tx0 = (t % tilesX) * kTileSize * dx, ty0 = (t / tilesX) * kTileSize * dx;
            const double tx1 = tx0 + kTileSize * dx, ty1 = ty0 + kTileSize * dx;
            if (!(cx + reach < tx0 || cx - reach > tx1 || cy + reach < ty0 || cy - reach > ty1))
                reached.push_back(t);
        }
        last.bytesMoved += double(list.size()) * double(outs.size() + 1) * double(kPB);
        if (reached.empty())
            continue;
        const int nr = int(reached.size());
        setList(listA, reached);
        originsOf(reached);
        setFootprint(pw, op, fps);
        bindCommon(listA);
        bindN({origins, pushW});
        ctx->dispatch(pw, 5, 5, nr);
        bindN({pushW, pushU, pushV});
        ctx->dispatch(pu, 5, 5, nr);
        bindN({pushU, pushV, pushFU, pushFV});
        ctx->dispatch(pf, 5, 5, nr);
        for (const ops::PushedChannel& m : moved) {
            pt.set("uMob", m.mobility);
            pt.set("uQTimesWet", 0);
            pt.set("uDivNew", 0);
            bindN({ch(m.channel), nx(m.channel), pushFU, pushFV, ch(chWet), dummy});
            run(pt, listA, nr);
        }
        if (impasto) {
            pt.set("uMob", 2);
            pt.set("uQTimesWet", 1);
            pt.set("uDivNew", 1);
            bindN({ch(chPV), nx(chWet), pushFU, pushFV, ch(chWet), nx(chPV)});
            run(pt, listA, nr);
        }
        commit(reached, outs);
    }
    const int n = int(list.size());
    if (sp.fluid && sp.momentumTransfer > 0.0) {
        const ops::FootprintSampler fps(op, xEnd, yEnd);
        setList(listA, list);
        originsOf(list);
        GlProgram& pm = prog("pushMomentum", glsl::kPushMomentum);
        setFootprint(pm, op, fps);
        pm.set("uPressure", float(op.pressure));
        pm.set("uDxF", float(dx));
        const float mt = float(sp.momentumTransfer);
        pm.set("uTargetU", mt * float(op.vx));
        pm.set("uTargetV", mt * float(op.vy));
        pm.set("uExposure", float(op.dt / kToolRateSeconds));
        pm.set("uWetThreshold", float(sp.wetThreshold));
        pm.set("uMaxSpeed", float(sp.maxSpeed));
        bindN({origins, ch(chW), ch(chU), ch(chV), nx(chU), nx(chV)});
        run(pm, listA, n);
        commit(list, {chU, chV});
        last.bytesMoved += double(n) * 6.0 * double(kPB);
    }
    if (op.kind == ToolKind::Spatula && impasto) {
        const ops::FootprintSampler fps(op, xEnd, yEnd);
        setList(listA, list);
        originsOf(list);
        GlProgram& pl = prog("flatten", glsl::kFlatten);
        setFootprint(pl, op, fps);
        pl.set("uDxF", float(dx));
        pl.set("uStrength", float(op.strength * op.pressure));
        pl.set("uVolMob", float(sp.volumeMobility));
        const int passes = ops::flattenPasses(op.dt, dx);
        pl.set("uRate", float(ops::flattenRate(op.dt, dx, passes)));
        std::vector<int> fouts = {chPV};
        for (int k = 0; k < slots; ++k)
            fouts.push_back(CanvasState::suspendedChannel(k));
        for (int pass = 0; pass < passes; ++pass) {
            pl.set("uPigment", 0);
            bindN({origins, ch(chPV), dummy, nx(chPV)});
            run(pl, listA, n);
            pl.set("uPigment", 1);
            for (int k = 0; k < slots; ++k) {
                const int gs = CanvasState::suspendedChannel(k);
                bindN({origins, ch(chPV), ch(gs), nx(gs)});
                run(pl, listA, n);
            }
            commit(list, fouts);
            last.bytesMoved += double(n) * double(2 * fouts.size() + 2) * double(kPB);
        }
    }
    for (int t : touchedList)
        touched[std::size_t(t)] = 1;
    for (int t : list)
        touched[std::size_t(t)] = 1;
    return result;
}

void GlStepper::Impl::dryNow()
{
    std::vector<Query> qs;
    for (int c = 0; c < C; c += 2)
        qs.push_back({2, c, std::min(c + 1, C - 1)});
    const std::vector<unsigned> nz = occupancy(qs, false);
    std::vector<int> list;
    for (int t = 0; t < tiles; ++t) {
        bool any = false;
        for (std::size_t q = 0; q < qs.size(); ++q)
            any = any || nz[q * std::size_t(tiles) + std::size_t(t)];
        for (int c = 0; c < C; ++c)
            any = any || forced[std::size_t(t) * std::size_t(C) + std::size_t(c)];
        if (any)
            list.push_back(t);
    }
    if (list.empty())
        return;
    const int n = int(list.size());
    setList(listA, list);
    ensureSums(std::size_t(n) * 2);
    GlProgram& ps = linear("planeSum", glsl::kPlaneSum);
    ps.set("uCount", n);
    std::vector<double> s(std::size_t(n) * 2);
    for (int q = 0; q < 2; ++q) {
        bindCommon(listA);
        bindN({cur[std::size_t(q == 0 ? chW : chS)], sums});
        ctx->dispatch(ps, (n + 63) / 64, 1, 1);
        download(sums, 0, std::size_t(n) * sizeof(double), s.data() + std::size_t(q) * std::size_t(n));
    }
    double evaporated = 0.0, capEvaporated = 0.0;
    for (int i = 0; i < n; ++i) {
        evaporated += s[std::size_t(i)];
        capEvaporated += s[std::size_t(n + i)];
    }
    GlProgram& pset = prog("settleAll", glsl::kSettleAll);
    std::vector<int> outs;
    for (int k = 0; k < slots; ++k) {
        const int gs = CanvasState::suspendedChannel(k), gd = CanvasState::depositedChannel(k);
        bindN({cur[std::size_t(gs)], cur[std::size_t(gd)]});
        run(pset, listA, n);
        outs.push_back(gs);
        outs.push_back(gd);
    }
    bindN({cur[std::size_t(chPV)], cur[std::size_t(chDV)]});
    run(pset, listA, n);
    outs.push_back(chPV);
    outs.push_back(chDV);
    for (int c : {chW, chS, chU, chV, chP, chM, chWet}) {
        for (int t : list)
            ctx->clearBuffer(cur[std::size_t(c)], std::size_t(t) * kPB, kPB);
        outs.push_back(c);
    }
    markWritten(list, outs);
    compacted(list);
    totals.evaporated += evaporated;
    totals.capillaryEvaporated += capEvaporated;
}

void GlStepper::Impl::setState(const CanvasState& state)
{
    if (state.isNull() || state.width() != setup.geometry.width || state.height() != setup.geometry.height)
        throw std::invalid_argument("canvas state size " + std::to_string(state.width()) + "x" +
                                    std::to_string(state.height()) + " differs from the layer's " +
                                    std::to_string(setup.geometry.width) + "x" +
                                    std::to_string(setup.geometry.height));
    if (state.pigmentSlots() > int(setup.pigments.size()))
        throw std::invalid_argument("canvas state has " + std::to_string(state.pigmentSlots()) +
                                    " pigment slots but the layer names " + std::to_string(setup.pigments.size()) +
                                    " pigments");
    ctx->makeCurrent();
    flushPending();
    if (cur.empty() || state.width() != W || state.height() != H || state.pigmentSlots() != slots)
        allocate(state.width(), state.height(), state.pigmentSlots());
    const TiledGrid& g = state.grid();
    const TiledGrid& r = resident.grid();
    for (int c = 0; c < C; ++c)
        for (int t = 0; t < tiles; ++t) {
            const std::size_t i = std::size_t(t) * std::size_t(C) + std::size_t(c);
            const PlanePtr& np = g.planePtr(t, c);
            forced[i] = np ? 1 : 0;
            maybe[i] = np ? 1 : 0;
            if (!dirty[i] && np == r.planePtr(t, c)) {
                ++transfer.planesSkipped;
                continue;
            }
            if (!np) {
                ctx->clearBuffer(cur[std::size_t(c)], std::size_t(t) * kPB, kPB);
                ++transfer.planesCleared;
            } else {
                upload(cur[std::size_t(c)], std::size_t(t) * kPB, kPB, np->data());
                ++transfer.planesUploaded;
                transfer.bytesUploaded += double(kPB);
            }
            dirty[i] = 0;
        }
    ctx->check("uploading the canvas state");
    resident = state;
    std::fill(touched.begin(), touched.end(), 0);
    std::fill(stepped.begin(), stepped.end(), 0);
}

void GlStepper::Impl::syncDown()
{
    ctx->makeCurrent();
    TiledGrid& r = resident.grid();
    std::vector<float> buf;
    for (int c = 0; c < C; ++c) {
        for (int t = 0; t < tiles;) {
            if (!dirty[std::size_t(t) * std::size_t(C) + std::size_t(c)]) {
                ++t;
                continue;
            }
            int e2 = t + 1;
            while (e2 < tiles && dirty[std::size_t(e2) * std::size_t(C) + std::size_t(c)])
                ++e2;
            buf.resize(std::size_t(e2 - t) * kTileCells);
            download(cur[std::size_t(c)], std::size_t(t) * kPB, std::size_t(e2 - t) * kPB, buf.data());
            transfer.bytesDownloaded += double(e2 - t) * double(kPB);
            transfer.planesDownloaded += e2 - t;
            for (int u = t; u < e2; ++u) {
                const float* src = buf.data() + std::size_t(u - t) * kTileCells;
                dirty[std::size_t(u) * std::size_t(C) + std::size_t(c)] = 0;
                if (std::memcmp(src, r.plane(u, c), kPB) == 0)
                    continue; // unchanged: keep the shared plane
                bool zero = true;
                for (int i = 0; i < kTileCells && zero; ++i)
                    zero = src[i] == 0.0f;
                if (zero) {
                    r.clearPlane(u, c);
                    continue;
                }
                auto p = std::make_shared<Plane>();
                std::memcpy(p->data(), src, kPB);
                r.setPlane(u, c, std::move(p));
            }
            t = e2;
        }
    }
}

// ------------------------------------------------------------------------------------------

GlStepper::GlStepper(const LayerSetup& setup, int threads) : d(std::make_unique<Impl>())
{
    d->ctx = GlContext::current();
    d->f = d->ctx->f();
    d->threads = threads > 0 ? threads : 1;
    d->buildPrograms();
    setSetup(setup);
}

GlStepper::~GlStepper()
{
    if (d && d->ctx) {
        d->ctx->makeCurrent();
        d->freeChannels();
        for (GLuint* b : {&d->dummy, &d->sums, &d->paperSums, &d->pushW, &d->pushU, &d->pushV, &d->pushFU, &d->pushFV, &d->origins,
                          &d->work, &d->res, &d->fp})
            d->ctx->deleteBuffer(*b);
    }
}

void GlStepper::setSetup(const LayerSetup& setup)
{
    if (const std::string e = setup.validate(); !e.empty())
        throw std::invalid_argument(e);
    d->ctx->makeCurrent();
    const bool keep = !d->resident.isNull() && d->W == setup.geometry.width && d->H == setup.geometry.height &&
                      d->slots <= int(setup.pigments.size());
    d->setup = setup;
    if (!keep) {
        setState(CanvasState(setup.geometry.width, setup.geometry.height, int(setup.pigments.size())));
    } else {
        d->uploadPaper();
        d->uploadMask();
    }
}

const LayerSetup& GlStepper::setup() const { return d->setup; }

void GlStepper::setDrying(const DryingSettings& drying)
{
    if (const std::string e = drying.validate(); !e.empty())
        throw std::invalid_argument(e);
    d->setup.drying = drying;
}

void GlStepper::setMask(std::shared_ptr<const TiledGrid> mask)
{
    LayerSetup s = d->setup;
    s.mask = std::move(mask);
    if (const std::string e = s.validate(); !e.empty())
        throw std::invalid_argument(e);
    d->setup = std::move(s);
    d->ctx->makeCurrent();
    d->uploadMask();
}

void GlStepper::setParams(const SimParams& params)
{
    params.validateOrThrow();
    d->setup.params = params;
}

void GlStepper::setState(const CanvasState& state) { d->setState(state); }

CanvasState GlStepper::state() const
{
    d->syncDown();
    return d->resident;
}

ToolResult GlStepper::apply(const ToolOp& opIn)
{
    opIn.validate(d->slots);
    ToolOp op = opIn;
    if (d->setup.params.dryMedium && op.kind == ToolKind::Deposit)
        op.kind = ToolKind::DryDeposit;
    d->ctx->makeCurrent();
    const ToolResult r =
        (op.kind == ToolKind::Push || op.kind == ToolKind::Spatula) ? d->push(op) : d->pointwise(op);
    d->ctx->check("a tool operation");
    return r;
}

void GlStepper::step(double dt)
{
    if (!std::isfinite(dt) || dt < 0.0 || dt > 1e4)
        throw std::invalid_argument("step dt must be in [0, 10000] s, got " + std::to_string(dt));
    d->ctx->makeCurrent();
    d->flushPending();
    d->last = StepStats();
    const SimParams& p = d->setup.params;
    const std::vector<int> act = d->active(p.fluid);
    std::fill(d->touched.begin(), d->touched.end(), 0);
    if (dt > 0.0 && !act.empty()) {
        if (p.fluid)
            d->stepFluid(dt, d->dilate(act));
        else if (isImpasto(p))
            d->stepPaintClock(dt, act);
    }
    d->ctx->check("a simulation step");
    d->totals += d->last;
}

void GlStepper::dryNow()
{
    d->ctx->makeCurrent();
    d->flushPending();
    d->dryNow();
    d->ctx->check("dry now");
}

const StepStats& GlStepper::lastStats() const
{
    d->ctx->makeCurrent();
    d->flushPending();
    return d->last;
}

const StepStats& GlStepper::totals() const
{
    d->ctx->makeCurrent();
    d->flushPending();
    return d->totals;
}

void GlStepper::resetTotals()
{
    d->ctx->makeCurrent();
    d->flushPending();
    d->totals = StepStats();
}

void GlStepper::setThreadCount(int threads) { d->threads = threads > 0 ? threads : 1; }
int GlStepper::threadCount() const { return d->threads; }

std::vector<int> GlStepper::activeTiles() const
{
    d->ctx->makeCurrent();
    const std::vector<int> a = d->active(false);
    return d->setup.params.fluid ? d->dilate(a) : a;
}

const GlStepper::TransferStats& GlStepper::transferStats() const { return d->transfer; }
void GlStepper::resetTransferStats() { d->transfer = TransferStats(); }
std::string GlStepper::renderer() const { return d->ctx->renderer(); }

void GlStepper::finish() const
{
    d->ctx->makeCurrent();
    d->f->glFinish();
}

} // namespace ug::sim::gl
