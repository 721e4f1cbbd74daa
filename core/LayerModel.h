#pragma once
// The layers of one shot for views, top layer first. Edits made through setData() and
// moveRows() become undo commands on the project's stack; the model never writes the
// document itself.
#include "Document.h"

#include <QAbstractListModel>
#include <QPointer>

namespace ug::core {

class Project;

class LayerModel : public QAbstractListModel
{
    Q_OBJECT
public:
    enum Role {
        IdRole = Qt::UserRole + 1,
        VisibleRole,
        LockedRole,
        OpacityRole,
        MediumRole,         // sim::Medium as int
        DryingSpeedRole,
        PermanentlyWetRole,
        MaskEnabledRole,
        MaskInvertedRole,
        HasMaskRole,
        LayerIndexRole      // bottom-up index in the shot
    };
    Q_ENUM(Role)

    explicit LayerModel(QObject* parent = nullptr);
    void setProject(Project* project, Id shotId);
    Project* project() const { return m_project; }
    Id shotId() const { return m_shotId; }
    Id layerIdAt(int row) const;
    int rowOf(Id layerId) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QHash<int, QByteArray> roleNames() const override;
    bool moveRows(const QModelIndex& sourceParent, int sourceRow, int count, const QModelIndex& destinationParent,
                  int destinationChild) override;
    Qt::DropActions supportedDropActions() const override { return Qt::MoveAction; }

private:
    const Shot* shot() const;
    int layerIndexOfRow(int row) const;
    void onLayersChanged(Id shotId);

    QPointer<Project> m_project;
    Id m_shotId = 0;
    int m_rows = 0;
};

} // namespace ug::core
