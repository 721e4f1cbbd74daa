#pragma once
// Pigment palettes: the default Curtis palette shipped as a JSON resource, and user
// palettes read from JSON files with every value checked.
#include <sim/Pigment.h>

#include <QByteArray>
#include <QString>

#include <vector>

namespace ug::core {

class Palette
{
public:
    // The Curtis 1997 palette (resources/pigments/curtis.json, compiled in).
    static std::vector<sim::Pigment> defaultPalette();
    // Parses a JSON array of {name, K:[r,g,b], S:[r,g,b], density, staining, granulation}.
    // On failure returns false and sets `error` naming the entry and the field.
    static bool fromJson(const QByteArray& json, std::vector<sim::Pigment>& out, QString& error);
    static QByteArray toJson(const std::vector<sim::Pigment>& pigments);
};

} // namespace ug::core
