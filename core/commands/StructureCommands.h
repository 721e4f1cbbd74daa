#pragma once
// Undo commands that add, remove and rename scenes and shots.
#include <core/Document.h>

#include <QUndoCommand>

namespace ug::core {

class Project;

class AddSceneCommand : public QUndoCommand
{
public:
    // A scene with one shot of one frame and the given number of layers.
    AddSceneCommand(Project* project, int index, const QString& name, int layers);
    void redo() override;
    void undo() override;
    Id sceneId() const { return m_scene.id; }

private:
    Project* m_project;
    int m_index;
    Scene m_scene;
};

class RemoveSceneCommand : public QUndoCommand
{
public:
    RemoveSceneCommand(Project* project, Id sceneId);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    int m_index = -1;
    Id m_id;
    Scene m_scene;
};

class AddShotCommand : public QUndoCommand
{
public:
    // A shot with one empty frame and the given number of layers.
    AddShotCommand(Project* project, Id sceneId, int index, const QString& name, int layers);
    void redo() override;
    void undo() override;
    Id shotId() const { return m_shot.id; }

private:
    Project* m_project;
    Id m_sceneId;
    int m_index;
    Shot m_shot;
};

class RemoveShotCommand : public QUndoCommand
{
public:
    RemoveShotCommand(Project* project, Id shotId);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    Id m_sceneId = 0;
    int m_index = -1;
    Id m_id;
    Shot m_shot;
};

class RenameCommand : public QUndoCommand
{
public:
    enum Target { SceneName, ShotName };
    RenameCommand(Project* project, Target target, Id id, const QString& name);
    void redo() override;
    void undo() override;

private:
    void apply(const QString& name);
    Project* m_project;
    Target m_target;
    Id m_id;
    QString m_old;
    QString m_new;
};

class SetReferenceCommand : public QUndoCommand
{
public:
    SetReferenceCommand(Project* project, Id shotId, const ReferenceImage& reference);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Project* m_project;
    Id m_shotId;
    ReferenceImage m_old;
    ReferenceImage m_new;
};

class SetGuidesCommand : public QUndoCommand
{
public:
    // Throws std::invalid_argument with Guide::validate()'s message.
    SetGuidesCommand(Project* project, Id shotId, const std::vector<Guide>& guides, const QString& text);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    Id m_shotId;
    std::vector<Guide> m_old;
    std::vector<Guide> m_new;
};

class SetSettingsCommand : public QUndoCommand
{
public:
    // Frame rate, name, drying and palette edits. The canvas size is fixed per project.
    SetSettingsCommand(Project* project, const ProjectSettings& settings, const QString& text);
    void redo() override;
    void undo() override;

private:
    Project* m_project;
    ProjectSettings m_old;
    ProjectSettings m_new;
};

} // namespace ug::core
