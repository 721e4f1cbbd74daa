#pragma once
// The onion skin's neighbour frames, composited (scene-linear, before the display
// transform) on a background thread and kept by frame id until their paint changes, or
// until a layer edit changes how frames composite (a rename or a lock keeps them). The
// backdrop they darken (the substrate with no paint) is composited on that thread too.
// Each time the current frame, the settings or a neighbour change, it hands the simulation
// controller the neighbours that are ready; the worker composes them with the live frame
// (core::OnionSkin::compose) before the display transform.
#include <core/Document.h>
#include <core/OnionSkin.h>

#include <QHash>
#include <QObject>
#include <QPointer>

#include <memory>

namespace ug::core {
class Project;
}

namespace ug::ui {

class BackgroundRenderer;
class ProjectSession;
class SimulationController;

class OnionSkinCache : public QObject
{
    Q_OBJECT
public:
    OnionSkinCache(ProjectSession* session, SimulationController* sim, QObject* parent = nullptr);
    ~OnionSkinCache() override;

    void setSettings(const core::OnionSkinSettings& settings);
    const core::OnionSkinSettings& settings() const { return m_settings; }
    void setEnabled(bool on);
    bool isEnabled() const { return m_settings.enabled; }
    // True when every neighbour the settings ask for is composed into the live image.
    bool isReady() const { return m_ready; }
    // The neighbour composited for frame `frameId`; null while it is not (yet).
    std::shared_ptr<const sim::Image> image(core::Id frameId) const { return m_images.value(frameId); }
    // True once the backdrop for the current layers is known (it comes from the worker).
    bool hasBackdrop() const { return m_backdropValid; }

Q_SIGNALS:
    void settingsChanged(const ug::core::OnionSkinSettings& settings);
    void readyChanged(bool ready);

private:
    void onProjectChanged(core::Project* project);
    void onLayersChanged(core::Id shotId);
    void reset();
    void update();
    void request(core::Id frameId, int frameIndex);
    void requestBackdrop(const core::Shot& shot);

    ProjectSession* m_session;
    SimulationController* m_sim;
    QPointer<core::Project> m_project;
    core::OnionSkinSettings m_settings;
    QHash<core::Id, std::shared_ptr<const sim::Image>> m_images;
    // Frame id -> serial of the render in flight for it: a result whose serial is not the
    // one asked for last (the frame changed meanwhile, or the cache was reset) is dropped.
    QHash<core::Id, quint64> m_requested;
    quint64 m_serial = 0;
    core::Id m_shotId = 0;             // the shot the images and the backdrop belong to
    std::vector<core::Layer> m_layers; // the layers they were composited with
    std::array<float, 3> m_backdrop{1.f, 1.f, 1.f};
    bool m_backdropValid = false;
    quint64 m_backdropRequest = 0; // serial of the backdrop render in flight, 0: none
    bool m_ready = true;
    std::unique_ptr<BackgroundRenderer> m_renderer;
};

} // namespace ug::ui
