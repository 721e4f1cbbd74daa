#include "ThumbnailCache.h"

#include "BackgroundRenderer.h"
#include "FrameRenderer.h"

#include <core/Project.h>

namespace ug::ui {

ThumbnailCache::ThumbnailCache(QObject* parent) : QObject(parent), m_renderer(std::make_unique<BackgroundRenderer>(1))
{
}

ThumbnailCache::~ThumbnailCache()
{
    m_renderer.reset(); // the worker goes before the entries its results would land in
}

void ThumbnailCache::setProject(core::Project* project, core::Id shotId)
{
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    m_renderer->clear();
    m_entries.clear();
    m_project = project;
    m_shotId = shotId;
    if (project) {
        connect(project, &core::Project::canvasChanged, this, [this](core::Id shot, core::Id frame, core::Id layer) {
            if (shot == m_shotId)
                invalidate(frame, layer);
        });
        // Layer properties (medium, pigment slots) change how every cell of the shot looks.
        connect(project, &core::Project::layersChanged, this, [this](core::Id shot) {
            if (shot == m_shotId)
                for (Entry& e : m_entries)
                    e.generation = ++m_generation;
        });
        connect(project, &core::Project::settingsChanged, this, [this] {
            for (Entry& e : m_entries)
                e.generation = ++m_generation;
        });
    }
}

void ThumbnailCache::setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display,
                                    const QString& view)
{
    m_config = std::move(config);
    m_display = display;
    m_view = view;
    for (Entry& e : m_entries)
        e.generation = ++m_generation;
}

void ThumbnailCache::invalidate(core::Id frameId, core::Id layerId)
{
    auto it = m_entries.find({frameId, layerId});
    if (it != m_entries.end())
        it->generation = ++m_generation;
}

bool ThumbnailCache::isIdle() const
{
    return m_renderer->isIdle();
}

QImage ThumbnailCache::thumbnail(core::Id frameId, core::Id layerId)
{
    Entry& e = m_entries[{frameId, layerId}];
    if ((e.image.isNull() || e.rendered != e.generation) && !e.requested && m_project) {
        const core::Shot* shot = m_project->shot(m_shotId);
        const int frame = m_project->frameIndex(m_shotId, frameId);
        const int layer = m_project->layerIndex(m_shotId, layerId);
        if (!shot || frame < 0 || layer < 0)
            return e.image;
        e.requested = true;
        const quint64 generation = e.generation;
        const core::ProjectSettings settings = m_project->settings();
        core::Shot one = FrameRenderer::oneFrameShot(*shot, frame);
        const int downscale = std::max(1, settings.geometry.width / m_maxWidth);
        QPointer<ThumbnailCache> self(this);
        m_renderer->post([self, settings, one = std::move(one), layer, downscale, generation, frameId, layerId,
                          config = m_config, display = m_display, view = m_view](FrameRenderer& r) {
            const sim::Image img = r.composite(settings, one, 0, layer);
            QImage thumb = FrameRenderer::toDisplay(img, config.get(), display, view, downscale);
            QMetaObject::invokeMethod(
                self.data(),
                [self, thumb = std::move(thumb), generation, frameId, layerId] {
                    if (!self)
                        return;
                    auto it = self->m_entries.find({frameId, layerId});
                    if (it == self->m_entries.end())
                        return;
                    it->requested = false;
                    it->image = thumb;
                    it->rendered = generation;
                    Q_EMIT self->thumbnailReady(frameId, layerId);
                },
                Qt::QueuedConnection);
        });
    }
    return e.image;
}

} // namespace ug::ui
