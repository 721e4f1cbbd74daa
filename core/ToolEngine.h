#pragma once
// Turns contacts into simulation operations for the active tool.
//
// Every source (mouse, tablet, touch, camera, a replayed session) reaches the paint through
// here, so live input and replay take the same path. Each contact's previous sample is
// kept: a move becomes an operation covering the interval since that sample, with the
// contact's own velocity (from the camera's flow) or the one its motion implies. Time
// comes from the contacts' timestamps, never from a clock, so a replay is bit-identical.
#include "ToolSettings.h"

#include <input/Contact.h>
#include <input/ToolMapper.h>
#include <sim/ToolOp.h>

#include <array>
#include <functional>
#include <map>

namespace ug::core {

class ToolEngine
{
public:
    ToolEngine();

    void setActiveTool(ToolId tool) { m_active = tool; }
    ToolId activeTool() const { return m_active; }
    // Throws std::invalid_argument with ToolSettings::validate()'s message.
    void setSettings(ToolId tool, const ToolSettings& settings);
    const ToolSettings& settings(ToolId tool) const { return m_settings[std::size_t(tool)]; }
    input::ToolMapper& mapper() { return m_mapper; }
    const input::ToolMapper& mapper() const { return m_mapper; }

    struct Output
    {
        ToolId tool = ToolId::Brush;
        bool hasOp = false;       // `op` is to be applied (to the canvas, or to the mask for mask tools)
        sim::ToolOp op;
        bool strokeStarted = false; // first contact down: the moment to remember "before"
        bool strokeEnded = false;   // last contact up: the moment to record an undo step
    };
    // `slotFor` maps a palette index to the active layer's pigment slot (-1: none free).
    Output process(const input::Contact& contact, const std::function<int(int)>& slotFor);
    int activeContacts() const { return int(m_contacts.size()); }
    void reset() { m_contacts.clear(); }

    static bool isMaskTool(ToolId t) { return t == ToolId::MaskBrush || t == ToolId::MaskEraser; }
    // What a resolved device hint means among our tools (eraser end, camera tissue, ...).
    ToolId toolFor(const input::Contact& contact) const;

private:
    struct Track
    {
        ToolId tool;
        double x, y;
        qint64 timeUs;
    };
    void fillOp(sim::ToolOp& op, ToolId tool, const input::Contact& c, const std::function<int(int)>& slotFor) const;

    ToolId m_active = ToolId::Brush;
    std::array<ToolSettings, kToolCount> m_settings;
    input::ToolMapper m_mapper;
    std::map<quint64, Track> m_contacts;
};

} // namespace ug::core
