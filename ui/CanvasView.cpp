#include "CanvasView.h"

#include <input/InputSource.h>

#include <QEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QScreen>
#include <QTabletEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace ug::ui {

CanvasView::CanvasView(QWidget* parent) : QOpenGLWidget(parent)
{
    setObjectName(QStringLiteral("canvasView"));
    setMouseTracking(true);
    setAttribute(Qt::WA_AcceptTouchEvents);
    setAttribute(Qt::WA_TabletTracking);
    setFocusPolicy(Qt::StrongFocus);
    setCursor(Qt::BlankCursor);
    setMinimumSize(200, 200);
}

CanvasView::~CanvasView() = default;

void CanvasView::setCanvasSize(QSizeF sizeMm, QSize cells)
{
    const bool changed = sizeMm != m_sizeMm || cells != m_cells;
    m_sizeMm = sizeMm;
    m_cells = cells;
    if (changed) {
        m_fitPending = true;
        fitToView();
    }
    updateSources();
    update();
}

void CanvasView::setImage(std::shared_ptr<const QImage> image)
{
    m_image = std::move(image);
    update();
}

double CanvasView::pxPerMm() const
{
    const QScreen* s = screen();
    const double dpi = s ? s->logicalDotsPerInch() : 96.0;
    return dpi / 25.4;
}

QTransform CanvasView::canvasToWidget() const
{
    QTransform t;
    t.translate(width() / 2.0 + m_pan.x(), height() / 2.0 + m_pan.y());
    t.rotate(m_rotation);
    const double s = m_zoom * pxPerMm();
    t.scale(s, s);
    t.translate(-m_sizeMm.width() / 2.0, -m_sizeMm.height() / 2.0);
    return t;
}

QTransform CanvasView::widgetToCanvas() const
{
    return canvasToWidget().inverted();
}

void CanvasView::setZoom(double zoom, QPointF anchor)
{
    zoom = std::clamp(zoom, 0.05, 64.0);
    if (anchor.x() < 0)
        anchor = QPointF(width() / 2.0, height() / 2.0);
    // Keep the canvas point under the anchor where it is.
    const QPointF mm = widgetToCanvas().map(anchor);
    m_zoom = zoom;
    const QPointF moved = canvasToWidget().map(mm);
    m_pan += anchor - moved;
    m_fitPending = false;
    updateSources();
    update();
    Q_EMIT viewChanged();
}

void CanvasView::setRotationDeg(double deg)
{
    deg = std::fmod(deg, 360.0);
    if (deg > 180.0)
        deg -= 360.0;
    if (deg <= -180.0)
        deg += 360.0;
    m_rotation = deg;
    updateSources();
    update();
    Q_EMIT viewChanged();
}

void CanvasView::setPan(QPointF pan)
{
    m_pan = pan;
    updateSources();
    update();
    Q_EMIT viewChanged();
}

void CanvasView::zoomIn()
{
    setZoom(m_zoom * 1.25);
}

void CanvasView::zoomOut()
{
    setZoom(m_zoom / 1.25);
}

void CanvasView::fitToView()
{
    if (width() <= 0 || height() <= 0 || m_sizeMm.isEmpty())
        return;
    const double margin = 0.92;
    const double z = margin * std::min(width() / m_sizeMm.width(), height() / m_sizeMm.height()) / pxPerMm();
    m_zoom = std::clamp(z, 0.05, 64.0);
    m_pan = QPointF();
    m_rotation = 0.0;
    updateSources();
    update();
    Q_EMIT viewChanged();
}

void CanvasView::setFootprint(double diameterMm, double hardness)
{
    m_footprintMm = diameterMm;
    m_hardness = hardness;
    update();
}

void CanvasView::setMaskOverlay(const QImage& mask)
{
    if (mask.isNull()) {
        m_mask = QImage();
    } else {
        // Red where masked, alpha by the mask value.
        QImage tint(mask.size(), QImage::Format_ARGB32_Premultiplied);
        for (int y = 0; y < mask.height(); ++y) {
            const uchar* src = mask.constScanLine(y);
            auto* dst = reinterpret_cast<QRgb*>(tint.scanLine(y));
            for (int x = 0; x < mask.width(); ++x) {
                const int a = src[x] * 115 / 255;
                dst[x] = qRgba(a * 230 / 255, a * 30 / 255, a * 40 / 255, a);
            }
        }
        m_mask = tint;
    }
    update();
}

void CanvasView::setMaskOverlayVisible(bool visible)
{
    m_maskVisible = visible;
    update();
}

void CanvasView::setReference(const QImage& image, double opacity, bool above)
{
    m_reference = image;
    m_referenceOpacity = opacity;
    m_referenceAbove = above;
    update();
}

void CanvasView::setReferenceVisible(bool visible)
{
    m_referenceVisible = visible;
    update();
}

void CanvasView::addInputSource(input::InputSource* source)
{
    m_sources.append(source);
    source->attach(this);
    // Our own filter must run first (filters run newest first) so the cursor follows strokes.
    removeEventFilter(this);
    installEventFilter(this);
    updateSources();
}

void CanvasView::updateSources()
{
    const QTransform t = widgetToCanvas();
    const double cell = m_cells.width() > 0 ? m_sizeMm.width() / m_cells.width() : 0.5;
    for (const auto& s : std::as_const(m_sources))
        if (s) {
            s->setViewTransform(t);
            s->setFootprintCellMm(cell);
        }
}

void CanvasView::initializeGL() {}

void CanvasView::resizeGL(int, int)
{
    if (m_fitPending)
        fitToView();
    updateSources();
}

void CanvasView::paintGL()
{
    // A GL clear is far cheaper than a painted rectangle on a software rasterizer.
    QOpenGLContext::currentContext()->functions()->glClearColor(58 / 255.f, 60 / 255.f, 64 / 255.f, 1.f);
    QOpenGLContext::currentContext()->functions()->glClear(GL_COLOR_BUFFER_BIT);
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::SmoothPixmapTransform); // paint is continuous: filter the cells
    p.setTransform(canvasToWidget());
    const QRectF canvas(QPointF(0, 0), m_sizeMm);

    // Drop shadow, so the glass reads as an object on the desk.
    p.fillRect(canvas.translated(m_sizeMm.width() * 0.006, m_sizeMm.width() * 0.006), QColor(0, 0, 0, 90));
    const bool referenceBelow = !m_reference.isNull() && m_referenceVisible && !m_referenceAbove;
    if (referenceBelow) {
        // Under the glass, on the light table: light passes the drawing, then the paint.
        p.fillRect(canvas, Qt::white);
        p.setOpacity(m_referenceOpacity);
        p.drawImage(canvas, m_reference);
        p.setOpacity(1.0);
    }
    if (m_image && !m_image->isNull()) {
        if (referenceBelow)
            p.setCompositionMode(QPainter::CompositionMode_Multiply);
        p.drawImage(canvas, *m_image);
        p.setCompositionMode(QPainter::CompositionMode_SourceOver);
    } else if (!referenceBelow) {
        p.fillRect(canvas, QColor(245, 245, 240));
    }
    if (!m_reference.isNull() && m_referenceVisible && m_referenceAbove) {
        p.setOpacity(m_referenceOpacity);
        p.drawImage(canvas, m_reference);
        p.setOpacity(1.0);
    }
    if (m_maskVisible && !m_mask.isNull())
        p.drawImage(canvas, m_mask);

    QPen border(QColor(20, 20, 22));
    border.setCosmetic(true);
    p.setPen(border);
    p.setBrush(Qt::NoBrush);
    p.drawRect(canvas);

    if (m_cursorInside && m_cursor.x() >= 0) {
        // The footprint, in canvas millimetres, at the pointer: outer edge and the hard core.
        const QPointF c = widgetToCanvas().map(m_cursor);
        const double r = m_footprintMm / 2.0;
        QPen dark(QColor(0, 0, 0, 200), 1.5);
        dark.setCosmetic(true);
        QPen light(QColor(255, 255, 255, 220), 1.0);
        light.setCosmetic(true);
        p.setPen(dark);
        p.drawEllipse(c, r, r);
        p.setPen(light);
        p.drawEllipse(c, r, r);
        if (m_hardness < 0.98) {
            QPen core(QColor(255, 255, 255, 120), 1.0, Qt::DotLine);
            core.setCosmetic(true);
            p.setPen(core);
            const double rc = r * std::max(0.05, m_hardness);
            p.drawEllipse(c, rc, rc);
        }
        p.resetTransform();
        p.setPen(QPen(QColor(255, 255, 255, 200), 1.0));
        p.drawLine(m_cursor - QPointF(3, 0), m_cursor + QPointF(3, 0));
        p.drawLine(m_cursor - QPointF(0, 3), m_cursor + QPointF(0, 3));
    }
    p.end();
    ++m_redraws;
    Q_EMIT redrawn();
}

bool CanvasView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == this) {
        switch (event->type()) {
        case QEvent::MouseMove:
        case QEvent::MouseButtonPress:
            m_cursor = static_cast<QMouseEvent*>(event)->position();
            m_cursorInside = true;
            update();
            break;
        case QEvent::TabletMove:
        case QEvent::TabletPress:
            m_cursor = static_cast<QTabletEvent*>(event)->position();
            m_cursorInside = true;
            update();
            break;
        default: break;
        }
    }
    return QOpenGLWidget::eventFilter(watched, event);
}

void CanvasView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() == Qt::MiddleButton || (e->button() == Qt::RightButton)) {
        m_drag = (e->modifiers() & Qt::ShiftModifier) || e->button() == Qt::RightButton ? Drag::Rotate : Drag::Pan;
        m_dragLast = e->position();
        e->accept();
        return;
    }
    QOpenGLWidget::mousePressEvent(e);
}

void CanvasView::mouseMoveEvent(QMouseEvent* e)
{
    if (m_drag == Drag::Pan) {
        setPan(m_pan + (e->position() - m_dragLast));
        m_dragLast = e->position();
    } else if (m_drag == Drag::Rotate) {
        const QPointF c(width() / 2.0 + m_pan.x(), height() / 2.0 + m_pan.y());
        const double a0 = std::atan2(m_dragLast.y() - c.y(), m_dragLast.x() - c.x());
        const double a1 = std::atan2(e->position().y() - c.y(), e->position().x() - c.x());
        setRotationDeg(m_rotation + (a1 - a0) * 180.0 / M_PI);
        m_dragLast = e->position();
    }
    QOpenGLWidget::mouseMoveEvent(e);
}

void CanvasView::mouseReleaseEvent(QMouseEvent* e)
{
    if (m_drag != Drag::None && (e->button() == Qt::MiddleButton || e->button() == Qt::RightButton)) {
        m_drag = Drag::None;
        e->accept();
        return;
    }
    QOpenGLWidget::mouseReleaseEvent(e);
}

void CanvasView::wheelEvent(QWheelEvent* e)
{
    const double steps = e->angleDelta().y() / 120.0;
    if (e->modifiers() & Qt::ShiftModifier)
        setRotationDeg(m_rotation + steps * 15.0);
    else
        setZoom(m_zoom * std::pow(1.15, steps), e->position());
    e->accept();
}

void CanvasView::leaveEvent(QEvent* e)
{
    m_cursorInside = false;
    update();
    QOpenGLWidget::leaveEvent(e);
}

} // namespace ug::ui
