#pragma once
// Brush presets as JSON: the project file's meta 'brush_presets' and recorded sessions hold
// this form. Every field must be present with its type, and values as
// sim::brush::BrushPreset::validate() wants them.
#include <sim/brush/BrushPreset.h>

#include <QString>

#include <vector>

namespace ug::core {

inline constexpr int kMaxBrushPresets = 16; // the most a project holds

QString brushPresetsToJson(const std::vector<sim::brush::BrushPreset>& presets);
// False with *why saying what is wrong (the caller names the file or line).
bool brushPresetsFromJson(const QString& text, std::vector<sim::brush::BrushPreset>& out, QString* why);

} // namespace ug::core
