#include "TimelineDelegate.h"

#include "ThumbnailCache.h"

#include <core/Project.h>
#include <core/TimelineModel.h>

#include <QPainter>
#include <QPainterPath>

namespace ug::ui {

using core::TimelineModel;

TimelineDelegate::TimelineDelegate(ThumbnailCache* thumbnails, QObject* parent)
    : QStyledItemDelegate(parent), m_thumbnails(thumbnails)
{
}

QSize TimelineDelegate::sizeHint(const QStyleOptionViewItem&, const QModelIndex& index) const
{
    const int hold = std::max(1, index.data(TimelineModel::HoldRole).toInt());
    return {76 + 18 * (hold - 1), 62};
}

void TimelineDelegate::paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const
{
    const QRect r = option.rect.adjusted(1, 1, -1, -1);
    const bool current = index.column() == m_current;
    const bool active = index.row() == m_activeRow;
    p->save();
    p->fillRect(r, current ? QColor(70, 90, 120) : QColor(48, 50, 54));
    const auto frameId = core::Id(index.data(TimelineModel::FrameIdRole).toULongLong());
    const auto layerId = core::Id(index.data(TimelineModel::LayerIdRole).toULongLong());
    const QRect pic = r.adjusted(3, 3, -3, -14);
    const QImage thumb = m_thumbnails ? m_thumbnails->thumbnail(frameId, layerId) : QImage();
    if (!thumb.isNull()) {
        const QSize s = thumb.size().scaled(pic.size(), Qt::KeepAspectRatio);
        const QRect target(pic.center() - QPoint(s.width() / 2, s.height() / 2), s);
        p->drawImage(target, thumb);
        p->setPen(QColor(20, 20, 22));
        p->drawRect(target.adjusted(0, 0, -1, -1));
    } else {
        p->fillRect(pic, QColor(90, 92, 96));
    }
    // Copy-on-write: the cell holds exactly its predecessor's paint (not pushed on yet).
    if (index.data(TimelineModel::SharedWithPreviousRole).toBool()) {
        p->setPen(QPen(QColor(240, 200, 80), 1, Qt::DashLine));
        p->drawRect(pic.adjusted(0, 0, -1, -1));
    }
    p->setPen(current ? Qt::white : QColor(200, 200, 200));
    QFont f = option.font;
    f.setPointSizeF(std::max(6.0, f.pointSizeF() - 1.5));
    p->setFont(f);
    const QRect text(r.left() + 3, r.bottom() - 12, r.width() - 6, 12);
    const int number = index.data(TimelineModel::FrameNumberRole).toInt();
    const int hold = index.data(TimelineModel::HoldRole).toInt();
    p->drawText(text, Qt::AlignLeft | Qt::AlignVCenter,
                hold > 1 ? tr("%1 \u00d7%2").arg(number).arg(hold) : QString::number(number));
    if (index.data(TimelineModel::IsKeyRole).toBool()) {
        // The keyframe mark, a diamond, with its label.
        const QPointF c(r.right() - 8, r.bottom() - 6);
        QPainterPath d;
        d.moveTo(c + QPointF(0, -5));
        d.lineTo(c + QPointF(5, 0));
        d.lineTo(c + QPointF(0, 5));
        d.lineTo(c + QPointF(-5, 0));
        d.closeSubpath();
        p->setRenderHint(QPainter::Antialiasing);
        p->fillPath(d, QColor(250, 190, 60));
        const QString label = index.data(TimelineModel::KeyLabelRole).toString();
        if (!label.isEmpty() && index.row() == 0) {
            p->setPen(QColor(250, 210, 120));
            p->drawText(pic.adjusted(2, 0, 0, 0), Qt::AlignLeft | Qt::AlignTop, label);
        }
    }
    if (current || active) {
        p->setPen(QPen(current ? QColor(120, 180, 255) : QColor(120, 120, 130), current && active ? 2 : 1));
        p->setBrush(Qt::NoBrush);
        p->drawRect(r.adjusted(0, 0, -1, -1));
    }
    p->restore();
}

} // namespace ug::ui
