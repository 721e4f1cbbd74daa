#pragma once
// The tools: brush, finger, palette knife, tissue, sponge, pencil, pastel, the two erasers,
// dryer and water spray (and the mask brush and eraser the layers dock asks for), each
// with its own settings (size, pressure response, load, water, hardness, strength) that
// are remembered per tool between sessions, and a preview of its footprint.
#include <core/ToolSettings.h>

#include <QDockWidget>

#include <array>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QSlider;

namespace ug::ui {

class FootprintPreview;

class ToolsDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit ToolsDock(QWidget* parent = nullptr);

    core::ToolId activeTool() const { return m_active; }
    void setActiveTool(core::ToolId tool);
    const core::ToolSettings& settings(core::ToolId tool) const { return m_settings[std::size_t(tool)]; }
    void setSettings(core::ToolId tool, const core::ToolSettings& settings);
    // The palette dock's pigment goes onto every tool that carries pigment.
    void setPigment(int paletteIndex);
    // Bigger / smaller brush ([ and ]).
    void scaleSize(double factor);

    void saveSettings() const;
    void restoreSettings();

    // The Brush tool's virtual brush: which of the project's presets, and whether it keeps
    // what it carries between strokes (a dirty brush) or is loaded afresh for each one.
    void setBrushPresets(const QStringList& names); // display names, in the project's order
    int activeBrush() const { return m_brush; }
    void setActiveBrush(int index);
    bool keepBrushLoad() const { return m_keep; }
    void setKeepBrushLoad(bool on);
    // What a preset is called on screen: the built-in ones translated, others as named.
    static QString brushDisplayName(const QString& presetName);

Q_SIGNALS:
    void activeToolChanged(ug::core::ToolId tool);
    void settingsChanged(ug::core::ToolId tool, const ug::core::ToolSettings& settings);
    void activeBrushChanged(int index);
    void keepBrushLoadChanged(bool on);
    void reloadBrushRequested();
    void cleanBrushRequested();
    void editBrushesRequested();

private:
    void showSettings();
    void readControls();

    core::ToolId m_active = core::ToolId::Brush;
    std::array<core::ToolSettings, core::kToolCount> m_settings;
    QButtonGroup* m_group;
    QDoubleSpinBox* m_size;
    QDoubleSpinBox* m_response;
    QSlider* m_load;
    QSlider* m_water;
    QSlider* m_hardness;
    QSlider* m_strength;
    FootprintPreview* m_preview;
    QGroupBox* m_brushBox;
    QComboBox* m_brushPreset;
    QCheckBox* m_keepLoad;
    int m_brush = 0;
    bool m_keep = false;
    bool m_updating = false;
};

} // namespace ug::ui
