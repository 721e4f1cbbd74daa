#include "FlipbookCache.h"

#include "BackgroundRenderer.h"
#include "FrameRenderer.h"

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
    ++m_generation;
}

void FlipbookCache::setProject(core::Project* project, core::Id shotId)
{
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    clear();
    m_project = project;
    m_shotId = shotId;
    if (!project)
        return;
    connect(project, &core::Project::canvasChanged, this, [this](core::Id shot, core::Id frame, core::Id) {
        if (shot != m_shotId)
            return;
        m_images.remove(frame);
        m_requested.remove(frame);
    });
    connect(project, &core::Project::layersChanged, this, [this](core::Id shot) {
        if (shot == m_shotId)
            clear();
    });
    connect(project, &core::Project::settingsChanged, this, &FlipbookCache::clear);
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
    const core::ProjectSettings settings = m_project->settings();
    QPointer<FlipbookCache> self(this);
    for (int i = first; i <= last; ++i) {
        const core::Id id = s->frames[std::size_t(i)].id;
        if (m_images.contains(id) || m_requested.value(id) == m_generation + 1)
            continue;
        m_requested[id] = m_generation + 1;
        const quint64 generation = m_generation;
        core::Shot one = FrameRenderer::oneFrameShot(*s, i);
        m_renderer->post([self, settings, one = std::move(one), id, generation, config = m_config,
                          display = m_display, view = m_view](FrameRenderer& r) {
            QImage img = FrameRenderer::toDisplay(r.composite(settings, one, 0), config.get(), display, view);
            QMetaObject::invokeMethod(
                self.data(),
                [self, img = std::move(img), id, generation] {
                    if (!self || generation != self->m_generation || !self->m_requested.contains(id))
                        return; // dropped or changed meanwhile
                    self->m_requested.remove(id);
                    self->m_images.insert(id, img);
                    const int index = self->m_project ? self->m_project->frameIndex(self->m_shotId, id) : -1;
                    int cached = 0;
                    for (int k = self->m_wantFirst; k <= self->m_wantLast; ++k)
                        cached += self->contains(k) ? 1 : 0;
                    Q_EMIT self->frameCached(index);
                    Q_EMIT self->progress(cached, self->m_wantLast - self->m_wantFirst + 1);
                },
                Qt::QueuedConnection);
        });
    }
}

} // namespace ug::ui
