#include "StructureCommands.h"

#include "CommandIds.h"

#include <core/Project.h>

#include <QCoreApplication>

#include <stdexcept>

namespace ug::core {

namespace {
QString trc(const char* s)
{
    return QCoreApplication::translate("ug::core::Commands", s);
}

Shot makeShot(Project* project, const QString& name, int layers)
{
    Shot shot;
    shot.id = project->allocateId();
    shot.name = name;
    for (int l = 0; l < layers; ++l) {
        Layer layer;
        layer.id = project->allocateId();
        layer.name = trc("Layer %1").arg(l + 1);
        layer.pigmentSlots.assign(std::size_t(project->settings().pigmentSlotsPerLayer), -1);
        shot.layers.push_back(std::move(layer));
    }
    Frame frame;
    frame.id = project->allocateId();
    frame.canvases.assign(std::size_t(layers), project->emptyCanvas());
    shot.frames.push_back(std::move(frame));
    return shot;
}
} // namespace

AddSceneCommand::AddSceneCommand(Project* project, int index, const QString& name, int layers)
    : m_project(project), m_index(index)
{
    setText(trc("Add scene"));
    m_scene.id = project->allocateId();
    m_scene.name = name;
    m_scene.shots.push_back(makeShot(project, trc("Shot %1").arg(1), layers));
}

void AddSceneCommand::redo()
{
    m_project->insertScene(m_index, m_scene);
}

void AddSceneCommand::undo()
{
    m_scene = m_project->takeScene(m_index);
}

RemoveSceneCommand::RemoveSceneCommand(Project* project, Id sceneId) : m_project(project), m_id(sceneId)
{
    setText(trc("Remove scene"));
}

void RemoveSceneCommand::redo()
{
    for (int i = 0; i < m_project->sceneCount(); ++i)
        if (m_project->scenes()[std::size_t(i)].id == m_id)
            m_index = i;
    m_scene = m_project->takeScene(m_index);
}

void RemoveSceneCommand::undo()
{
    m_project->insertScene(m_index, std::move(m_scene));
}

AddShotCommand::AddShotCommand(Project* project, Id sceneId, int index, const QString& name, int layers)
    : m_project(project), m_sceneId(sceneId), m_index(index), m_shot(makeShot(project, name, layers))
{
    setText(trc("Add shot"));
}

void AddShotCommand::redo()
{
    m_project->insertShot(m_sceneId, m_index, m_shot);
}

void AddShotCommand::undo()
{
    m_shot = m_project->takeShot(m_shot.id);
}

RemoveShotCommand::RemoveShotCommand(Project* project, Id shotId) : m_project(project), m_id(shotId)
{
    setText(trc("Remove shot"));
}

void RemoveShotCommand::redo()
{
    const ShotRef r = m_project->shotRef(m_id);
    m_sceneId = m_project->scenes()[std::size_t(r.scene)].id;
    m_index = r.shot;
    m_shot = m_project->takeShot(m_id);
}

void RemoveShotCommand::undo()
{
    m_project->insertShot(m_sceneId, m_index, std::move(m_shot));
}

RenameCommand::RenameCommand(Project* project, Target target, Id id, const QString& name)
    : m_project(project), m_target(target), m_id(id), m_new(name)
{
    if (target == SceneName) {
        const Scene* s = project->scene(id);
        if (!s)
            throw std::invalid_argument("no scene with id " + std::to_string(id));
        m_old = s->name;
        setText(trc("Rename scene"));
    } else {
        const Shot* s = project->shot(id);
        if (!s)
            throw std::invalid_argument("no shot with id " + std::to_string(id));
        m_old = s->name;
        setText(trc("Rename shot"));
    }
}

void RenameCommand::apply(const QString& name)
{
    if (m_target == SceneName)
        m_project->setSceneName(m_id, name);
    else
        m_project->setShotName(m_id, name);
}

void RenameCommand::redo()
{
    apply(m_new);
}

void RenameCommand::undo()
{
    apply(m_old);
}

SetReferenceCommand::SetReferenceCommand(Project* project, Id shotId, const ReferenceImage& reference)
    : m_project(project), m_shotId(shotId), m_old(project->shot(shotId)->reference), m_new(reference)
{
    setText(trc("Change reference image"));
}

void SetReferenceCommand::redo()
{
    m_project->setReference(m_shotId, m_new);
}

void SetReferenceCommand::undo()
{
    m_project->setReference(m_shotId, m_old);
}

int SetReferenceCommand::id() const
{
    return CmdReferenceOpacity;
}

bool SetReferenceCommand::mergeWith(const QUndoCommand* other)
{
    auto* o = static_cast<const SetReferenceCommand*>(other);
    // Only slider drags on the same shot's opacity/placement merge; a new image does not.
    if (o->m_shotId != m_shotId || o->m_new.data != m_new.data)
        return false;
    m_new = o->m_new;
    return true;
}

SetGuidesCommand::SetGuidesCommand(Project* project, Id shotId, const std::vector<Guide>& guides, const QString& text)
    : m_project(project), m_shotId(shotId), m_new(guides)
{
    const Shot* s = project->shot(shotId);
    if (!s)
        throw std::invalid_argument("no shot with id " + std::to_string(shotId));
    for (const Guide& g : guides)
        if (const QString e = g.validate(); !e.isEmpty())
            throw std::invalid_argument(e.toStdString());
    m_old = s->guides;
    setText(text);
}

void SetGuidesCommand::redo()
{
    m_project->setGuides(m_shotId, m_new);
}

void SetGuidesCommand::undo()
{
    m_project->setGuides(m_shotId, m_old);
}

SetSettingsCommand::SetSettingsCommand(Project* project, const ProjectSettings& settings, const QString& text)
    : m_project(project), m_old(project->settings()), m_new(settings)
{
    if (!(settings.geometry == m_old.geometry) || settings.pigmentSlotsPerLayer != m_old.pigmentSlotsPerLayer)
        throw std::invalid_argument("the canvas size and pigment slots of a project cannot change");
    setText(text);
}

void SetSettingsCommand::redo()
{
    m_project->setSettings(m_new);
}

void SetSettingsCommand::undo()
{
    m_project->setSettings(m_old);
}

} // namespace ug::core
