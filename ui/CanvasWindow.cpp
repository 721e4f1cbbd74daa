#include "CanvasWindow.h"

#include "CanvasView.h"

namespace ug::ui {

CanvasWindow::CanvasWindow(CanvasView* view) : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), m_view(view)
{
    setFlag(Qt::WindowDoesNotAcceptFocus);
    setCursor(Qt::BlankCursor);
}

void CanvasWindow::paintGL()
{
    m_view->paintCanvas(this);
}

bool CanvasWindow::event(QEvent* e)
{
    if (m_view->handleCanvasEvent(e))
        return true;
    return QOpenGLWindow::event(e);
}

} // namespace ug::ui
