#pragma once
// The tools an animator picks in the tools dock, and each one's settings.
#include <QString>

#include <array>

namespace ug::core {

enum class ToolId : int {
    Brush = 0,
    Finger,
    Spatula,
    Tissue,
    Sponge,
    Pencil,
    Pastel,
    PigmentEraser,
    WaterEraser,
    Dryer,
    Spray,
    MaskBrush,
    MaskEraser,
};
inline constexpr int kToolCount = 13;

struct ToolSettings
{
    double sizeMm = 4.0;          // footprint diameter
    double pressureResponse = 1.0; // exponent on pressure: < 1 responds early, > 1 late
    double load = 0.5;            // pigment on the tool, 0..1
    double water = 0.5;           // water on the tool, 0..1
    double hardness = 0.5;        // 0 soft edge .. 1 hard disc
    double strength = 1.0;        // transfer / removal fraction, 0..1
    int pigment = 0;              // palette index the tool carries
    bool operator==(const ToolSettings&) const = default;

    static ToolSettings defaultsFor(ToolId tool);
    // Empty when valid, else names the bad field and value.
    QString validate() const;
};

QString toolName(ToolId tool); // translated, for menus and the dock
const char* toolKey(ToolId tool); // stable id for settings and sessions: "brush", "finger", ...
bool toolFromKey(const QString& key, ToolId& out);

} // namespace ug::core
