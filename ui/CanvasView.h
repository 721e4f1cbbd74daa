#pragma once
// The live canvas: shows the newest finished image of the simulation (already composited
// with Kubelka-Munk and put through the OCIO display transform by the worker), with pan,
// zoom and rotation, the tool's footprint as the cursor, the active layer's mask as a red
// overlay and the shot's reference image above or below the paint.
//
// The GL surface is a CanvasWindow (a native QOpenGLWindow, see there why) filling this
// widget. Input plugins attach to that window (inputWindow()) and read its events; the view
// gives them the widget-to-canvas-millimetre transform whenever it changes. Painting never
// waits on the simulation: it only draws the last image it was handed.
#include <core/Guide.h>

#include <QImage>
#include <QList>
#include <QWidget>
#include <QPointer>
#include <QTransform>

#include <memory>

namespace ug::input {
class InputSource;
}

namespace ug::ui {

class CanvasWindow;

class CanvasView : public QWidget
{
    Q_OBJECT
public:
    explicit CanvasView(QWidget* parent = nullptr);
    ~CanvasView() override;

    // The canvas: physical size and the image (one pixel per cell) to show.
    void setCanvasSize(QSizeF sizeMm, QSize cells);
    QSizeF canvasSizeMm() const { return m_sizeMm; }
    QSize canvasCells() const { return m_cells; }
    void setImage(std::shared_ptr<const QImage> image);
    std::shared_ptr<const QImage> image() const { return m_image; }

    // Zoom 1 (100%) shows canvas millimetres at their physical size on the screen.
    double zoom() const { return m_zoom; }
    void setZoom(double zoom, QPointF anchorWidgetPx = QPointF(-1, -1));
    double rotationDeg() const { return m_rotation; }
    void setRotationDeg(double deg);
    QPointF pan() const { return m_pan; }
    void setPan(QPointF pan);
    void zoomIn();
    void zoomOut();
    void fitToView();
    void resetRotation() { setRotationDeg(0.0); }

    QTransform canvasToWidget() const; // mm -> widget logical px
    QTransform widgetToCanvas() const;

    // Footprint cursor: diameter in mm, hardness 0..1.
    void setFootprint(double diameterMm, double hardness);
    // The mask overlay: 1 channel, 1 = masked (red), one value per cell. Null image hides it.
    void setMaskOverlay(const QImage& mask); // Format_Grayscale8
    void setMaskOverlayVisible(bool visible);
    bool isMaskOverlayVisible() const { return m_maskVisible; }
    void setReference(const QImage& image, double opacity, bool above);
    void setReferenceVisible(bool visible);

    void addInputSource(input::InputSource* source);

    // Keyframed guides, drawn where their interpolation puts them at `frame`.
    void setGuides(const std::vector<core::Guide>& guides, double frame);
    // Guide outline drawing: left clicks become guidePointClicked (mm) instead of paint.
    void setGuideDrawing(bool on, const std::vector<QPointF>& pointsSoFar);
    bool isGuideDrawing() const { return m_guideDrawing; }

    // Redraws done since construction (the benchmark reads it).
    quint64 redrawCount() const { return m_redraws; }
    void requestRedraw();
    // Where pointer, tablet and touch events arrive (tests send theirs here).
    QWindow* inputWindow() const;
    QImage grabFramebuffer();

    // For CanvasWindow: draw into it, and handle its view events (pan, zoom, cursor).
    void paintCanvas(QPaintDevice* device);
    bool handleCanvasEvent(QEvent* event);

Q_SIGNALS:
    void viewChanged();
    void redrawn();
    void guidePointClicked(QPointF mm);

protected:
    void resizeEvent(QResizeEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void updateSources();
    double pxPerMm() const;

    QSizeF m_sizeMm{200.0, 200.0};
    QSize m_cells{1024, 1024};
    std::shared_ptr<const QImage> m_image;
    QImage m_mask;
    bool m_maskVisible = true;
    QImage m_reference;
    double m_referenceOpacity = 0.5;
    bool m_referenceAbove = false;
    bool m_referenceVisible = true;
    double m_zoom = 1.0;
    double m_rotation = 0.0;
    QPointF m_pan;
    bool m_fitPending = true;
    double m_footprintMm = 4.0;
    double m_hardness = 0.5;
    QPointF m_cursor{-1, -1};
    bool m_cursorInside = false;
    enum class Drag { None, Pan, Rotate } m_drag = Drag::None;
    QPointF m_dragLast;
    QList<QPointer<input::InputSource>> m_sources;
    std::vector<core::Guide> m_guides;
    double m_guideFrame = 0.0;
    bool m_guideDrawing = false;
    std::vector<QPointF> m_guidePoints;
    CanvasWindow* m_gl = nullptr;
    quint64 m_redraws = 0;
};

} // namespace ug::ui
