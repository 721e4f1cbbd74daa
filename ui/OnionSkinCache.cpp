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
    reset();
    if (project) {
        connect(project, &core::Project::canvasChanged, this, [this](core::Id, core::Id frame, core::Id) {
            const bool cached = m_images.remove(frame);
            const bool inFlight = m_requested.remove(frame);
            if (cached || inFlight)
                update();
        });
        connect(project, &core::Project::framesChanged, this, &OnionSkinCache::update);
        connect(project, &core::Project::layersChanged, this, &OnionSkinCache::onLayersChanged);
        connect(project, &core::Project::settingsChanged, this, [this] {
            reset();
            update();
        });
    }
    update();
}

void OnionSkinCache::onLayersChanged(core::Id shotId)
{
    const core::Shot* shot = m_project ? m_project->shot(shotId) : nullptr;
    if (shotId != m_shotId || (shot && core::layersComposeAlike(shot->layers, m_layers)))
        return; // another shot's, or a rename, a lock, a mask: the images still hold
    reset();
    update();
}

void OnionSkinCache::reset()
{
    m_renderer->clear();
    m_images.clear();
    m_requested.clear();
    m_backdrop = {1.f, 1.f, 1.f};
    m_backdropValid = false;
    m_backdropRequest = 0;
    const core::Shot* shot = m_session->shot();
    m_shotId = shot ? shot->id : 0;
    m_layers = shot ? shot->layers : std::vector<core::Layer>();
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
    if (!shot || m_requested.contains(frameId))
        return;
    const quint64 serial = ++m_serial;
    m_requested[frameId] = serial;
    QPointer<OnionSkinCache> self(this);
    m_renderer->post([self, settings = m_project->settings(),
                      one = FrameRenderer::oneFrameShot(*shot, frameIndex), frameId,
                      serial](FrameRenderer& r) {
        auto img = std::make_shared<const sim::Image>(r.composite(settings, one, 0));
        QMetaObject::invokeMethod(
            self.data(),
            [self, img, frameId, serial] {
                if (!self || self->m_requested.value(frameId) != serial)
                    return; // reset, or the frame changed and was asked for again meanwhile
                self->m_requested.remove(frameId);
                self->m_images.insert(frameId, img);
                self->update();
            },
            Qt::QueuedConnection);
    });
}

void OnionSkinCache::requestBackdrop(const core::Shot& shot)
{
    // The substrate with no paint: what a neighbour's paint darkens. Even the empty canvases
    // are made on the worker (Project::emptyCanvas's size).
    core::Shot blank;
    blank.id = shot.id;
    blank.layers = shot.layers;
    const quint64 serial = ++m_serial;
    m_backdropRequest = serial;
    QPointer<OnionSkinCache> self(this);
    m_renderer->post(
        [self, settings = m_project->settings(), blank = std::move(blank), serial](FrameRenderer& r) mutable {
            core::Frame f;
            f.id = 1;
            f.canvases.assign(blank.layers.size(),
                              sim::CanvasState(settings.geometry.width, settings.geometry.height,
                                               settings.pigmentSlotsPerLayer));
            blank.frames.push_back(std::move(f));
            const sim::Image img = r.composite(settings, blank, 0);
            std::array<double, 3> sum{0, 0, 0};
            const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
            for (std::size_t i = 0; i < n; ++i)
                for (int c = 0; c < 3; ++c)
                    sum[std::size_t(c)] += img.pixels[i * std::size_t(img.channels) + std::size_t(c)];
            std::array<float, 3> backdrop{1.f, 1.f, 1.f};
            for (int c = 0; c < 3; ++c)
                backdrop[std::size_t(c)] = n ? float(sum[std::size_t(c)] / double(n)) : 1.f;
            QMetaObject::invokeMethod(
                self.data(),
                [self, backdrop, serial] {
                    if (!self || self->m_backdropRequest != serial)
                        return; // reset meanwhile
                    self->m_backdropRequest = 0;
                    self->m_backdrop = backdrop;
                    self->m_backdropValid = true;
                    self->update();
                },
                Qt::QueuedConnection);
        });
}

void OnionSkinCache::update()
{
    const core::Shot* shot = m_session->shot();
    const int current = m_session->frameIndex();
    if ((shot ? shot->id : 0) != m_shotId)
        reset(); // another shot: other layers, other backdrop
    std::vector<SimulationController::OnionNeighbour> ready;
    bool all = true;
    if (m_settings.enabled && shot && current >= 0 && m_project) {
        // Without layers there is no paint to darken the substrate: the default backdrop holds.
        const bool backdrop = m_backdropValid || shot->layers.empty();
        if (!backdrop) {
            all = false;
            if (!m_backdropRequest)
                requestBackdrop(*shot);
        }
        for (const core::OnionFrame& f : core::OnionSkin::frames(*shot, current, m_settings)) {
            const core::Frame& frame = shot->frames[std::size_t(f.frame)];
            const auto it = m_images.constFind(frame.id);
            if (it == m_images.constEnd()) {
                all = false;
                request(frame.id, f.frame);
                continue;
            }
            if (!backdrop)
                continue; // composed against the wrong substrate it would flash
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
