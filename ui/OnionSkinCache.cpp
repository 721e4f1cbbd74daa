#include "OnionSkinCache.h"

#include "BackgroundRenderer.h"
#include "FrameRenderer.h"
#include "ProjectSession.h"
#include "SimulationController.h"

#include <core/Project.h>

namespace ug::ui {

OnionSkinCache::OnionSkinCache(ProjectSession* session, SimulationController* sim, QObject* parent)
    : QObject(parent), m_session(session), m_sim(sim), m_renderer(std::make_unique<BackgroundRenderer>(1))
{
    connect(session, &ProjectSession::projectChanged, this, &OnionSkinCache::onProjectChanged);
    connect(session, &ProjectSession::currentFrameChanged, this, &OnionSkinCache::update);
    onProjectChanged(session->project());
}

OnionSkinCache::~OnionSkinCache()
{
    m_renderer.reset();
}

void OnionSkinCache::onProjectChanged(core::Project* project)
{
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    m_project = project;
    m_renderer->clear();
    m_images.clear();
    m_requested.clear();
    ++m_generation;
    m_backdropValid = false;
    if (project) {
        connect(project, &core::Project::canvasChanged, this, [this](core::Id, core::Id frame, core::Id) {
            if (m_images.remove(frame) || m_requested.remove(frame))
                update();
        });
        connect(project, &core::Project::framesChanged, this, &OnionSkinCache::update);
        auto reset = [this] {
            m_renderer->clear();
            m_images.clear();
            m_requested.clear();
            ++m_generation;
            m_backdropValid = false;
            update();
        };
        connect(project, &core::Project::layersChanged, this, reset);
        connect(project, &core::Project::settingsChanged, this, reset);
    }
    update();
}

void OnionSkinCache::setSettings(const core::OnionSkinSettings& settings)
{
    if (!settings.validate().isEmpty())
        return;
    m_settings = settings;
    update();
    Q_EMIT settingsChanged(m_settings);
}

void OnionSkinCache::setEnabled(bool on)
{
    core::OnionSkinSettings s = m_settings;
    s.enabled = on;
    setSettings(s);
}

void OnionSkinCache::request(core::Id frameId, int frameIndex)
{
    const core::Shot* shot = m_session->shot();
    if (!shot || m_requested.value(frameId) == m_generation + 1)
        return;
    m_requested[frameId] = m_generation + 1;
    const quint64 generation = m_generation;
    QPointer<OnionSkinCache> self(this);
    m_renderer->post([self, settings = m_project->settings(), one = FrameRenderer::oneFrameShot(*shot, frameIndex),
                      frameId, generation](FrameRenderer& r) {
        auto img = std::make_shared<const sim::Image>(r.composite(settings, one, 0));
        QMetaObject::invokeMethod(
            self.data(),
            [self, img, frameId, generation] {
                if (!self || generation != self->m_generation || !self->m_requested.contains(frameId))
                    return;
                self->m_requested.remove(frameId);
                self->m_images.insert(frameId, img);
                self->update();
            },
            Qt::QueuedConnection);
    });
}

void OnionSkinCache::update()
{
    const core::Shot* shot = m_session->shot();
    const int current = m_session->frameIndex();
    std::vector<SimulationController::OnionNeighbour> ready;
    bool all = true;
    if (m_settings.enabled && shot && current >= 0 && m_project) {
        if (!m_backdropValid && !shot->layers.empty()) {
            // The substrate with no paint: what a neighbour's paint darkens.
            core::Shot blank;
            blank.id = shot->id;
            blank.layers = shot->layers;
            core::Frame f;
            f.id = 1;
            f.canvases.assign(shot->layers.size(), m_project->emptyCanvas());
            blank.frames.push_back(f);
            FrameRenderer r(1);
            const sim::Image img = r.composite(m_project->settings(), blank, 0);
            std::array<double, 3> sum{0, 0, 0};
            const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
            for (std::size_t i = 0; i < n; ++i)
                for (int c = 0; c < 3; ++c)
                    sum[std::size_t(c)] += img.pixels[i * std::size_t(img.channels) + std::size_t(c)];
            for (int c = 0; c < 3; ++c)
                m_backdrop[std::size_t(c)] = n ? float(sum[std::size_t(c)] / double(n)) : 1.f;
            m_backdropValid = true;
        }
        for (const core::OnionFrame& f : core::OnionSkin::frames(*shot, current, m_settings)) {
            const core::Frame& frame = shot->frames[std::size_t(f.frame)];
            const auto it = m_images.constFind(frame.id);
            if (it == m_images.constEnd()) {
                all = false;
                request(frame.id, f.frame);
                continue;
            }
            SimulationController::OnionNeighbour n;
            n.image = *it;
            n.frame = f;
            if (m_settings.wetOverlay)
                n.wet = frame.canvases;
            ready.push_back(std::move(n));
        }
    }
    m_sim->setOnionSkin(m_settings, std::move(ready), m_backdrop);
    if (all != m_ready) {
        m_ready = all;
        Q_EMIT readyChanged(all);
    }
}

} // namespace ug::ui
