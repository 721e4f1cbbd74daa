#include "FlipbookCache.h"

#include "BackgroundRenderer.h"
#include "FrameRenderer.h"

#include <core/OnionSkin.h>
#include <core/Project.h>

#include <thread>

namespace ug::ui {

FlipbookCache::FlipbookCache(QObject* parent)
    : QObject(parent),
      m_renderer(std::make_unique<BackgroundRenderer>(std::max(1, int(std::thread::hardware_concurrency()) - 1)))
{
}

FlipbookCache::~FlipbookCache()
{
    m_renderer.reset();
}

void FlipbookCache::clear()
{
    m_renderer->clear();
    m_images.clear();
    m_requested.clear();
    m_wantedCached = 0;
}

void FlipbookCache::setProject(core::Project* project, core::Id shotId)
{
    if (project == m_project && shotId == m_shotId)
        return; // scrubbing: what is cached still holds
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    clear();
    m_project = project;
    m_shotId = shotId;
    m_indexValid = false;
    m_countValid = false;
    const core::Shot* shot = project ? project->shot(shotId) : nullptr;
    m_layers = shot ? shot->layers : std::vector<core::Layer>();
    if (!project)
        return;
    connect(project, &core::Project::canvasChanged, this, [this](core::Id shot, core::Id frame, core::Id) {
        if (shot != m_shotId)
            return;
        m_requested.remove(frame);
        if (m_images.remove(frame) && isWanted(frame))
            --m_wantedCached;
    });
    connect(project, &core::Project::framesChanged, this, [this](core::Id shot) {
        if (shot != m_shotId)
            return;
        m_indexValid = false; // frames moved: the indices, and which frames the range holds
        m_countValid = false;
    });
    connect(project, &core::Project::structureChanged, this, [this] {
        m_indexValid = false;
        m_countValid = false;
    });
    connect(project, &core::Project::layersChanged, this, &FlipbookCache::onLayersChanged);
    connect(project, &core::Project::settingsChanged, this, &FlipbookCache::clear);
}

void FlipbookCache::onLayersChanged(core::Id shotId)
{
    const core::Shot* shot = m_project ? m_project->shot(shotId) : nullptr;
    if (shotId != m_shotId || !shot || core::layersComposeAlike(shot->layers, m_layers))
        return; // another shot's, or a rename, a lock, a mask: the images still hold
    clear();
    m_layers = shot->layers;
}

int FlipbookCache::indexOf(core::Id frameId)
{
    if (!m_indexValid) {
        m_index.clear();
        if (const core::Shot* s = m_project ? m_project->shot(m_shotId) : nullptr)
            for (std::size_t i = 0; i < s->frames.size(); ++i)
                m_index.insert(s->frames[i].id, int(i));
        m_indexValid = true;
    }
    return m_index.value(frameId, -1);
}

bool FlipbookCache::isWanted(core::Id frameId)
{
    const int i = indexOf(frameId);
    return i >= m_wantFirst && i <= m_wantLast;
}

void FlipbookCache::setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display,
                                   const QString& view)
{
    m_config = std::move(config);
    m_display = display;
    m_view = view;
    clear();
}

QImage FlipbookCache::image(int frameIndex) const
{
    const core::Shot* s = m_project ? m_project->shot(m_shotId) : nullptr;
    if (!s || frameIndex < 0 || frameIndex >= int(s->frames.size()))
        return {};
    return m_images.value(s->frames[std::size_t(frameIndex)].id);
}

bool FlipbookCache::isComplete(int first, int last) const
{
    for (int i = first; i <= last; ++i)
        if (!contains(i))
            return false;
    return true;
}

bool FlipbookCache::isIdle() const
{
    return m_renderer->isIdle();
}

void FlipbookCache::fill(int first, int last)
{
    const core::Shot* s = m_project ? m_project->shot(m_shotId) : nullptr;
    if (!s)
        return;
    first = std::clamp(first, 0, int(s->frames.size()) - 1);
    last = std::clamp(last, first, int(s->frames.size()) - 1);
    m_wantFirst = first;
    m_wantLast = last;
    m_wantedCached = 0;
    const core::ProjectSettings settings = m_project->settings();
    for (int i = first; i <= last; ++i) {
        const core::Id id = s->frames[std::size_t(i)].id;
        if (m_images.contains(id))
            ++m_wantedCached;
        else if (!m_requested.contains(id))
            post(*s, i, settings);
    }
    m_countValid = true;
}

void FlipbookCache::request(int frameIndex)
{
    const core::Shot* s = m_project ? m_project->shot(m_shotId) : nullptr;
    if (!s || frameIndex < 0 || frameIndex >= int(s->frames.size()))
        return;
    const core::Id id = s->frames[std::size_t(frameIndex)].id;
    if (!m_images.contains(id) && !m_requested.contains(id))
        post(*s, frameIndex, m_project->settings());
}

void FlipbookCache::post(const core::Shot& s, int frameIndex, const core::ProjectSettings& settings)
{
    const core::Id id = s.frames[std::size_t(frameIndex)].id;
    const quint64 serial = ++m_serial;
    m_requested.insert(id, serial);
    core::Shot one = FrameRenderer::oneFrameShot(s, frameIndex);
    QPointer<FlipbookCache> self(this);
    m_renderer->post([self, settings, one = std::move(one), id, serial, config = m_config,
                      display = m_display, view = m_view](FrameRenderer& r) {
        QImage img;
        QString error;
        try {
            img = FrameRenderer::toDisplay(r.composite(settings, one, 0), config.get(), display, view);
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(
            self.data(),
            [self, img = std::move(img), error, id, serial] {
                if (!self || self->m_requested.value(id) != serial)
                    return; // cleared, or the paint changed and was asked for again meanwhile
                self->m_requested.remove(id);
                const int index = self->indexOf(id);
                if (!error.isEmpty() || img.isNull()) {
                    Q_EMIT self->frameFailed(index,
                                             error.isEmpty() ? tr("the frame composited to nothing") : error);
                    return;
                }
                self->m_images.insert(id, img);
                if (!self->m_countValid) {
                    // The frames moved since the count: once per frame edit, not per frame.
                    self->m_wantedCached = 0;
                    for (int k = self->m_wantFirst; k <= self->m_wantLast; ++k)
                        self->m_wantedCached += self->contains(k) ? 1 : 0;
                    self->m_countValid = true;
                } else if (index >= self->m_wantFirst && index <= self->m_wantLast) {
                    ++self->m_wantedCached;
                }
                Q_EMIT self->frameCached(index);
                Q_EMIT self->progress(self->m_wantedCached, self->m_wantLast - self->m_wantFirst + 1);
            },
            Qt::QueuedConnection);
    });
}

} // namespace ug::ui
