#include "LayerCommands.h"

#include <core/Project.h>

#include <QCoreApplication>

#include <stdexcept>

namespace ug::core {

namespace {
QString trc(const char* s)
{
    return QCoreApplication::translate("ug::core::Commands", s);
}
const Shot& requireShot(const Project* p, Id shotId)
{
    const Shot* s = p->shot(shotId);
    if (!s)
        throw std::invalid_argument("no shot with id " + std::to_string(shotId));
    return *s;
}
int requireLayer(const Project* p, Id shotId, Id layerId)
{
    const int i = p->layerIndex(shotId, layerId);
    if (i < 0)
        throw std::invalid_argument("no layer with id " + std::to_string(layerId));
    return i;
}
} // namespace

AddLayerCommand::AddLayerCommand(Project* project, Id shotId, int index, const QString& name, sim::Medium medium)
    : m_project(project), m_shotId(shotId), m_index(index)
{
    const Shot& shot = requireShot(project, shotId);
    if (index < 0 || index > int(shot.layers.size()))
        throw std::invalid_argument("layer index " + std::to_string(index) + " is outside 0.." +
                                    std::to_string(shot.layers.size()));
    m_layer.id = project->allocateId();
    m_layer.name = name;
    m_layer.medium = medium;
    m_layer.pigmentSlots.assign(std::size_t(project->settings().pigmentSlotsPerLayer), -1);
    m_canvases.assign(shot.frames.size(), project->emptyCanvas());
    setText(trc("Add layer"));
}

void AddLayerCommand::redo()
{
    m_project->insertLayer(m_shotId, m_index, m_layer, m_canvases);
}

void AddLayerCommand::undo()
{
    auto taken = m_project->takeLayer(m_shotId, m_index);
    m_canvases = std::move(taken.second);
}

DuplicateLayerCommand::DuplicateLayerCommand(Project* project, Id shotId, Id layerId)
    : m_project(project), m_shotId(shotId)
{
    const Shot& shot = requireShot(project, shotId);
    const int src = requireLayer(project, shotId, layerId);
    m_index = src + 1;
    m_layer = shot.layers[std::size_t(src)];
    m_layer.id = project->allocateId();
    m_layer.name = trc("%1 copy").arg(m_layer.name);
    for (const auto& f : shot.frames)
        m_canvases.push_back(f.canvases[std::size_t(src)]);
    setText(trc("Duplicate layer"));
}

void DuplicateLayerCommand::redo()
{
    m_project->insertLayer(m_shotId, m_index, m_layer, m_canvases);
}

void DuplicateLayerCommand::undo()
{
    m_canvases = m_project->takeLayer(m_shotId, m_index).second;
}

RemoveLayerCommand::RemoveLayerCommand(Project* project, Id shotId, Id layerId)
    : m_project(project), m_shotId(shotId), m_layerId(layerId)
{
    const Shot& shot = requireShot(project, shotId);
    requireLayer(project, shotId, layerId);
    if (shot.layers.size() <= 1)
        throw std::invalid_argument("a shot keeps at least one layer");
    setText(trc("Delete layer"));
}

void RemoveLayerCommand::redo()
{
    m_index = m_project->layerIndex(m_shotId, m_layerId);
    auto taken = m_project->takeLayer(m_shotId, m_index);
    m_layer = std::move(taken.first);
    m_canvases = std::move(taken.second);
}

void RemoveLayerCommand::undo()
{
    m_project->insertLayer(m_shotId, m_index, std::move(m_layer), std::move(m_canvases));
}

MoveLayerCommand::MoveLayerCommand(Project* project, Id shotId, int from, int to)
    : m_project(project), m_shotId(shotId), m_from(from), m_to(to)
{
    const int n = int(requireShot(project, shotId).layers.size());
    if (from < 0 || from >= n || to < 0 || to >= n)
        throw std::invalid_argument("layer move " + std::to_string(from) + " -> " + std::to_string(to) +
                                    " is outside 0.." + std::to_string(n - 1));
    setText(trc("Move layer"));
}

void MoveLayerCommand::redo()
{
    m_project->moveLayer(m_shotId, m_from, m_to);
}

void MoveLayerCommand::undo()
{
    m_project->moveLayer(m_shotId, m_to, m_from);
}

SetLayerCommand::SetLayerCommand(Project* project, Id shotId, const Layer& after, const QString& text, int mergeId)
    : m_project(project), m_shotId(shotId), m_after(after), m_mergeId(mergeId)
{
    const int i = requireLayer(project, shotId, after.id);
    m_before = project->shot(shotId)->layers[std::size_t(i)];
    if (!(after.opacity >= 0.0f && after.opacity <= 1.0f))
        throw std::invalid_argument("layer opacity " + std::to_string(after.opacity) + " is outside 0..1");
    if (!(after.dryingSpeed >= 0.0f && after.dryingSpeed <= 100.0f))
        throw std::invalid_argument("layer drying speed " + std::to_string(after.dryingSpeed) +
                                    " is outside 0..100");
    if (after.pigmentSlots.size() != m_before.pigmentSlots.size())
        throw std::invalid_argument("a layer's pigment slot count cannot change");
    const auto& g = project->settings().geometry;
    if (!after.mask.isNull() && (after.mask.width() != g.width || after.mask.height() != g.height ||
                                 after.mask.channels() != 1))
        throw std::invalid_argument("layer mask does not match the canvas");
    setText(text);
}

void SetLayerCommand::redo()
{
    m_project->setLayer(m_shotId, m_after);
}

void SetLayerCommand::undo()
{
    m_project->setLayer(m_shotId, m_before);
}

bool SetLayerCommand::mergeWith(const QUndoCommand* other)
{
    auto* o = static_cast<const SetLayerCommand*>(other);
    if (o->m_shotId != m_shotId || o->m_after.id != m_after.id)
        return false;
    m_after = o->m_after;
    return true;
}

PaintCommand::PaintCommand(Project* project, Id shotId, Id frameId, Id layerId, sim::CanvasState before,
                           sim::CanvasState after, const QString& text)
    : m_project(project), m_shotId(shotId), m_frameId(frameId), m_layerId(layerId), m_before(std::move(before)),
      m_after(std::move(after))
{
    if (!project->canvas(shotId, frameId, layerId))
        throw std::invalid_argument("no canvas for frame " + std::to_string(frameId) + " layer " +
                                    std::to_string(layerId));
    setText(text);
}

void PaintCommand::redo()
{
    m_project->setCanvas(m_shotId, m_frameId, m_layerId, m_after);
}

void PaintCommand::undo()
{
    m_project->setCanvas(m_shotId, m_frameId, m_layerId, m_before);
}

std::size_t PaintCommand::costBytes() const
{
    return m_before.grid().uniqueBytes(&m_after.grid()) + m_after.grid().uniqueBytes(&m_before.grid());
}

} // namespace ug::core
