#pragma once
// The exposure sheet of one shot for views: a row per layer (top layer first), a column
// per frame. Frame-level edits (keys, labels, holds) made through setData() and frame
// moves through moveColumns() become undo commands.
#include "Document.h"

#include <QAbstractTableModel>
#include <QPointer>

namespace ug::core {

class Project;

class TimelineModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Role {
        FrameIdRole = Qt::UserRole + 1,
        LayerIdRole,
        IsKeyRole,
        KeyLabelRole,
        HoldRole,
        FrameNumberRole,  // 1-based position on the shot's timeline, counting holds
        HasPaintRole,     // the cell's canvas holds any paint
        SharedWithPreviousRole // the cell shares all its planes with the previous frame
    };
    Q_ENUM(Role)

    explicit TimelineModel(QObject* parent = nullptr);
    void setProject(Project* project, Id shotId);
    Project* project() const { return m_project; }
    Id shotId() const { return m_shotId; }
    Id frameIdAt(int column) const;
    int columnOf(Id frameId) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QHash<int, QByteArray> roleNames() const override;
    bool moveColumns(const QModelIndex& sourceParent, int sourceColumn, int count,
                     const QModelIndex& destinationParent, int destinationChild) override;

private:
    const Shot* shot() const;
    void refresh(Id shotId);

    QPointer<Project> m_project;
    Id m_shotId = 0;
    int m_rows = 0;
    int m_columns = 0;
};

} // namespace ug::core
