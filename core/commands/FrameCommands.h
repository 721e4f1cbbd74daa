#pragma once
// Undo commands on the frames of a shot: the paint-on-glass "next frame from this one",
// insert, duplicate, delete, move, hold and keyframe marks. Guide keys name frames by
// index, so inserting, deleting and moving a frame move them along with the drawings.
#include <core/Document.h>

#include <QUndoCommand>

namespace ug::core {

class Project;

class InsertFrameCommand : public QUndoCommand
{
public:
    enum Source {
        CopyOf, // copy-on-write copy of `sourceFrame` (next frame from this one, duplicate)
        Blank   // empty canvases
    };
    // Inserts at `index` (0..frames). For CopyOf, `sourceFrameId` names the frame to copy.
    InsertFrameCommand(Project* project, Id shotId, int index, Source source, Id sourceFrameId = 0);
    void redo() override;
    void undo() override;
    Id frameId() const { return m_frame.id; }

private:
    Project* m_project;
    Id m_shotId;
    int m_index;
    Frame m_frame;
    std::vector<Guide> m_guidesBefore;
};

class RemoveFrameCommand : public QUndoCommand
{
public:
    RemoveFrameCommand(Project* project, Id shotId, Id frameId);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    Id m_shotId;
    Id m_frameId;
    int m_index = -1;
    Frame m_frame;
    std::vector<Guide> m_guidesBefore;
};

class MoveFrameCommand : public QUndoCommand
{
public:
    MoveFrameCommand(Project* project, Id shotId, int from, int to);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    Id m_shotId;
    int m_from;
    int m_to;
    std::vector<Guide> m_guidesBefore;
};

class SetFrameMetaCommand : public QUndoCommand
{
public:
    // hold >= 1 (exposures); a keyframe mark with an optional label.
    SetFrameMetaCommand(Project* project, Id shotId, Id frameId, int hold, bool isKey, const QString& keyLabel);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    Id m_shotId;
    Id m_frameId;
    int m_oldHold, m_newHold;
    bool m_oldKey, m_newKey;
    QString m_oldLabel, m_newLabel;
};

} // namespace ug::core
