#pragma once
// Keyframed guides of the current shot: an outline drawn on the canvas with the mouse (a
// polyline, closed) or the shot's reference image, posed (position, rotation, scale,
// opacity) at keys with an easing to the next one. The canvas draws each guide where its
// interpolation puts it at the current frame: the target the paint is pushed towards.
// Every edit is one SetGuidesCommand.
#include <core/Guide.h>

#include <QDockWidget>

class QComboBox;
class QDoubleSpinBox;
class QListWidget;
class QPushButton;

namespace ug::ui {

class CanvasView;
class ProjectSession;

class GuidesDock : public QDockWidget
{
    Q_OBJECT
public:
    GuidesDock(ProjectSession* session, CanvasView* canvas, QWidget* parent = nullptr);

    // Outline drawing: canvas clicks add points; finishOutline() adds the guide.
    void startOutline();
    void addOutlinePoint(QPointF mm);
    bool finishOutline();
    void addReferenceGuide();
    void removeGuide();
    int currentGuide() const;
    void setCurrentGuide(int index);
    // The pose fields as a key at the current frame, on the selected guide.
    void setKeyHere();
    void removeKeyHere();
    void setPose(const core::GuideKey& pose); // fills the fields (frame is ignored)
    core::GuideKey pose() const;

private:
    void refresh();
    void showPose();
    void updateCanvas();
    void push(const std::vector<core::Guide>& guides, const QString& text);

    ProjectSession* m_session;
    CanvasView* m_canvas;
    QListWidget* m_list;
    QPushButton* m_draw;
    QDoubleSpinBox* m_x;
    QDoubleSpinBox* m_y;
    QDoubleSpinBox* m_rotation;
    QDoubleSpinBox* m_scale;
    QDoubleSpinBox* m_opacity;
    QComboBox* m_easing;
    std::vector<QPointF> m_outline;
    bool m_drawing = false;
    bool m_updating = false;
};

} // namespace ug::ui
