#include "ProjectSession.h"

#include <core/Project.h>

#include <algorithm>

namespace ug::ui {

ProjectSession::ProjectSession(QObject* parent) : QObject(parent) {}

ProjectSession::~ProjectSession() = default;

void ProjectSession::setProject(std::unique_ptr<core::Project> project)
{
    std::unique_ptr<core::Project> old = std::move(m_project);
    m_project = std::move(project);
    m_shotId = m_frameId = m_layerId = 0;
    if (m_project) {
        connect(m_project.get(), &core::Project::framesChanged, this, [this] { repair(); });
        connect(m_project.get(), &core::Project::layersChanged, this, [this] { repair(); });
        connect(m_project.get(), &core::Project::structureChanged, this, [this] { repair(); });
        if (!m_project->scenes().empty() && !m_project->scenes().front().shots.empty())
            m_shotId = m_project->scenes().front().shots.front().id;
        if (const core::Shot* s = shot()) {
            if (!s->frames.empty())
                m_frameId = s->frames.front().id;
            if (!s->layers.empty())
                m_layerId = s->layers.back().id;
        }
    }
    Q_EMIT projectChanged(m_project.get());
    Q_EMIT currentFrameChanged(m_shotId, m_frameId);
    Q_EMIT activeLayerChanged(m_layerId);
    if (old)
        old->disconnect(this);
}

const core::Shot* ProjectSession::shot() const
{
    return m_project ? m_project->shot(m_shotId) : nullptr;
}

const core::Layer* ProjectSession::activeLayer() const
{
    return m_project ? m_project->layer(m_shotId, m_layerId) : nullptr;
}

int ProjectSession::frameIndex() const
{
    return m_project ? m_project->frameIndex(m_shotId, m_frameId) : -1;
}

int ProjectSession::frameCount() const
{
    const core::Shot* s = shot();
    return s ? int(s->frames.size()) : 0;
}

void ProjectSession::setShot(core::Id shotId)
{
    if (!m_project || !m_project->shot(shotId) || shotId == m_shotId)
        return;
    m_shotId = shotId;
    m_layerId = 0;
    // The same place in the other shot (as far as it goes).
    const core::Shot* s = shot();
    m_frameId = s && !s->frames.empty()
                    ? s->frames[std::size_t(std::clamp(m_lastFrameIndex, 0, int(s->frames.size()) - 1))].id
                    : 0;
    repair();
    Q_EMIT currentFrameChanged(m_shotId, m_frameId);
    Q_EMIT activeLayerChanged(m_layerId);
}

void ProjectSession::setFrameIndex(int index)
{
    const core::Shot* s = shot();
    if (!s || index < 0 || index >= int(s->frames.size()))
        return;
    const core::Id id = s->frames[std::size_t(index)].id;
    if (id == m_frameId)
        return;
    m_frameId = id;
    m_lastFrameIndex = index;
    Q_EMIT currentFrameChanged(m_shotId, m_frameId);
}

void ProjectSession::setActiveLayer(core::Id layerId)
{
    if (!m_project || !m_project->layer(m_shotId, layerId) || layerId == m_layerId)
        return;
    m_layerId = layerId;
    Q_EMIT activeLayerChanged(m_layerId);
}

void ProjectSession::repair()
{
    const core::Shot* s = shot();
    if (!s)
        return;
    const core::Id oldFrame = m_frameId;
    const core::Id oldLayer = m_layerId;
    // The frame shown went away (deleted, or its New frame undone): the one before it, where the
    // artist came from (the same index would be the frame after it).
    if (!m_project->frame(m_shotId, m_frameId) && !s->frames.empty())
        m_frameId = s->frames[std::size_t(std::clamp(m_lastFrameIndex - 1, 0, int(s->frames.size()) - 1))].id;
    m_lastFrameIndex = frameIndex();
    if (!m_project->layer(m_shotId, m_layerId))
        m_layerId = s->layers.empty() ? 0 : s->layers.back().id;
    if (m_frameId != oldFrame)
        Q_EMIT currentFrameChanged(m_shotId, m_frameId);
    if (m_layerId != oldLayer)
        Q_EMIT activeLayerChanged(m_layerId);
}

} // namespace ug::ui
