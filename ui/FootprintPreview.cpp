#include "FootprintPreview.h"

#include <QFontMetricsF>

#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QRadialGradient>

#include <algorithm>
#include <cmath>

namespace ug::ui {

namespace {
bool isRemoval(core::ToolId t)
{
    using core::ToolId;
    return t == ToolId::Tissue || t == ToolId::Sponge || t == ToolId::PigmentEraser || t == ToolId::WaterEraser ||
           t == ToolId::Dryer || t == ToolId::MaskEraser;
}
} // namespace

FootprintPreview::FootprintPreview(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("footprintPreview"));
    setMinimumHeight(90);
}

void FootprintPreview::setTool(core::ToolId tool, const core::ToolSettings& settings)
{
    m_tool = tool;
    m_settings = settings;
    update();
}

void FootprintPreview::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(236, 236, 232));
    const int h = height();
    const QRectF disc(0, 0, h, h);
    // The footprint at a scale that fits, with the scale written under it.
    const double box = h - 16.0;
    const double mmScale = std::max(10.0, std::ceil(m_settings.sizeMm * 1.2 / 5.0) * 5.0); // mm across the box
    const double r = 0.5 * box * m_settings.sizeMm / mmScale;
    const QPointF c(disc.center().x(), 8 + box / 2.0);
    QRadialGradient g(c, std::max(r, 0.5));
    const double hard = std::clamp(m_settings.hardness, 0.0, 1.0);
    const QColor ink = isRemoval(m_tool) ? QColor(190, 70, 60) : QColor(40, 70, 140);
    g.setColorAt(0.0, ink);
    g.setColorAt(std::max(0.01, hard * 0.98), ink);
    QColor edge = ink;
    edge.setAlpha(0);
    g.setColorAt(1.0, edge);
    p.setPen(Qt::NoPen);
    p.setBrush(g);
    p.drawEllipse(c, r, r);
    p.setPen(QColor(90, 90, 90));
    drawCaption(p, QRectF(0, h - 16, h, 16),
                tr("%1 mm in %2 mm")
                    .arg(QLocale().toString(m_settings.sizeMm, 'f', 1))
                    .arg(QLocale().toString(mmScale, 'f', 0)));

    // Pressure response: strength = pressure ^ response.
    const QRectF curve(h + 8, 8, std::max(10.0, width() - h - 16.0), h - 38.0);
    p.setPen(QColor(170, 170, 165));
    p.setBrush(Qt::NoBrush);
    p.drawRect(curve);
    QPainterPath path;
    for (int i = 0; i <= 32; ++i) {
        const double x = i / 32.0;
        const double y = std::pow(x, m_settings.pressureResponse);
        const QPointF pt(curve.left() + x * curve.width(), curve.bottom() - y * curve.height());
        if (i == 0)
            path.moveTo(pt);
        else
            path.lineTo(pt);
    }
    p.setPen(QPen(ink, 2.0));
    p.drawPath(path);
    p.setPen(QColor(90, 90, 90));
    drawCaption(p, QRectF(curve.left() - 6, h - 29, curve.width() + 12, 28), tr("pressure \u2192 strength"));
}

void FootprintPreview::drawCaption(QPainter& p, const QRectF& box, const QString& text)
{
    // Smaller type, then a second line, where a narrow dock or a longer translation would
    // cut it.
    QFont f = p.font();
    const double pt = f.pointSizeF() > 0 ? f.pointSizeF() : 9.0;
    const double need = QFontMetricsF(f).horizontalAdvance(text);
    if (need > box.width())
        f.setPointSizeF(std::max(7.0, pt * box.width() / need));
    p.save();
    p.setFont(f);
    p.drawText(box, Qt::AlignHCenter | Qt::AlignBottom | Qt::TextWordWrap, text);
    p.restore();
}

} // namespace ug::ui
