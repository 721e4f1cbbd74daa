#pragma once
// Turns contacts into simulation operations for the active tool.
//
// Every source (mouse, tablet, touch, camera, a replayed session) reaches the paint through
// here, so live input and replay take the same path. Each contact's previous sample is
// kept: a move becomes an operation covering the interval since that sample, with the
// contact's own velocity (from the camera's flow) or the one its motion implies. Time
// comes from the contacts' timestamps, never from a clock, so a replay is bit-identical.
//
// The brush is a virtual tuft (sim::brush::Tuft) per contact, made on Down from the active
// brush preset (size scales it, load and water fill its reservoir): each sample moves its
// handle (tablet pressure and tilt, or a synthetic pose for mouse and touch) and the op's
// footprint is the deformed tuft's contact; what the stepper reports moving (feedBack())
// keeps the reservoir honest, so the brush runs dry and carries what it picks up. A camera
// brush contact with an observed footprint uses that footprint, with the same reservoir.
#include "ToolSettings.h"

#include <input/Contact.h>
#include <input/ToolMapper.h>
#include <sim/ToolOp.h>
#include <sim/brush/BrushLoad.h>
#include <sim/brush/BrushPreset.h>
#include <sim/brush/Tuft.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <vector>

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
    // Brush presets (empty: the built-in round) and which one the Brush tool uses.
    // Throws std::invalid_argument (BrushPreset::validate's message) for a bad preset.
    void setBrushPresets(const std::vector<sim::brush::BrushPreset>& presets);
    const std::vector<sim::brush::BrushPreset>& brushPresets() const { return m_presets; }
    // Another preset is another brush: what the old one carried stays with it.
    void setActiveBrush(int index)
    {
        if (index != m_activeBrush)
            m_carried.reset();
        m_activeBrush = index;
    }
    int activeBrush() const { return m_activeBrush; }
    // A dirty brush: with keep on, what the brush holds when it lifts is what it carries into
    // the next stroke (until reloadBrush(), cleanBrush() or dropCarried()); off, every stroke
    // starts freshly loaded from the palette. At another size the brush keeps what it holds, as
    // far as it can hold it (BrushLoad::resized); another preset starts loaded from the palette.
    void setKeepBrushLoad(bool on) { m_keepLoad = on; }
    bool keepBrushLoad() const { return m_keepLoad; }
    void reloadBrush() { m_carried.reset(); m_cleanNext = false; } // next stroke: loaded from the palette
    void cleanBrush() { m_carried.reset(); m_cleanNext = true; }   // next stroke: rinsed, water only
    void dropCarried() { m_carried.reset(); }                      // another layer: its pigment slots differ
    const std::optional<sim::brush::BrushLoad>& carriedLoad() const { return m_carried; }
    bool cleanNext() const { return m_cleanNext; }
    void setCarried(std::optional<sim::brush::BrushLoad> load, bool cleanNext)
    {
        m_carried = std::move(load);
        m_cleanNext = cleanNext;
    }
    // Cell size of the canvas the ops land on: the brush footprint is rasterised at it.
    void setCanvasCellMm(double mm) { m_cellMm = mm > 0.0 ? mm : m_cellMm; }
    input::ToolMapper& mapper() { return m_mapper; }
    const input::ToolMapper& mapper() const { return m_mapper; }

    struct Output
    {
        ToolId tool = ToolId::Brush;
        bool hasOp = false;       // `op` is to be applied (to the canvas, or to the mask for mask tools)
        sim::ToolOp op;
        bool strokeStarted = false; // first contact down: the moment to remember "before"
        bool strokeEnded = false;   // last contact up: the moment to record an undo step
        QString error;              // why this sample has no op (the model refused it); empty: none
        // A brush sample the tuft followed in substeps: their ops, to apply instead of `op`, in
        // order (each but the first refilled from the brush first). Empty otherwise.
        std::vector<sim::ToolOp> substeps;
        // The op's footprint already covers the way it travelled (a tuft's contact with what it
        // swept): it is laid once, not in pieces along the way.
        bool swept = false;
    };
    // `slotFor` maps a palette index to the active layer's pigment slot (-1: none free). Does
    // not throw for a sample the brush model refuses: that sample has no op and says why
    // (Output::error), and the contact goes on or ends as its phase says.
    Output process(const input::Contact& contact, const std::function<int(int)>& slotFor);
    // A piece of this contact's op about to be applied after an earlier piece: the brush's
    // water and pigment on it are set again from what the brush now holds.
    void refill(const input::Contact& contact, sim::ToolOp& op) const;
    // What the stepper did with the op `process` returned for this contact: the brush books it.
    void feedBack(const input::Contact& contact, const sim::ToolResult& result);
    // The brush reservoir of a contact still down (null when it has none).
    const sim::brush::BrushLoad* brushLoad(const input::Contact& contact) const;
    const sim::brush::Tuft* tuft(const input::Contact& contact) const;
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
        std::optional<sim::brush::Tuft> tuft;   // brush: the deforming tuft (none for a camera footprint)
        std::optional<sim::brush::BrushLoad> load; // brush: what it carries
        double leanX = 0.0, leanY = 0.0;        // synthetic pose: where the handle leans (0..1)
    };
    Output processContact(const input::Contact& contact, const std::function<int(int)>& slotFor);
    void fillOp(sim::ToolOp& op, ToolId tool, const input::Contact& c, const std::function<int(int)>& slotFor) const;
    void startBrush(Track& t, const input::Contact& c, const std::function<int(int)>& slotFor);
    // Moves the brush to the contact (pressure 0 when lifting) and sets the op's footprint and
    // load; false when nothing touches the glass.
    // A sample the tuft followed in substeps also gives each substep's op (`substeps`, when not
    // null): what to apply instead of `op`, in order.
    bool brushOp(sim::ToolOp& op, Track& t, const input::Contact& c, double dt, bool down, bool lift,
                 std::vector<sim::ToolOp>* substeps) const;

    ToolId m_active = ToolId::Brush;
    std::array<ToolSettings, kToolCount> m_settings;
    input::ToolMapper m_mapper;
    std::map<quint64, Track> m_contacts;
    std::vector<sim::brush::BrushPreset> m_presets = sim::brush::BrushPreset::defaults();
    int m_activeBrush = 0;
    double m_cellMm = 0.2;
    bool m_keepLoad = false;
    bool m_cleanNext = false;
    std::optional<sim::brush::BrushLoad> m_carried;
    quint64 m_carriedFrom = 0; // the contact whose lift m_carried came from, until its feedBack
    std::optional<sim::brush::BrushLoad> m_lifted; // the last lifted brush's reservoir, until the next sample
    quint64 m_liftedFrom = 0;
};

} // namespace ug::core
