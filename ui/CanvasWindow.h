#pragma once
// The native OpenGL surface inside CanvasView. A QOpenGLWindow in a window container
// instead of a QOpenGLWidget because a QOpenGLWidget makes Qt re-compose and present the
// whole main window on every canvas redraw. On a software rasterizer (llvmpipe, 2 shared
// cores) a 1400 x 900 main window managed 27-39 canvas redraws/s that way and 138-158 with
// a native GL window presenting only itself (same load, same drawing); bench_ui went from
// 17-40 to about 60 redraws/s with the simulation running. It draws and forwards its events to the
// CanvasView, which keeps all the state; it never takes keyboard focus, so the main
// window's shortcuts keep working while the artist paints.
#include <QOpenGLWindow>

namespace ug::ui {

class CanvasView;

class CanvasWindow : public QOpenGLWindow
{
    Q_OBJECT
public:
    explicit CanvasWindow(CanvasView* view);

protected:
    void paintGL() override;
    bool event(QEvent* e) override;

private:
    CanvasView* m_view;
};

} // namespace ug::ui
