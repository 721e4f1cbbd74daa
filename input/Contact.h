#pragma once
// One sample of something touching the glass. Every input source (mouse, tablet, touch,
// FTIR camera, a replayed session) produces these and nothing else, so the paint sees one
// kind of input whatever the device. Geometry is in canvas millimetres, time in microseconds.
#include "Footprint.h"

#include <QMetaType>
#include <QPointF>
#include <QString>

namespace ug::input {

enum class ContactPhase : quint8 { Down, Move, Up };

// What the device believes touches the glass. A hint: the active tool decides (ToolMapper).
enum class ToolHint : quint8 {
    Unknown,
    Mouse,
    Stylus,   // tablet pen tip
    Eraser,   // tablet pen turned over
    Airbrush, // tablet airbrush
    Finger,
    Palm,
    Brush,
    Tissue,
};

struct Contact
{
    // Which fields the source measured; the others hold defaults.
    enum Capability : quint8 {
        HasPressure = 1 << 0,
        HasTilt = 1 << 1,
        HasRotation = 1 << 2,
        HasVelocity = 1 << 3,
        HasFootprint = 1 << 4,
        HasAngularVelocity = 1 << 5,
    };

    quint32 source = 0; // which source instance (InputRouter numbers them); ids are per source
    quint32 id = 0;     // stable from Down to Up
    ContactPhase phase = ContactPhase::Down;
    qint64 timeUs = 0;   // microseconds on the source's clock; monotonic per stream
    QPointF positionMm;  // canvas millimetres, origin top-left, y down
    QPointF velocityMmPerS;
    double angularVelocity = 0.0; // rad/s about positionMm, positive turning +x toward +y
    double pressure = 1.0;        // 0..1
    double tiltXDeg = 0.0;        // -90..90, as QTabletEvent
    double tiltYDeg = 0.0;
    double rotationDeg = 0.0; // barrel or contact-ellipse rotation, degrees
    ToolHint tool = ToolHint::Unknown;
    quint8 capabilities = 0;
    Footprint footprint;

    bool has(Capability c) const { return (capabilities & c) != 0; }
    quint64 key() const { return (quint64(source) << 32) | id; }

    // Exact, field by field (doubles compared bit for bit): what replay determinism means.
    bool isIdenticalTo(const Contact& other) const;
};

QString phaseName(ContactPhase phase);
bool phaseFromName(const QString& name, ContactPhase* phase);
QString toolHintName(ToolHint tool);
bool toolHintFromName(const QString& name, ToolHint* tool);

} // namespace ug::input

Q_DECLARE_METATYPE(ug::input::Contact)
