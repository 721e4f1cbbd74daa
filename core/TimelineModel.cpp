#include "TimelineModel.h"

#include "Project.h"
#include "commands/FrameCommands.h"

#include <QUndoStack>

namespace ug::core {

TimelineModel::TimelineModel(QObject* parent) : QAbstractTableModel(parent) {}

void TimelineModel::setProject(Project* project, Id shotId)
{
    beginResetModel();
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    m_project = project;
    m_shotId = shotId;
    if (project) {
        connect(project, &Project::framesChanged, this, &TimelineModel::refresh);
        connect(project, &Project::layersChanged, this, &TimelineModel::refresh);
        connect(project, &Project::structureChanged, this, [this] { refresh(m_shotId); });
        connect(project, &Project::canvasChanged, this, [this](Id shotId, Id frameId, Id layerId) {
            if (shotId != m_shotId)
                return;
            const int c = columnOf(frameId);
            const int li = m_project->layerIndex(shotId, layerId);
            if (c >= 0 && li >= 0) {
                const QModelIndex i = index(m_rows - 1 - li, c);
                Q_EMIT dataChanged(i, i.siblingAtColumn(std::min(c + 1, m_columns - 1)));
            }
        });
    }
    const Shot* s = shot();
    m_rows = s ? int(s->layers.size()) : 0;
    m_columns = s ? int(s->frames.size()) : 0;
    endResetModel();
}

const Shot* TimelineModel::shot() const
{
    return m_project ? m_project->shot(m_shotId) : nullptr;
}

void TimelineModel::refresh(Id shotId)
{
    if (shotId != m_shotId)
        return;
    const Shot* s = shot();
    const int rows = s ? int(s->layers.size()) : 0;
    const int cols = s ? int(s->frames.size()) : 0;
    if (rows != m_rows || cols != m_columns) {
        beginResetModel();
        m_rows = rows;
        m_columns = cols;
        endResetModel();
    } else if (rows > 0 && cols > 0) {
        Q_EMIT dataChanged(index(0, 0), index(rows - 1, cols - 1));
        Q_EMIT headerDataChanged(Qt::Horizontal, 0, cols - 1);
        Q_EMIT headerDataChanged(Qt::Vertical, 0, rows - 1);
    }
}

Id TimelineModel::frameIdAt(int column) const
{
    const Shot* s = shot();
    return s && column >= 0 && column < int(s->frames.size()) ? s->frames[std::size_t(column)].id : 0;
}

int TimelineModel::columnOf(Id frameId) const
{
    return m_project ? m_project->frameIndex(m_shotId, frameId) : -1;
}

int TimelineModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : m_rows;
}

int TimelineModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : m_columns;
}

QVariant TimelineModel::data(const QModelIndex& index, int role) const
{
    const Shot* s = shot();
    if (!s || !index.isValid() || index.column() >= int(s->frames.size()) || index.row() >= int(s->layers.size()))
        return {};
    const Frame& f = s->frames[std::size_t(index.column())];
    const std::size_t li = s->layers.size() - 1 - std::size_t(index.row());
    switch (role) {
    case Qt::DisplayRole:
    case FrameNumberRole: {
        int number = 1;
        for (int c = 0; c < index.column(); ++c)
            number += s->frames[std::size_t(c)].hold;
        return number;
    }
    case Qt::ToolTipRole:
        return f.isKey && !f.keyLabel.isEmpty() ? f.keyLabel : QVariant();
    case FrameIdRole: return QVariant::fromValue<qulonglong>(f.id);
    case LayerIdRole: return QVariant::fromValue<qulonglong>(s->layers[li].id);
    case IsKeyRole: return f.isKey;
    case KeyLabelRole: return f.keyLabel;
    case HoldRole: return f.hold;
    case HasPaintRole: return f.canvases[li].grid().nonEmptyPlanes() > 0;
    case SharedWithPreviousRole: {
        if (index.column() == 0)
            return false;
        const auto& prev = s->frames[std::size_t(index.column() - 1)].canvases[li].grid();
        return f.canvases[li].grid().uniqueBytes(&prev) == 0;
    }
    default: return {};
    }
}

bool TimelineModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const Shot* s = shot();
    if (!s || !index.isValid() || index.column() >= int(s->frames.size()))
        return false;
    const Frame& f = s->frames[std::size_t(index.column())];
    int hold = f.hold;
    bool key = f.isKey;
    QString label = f.keyLabel;
    switch (role) {
    case IsKeyRole: key = value.toBool(); break;
    case KeyLabelRole:
        label = value.toString();
        key = key || !label.isEmpty();
        break;
    case HoldRole: {
        bool ok = false;
        hold = value.toInt(&ok);
        if (!ok || hold < 1 || hold > 1000)
            return false;
        break;
    }
    default: return false;
    }
    if (hold == f.hold && key == f.isKey && label == f.keyLabel)
        return false;
    m_project->undoStack()->push(new SetFrameMetaCommand(m_project, m_shotId, f.id, hold, key, label));
    return true;
}

QVariant TimelineModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    const Shot* s = shot();
    if (!s)
        return {};
    if (orientation == Qt::Horizontal && section >= 0 && section < int(s->frames.size())) {
        if (role == Qt::DisplayRole)
            return data(index(0, section), FrameNumberRole);
        if (role == IsKeyRole)
            return s->frames[std::size_t(section)].isKey;
        if (role == KeyLabelRole)
            return s->frames[std::size_t(section)].keyLabel;
        if (role == FrameIdRole)
            return QVariant::fromValue<qulonglong>(s->frames[std::size_t(section)].id);
    }
    if (orientation == Qt::Vertical && section >= 0 && section < int(s->layers.size())) {
        const Layer& l = s->layers[s->layers.size() - 1 - std::size_t(section)];
        if (role == Qt::DisplayRole)
            return l.name;
        if (role == LayerIdRole)
            return QVariant::fromValue<qulonglong>(l.id);
    }
    return {};
}

Qt::ItemFlags TimelineModel::flags(const QModelIndex& index) const
{
    return index.isValid() ? Qt::ItemIsEnabled | Qt::ItemIsSelectable : Qt::NoItemFlags;
}

QHash<int, QByteArray> TimelineModel::roleNames() const
{
    QHash<int, QByteArray> r = QAbstractTableModel::roleNames();
    r[FrameIdRole] = "frameId";
    r[LayerIdRole] = "layerId";
    r[IsKeyRole] = "isKey";
    r[KeyLabelRole] = "keyLabel";
    r[HoldRole] = "hold";
    r[FrameNumberRole] = "frameNumber";
    r[HasPaintRole] = "hasPaint";
    r[SharedWithPreviousRole] = "sharedWithPrevious";
    return r;
}

bool TimelineModel::moveColumns(const QModelIndex& sourceParent, int sourceColumn, int count,
                                const QModelIndex& destinationParent, int destinationChild)
{
    if (sourceParent.isValid() || destinationParent.isValid() || count != 1 || !shot())
        return false;
    if (sourceColumn < 0 || sourceColumn >= m_columns || destinationChild < 0 || destinationChild > m_columns)
        return false;
    const int finalColumn = destinationChild > sourceColumn ? destinationChild - 1 : destinationChild;
    if (finalColumn == sourceColumn)
        return false;
    m_project->undoStack()->push(new MoveFrameCommand(m_project, m_shotId, sourceColumn, finalColumn));
    return true;
}

} // namespace ug::core
