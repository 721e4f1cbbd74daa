#pragma once
// Draws one exposure-sheet cell of the timeline: the layer's thumbnail of that frame, the
// frame number, a keyframe mark with its label, the hold, whether the cell still shares its
// paint with the previous frame (copy-on-write, nothing pushed yet), and the current frame.
#include <QStyledItemDelegate>

namespace ug::ui {

class ThumbnailCache;

class TimelineDelegate : public QStyledItemDelegate
{
    Q_OBJECT
public:
    TimelineDelegate(ThumbnailCache* thumbnails, QObject* parent = nullptr);
    void setCurrentColumn(int column) { m_current = column; }
    void setActiveRow(int row) { m_activeRow = row; }
    void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;

private:
    ThumbnailCache* m_thumbnails;
    int m_current = -1;
    int m_activeRow = -1;
};

} // namespace ug::ui
