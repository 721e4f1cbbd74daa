#include "ToolEngine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ug::core {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kTapSeconds = 1.0 / 120.0; // what a contact that just landed covers
constexpr double kMaxIntervalSeconds = 0.1; // a stalled stream does not become one huge jump
// Samples closer in time than this (events delivered in a burst, a 1 kHz tablet) fold into
// the next one: a motion over microseconds is no velocity a finger or brush has.
constexpr double kMinIntervalSeconds = 0.002;
constexpr double kMousePress = 0.75;        // brush pressure of a device that measures none
constexpr double kSyntheticTilt = 0.5;      // rad: a synthetic handle leans this far into the motion
constexpr double kLeanSeconds = 0.06;       // how quickly the synthetic lean follows the motion
constexpr double kBrushSizeMm = 4.0;        // tool size at which a preset has its own sizes
constexpr double kMaxFootprintCells = 128.0; // a huge brush on a fine canvas: coarser footprint
constexpr double kMaxOpTilt = 1.5;           // rad: what ToolOp accepts

sim::ToolKind kindOf(ToolId t)
{
    switch (t) {
    case ToolId::Brush: return sim::ToolKind::Deposit;
    case ToolId::Finger: return sim::ToolKind::Push;
    case ToolId::Spatula: return sim::ToolKind::Spatula;
    case ToolId::Tissue:
    case ToolId::Sponge: return sim::ToolKind::Absorb;
    case ToolId::Pencil:
    case ToolId::Pastel: return sim::ToolKind::DryDeposit;
    case ToolId::PigmentEraser: return sim::ToolKind::RemovePigment;
    case ToolId::WaterEraser: return sim::ToolKind::RemoveWater;
    case ToolId::Dryer: return sim::ToolKind::Dry;
    case ToolId::Spray: return sim::ToolKind::Wet;
    case ToolId::MaskBrush:
    case ToolId::MaskEraser: return sim::ToolKind::Deposit; // rasterised into the mask, not the paint
    }
    return sim::ToolKind::Deposit;
}

// Tools that act where they land; pushing tools only act when they move.
bool actsOnDown(ToolId t)
{
    return t != ToolId::Finger && t != ToolId::Spatula;
}
} // namespace

ToolEngine::ToolEngine()
{
    for (int i = 0; i < kToolCount; ++i)
        m_settings[std::size_t(i)] = ToolSettings::defaultsFor(ToolId(i));
}

void ToolEngine::setSettings(ToolId tool, const ToolSettings& settings)
{
    const QString err = settings.validate();
    if (!err.isEmpty())
        throw std::invalid_argument(err.toStdString());
    m_settings[std::size_t(tool)] = settings;
}

void ToolEngine::setBrushPresets(const std::vector<sim::brush::BrushPreset>& presets)
{
    for (const auto& p : presets)
        p.validate();
    m_presets = presets;
}

const sim::brush::BrushLoad* ToolEngine::brushLoad(const input::Contact& contact) const
{
    auto it = m_contacts.find(contact.key());
    return it != m_contacts.end() && it->second.load ? &*it->second.load : nullptr;
}

const sim::brush::Tuft* ToolEngine::tuft(const input::Contact& contact) const
{
    auto it = m_contacts.find(contact.key());
    return it != m_contacts.end() && it->second.tuft ? &*it->second.tuft : nullptr;
}

void ToolEngine::feedBack(const input::Contact& contact, const sim::ToolResult& result)
{
    auto it = m_contacts.find(contact.key());
    if (it != m_contacts.end() && it->second.load)
        it->second.load->apply(result, m_cellMm * m_cellMm);
    else if (it == m_contacts.end() && m_lifted && m_liftedFrom == contact.key()) {
        // The lift's transfer (all its pieces), after process() let go: the brush that lifted
        // books it, and so does what it carries into the next stroke.
        m_lifted->apply(result, m_cellMm * m_cellMm);
        if (m_carried && m_carriedFrom == contact.key())
            m_carried->apply(result, m_cellMm * m_cellMm);
    }
}

void ToolEngine::refill(const input::Contact& contact, sim::ToolOp& op) const
{
    const sim::brush::BrushLoad* load = nullptr;
    const auto it = m_contacts.find(contact.key());
    if (it != m_contacts.end() && it->second.load)
        load = &*it->second.load;
    else if (m_lifted && m_liftedFrom == contact.key())
        load = &*m_lifted; // the lift, after process() let the contact go
    if (!load)
        return;
    double area = 0.0;
    for (float v : op.footprint.values)
        area += v;
    area *= op.footprint.cellMm * op.footprint.cellMm;
    op.strength = m_settings[std::size_t(ToolId::Brush)].strength;
    load->fill(op, area);
}

void ToolEngine::startBrush(Track& t, const input::Contact& c, const std::function<int(int)>& slotFor)
{
    const ToolSettings& s = m_settings[std::size_t(ToolId::Brush)];
    sim::brush::BrushPreset preset;
    if (m_activeBrush >= 0 && m_activeBrush < int(m_presets.size()))
        preset = m_presets[std::size_t(m_activeBrush)];
    else if (!m_presets.empty())
        preset = m_presets.front();
    const double scale = std::clamp(s.sizeMm / kBrushSizeMm, 0.01, 100.0);
    sim::brush::BrushPreset scaled = preset;
    scaled.lengthMm *= scale;
    scaled.widthMm *= scale;
    scaled.thicknessMm *= scale;
    // The camera table sees the real brush's contact: use it; everything else drives a tuft.
    if (!(c.has(input::Contact::HasFootprint) && !c.footprint.isEmpty()))
        t.tuft.emplace(preset, scale);
    const double capacity = sim::brush::BrushLoad::capacityFor(scaled);
    if (m_keepLoad && m_carried) {
        t.load = m_carried->capacity() == capacity ? *m_carried : m_carried->resized(capacity);
        return;
    }
    t.load.emplace(capacity);
    if (m_cleanNext) {
        t.load->clean(s.water);
        m_cleanNext = false;
        return;
    }
    const int slot = slotFor ? slotFor(s.pigment) : -1;
    t.load->reload(slot < sim::kMaxPigmentSlots ? slot : -1, s.load, s.water);
}

bool ToolEngine::brushOp(sim::ToolOp& op, Track& t, const input::Contact& c, double dt, bool down, bool lift,
                         std::vector<sim::ToolOp>* substeps) const
{
    const ToolSettings& s = m_settings[std::size_t(ToolId::Brush)];
    if (t.tuft) {
        constexpr double deg = 3.14159265358979323846 / 180.0;
        const double p = lift ? 0.0
                              : (c.has(input::Contact::HasPressure)
                                     ? std::pow(std::clamp(c.pressure, 0.0, 1.0), s.pressureResponse)
                                     : kMousePress);
        double tx = 0.0, ty = 0.0;
        if (c.has(input::Contact::HasTilt)) {
            tx = c.tiltXDeg * deg;
            ty = c.tiltYDeg * deg;
        } else {
            // Mouse and touch: the handle leans into the motion, so the tuft trails it.
            const double speed = std::hypot(op.vx, op.vy);
            const double a = 1.0 - std::exp(-std::max(dt, 0.0) / kLeanSeconds);
            if (speed > 1.0) {
                t.leanX += a * (op.vx / speed - t.leanX);
                t.leanY += a * (op.vy / speed - t.leanY);
            }
            tx = std::atan(t.leanX * std::tan(kSyntheticTilt));
            ty = std::atan(t.leanY * std::tan(kSyntheticTilt));
        }
        const double rot = c.has(input::Contact::HasRotation) ? c.rotationDeg * deg : 0.0;
        const sim::brush::HandlePose pose = t.tuft->poseFor(c.positionMm.x(), c.positionMm.y(), p, tx, ty, rot);
        if (down)
            t.tuft->reset(pose);
        else
            t.tuft->update(pose, dt);
        double x0, y0, x1, y1;
        if (!t.tuft->contactBounds(x0, y0, x1, y1))
            return false;
        const double cx = op.x + 0.5 * op.vx * op.dt, cy = op.y + 0.5 * op.vy * op.dt;
        const double extent = std::max({cx - x0, x1 - cx, cy - y0, y1 - cy});
        op.footprint = t.tuft->footprint(std::max(m_cellMm, extent / kMaxFootprintCells), cx, cy);
        if (op.footprint.isEmpty())
            return false;
        // The contact's weights carry the pressure; the transfer rate is the tool's.
        op.pressure = 1.0;
        op.strength = s.strength;
        op.tiltX = op.tiltY = 0.0;
        // A quick sample the tuft followed in substeps: each substep's contact (with what it
        // swept since the one before) over its share of the interval, where the tool was then.
        const int k = t.tuft->substeps();
        if (substeps && k > 1)
            for (int i = 0; i < k; ++i) {
                double bx0, by0, bx1, by1;
                if (!t.tuft->substepBounds(i, bx0, by0, bx1, by1))
                    continue;
                sim::ToolOp sub = op;
                sub.dt = op.dt / k;
                sub.x = op.x + op.vx * op.dt * i / k;
                sub.y = op.y + op.vy * op.dt * i / k;
                const double sx = sub.x + 0.5 * sub.vx * sub.dt, sy = sub.y + 0.5 * sub.vy * sub.dt;
                const double e = std::max({sx - bx0, bx1 - sx, sy - by0, by1 - sy});
                sub.footprint =
                    t.tuft->substepFootprint(i, std::max(m_cellMm, e / kMaxFootprintCells), sx, sy);
                if (!sub.footprint.isEmpty())
                    substeps->push_back(std::move(sub));
            }
    }
    auto fillFromLoad = [&](sim::ToolOp& o) {
        double area = 0.0;
        for (float v : o.footprint.values)
            area += v;
        area *= o.footprint.cellMm * o.footprint.cellMm;
        if (t.load)
            t.load->fill(o, area);
    };
    fillFromLoad(op);
    if (substeps && !substeps->empty())
        fillFromLoad(substeps->front()); // the later ones are filled as they come (refill)
    return true;
}

ToolId ToolEngine::toolFor(const input::Contact& contact) const
{
    switch (m_mapper.resolve(contact)) {
    case input::ToolHint::Eraser: return contact.tool == input::ToolHint::Eraser ? ToolId::PigmentEraser : m_active;
    case input::ToolHint::Finger: return contact.has(input::Contact::HasFootprint) && m_mapper.footprintMapping() ? ToolId::Finger : m_active;
    case input::ToolHint::Tissue:
    case input::ToolHint::Palm: return m_mapper.footprintMapping() ? ToolId::Tissue : m_active;
    default: return m_active;
    }
}

void ToolEngine::fillOp(sim::ToolOp& op, ToolId tool, const input::Contact& c, const std::function<int(int)>& slotFor) const
{
    const ToolSettings& s = m_settings[std::size_t(tool)];
    const double p = std::pow(std::clamp(c.has(input::Contact::HasPressure) ? c.pressure : 1.0, 0.0, 1.0),
                              s.pressureResponse);
    op.kind = kindOf(tool);
    op.pressure = p;
    op.hardness = s.hardness;
    // A pressed tool spreads: half its size at a touch, all of it at full pressure.
    const bool spreads = tool == ToolId::Brush || tool == ToolId::Pastel || tool == ToolId::Pencil ||
                         tool == ToolId::Sponge || tool == ToolId::Tissue;
    op.radius = 0.5 * s.sizeMm * (spreads ? 0.5 + 0.5 * p : 1.0);
    op.strength = s.strength * (tool == ToolId::Finger || tool == ToolId::Spatula ? 1.0 : p);
    // A pen lying flat (a tablet reports up to 90 degrees) stretches the disc as far as the
    // model goes (ToolOp's limit, 1.5 rad): the tilt is a device reading, not a bad value.
    op.tiltX =
        c.has(input::Contact::HasTilt) ? std::clamp(c.tiltXDeg * kDegToRad, -kMaxOpTilt, kMaxOpTilt) : 0.0;
    op.tiltY =
        c.has(input::Contact::HasTilt) ? std::clamp(c.tiltYDeg * kDegToRad, -kMaxOpTilt, kMaxOpTilt) : 0.0;
    if (tool == ToolId::Brush || tool == ToolId::Pencil || tool == ToolId::Pastel) {
        const int slot = slotFor ? slotFor(s.pigment) : -1;
        if (slot >= 0 && slot < sim::kMaxPigmentSlots) {
            op.pigment.weights[std::size_t(slot)] = 1.0f;
            op.pigment.amount = float(s.load);
        }
    }
    if (tool == ToolId::Brush || tool == ToolId::Spray)
        op.water = 0.3 * s.water;
    op.seed = std::uint32_t(c.key() * 2654435761u);
    if (c.has(input::Contact::HasFootprint) && !c.footprint.isEmpty()) {
        const input::Footprint& f = c.footprint;
        op.footprint.width = f.width();
        op.footprint.height = f.height();
        op.footprint.cellMm = f.cellMm();
        op.footprint.values.resize(std::size_t(f.width()) * std::size_t(f.height()));
        for (int y = 0; y < f.height(); ++y)
            for (int x = 0; x < f.width(); ++x)
                op.footprint.values[std::size_t(y * f.width() + x)] = float(f.weight(x, y)) / 255.0f;
    }
}

ToolEngine::Output ToolEngine::process(const input::Contact& c, const std::function<int(int)>& slotFor)
{
    try {
        return processContact(c, slotFor);
    } catch (const std::exception& e) {
        // The op of this sample is refused (a brush the model cannot pose, ...); the contact
        // itself goes on, or ends, as its phase says (processContact let go of a contact that
        // could not start or has lifted), so the stroke is recorded and the next one is a new one.
        Output out;
        const auto it = m_contacts.find(c.key());
        out.tool = it != m_contacts.end() ? it->second.tool : toolFor(c);
        out.strokeEnded = c.phase == input::ContactPhase::Up && m_contacts.empty();
        out.error = QString::fromStdString(e.what());
        return out;
    }
}

ToolEngine::Output ToolEngine::processContact(const input::Contact& c, const std::function<int(int)>& slotFor)
{
    Output out;
    m_carriedFrom = 0; // a lift's pieces have all been booked by now
    m_liftedFrom = 0;
    m_lifted.reset();
    const quint64 key = c.key();
    auto footprintCentre = [&](double& x, double& y) {
        if (c.has(input::Contact::HasFootprint) && !c.footprint.isEmpty()) {
            x = c.footprint.originMm().x() + 0.5 * c.footprint.width() * c.footprint.cellMm();
            y = c.footprint.originMm().y() + 0.5 * c.footprint.height() * c.footprint.cellMm();
        } else {
            x = c.positionMm.x();
            y = c.positionMm.y();
        }
    };
    double x = 0.0, y = 0.0;
    footprintCentre(x, y);
    switch (c.phase) {
    case input::ContactPhase::Down: {
        out.strokeStarted = m_contacts.empty();
        const ToolId tool = toolFor(c);
        Track& t = m_contacts[key];
        t = Track{tool, x, y, c.timeUs, std::nullopt, std::nullopt};
        out.tool = tool;
        try {
            if (tool == ToolId::Brush)
                startBrush(t, c, slotFor);
            if (actsOnDown(tool)) {
                fillOp(out.op, tool, c, slotFor);
                out.op.x = x;
                out.op.y = y;
                out.op.dt = kTapSeconds;
                out.hasOp = tool == ToolId::Brush
                                ? brushOp(out.op, t, c, kTapSeconds, true, false, &out.substeps)
                                : true;
                out.swept = out.hasOp && t.tuft.has_value();
            }
        } catch (...) {
            // A contact that could not start is no contact: the next stroke starts as one.
            m_contacts.erase(key);
            throw;
        }
        break;
    }
    case input::ContactPhase::Move: {
        auto it = m_contacts.find(key);
        if (it == m_contacts.end())
            return out; // a move without a down (stream joined mid-stroke): ignored
        Track& t = it->second;
        out.tool = t.tool;
        const double dt = std::clamp(double(c.timeUs - t.timeUs) * 1e-6, 0.0, kMaxIntervalSeconds);
        if (dt < kMinIntervalSeconds)
            return out; // the next sample covers this motion too
        fillOp(out.op, t.tool, c, slotFor);
        out.op.x = t.x;
        out.op.y = t.y;
        out.op.dt = dt;
        // A camera contact's velocity comes from optical flow inside its footprint (a turning
        // tissue), which its motion alone does not show. Pointer devices' velocities are just
        // their motion, measured on the device's clock: recompute it on the stream's clock,
        // which is the one recorded and replayed.
        if (c.has(input::Contact::HasVelocity) && c.has(input::Contact::HasFootprint)) {
            out.op.vx = c.velocityMmPerS.x();
            out.op.vy = c.velocityMmPerS.y();
        } else {
            out.op.vx = (x - t.x) / dt;
            out.op.vy = (y - t.y) / dt;
        }
        out.hasOp = t.tool == ToolId::Brush ? brushOp(out.op, t, c, dt, false, false, &out.substeps) : true;
        out.swept = out.hasOp && t.tuft.has_value();
        t.x = x;
        t.y = y;
        t.timeUs = c.timeUs;
        break;
    }
    case input::ContactPhase::Up: {
        auto it = m_contacts.find(key);
        if (it == m_contacts.end())
            return out;
        out.tool = it->second.tool;
        Track& t = it->second;
        // The contact ends here whatever its last op does (a throw included): a contact left
        // behind would make every later stroke part of this one.
        struct Release
        {
            std::map<quint64, Track>& contacts;
            std::map<quint64, Track>::iterator it;
            ~Release() { contacts.erase(it); }
        } release{m_contacts, it};
        // A brush's tuft leaves the glass with one last sample, tip last; any other contact
        // applies the motion since its last op (samples too close together to be one).
        const bool lift = t.tool == ToolId::Brush && t.tuft;
        if (lift || x != t.x || y != t.y) {
            // A brush lifted where it last was takes off in kTapSeconds, whatever the device's
            // sample interval (the lift's transfer would otherwise follow the sample rate).
            const bool still = x == t.x && y == t.y;
            const double dt = lift && still
                                  ? kTapSeconds
                                  : std::clamp(double(c.timeUs - t.timeUs) * 1e-6,
                                               lift ? kTapSeconds : kMinIntervalSeconds, kMaxIntervalSeconds);
            fillOp(out.op, t.tool, c, slotFor);
            out.op.x = t.x;
            out.op.y = t.y;
            out.op.dt = dt;
            out.op.vx = (x - t.x) / dt;
            out.op.vy = (y - t.y) / dt;
            out.hasOp =
                t.tool == ToolId::Brush ? brushOp(out.op, t, c, dt, false, lift, &out.substeps) : true;
            out.swept = out.hasOp && t.tuft.has_value();
        }
        // The brush that lifted keeps its reservoir until the lift's pieces are laid (refill,
        // feedBack): kept or not, they are filled from what it holds, not from the palette.
        if (t.tool == ToolId::Brush && t.load) {
            m_lifted = t.load;
            m_liftedFrom = key;
        }
        if (t.tool == ToolId::Brush && t.load && m_keepLoad) {
            m_carried = t.load; // the lift's own transfer is booked by feedBack()
            m_carriedFrom = key;
        }
        out.strokeEnded = m_contacts.size() == 1; // this one, released on the way out
        break;
    }
    }
    return out;
}

} // namespace ug::core
