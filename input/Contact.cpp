#include "Contact.h"

#include <array>
#include <bit>
#include <utility>

namespace ug::input {

namespace {
bool same(double a, double b)
{
    return std::bit_cast<quint64>(a) == std::bit_cast<quint64>(b);
}

const std::array<std::pair<ContactPhase, const char*>, 3> kPhases = {{
    {ContactPhase::Down, "down"},
    {ContactPhase::Move, "move"},
    {ContactPhase::Up, "up"},
}};

const std::array<std::pair<ToolHint, const char*>, 9> kTools = {{
    {ToolHint::Unknown, "unknown"},
    {ToolHint::Mouse, "mouse"},
    {ToolHint::Stylus, "stylus"},
    {ToolHint::Eraser, "eraser"},
    {ToolHint::Airbrush, "airbrush"},
    {ToolHint::Finger, "finger"},
    {ToolHint::Palm, "palm"},
    {ToolHint::Brush, "brush"},
    {ToolHint::Tissue, "tissue"},
}};
} // namespace

bool Contact::isIdenticalTo(const Contact& o) const
{
    return source == o.source && id == o.id && phase == o.phase && timeUs == o.timeUs
        && same(positionMm.x(), o.positionMm.x()) && same(positionMm.y(), o.positionMm.y())
        && same(velocityMmPerS.x(), o.velocityMmPerS.x()) && same(velocityMmPerS.y(), o.velocityMmPerS.y())
        && same(angularVelocity, o.angularVelocity) && same(pressure, o.pressure) && same(tiltXDeg, o.tiltXDeg)
        && same(tiltYDeg, o.tiltYDeg) && same(rotationDeg, o.rotationDeg) && tool == o.tool
        && capabilities == o.capabilities && footprint == o.footprint
        && same(footprint.originMm().x(), o.footprint.originMm().x())
        && same(footprint.originMm().y(), o.footprint.originMm().y())
        && same(footprint.cellMm(), o.footprint.cellMm());
}

QString phaseName(ContactPhase phase)
{
    for (const auto& [p, name] : kPhases)
        if (p == phase)
            return QString::fromLatin1(name);
    return {};
}

bool phaseFromName(const QString& name, ContactPhase* phase)
{
    for (const auto& [p, n] : kPhases) {
        if (name == QLatin1String(n)) {
            *phase = p;
            return true;
        }
    }
    return false;
}

QString toolHintName(ToolHint tool)
{
    for (const auto& [t, name] : kTools)
        if (t == tool)
            return QString::fromLatin1(name);
    return {};
}

bool toolHintFromName(const QString& name, ToolHint* tool)
{
    for (const auto& [t, n] : kTools) {
        if (name == QLatin1String(n)) {
            *tool = t;
            return true;
        }
    }
    return false;
}

} // namespace ug::input
