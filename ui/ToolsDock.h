#pragma once
// The tools: brush, finger, palette knife, tissue, sponge, pencil, pastel, the two erasers,
// dryer and water spray (and the mask brush and eraser the layers dock asks for), each
// with its own settings (size, pressure response, load, water, hardness, strength) that
// are remembered per tool between sessions, and a preview of its footprint.
#include <core/ToolSettings.h>

#include <QDockWidget>

#include <array>

class QButtonGroup;
class QDoubleSpinBox;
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

Q_SIGNALS:
    void activeToolChanged(ug::core::ToolId tool);
    void settingsChanged(ug::core::ToolId tool, const ug::core::ToolSettings& settings);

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
    bool m_updating = false;
};

} // namespace ug::ui
