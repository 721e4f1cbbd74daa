#include "ToolSettings.h"

#include <QCoreApplication>

#include <cmath>

namespace ug::core {

namespace {
constexpr const char* kKeys[kToolCount] = {"brush",  "finger", "spatula",        "tissue",       "sponge",
                                           "pencil", "pastel", "pigment-eraser", "water-eraser", "dryer",
                                           "spray",  "mask-brush", "mask-eraser"};
constexpr const char* kNames[kToolCount] = {
    QT_TRANSLATE_NOOP("ug::core::Tools", "Brush"),          QT_TRANSLATE_NOOP("ug::core::Tools", "Finger"),
    QT_TRANSLATE_NOOP("ug::core::Tools", "Palette knife"),  QT_TRANSLATE_NOOP("ug::core::Tools", "Tissue"),
    QT_TRANSLATE_NOOP("ug::core::Tools", "Sponge"),         QT_TRANSLATE_NOOP("ug::core::Tools", "Pencil"),
    QT_TRANSLATE_NOOP("ug::core::Tools", "Pastel"),         QT_TRANSLATE_NOOP("ug::core::Tools", "Pigment eraser"),
    QT_TRANSLATE_NOOP("ug::core::Tools", "Water eraser"),   QT_TRANSLATE_NOOP("ug::core::Tools", "Dryer"),
    QT_TRANSLATE_NOOP("ug::core::Tools", "Water spray"),    QT_TRANSLATE_NOOP("ug::core::Tools", "Mask brush"),
    QT_TRANSLATE_NOOP("ug::core::Tools", "Mask eraser")};
} // namespace

ToolSettings ToolSettings::defaultsFor(ToolId tool)
{
    ToolSettings s;
    switch (tool) {
    case ToolId::Brush: s = {4.0, 1.0, 0.6, 0.5, 0.3, 1.0, 0}; break;
    case ToolId::Finger: s = {8.0, 1.0, 0.0, 0.0, 0.4, 1.0, 0}; break;
    case ToolId::Spatula: s = {12.0, 1.0, 0.0, 0.0, 0.9, 1.0, 0}; break;
    case ToolId::Tissue: s = {14.0, 1.0, 0.0, 0.0, 0.2, 0.6, 0}; break;
    case ToolId::Sponge: s = {20.0, 1.0, 0.0, 0.0, 0.1, 0.4, 0}; break;
    case ToolId::Pencil: s = {0.8, 1.5, 0.6, 0.0, 0.9, 1.0, 5}; break;
    case ToolId::Pastel: s = {6.0, 1.0, 0.7, 0.0, 0.5, 1.0, 0}; break;
    case ToolId::PigmentEraser: s = {8.0, 1.0, 0.0, 0.0, 0.6, 0.8, 0}; break;
    case ToolId::WaterEraser: s = {8.0, 1.0, 0.0, 0.0, 0.6, 0.8, 0}; break;
    case ToolId::Dryer: s = {30.0, 1.0, 0.0, 0.0, 0.1, 0.5, 0}; break;
    case ToolId::Spray: s = {25.0, 1.0, 0.0, 0.6, 0.1, 0.5, 0}; break;
    case ToolId::MaskBrush: s = {6.0, 1.0, 0.0, 0.0, 0.8, 1.0, 0}; break;
    case ToolId::MaskEraser: s = {6.0, 1.0, 0.0, 0.0, 0.8, 1.0, 0}; break;
    }
    return s;
}

QString ToolSettings::validate() const
{
    auto bad = [](const char* field, double v, const char* range) {
        return QCoreApplication::translate("ug::core::Tools", "tool %1 %2 is outside %3")
            .arg(QLatin1String(field))
            .arg(v)
            .arg(QLatin1String(range));
    };
    if (!std::isfinite(sizeMm) || sizeMm < 0.05 || sizeMm > 500.0)
        return bad("size", sizeMm, "0.05..500 mm");
    if (!std::isfinite(pressureResponse) || pressureResponse < 0.1 || pressureResponse > 10.0)
        return bad("pressure response", pressureResponse, "0.1..10");
    for (auto [name, v] : {std::pair{"load", load}, {"water", water}, {"hardness", hardness}, {"strength", strength}})
        if (!std::isfinite(v) || v < 0.0 || v > 1.0)
            return bad(name, v, "0..1");
    if (pigment < 0 || pigment > 255)
        return bad("pigment", pigment, "0..255");
    return {};
}

QString toolName(ToolId tool)
{
    return QCoreApplication::translate("ug::core::Tools", kNames[int(tool)]);
}

const char* toolKey(ToolId tool)
{
    return kKeys[int(tool)];
}

bool toolFromKey(const QString& key, ToolId& out)
{
    for (int i = 0; i < kToolCount; ++i)
        if (key == QLatin1String(kKeys[i])) {
            out = ToolId(i);
            return true;
        }
    return false;
}

} // namespace ug::core
