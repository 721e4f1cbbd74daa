#pragma once
// A small picture of the active tool's footprint: its size against a millimetre scale, the
// hardness of its edge and how pressure maps to strength, so settings can be judged
// before touching the canvas.
#include <core/ToolSettings.h>

#include <QWidget>

class QPainter;

namespace ug::ui {

class FootprintPreview : public QWidget
{
    Q_OBJECT
public:
    explicit FootprintPreview(QWidget* parent = nullptr);
    void setTool(core::ToolId tool, const core::ToolSettings& settings);
    QSize sizeHint() const override { return {220, 110}; }

protected:
    void paintEvent(QPaintEvent* e) override;

private:
    static void drawCaption(QPainter& p, const QRectF& box, const QString& text);
    core::ToolId m_tool = core::ToolId::Brush;
    core::ToolSettings m_settings;
};

} // namespace ug::ui
