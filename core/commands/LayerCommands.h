#pragma once
// Undo commands on the layers of a shot, and the paint command that swaps canvas tiles.
#include <core/Document.h>

#include <QUndoCommand>

namespace ug::core {

class Project;

class AddLayerCommand : public QUndoCommand
{
public:
    AddLayerCommand(Project* project, Id shotId, int index, const QString& name, sim::Medium medium);
    void redo() override;
    void undo() override;
    Id layerId() const { return m_layer.id; }

private:
    Project* m_project;
    Id m_shotId;
    int m_index;
    Layer m_layer;
    std::vector<sim::CanvasState> m_canvases;
};

class DuplicateLayerCommand : public QUndoCommand
{
public:
    // The copy goes above the original and shares its paint (copy-on-write).
    DuplicateLayerCommand(Project* project, Id shotId, Id layerId);
    void redo() override;
    void undo() override;
    Id layerId() const { return m_layer.id; }

private:
    Project* m_project;
    Id m_shotId;
    int m_index;
    Layer m_layer;
    std::vector<sim::CanvasState> m_canvases;
};

class RemoveLayerCommand : public QUndoCommand
{
public:
    RemoveLayerCommand(Project* project, Id shotId, Id layerId);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    Id m_shotId;
    Id m_layerId;
    int m_index = -1;
    Layer m_layer;
    std::vector<sim::CanvasState> m_canvases;
};

class MoveLayerCommand : public QUndoCommand
{
public:
    MoveLayerCommand(Project* project, Id shotId, int from, int to);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    Id m_shotId;
    int m_from;
    int m_to;
};

// Any change of a layer's properties or mask: stores the whole Layer before and after
// (the mask grid is shared copy-on-write, so this is cheap). Consecutive edits of the
// same layer with the same merge id (a slider drag) merge into one step.
class SetLayerCommand : public QUndoCommand
{
public:
    SetLayerCommand(Project* project, Id shotId, const Layer& after, const QString& text, int mergeId = -1);
    void redo() override;
    void undo() override;
    int id() const override { return m_mergeId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Project* m_project;
    Id m_shotId;
    Layer m_before;
    Layer m_after;
    int m_mergeId;
};

// A stroke or any other change of one canvas: the canvas before and after. Undo and redo
// swap the tile planes back; nothing is re-simulated.
class PaintCommand : public QUndoCommand
{
public:
    PaintCommand(Project* project, Id shotId, Id frameId, Id layerId, sim::CanvasState before,
                 sim::CanvasState after, const QString& text);
    void redo() override;
    void undo() override;
    // Memory this step keeps alive that the current document does not (both directions).
    std::size_t costBytes() const;
    Id shotId() const { return m_shotId; }
    Id frameId() const { return m_frameId; }
    Id paintedLayerId() const { return m_layerId; }

private:
    Project* m_project;
    Id m_shotId;
    Id m_frameId;
    Id m_layerId;
    sim::CanvasState m_before;
    sim::CanvasState m_after;
};

} // namespace ug::core
