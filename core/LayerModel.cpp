#include "LayerModel.h"

#include "Project.h"
#include "commands/CommandIds.h"
#include "commands/LayerCommands.h"

#include <QUndoStack>

namespace ug::core {

LayerModel::LayerModel(QObject* parent) : QAbstractListModel(parent) {}

void LayerModel::setProject(Project* project, Id shotId)
{
    beginResetModel();
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    m_project = project;
    m_shotId = shotId;
    if (project) {
        connect(project, &Project::layersChanged, this, &LayerModel::onLayersChanged);
        connect(project, &Project::structureChanged, this, [this] { onLayersChanged(m_shotId); });
    }
    const Shot* s = shot();
    m_rows = s ? int(s->layers.size()) : 0;
    endResetModel();
}

const Shot* LayerModel::shot() const
{
    return m_project ? m_project->shot(m_shotId) : nullptr;
}

int LayerModel::layerIndexOfRow(int row) const
{
    return m_rows - 1 - row;
}

Id LayerModel::layerIdAt(int row) const
{
    const Shot* s = shot();
    if (!s || row < 0 || row >= int(s->layers.size()))
        return 0;
    return s->layers[std::size_t(layerIndexOfRow(row))].id;
}

int LayerModel::rowOf(Id layerId) const
{
    const int i = m_project ? m_project->layerIndex(m_shotId, layerId) : -1;
    return i < 0 ? -1 : m_rows - 1 - i;
}

void LayerModel::onLayersChanged(Id shotId)
{
    if (shotId != m_shotId)
        return;
    const Shot* s = shot();
    const int rows = s ? int(s->layers.size()) : 0;
    if (rows != m_rows) {
        beginResetModel();
        m_rows = rows;
        endResetModel();
    } else if (rows > 0) {
        Q_EMIT dataChanged(index(0), index(rows - 1));
    }
}

int LayerModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : m_rows;
}

QVariant LayerModel::data(const QModelIndex& index, int role) const
{
    const Shot* s = shot();
    if (!s || !index.isValid() || index.row() >= int(s->layers.size()))
        return {};
    const Layer& l = s->layers[std::size_t(layerIndexOfRow(index.row()))];
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole: return l.name;
    case Qt::CheckStateRole: return l.visible ? Qt::Checked : Qt::Unchecked;
    case IdRole: return QVariant::fromValue<qulonglong>(l.id);
    case VisibleRole: return l.visible;
    case LockedRole: return l.locked;
    case OpacityRole: return l.opacity;
    case MediumRole: return int(l.medium);
    case DryingSpeedRole: return l.dryingSpeed;
    case PermanentlyWetRole: return l.permanentlyWet;
    case MaskEnabledRole: return l.maskEnabled;
    case MaskInvertedRole: return l.maskInverted;
    case HasMaskRole: return !l.mask.isNull();
    case LayerIndexRole: return layerIndexOfRow(index.row());
    default: return {};
    }
}

bool LayerModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const Shot* s = shot();
    if (!s || !index.isValid() || index.row() >= int(s->layers.size()))
        return false;
    Layer l = s->layers[std::size_t(layerIndexOfRow(index.row()))];
    QString text;
    int merge = CmdNoMerge;
    switch (role) {
    case Qt::EditRole:
    case Qt::DisplayRole:
        if (value.toString().trimmed().isEmpty() || value.toString() == l.name)
            return false;
        l.name = value.toString();
        text = tr("Rename layer");
        break;
    case Qt::CheckStateRole:
    case VisibleRole: {
        const bool v = role == Qt::CheckStateRole ? value.toInt() == Qt::Checked : value.toBool();
        if (v == l.visible)
            return false;
        l.visible = v;
        text = v ? tr("Show layer") : tr("Hide layer");
        break;
    }
    case LockedRole:
        if (value.toBool() == l.locked)
            return false;
        l.locked = value.toBool();
        text = l.locked ? tr("Lock layer") : tr("Unlock layer");
        break;
    case OpacityRole: {
        bool ok = false;
        const float v = value.toFloat(&ok);
        if (!ok || !(v >= 0.0f && v <= 1.0f) || v == l.opacity)
            return false;
        l.opacity = v;
        text = tr("Layer opacity");
        merge = CmdLayerOpacity;
        break;
    }
    case MediumRole: {
        const int m = value.toInt();
        if (m < 0 || m >= sim::kMediumCount || sim::Medium(m) == l.medium)
            return false;
        l.medium = sim::Medium(m);
        text = tr("Layer medium");
        break;
    }
    case DryingSpeedRole: {
        bool ok = false;
        const float v = value.toFloat(&ok);
        if (!ok || !(v >= 0.0f && v <= 100.0f) || v == l.dryingSpeed)
            return false;
        l.dryingSpeed = v;
        text = tr("Layer drying speed");
        merge = CmdLayerDryingSpeed;
        break;
    }
    case PermanentlyWetRole:
        if (value.toBool() == l.permanentlyWet)
            return false;
        l.permanentlyWet = value.toBool();
        text = l.permanentlyWet ? tr("Keep layer wet") : tr("Let layer dry");
        break;
    case MaskEnabledRole:
        if (value.toBool() == l.maskEnabled)
            return false;
        l.maskEnabled = value.toBool();
        text = l.maskEnabled ? tr("Enable mask") : tr("Disable mask");
        break;
    case MaskInvertedRole:
        if (value.toBool() == l.maskInverted)
            return false;
        l.maskInverted = value.toBool();
        text = tr("Invert mask");
        break;
    default: return false;
    }
    m_project->undoStack()->push(new SetLayerCommand(m_project, m_shotId, l, text, merge));
    return true;
}

Qt::ItemFlags LayerModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::ItemIsDropEnabled;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable | Qt::ItemIsUserCheckable |
           Qt::ItemIsDragEnabled;
}

QHash<int, QByteArray> LayerModel::roleNames() const
{
    QHash<int, QByteArray> r = QAbstractListModel::roleNames();
    r[IdRole] = "layerId";
    r[VisibleRole] = "visible";
    r[LockedRole] = "locked";
    r[OpacityRole] = "opacity";
    r[MediumRole] = "medium";
    r[DryingSpeedRole] = "dryingSpeed";
    r[PermanentlyWetRole] = "permanentlyWet";
    r[MaskEnabledRole] = "maskEnabled";
    r[MaskInvertedRole] = "maskInverted";
    r[HasMaskRole] = "hasMask";
    r[LayerIndexRole] = "layerIndex";
    return r;
}

bool LayerModel::moveRows(const QModelIndex& sourceParent, int sourceRow, int count,
                          const QModelIndex& destinationParent, int destinationChild)
{
    if (sourceParent.isValid() || destinationParent.isValid() || count != 1 || !shot())
        return false;
    if (sourceRow < 0 || sourceRow >= m_rows || destinationChild < 0 || destinationChild > m_rows)
        return false;
    // Qt's destination is "insert before row"; convert to the final row of the item.
    const int finalRow = destinationChild > sourceRow ? destinationChild - 1 : destinationChild;
    if (finalRow == sourceRow)
        return false;
    m_project->undoStack()->push(
        new MoveLayerCommand(m_project, m_shotId, layerIndexOfRow(sourceRow), layerIndexOfRow(finalRow)));
    return true;
}

} // namespace ug::core
