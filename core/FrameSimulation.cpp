#include "FrameSimulation.h"

#include "Project.h"
#include "commands/LayerCommands.h"

#include <QCoreApplication>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ug::core {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::FrameSimulation", s);
}

QString strokeText(ToolId tool)
{
    return tr("%1 stroke").arg(toolName(tool));
}

// The mask the simulation obeys: 1 where paint may not arrive or settle.
std::shared_ptr<const sim::TiledGrid> effectiveMask(const Layer& l)
{
    if (!l.maskEnabled)
        return nullptr;
    if (l.mask.isNull())
        return nullptr; // nothing painted yet: nothing masked, inverted or not
    if (!l.maskInverted)
        return std::make_shared<const sim::TiledGrid>(l.mask);
    sim::TiledGrid inv(l.mask.width(), l.mask.height(), 1);
    for (int t = 0; t < inv.tileCount(); ++t) {
        const float* src = l.mask.plane(t, 0);
        float* dst = inv.mutablePlane(t, 0);
        const int w = inv.tileWidth(t), h = inv.tileHeight(t);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                dst[y * sim::kTileSize + x] = 1.0f - src[y * sim::kTileSize + x];
    }
    return std::make_shared<const sim::TiledGrid>(std::move(inv));
}
} // namespace

FrameSimulation::FrameSimulation(const ProjectSettings& settings, const Shot& shot, int frameIndex,
                                 sim::Backend backend, int threads)
    : m_backend(backend), m_threads(threads), m_compositor(std::make_unique<sim::Compositor>(threads))
{
    load(settings, shot, frameIndex);
}

FrameSimulation::~FrameSimulation() = default;

const char* FrameSimulation::backendName() const
{
    return m_steppers.empty() ? "cpu" : m_steppers.front()->backendName();
}

sim::LayerSetup FrameSimulation::setupFor(const Layer& layer) const
{
    sim::LayerSetup s;
    s.geometry = m_settings.geometry;
    s.paper = m_paper;
    s.params = sim::SimParams::forMedium(layer.medium);
    s.pigments = slotPigments(m_settings, layer);
    s.mask = effectiveMask(layer);
    s.drying.globalSpeed = m_settings.dryingSpeed;
    s.drying.layerSpeed = layer.dryingSpeed;
    s.drying.paused = m_settings.dryingPaused;
    s.drying.permanentlyWet = layer.permanentlyWet;
    return s;
}

std::vector<sim::Pigment> FrameSimulation::slotPigments(const ProjectSettings& settings, const Layer& layer)
{
    std::vector<sim::Pigment> out(layer.pigmentSlots.size());
    for (std::size_t k = 0; k < layer.pigmentSlots.size(); ++k) {
        const int p = layer.pigmentSlots[k];
        if (p >= 0 && p < int(settings.palette.size()))
            out[k] = settings.palette[std::size_t(p)];
        else if (!settings.palette.empty())
            out[k] = settings.palette.front(); // unused slot: holds no pigment
    }
    return out;
}

std::vector<sim::Pigment> FrameSimulation::slotPigments(int layer) const
{
    return setupFor(m_layers[std::size_t(layer)]).pigments;
}

void FrameSimulation::load(const ProjectSettings& settings, const Shot& shot, int frameIndex)
{
    if (frameIndex < 0 || frameIndex >= int(shot.frames.size()))
        throw std::invalid_argument("frame index " + std::to_string(frameIndex) + " is outside the shot");
    const bool paperChanged = !m_paper || !(m_settings.geometry == settings.geometry) ||
                              m_settings.substrate != settings.substrate || m_settings.paperSeed != settings.paperSeed;
    m_settings = settings;
    if (paperChanged)
        m_paper = std::make_shared<const sim::Paper>(settings.substrate, settings.paperSeed, settings.geometry);
    m_shotId = shot.id;
    const Frame& frame = shot.frames[std::size_t(frameIndex)];
    m_frameId = frame.id;
    m_layers = shot.layers;
    m_steppers.resize(m_layers.size());
    for (std::size_t l = 0; l < m_layers.size(); ++l) {
        const sim::LayerSetup setup = setupFor(m_layers[l]);
        if (!m_steppers[l])
            m_steppers[l] = sim::createStepper(m_backend, setup, m_threads);
        else
            m_steppers[l]->setSetup(setup);
        m_steppers[l]->setState(frame.canvases[l]);
    }
    m_active = std::clamp(m_active, 0, std::max(0, int(m_layers.size()) - 1));
    m_tools.setBrushPresets(settings.brushPresets);
    m_tools.reset();
    m_open.reset();
    m_pending.reset();
}

void FrameSimulation::updateLayers(const ProjectSettings& settings, const Shot& shot)
{
    if (shot.layers.size() != m_layers.size() || shot.id != m_shotId)
        throw std::logic_error("updateLayers: the layers changed; load() the frame instead");
    m_settings.dryingSpeed = settings.dryingSpeed;
    m_settings.dryingPaused = settings.dryingPaused;
    m_settings.palette = settings.palette;
    m_settings.brushPresets = settings.brushPresets;
    m_tools.setBrushPresets(settings.brushPresets);
    for (std::size_t l = 0; l < m_layers.size(); ++l) {
        m_layers[l] = shot.layers[l];
        const sim::CanvasState keep = m_steppers[l]->state();
        m_steppers[l]->setSetup(setupFor(m_layers[l]));
        m_steppers[l]->setState(keep);
    }
}

void FrameSimulation::setActiveLayer(int index)
{
    if (index < 0 || index >= layerCount())
        throw std::invalid_argument("layer index " + std::to_string(index) + " is outside the frame");
    if (index != m_active)
        m_tools.dropCarried(); // a carried brush's pigment slots are the old layer's
    m_active = index;
}

int FrameSimulation::slotFor(int layer, int paletteIndex)
{
    Layer& l = m_layers[std::size_t(layer)];
    if (paletteIndex < 0 || paletteIndex >= int(m_settings.palette.size()))
        return -1;
    for (std::size_t k = 0; k < l.pigmentSlots.size(); ++k)
        if (l.pigmentSlots[k] == paletteIndex)
            return int(k);
    for (std::size_t k = 0; k < l.pigmentSlots.size(); ++k)
        if (l.pigmentSlots[k] < 0) {
            l.pigmentSlots[k] = paletteIndex;
            const sim::CanvasState keep = m_steppers[std::size_t(layer)]->state();
            m_steppers[std::size_t(layer)]->setSetup(setupFor(l));
            m_steppers[std::size_t(layer)]->setState(keep);
            return int(k);
        }
    return -1;
}

void FrameSimulation::applyMaskOp(int layer, const sim::ToolOp& op, bool erase)
{
    Layer& l = m_layers[std::size_t(layer)];
    const auto& g = m_settings.geometry;
    if (l.mask.isNull())
        l.mask = sim::TiledGrid(g.width, g.height, 1);
    const double cell = g.cellSizeMm();
    // The segment the contact covered, stamped with a disc of the tool's radius.
    const double x1 = op.x + op.vx * op.dt, y1 = op.y + op.vy * op.dt;
    const double r = std::max(op.radius, 0.5 * cell);
    const int cx0 = std::max(0, int(std::floor((std::min(op.x, x1) - r) / cell)));
    const int cy0 = std::max(0, int(std::floor((std::min(op.y, y1) - r) / cell)));
    const int cx1 = std::min(g.width - 1, int(std::ceil((std::max(op.x, x1) + r) / cell)));
    const int cy1 = std::min(g.height - 1, int(std::ceil((std::max(op.y, y1) + r) / cell)));
    const double sx = x1 - op.x, sy = y1 - op.y, len2 = sx * sx + sy * sy;
    for (int y = cy0; y <= cy1; ++y)
        for (int x = cx0; x <= cx1; ++x) {
            const double px = (x + 0.5) * cell, py = (y + 0.5) * cell;
            double t = len2 > 0.0 ? ((px - op.x) * sx + (py - op.y) * sy) / len2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            const double d = std::hypot(px - (op.x + t * sx), py - (op.y + t * sy)) / r;
            if (d >= 1.0)
                continue;
            const double edge = std::clamp((1.0 - d) / std::max(1e-3, 1.0 - op.hardness), 0.0, 1.0);
            const float a = float(edge * op.pressure);
            const float cur = l.mask.at(0, x, y);
            const float v = erase ? std::min(cur, 1.0f - a) : std::max(cur, a);
            if (v != cur)
                l.mask.set(0, x, y, v);
        }
    const sim::CanvasState keep = m_steppers[std::size_t(layer)]->state();
    m_steppers[std::size_t(layer)]->setSetup(setupFor(l));
    m_steppers[std::size_t(layer)]->setState(keep);
}

namespace {
// A fast stroke is laid in pieces sim::strokeSpacingMm apart (sim::kStrokeSpacing of the
// footprint's reach): the density of a slow stroke, whose samples fall a few tenths of a
// millimetre apart. Each piece covers its share of the op's dt, so the contact tools lay as
// much as one op over the whole way would (sim::contactExposure).
constexpr int kMaxStrokeSteps = 64;
} // namespace

FrameSimulation::ContactResult FrameSimulation::applyContact(const input::Contact& contact)
{
    ContactResult r;
    const int layer = m_active;
    if (m_layers.empty())
        return r;
    const bool locked = m_layers[std::size_t(layer)].locked;
    // "Before" is taken before the first contact acts (it may claim a pigment slot).
    std::optional<Open> opening;
    if (!locked && contact.phase == input::ContactPhase::Down && m_tools.activeContacts() == 0)
        opening = Open{layer, m_steppers[std::size_t(layer)]->state(), m_layers[std::size_t(layer)], ToolId::Brush};
    m_tools.setCanvasCellMm(m_settings.geometry.cellSizeMm());
    auto out = m_tools.process(contact, [this, layer, locked](int palette) { return locked ? -1 : slotFor(layer, palette); });
    if (out.strokeStarted && opening) {
        opening->tool = out.tool;
        m_open = std::move(opening);
    }
    if (!out.error.isEmpty())
        r.warning = tr("The tool could not act here: %1").arg(out.error);
    if (locked) {
        if (out.strokeStarted)
            r.warning = tr("layer '%1' is locked").arg(m_layers[std::size_t(layer)].name);
        return r;
    }
    if (out.hasOp && m_open) {
        if (ToolEngine::isMaskTool(out.tool)) {
            applyMaskOp(m_open->layer, out.op, out.tool == ToolId::MaskEraser);
        } else {
            if ((out.tool == ToolId::Brush || out.tool == ToolId::Pastel || out.tool == ToolId::Pencil) &&
                out.op.pigment.amount > 0.0f && std::all_of(out.op.pigment.weights.begin(), out.op.pigment.weights.end(),
                                                             [](float w) { return w == 0.0f; }))
                r.warning = tr("layer '%1' has no free pigment slot").arg(m_layers[std::size_t(layer)].name);
            // A fast stroke covers a long way between two samples: laid down at one spot it
            // would leave a row of dabs, so it is laid at steps a fraction of the footprint
            // apart, each from what the brush still holds. (Pushes substep themselves.)
            sim::Stepper& stepper = *m_steppers[std::size_t(m_open->layer)];
            // A tuft that followed a quick sample in substeps lays each substep's contact over
            // its share of the interval, in order, each from what the brush still holds.
            const std::vector<sim::ToolOp> whole{out.op};
            const std::vector<sim::ToolOp>& ops = out.substeps.empty() ? whole : out.substeps;
            for (std::size_t piece = 0; piece < ops.size(); ++piece) {
                const sim::ToolOp& op = ops[piece];
                const double travel = std::hypot(op.vx, op.vy) * op.dt;
                const double spacing = sim::strokeSpacingMm(op, m_settings.geometry.cellSizeMm());
                const bool pointwise = op.kind != sim::ToolKind::Push && op.kind != sim::ToolKind::Spatula;
                const int n = pointwise && !out.swept
                                  ? int(std::clamp(std::ceil(travel / spacing), 1.0, double(kMaxStrokeSteps)))
                                  : 1;
                // Where the footprint's weight lies from its grid's centre: a tuft's contact sits
                // where the handle is now, not in the middle of the interval.
                double ox = 0.0, oy = 0.0;
                if (n > 1 && !op.footprint.isEmpty()) {
                    double sum = 0.0;
                    const sim::Footprint& f = op.footprint;
                    for (int y = 0; y < f.height; ++y)
                        for (int x = 0; x < f.width; ++x) {
                            const double w = f.values[std::size_t(y * f.width + x)];
                            sum += w;
                            ox += w * (x - 0.5 * (f.width - 1)) * f.cellMm;
                            oy += w * (y - 0.5 * (f.height - 1)) * f.cellMm;
                        }
                    if (sum > 0.0) {
                        ox /= sum;
                        oy /= sum;
                    }
                }
                for (int i = 0; i < n; ++i) {
                    sim::ToolOp sub = op;
                    if (n > 1) {
                        // Piece i ends (i + 1) / n of the way: the footprint's weight goes there.
                        sub.dt = op.dt / n;
                        const double f = double(i + 1) / n;
                        sub.x = op.x + op.vx * op.dt * f - ox - 0.5 * op.vx * sub.dt;
                        sub.y = op.y + op.vy * op.dt * f - oy - 0.5 * op.vy * sub.dt;
                    }
                    if (i > 0 || piece > 0)
                        m_tools.refill(contact, sub);
                    // The brush keeps its reservoir from what really moved.
                    m_tools.feedBack(contact, stepper.apply(sub));
                }
            }
        }
        r.applied = true;
    }
    if (out.strokeEnded && m_open) {
        StrokeRecord s;
        s.layer = m_open->layer;
        s.layerId = m_layers[std::size_t(s.layer)].id;
        s.before = std::move(m_open->before);
        s.after = m_steppers[std::size_t(s.layer)]->state();
        const Layer& now = m_layers[std::size_t(s.layer)];
        s.layerChanged = now.pigmentSlots != m_open->layerBefore.pigmentSlots ||
                         now.mask.isNull() != m_open->layerBefore.mask.isNull() ||
                         (!now.mask.isNull() && !(now.mask == m_open->layerBefore.mask));
        s.layerAfter = now;
        s.text = strokeText(m_open->tool);
        m_pending = std::move(s);
        m_open.reset();
        r.strokeEnded = true;
    }
    return r;
}

StrokeRecord FrameSimulation::takeStroke()
{
    if (!m_pending)
        throw std::logic_error("takeStroke: no stroke is pending");
    StrokeRecord s = std::move(*m_pending);
    m_pending.reset();
    return s;
}

void FrameSimulation::step(double dt)
{
    for (auto& s : m_steppers)
        s->step(dt);
}

void FrameSimulation::dryNow(int layer)
{
    for (int l = 0; l < layerCount(); ++l)
        if (layer < 0 || layer == l)
            m_steppers[std::size_t(l)]->dryNow();
}

void FrameSimulation::setState(int layer, const sim::CanvasState& state)
{
    m_steppers[std::size_t(layer)]->setState(state);
}

sim::CanvasState FrameSimulation::state(int layer) const
{
    return m_steppers[std::size_t(layer)]->state();
}

std::vector<sim::CanvasState> FrameSimulation::states() const
{
    std::vector<sim::CanvasState> out;
    out.reserve(m_steppers.size());
    for (const auto& s : m_steppers)
        out.push_back(s->state());
    return out;
}

sim::Image FrameSimulation::composite(bool withAlpha) const
{
    std::vector<sim::CanvasState> keep = states();
    std::vector<sim::CompositeLayer> layers(m_layers.size());
    for (std::size_t l = 0; l < m_layers.size(); ++l) {
        const sim::LayerSetup setup = setupFor(m_layers[l]);
        layers[l].state = &keep[l];
        layers[l].pigments = setup.pigments;
        layers[l].medium = m_layers[l].medium;
        // The filler of the parameters the layer's stepper runs with.
        layers[l].fillerScattering = float(setup.params.fillerScattering);
        layers[l].fillerAbsorption = float(setup.params.fillerAbsorption);
        layers[l].opacity = m_layers[l].opacity;
        layers[l].visible = m_layers[l].visible;
    }
    sim::CompositeSettings cs;
    cs.withAlpha = withAlpha;
    sim::Image out;
    m_compositor->composite(layers, *m_paper, cs, out, m_compositeCache);
    return out;
}

void pushStroke(Project& project, Id shotId, Id frameId, const StrokeRecord& stroke)
{
    QUndoStack* stack = project.undoStack();
    if (stroke.layerChanged) {
        stack->beginMacro(stroke.text);
        stack->push(new SetLayerCommand(&project, shotId, stroke.layerAfter, stroke.text));
        stack->push(new PaintCommand(&project, shotId, frameId, stroke.layerId, stroke.before, stroke.after, stroke.text));
        stack->endMacro();
    } else {
        stack->push(new PaintCommand(&project, shotId, frameId, stroke.layerId, stroke.before, stroke.after, stroke.text));
    }
}

} // namespace ug::core
