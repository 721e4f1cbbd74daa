#include "ToolEngine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ug::core {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kTapSeconds = 1.0 / 120.0; // what a contact that just landed covers
constexpr double kMaxIntervalSeconds = 0.1; // a stalled stream does not become one huge jump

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
    op.tiltX = c.has(input::Contact::HasTilt) ? c.tiltXDeg * kDegToRad : 0.0;
    op.tiltY = c.has(input::Contact::HasTilt) ? c.tiltYDeg * kDegToRad : 0.0;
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
    Output out;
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
        m_contacts[key] = {tool, x, y, c.timeUs};
        out.tool = tool;
        if (actsOnDown(tool)) {
            fillOp(out.op, tool, c, slotFor);
            out.op.x = x;
            out.op.y = y;
            out.op.dt = kTapSeconds;
            out.hasOp = true;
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
        if (dt <= 0.0) {
            t.x = x;
            t.y = y;
            return out;
        }
        fillOp(out.op, t.tool, c, slotFor);
        out.op.x = t.x;
        out.op.y = t.y;
        out.op.dt = dt;
        if (c.has(input::Contact::HasVelocity)) {
            out.op.vx = c.velocityMmPerS.x();
            out.op.vy = c.velocityMmPerS.y();
        } else {
            out.op.vx = (x - t.x) / dt;
            out.op.vy = (y - t.y) / dt;
        }
        out.hasOp = true;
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
        m_contacts.erase(it);
        out.strokeEnded = m_contacts.empty();
        break;
    }
    }
    return out;
}

} // namespace ug::core
