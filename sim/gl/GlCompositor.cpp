#include "GlCompositor.h"

#include "Compositor.glsl.h"
#include "GlContext.h"
#include "ops/Common.glsl.h"

#include <sim/SimParams.h>

#include <QOpenGLFunctions_4_3_Core>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ug::sim::gl {

namespace {
constexpr unsigned kSsbo = 0x90D2;
constexpr std::size_t kPB = kPlaneBytes;

struct ChannelCache
{
    GLuint buffer = 0;
    std::vector<PlanePtr> planes; // what the buffer holds, per tile
    std::vector<std::uint8_t> valid;
};
} // namespace

struct GlCompositor::Impl
{
    std::shared_ptr<GlContext> ctx;
    QOpenGLFunctions_4_3_Core* f = nullptr;
    int W = 0, H = 0, tilesX = 0, tilesY = 0, tiles = 0;
    GLuint listAll = 0, flags = 0, dummy = 0, paperH = 0, img = 0, acc = 0, out = 0, lit = 0;
    std::size_t outCap = 0;
    const Paper* paperKey = nullptr; // with its seed and substrate, in case an address is reused
    std::uint32_t paperSeed = 0;
    Substrate paperSubstrate = Substrate::Glass;
    std::vector<std::vector<ChannelCache>> layers; // [layer][channel]
    double uploaded = 0.0;

    void release()
    {
        for (GLuint* b : {&listAll, &flags, &paperH, &img, &acc, &out, &lit})
            ctx->deleteBuffer(*b);
        for (auto& l : layers)
            for (ChannelCache& c : l)
                ctx->deleteBuffer(c.buffer);
        layers.clear();
        outCap = 0;
        paperKey = nullptr;
    }
    void resize(int w, int h)
    {
        release();
        W = w;
        H = h;
        tilesX = (w + kTileSize - 1) / kTileSize;
        tilesY = (h + kTileSize - 1) / kTileSize;
        tiles = tilesX * tilesY;
        std::vector<int> all(static_cast<std::size_t>(tiles));
        for (int t = 0; t < tiles; ++t)
            all[std::size_t(t)] = t;
        listAll = ctx->createBuffer(all.size() * 4, all.data());
        flags = ctx->createBuffer(std::size_t(tiles) * 4);
        lit = ctx->createBuffer(std::size_t(tiles) * 4);
        paperH = ctx->createBuffer(std::size_t(tiles) * kPB);
        img = ctx->createBuffer(std::size_t(tiles) * kPB * 11);
        acc = ctx->createBuffer(std::size_t(tiles) * kPB * 7);
    }
    void upload(GLuint b, std::size_t off, std::size_t bytes, const void* data)
    {
        f->glBindBuffer(kSsbo, b);
        f->glBufferSubData(kSsbo, GLintptr(off), GLsizeiptr(bytes), data);
        f->glBindBuffer(kSsbo, 0);
    }
    // The buffer of channel `ch` of layer `li`, refreshed where its planes changed.
    GLuint channel(std::size_t li, const TiledGrid& g, int ch)
    {
        if (layers.size() <= li)
            layers.resize(li + 1);
        auto& l = layers[li];
        if (int(l.size()) <= ch)
            l.resize(std::size_t(ch) + 1);
        ChannelCache& c = l[std::size_t(ch)];
        if (!c.buffer) {
            c.buffer = ctx->createBuffer(std::size_t(tiles) * kPB);
            c.planes.assign(std::size_t(tiles), nullptr);
            c.valid.assign(std::size_t(tiles), 1); // a fresh buffer holds zeros = empty planes
        }
        for (int t = 0; t < tiles; ++t) {
            const PlanePtr& p = g.planePtr(t, ch);
            if (c.valid[std::size_t(t)] && c.planes[std::size_t(t)] == p)
                continue;
            if (p) {
                upload(c.buffer, std::size_t(t) * kPB, kPB, p->data());
                uploaded += double(kPB);
            } else {
                ctx->clearBuffer(c.buffer, std::size_t(t) * kPB, kPB);
            }
            c.planes[std::size_t(t)] = p;
            c.valid[std::size_t(t)] = 1;
        }
        return c.buffer;
    }
    GlProgram& prog(const char* name, const char* body)
    {
        GlProgram& p = ctx->program(name, {glsl::kPrelude, body});
        p.set("uTilesX", tilesX);
        p.set("uTilesY", tilesY);
        p.set("uWidth", W);
        p.set("uHeight", H);
        p.set("uHasMask", 0);
        p.set("uCells", tiles * kTileCells);
        return p;
    }
    void bindN(std::initializer_list<GLuint> bufs)
    {
        ctx->bind(0, listAll);
        ctx->bind(1, flags);
        ctx->bind(2, dummy);
        int b = 3;
        for (GLuint id : bufs)
            ctx->bind(b++, id ? id : dummy);
    }
};

GlCompositor::GlCompositor() : d(std::make_unique<Impl>())
{
    d->ctx = GlContext::current();
    d->f = d->ctx->f();
    d->dummy = d->ctx->createBuffer(64);
}

GlCompositor::~GlCompositor()
{
    if (d && d->ctx) {
        d->ctx->makeCurrent();
        d->release();
        d->ctx->deleteBuffer(d->dummy);
    }
}

double GlCompositor::bytesUploaded() const { return d->uploaded; }

Image GlCompositor::composite(const std::vector<CompositeLayer>& layers, const Paper& paper,
                              const CompositeSettings& st)
{
    const CanvasGeometry& geo = paper.geometry();
    const int W = geo.width, H = geo.height;
    for (std::size_t i = 0; i < layers.size(); ++i) {
        const CompositeLayer& l = layers[i];
        if (!l.state || l.state->width() != W || l.state->height() != H)
            throw std::invalid_argument("composite layer " + std::to_string(i) + " size differs from the paper's");
        if (int(l.pigments.size()) < l.state->pigmentSlots())
            throw std::invalid_argument("composite layer " + std::to_string(i) + " has " +
                                        std::to_string(l.state->pigmentSlots()) + " slots but " +
                                        std::to_string(l.pigments.size()) + " pigments");
        if (!std::isfinite(l.opacity) || l.opacity < 0.0f || l.opacity > 1.0f)
            throw std::invalid_argument("composite layer " + std::to_string(i) + " opacity must be in [0, 1]");
    }
    d->ctx->makeCurrent();
    if (W != d->W || H != d->H || !d->listAll)
        d->resize(W, H);
    if (d->paperKey != &paper || d->paperSeed != paper.seed() || d->paperSubstrate != paper.substrate()) {
        std::vector<float> dense(std::size_t(d->tiles) * kTileCells);
        for (int t = 0; t < d->tiles; ++t)
            std::memcpy(dense.data() + std::size_t(t) * kTileCells, paper.grid().plane(t, Paper::Height), kPB);
        d->upload(d->paperH, 0, dense.size() * 4, dense.data());
        d->paperKey = &paper;
        d->paperSeed = paper.seed();
        d->paperSubstrate = paper.substrate();
    }
    Image img;
    img.width = W;
    img.height = H;
    img.channels = st.withAlpha ? 4 : 3;
    const std::size_t outBytes = std::size_t(W) * std::size_t(H) * std::size_t(img.channels) * 4;
    if (d->outCap < outBytes) {
        d->ctx->deleteBuffer(d->out);
        d->out = d->ctx->createBuffer(outBytes);
        d->outCap = outBytes;
    }
    const bool glass = paper.isGlass();
    GlProgram& pi = d->prog("compositeInit", glsl::kCompositeInit);
    pi.set("uGlass", glass ? 1 : 0);
    pi.set("uWhite", float(paper.whiteness()));
    d->bindN({d->paperH, d->img});
    d->ctx->dispatch(pi, 4, 4, d->tiles);

    double L[3] = {st.lightDir[0], st.lightDir[1], st.lightDir[2]};
    const double ln = std::sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
    for (double& c : L)
        c /= ln > 0.0 ? ln : 1.0;
    double Hv[3] = {L[0], L[1], L[2] + 1.0};
    const double hn = std::sqrt(Hv[0] * Hv[0] + Hv[1] * Hv[1] + Hv[2] * Hv[2]);
    for (double& c : Hv)
        c /= hn;
    const float amb = float(st.ambient);
    const float flatShade = amb + (1.0f - amb) * float(std::max(0.0, L[2]));

    GlProgram& pa = d->prog("compositeAccumulate", glsl::kCompositeAccumulate);
    GlProgram& pl = d->prog("compositeLayer", glsl::kCompositeLayer);
    pl.set("uDxMm", float(geo.cellSizeMm()));
    pl.set("uMinPaint", kMinCompositedPaint);
    pl.set("uBump", float(st.bump));
    pl.set("uAmb", amb);
    pl.set("uFlatShade", flatShade);
    pl.set("uSpecular", float(st.specular));
    pl.set("uShininess", float(st.shininess));
    auto* f = d->f;
    const GLint locL = f->glGetUniformLocation(pl.id(), "uL"), locH = f->glGetUniformLocation(pl.id(), "uHv");
    f->glProgramUniform3d(pl.id(), locL, L[0], L[1], L[2]);
    f->glProgramUniform3d(pl.id(), locH, Hv[0], Hv[1], Hv[2]);
    const GLint locK = f->glGetUniformLocation(pa.id(), "uK"), locS = f->glGetUniformLocation(pa.id(), "uS");
    const int volCh = int(Channel::PaintVolume), dryCh = int(Channel::DryVolume), wetCh = int(Channel::Wetness);
    std::size_t li = 0;
    for (const CompositeLayer& l : layers) {
        if (!(l.visible && l.opacity > 0.0f))
            continue;
        const TiledGrid& g = l.state->grid();
        const SimParams fp = SimParams::forMedium(l.medium);
        d->ctx->clearBuffer(d->acc, 0, std::size_t(d->tiles) * kPB * 7);
        for (int k = 0; k < l.state->pigmentSlots(); ++k) {
            const Pigment& pig = l.pigments[std::size_t(k)];
            const GLuint gb = d->channel(li, g, CanvasState::suspendedChannel(k));
            const GLuint db = d->channel(li, g, CanvasState::depositedChannel(k));
            f->glProgramUniform3f(pa.id(), locK, pig.K[0], pig.K[1], pig.K[2]);
            f->glProgramUniform3f(pa.id(), locS, pig.S[0], pig.S[1], pig.S[2]);
            d->bindN({gb, db, d->acc});
            d->ctx->dispatch(pa, 4, 4, d->tiles);
        }
        std::vector<unsigned> litTiles(std::size_t(d->tiles), 0u);
        for (int t = 0; t < d->tiles; ++t)
            litTiles[std::size_t(t)] = (st.impastoLighting && (!g.isEmpty(t, volCh) || !g.isEmpty(t, dryCh))) ? 1u : 0u;
        d->upload(d->lit, 0, litTiles.size() * 4, litTiles.data());
        const GLuint pv = d->channel(li, g, volCh), dv = d->channel(li, g, dryCh), wet = d->channel(li, g, wetCh);
        pl.set("uOpacity", l.opacity);
        pl.set("uFillK", l.fillerAbsorption.value_or(float(fp.fillerAbsorption)));
        pl.set("uFillS", l.fillerScattering.value_or(float(fp.fillerScattering)));
        pl.set("uLighting", st.impastoLighting ? 1 : 0);
        d->bindN({d->acc, d->img, pv, dv, wet, d->lit});
        d->ctx->dispatch(pl, 4, 4, d->tiles);
        ++li;
    }
    GlProgram& pf = d->prog("compositeFinal", glsl::kCompositeFinal);
    pf.set("uAlpha", st.withAlpha ? 1 : 0);
    pf.set("uGlass", glass ? 1 : 0);
    pf.set("uBacklight", float(st.backlight));
    pf.set("uFrontLight", float(st.frontLight));
    d->bindN({d->img, d->out});
    d->ctx->dispatch(pf, 4, 4, d->tiles);
    img.pixels.resize(std::size_t(W) * std::size_t(H) * std::size_t(img.channels));
    f->glBindBuffer(kSsbo, d->out);
    f->glGetBufferSubData(kSsbo, 0, GLsizeiptr(outBytes), img.pixels.data());
    f->glBindBuffer(kSsbo, 0);
    return img;
}

} // namespace ug::sim::gl
