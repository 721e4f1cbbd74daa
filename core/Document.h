#pragma once
// The plain data of a project: scenes -> shots -> frames -> one canvas per layer.
//
// These structs hold no behaviour beyond lookups; every change to them goes through an
// undo command (core/commands) that calls Project's mutation functions, so the views
// (models) hear of every edit through Project's signals. Ids are stable for the life of
// the project and stored in the file; indices are not.
#include <sim/CanvasState.h>
#include <sim/Medium.h>
#include <sim/Pigment.h>
#include <sim/TiledGrid.h>
#include <sim/brush/BrushPreset.h>

#include "Guide.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <vector>

namespace ug::core {

using Id = std::uint64_t;

// What a layer is, shared by all frames of its shot (an exposure-sheet row).
struct Layer
{
    Id id = 0;
    QString name;
    sim::Medium medium = sim::Medium::Watercolour;
    bool visible = true;
    bool locked = false;
    float opacity = 1.0f;
    float dryingSpeed = 1.0f;   // multiplier on the project's drying speed
    bool permanentlyWet = false;
    // Pigment slot k of this layer's canvases holds palette entry pigmentSlots[k] (-1: unused).
    std::vector<int> pigmentSlots;
    // The mask: 1 channel, 1 = paint may not arrive or settle. Null grid: no mask painted.
    sim::TiledGrid mask;
    bool maskEnabled = false;
    bool maskInverted = false;
};

struct Frame
{
    Id id = 0;
    int hold = 1;             // exposures: how many frames of the shot this drawing is shown for
    bool isKey = false;       // keyframe mark
    QString keyLabel;
    QByteArray recordedInput; // the session events that turned the predecessor into this frame
    std::vector<sim::CanvasState> canvases; // one per layer, in the shot's layer order
};

struct ReferenceImage
{
    QByteArray data;      // encoded image (PNG/JPEG), stored in the project so it travels
    QString sourceName;   // file name it came from, for the user
    float opacity = 0.5f;
    bool above = false;   // drawn above the paint instead of under it
    bool operator==(const ReferenceImage&) const = default;
};

struct Shot
{
    Id id = 0;
    QString name;
    std::vector<Layer> layers; // bottom to top
    std::vector<Frame> frames;
    ReferenceImage reference;
    std::vector<Guide> guides; // keyframed targets drawn over the canvas
};

struct Scene
{
    Id id = 0;
    QString name;
    std::vector<Shot> shots;
};

struct ProjectSettings
{
    QString name;
    double fps = 24.0;
    sim::CanvasGeometry geometry{1024, 1024, 200.0, 200.0};
    sim::Substrate substrate = sim::Substrate::Glass;
    std::uint32_t paperSeed = 1;
    float dryingSpeed = 1.0f;
    bool dryingPaused = false;
    int pigmentSlotsPerLayer = 4;
    std::vector<sim::Pigment> palette;
    // The virtual brushes (round, flat, ... knife), editable; saved with the project.
    std::vector<sim::brush::BrushPreset> brushPresets = sim::brush::BrushPreset::defaults();
};

} // namespace ug::core
