#include "CanvasView.h"

#include "CanvasWindow.h"

#include <input/InputSource.h>

#include <QEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QScreen>
#include <QResizeEvent>
#include <QTabletEvent>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace ug::ui {

CanvasView::CanvasView(QWidget* parent) : QWidget(parent), m_gl(new CanvasWindow(this))
{
    setObjectName(QStringLiteral("canvasView"));
    m_gl->setObjectName(QStringLiteral("canvasWindow"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    QWidget* container = QWidget::createWindowContainer(m_gl, this);
    container->setFocusPolicy(Qt::NoFocus);
    layout->addWidget(container);
    setMinimumSize(200, 200);
}

void CanvasView::requestRedraw()
{
    m_gl->update();
}

QWindow* CanvasView::inputWindow() const
{
    return m_gl;
}

QImage CanvasView::grabFramebuffer()
{
    return m_gl->grabFramebuffer();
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
    requestRedraw();
}

void CanvasView::setImage(std::shared_ptr<const QImage> image)
{
    m_image = std::move(image);
    requestRedraw();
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
    requestRedraw();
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
    requestRedraw();
    Q_EMIT viewChanged();
}

void CanvasView::setPan(QPointF pan)
{
    m_pan = pan;
    updateSources();
    requestRedraw();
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
    requestRedraw();
    Q_EMIT viewChanged();
}

void CanvasView::setFootprint(double diameterMm, double hardness)
{
    m_footprintMm = diameterMm;
    m_hardness = hardness;
    requestRedraw();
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
    requestRedraw();
}

void CanvasView::setMaskOverlayVisible(bool visible)
{
    m_maskVisible = visible;
    requestRedraw();
}

void CanvasView::setReference(const QImage& image, double opacity, bool above)
{
    m_reference = image;
    m_referenceOpacity = opacity;
    m_referenceAbove = above;
    requestRedraw();
}

void CanvasView::setReferenceVisible(bool visible)
{
    m_referenceVisible = visible;
    requestRedraw();
}

void CanvasView::addInputSource(input::InputSource* source)
{
    m_sources.append(source);
    source->attach(m_gl);
    // Our own filter must run first (filters run newest first) so the cursor follows strokes.
    m_gl->removeEventFilter(this);
    m_gl->installEventFilter(this);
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

void CanvasView::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    if (m_fitPending)
        fitToView();
    updateSources();
}

void CanvasView::paintCanvas(QPaintDevice* device)
{
    // A GL clear is far cheaper than a painted rectangle on a software rasterizer.
    QOpenGLContext::currentContext()->functions()->glClearColor(58 / 255.f, 60 / 255.f, 64 / 255.f, 1.f);
    QOpenGLContext::currentContext()->functions()->glClear(GL_COLOR_BUFFER_BIT);
    QPainter p(device);
    p.setRenderHint(QPainter::SmoothPixmapTransform); // paint is continuous: filter the cells
    p.setTransform(canvasToWidget());
    const QRectF canvas(QPointF(0, 0), m_sizeMm);

    // Drop shadow, so the glass reads as an object on the desk: only the strips that show
    // (blending a whole canvas-sized rectangle costs a software rasterizer dearly).
    const double sh = m_sizeMm.width() * 0.006;
    p.fillRect(QRectF(canvas.right(), canvas.top() + sh, sh, canvas.height()), QColor(0, 0, 0, 90));
    p.fillRect(QRectF(canvas.left() + sh, canvas.bottom(), canvas.width() - sh, sh), QColor(0, 0, 0, 90));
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

    // Guides: the targets the paint is pushed towards, posed for this frame.
    for (const core::Guide& g : m_guides) {
        if (!g.visible || g.keys.empty())
            continue;
        const core::GuideKey pose = g.evaluate(m_guideFrame);
        if (g.kind == core::Guide::Kind::Reference) {
            if (m_reference.isNull())
                continue;
            p.save();
            p.translate(pose.positionMm);
            p.rotate(pose.rotationDeg);
            p.scale(pose.scale, pose.scale);
            p.setOpacity(std::clamp(pose.opacity, 0.0, 1.0));
            p.drawImage(canvas, m_reference);
            p.restore();
            continue;
        }
        const std::vector<QPointF> pts = g.placedOutline(pose);
        if (pts.size() < 2)
            continue;
        QPen pen(QColor(40, 200, 230, int(255 * std::clamp(pose.opacity, 0.0, 1.0))), 2.0);
        pen.setCosmetic(true);
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.setRenderHint(QPainter::Antialiasing);
        p.drawPolygon(pts.data(), int(pts.size()));
        p.setRenderHint(QPainter::Antialiasing, false);
    }
    if (m_guideDrawing && !m_guidePoints.empty()) {
        QPen pen(QColor(255, 120, 200), 1.5, Qt::DashLine);
        pen.setCosmetic(true);
        p.setPen(pen);
        p.drawPolyline(m_guidePoints.data(), int(m_guidePoints.size()));
    }

    p.setRenderHint(QPainter::Antialiasing); // for the outlines and the cursor, not the image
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

void CanvasView::setGuides(const std::vector<core::Guide>& guides, double frame)
{
    m_guides = guides;
    m_guideFrame = frame;
    requestRedraw();
}

void CanvasView::setGuideDrawing(bool on, const std::vector<QPointF>& pointsSoFar)
{
    m_guideDrawing = on;
    m_guidePoints = pointsSoFar;
    requestRedraw();
}

bool CanvasView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_gl && m_guideDrawing) {
        // Drawing a guide: the left button places points and paints nothing.
        if (event->type() == QEvent::MouseButtonPress) {
            auto* e = static_cast<QMouseEvent*>(event);
            if (e->button() == Qt::LeftButton) {
                Q_EMIT guidePointClicked(widgetToCanvas().map(e->position()));
                return true;
            }
        }
        if ((event->type() == QEvent::MouseMove || event->type() == QEvent::MouseButtonRelease) &&
            (static_cast<QMouseEvent*>(event)->buttons() & Qt::LeftButton ||
             static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton))
            return true;
    }
    if (watched == m_gl) {
        switch (event->type()) {
        case QEvent::MouseMove:
        case QEvent::MouseButtonPress:
            m_cursor = static_cast<QMouseEvent*>(event)->position();
            m_cursorInside = true;
            requestRedraw();
            break;
        case QEvent::TabletMove:
        case QEvent::TabletPress:
            m_cursor = static_cast<QTabletEvent*>(event)->position();
            m_cursorInside = true;
            requestRedraw();
            break;
        default: break;
        }
    }
    return QWidget::eventFilter(watched, event);
}

bool CanvasView::handleCanvasEvent(QEvent* event)
{
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::MiddleButton || e->button() == Qt::RightButton) {
            m_drag = (e->modifiers() & Qt::ShiftModifier) || e->button() == Qt::RightButton ? Drag::Rotate : Drag::Pan;
            m_dragLast = e->position();
            e->accept();
            return true;
        }
        return false;
    }
    case QEvent::MouseMove: {
        auto* e = static_cast<QMouseEvent*>(event);
        if (m_drag == Drag::Pan) {
            setPan(m_pan + (e->position() - m_dragLast));
            m_dragLast = e->position();
            return true;
        }
        if (m_drag == Drag::Rotate) {
            const QPointF c(width() / 2.0 + m_pan.x(), height() / 2.0 + m_pan.y());
            const double a0 = std::atan2(m_dragLast.y() - c.y(), m_dragLast.x() - c.x());
            const double a1 = std::atan2(e->position().y() - c.y(), e->position().x() - c.x());
            setRotationDeg(m_rotation + (a1 - a0) * 180.0 / M_PI);
            m_dragLast = e->position();
            return true;
        }
        return false;
    }
    case QEvent::MouseButtonRelease: {
        auto* e = static_cast<QMouseEvent*>(event);
        if (m_drag != Drag::None && (e->button() == Qt::MiddleButton || e->button() == Qt::RightButton)) {
            m_drag = Drag::None;
            return true;
        }
        return false;
    }
    case QEvent::Wheel: {
        auto* e = static_cast<QWheelEvent*>(event);
        const double steps = e->angleDelta().y() / 120.0;
        if (e->modifiers() & Qt::ShiftModifier)
            setRotationDeg(m_rotation + steps * 15.0);
        else
            setZoom(m_zoom * std::pow(1.15, steps), e->position());
        e->accept();
        return true;
    }
    case QEvent::Leave:
        m_cursorInside = false;
        requestRedraw();
        return false;
    default: return false;
    }
}

} // namespace ug::ui
