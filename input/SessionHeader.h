#pragma once
// The first line of a .ugsession file: format version, canvas geometry and the settings the
// session was recorded with. Replay needs the canvas to validate positions and to rebuild the
// same document; the settings (FTIR calibration, tool mapping, ...) are opaque JSON here.
#include <QJsonObject>
#include <QString>

namespace ug::input {

struct SessionHeader
{
    static constexpr int kFormatVersion = 1;
    static constexpr const char* kFormatName = "underglass-session";

    int version = kFormatVersion;
    double canvasWidthMm = 0.0;
    double canvasHeightMm = 0.0;
    int canvasWidthCells = 0;
    int canvasHeightCells = 0;
    QString application;   // who wrote it, e.g. "Underglass 0.1.0"
    QString created;       // ISO 8601 UTC
    QJsonObject settings;

    QJsonObject toJson() const;
    // Strict: a wrong format name, a newer version or an absurd canvas is a problem.
    static bool fromJson(const QJsonObject& object, SessionHeader* header, QString* problem);
    // How far outside the canvas a position may lie before it is absurd, in mm.
    double marginMm() const;
};

} // namespace ug::input
