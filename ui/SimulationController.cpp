#include "SimulationController.h"

#include "ProjectSession.h"
#include "StrokeCommand.h"

#include <core/ColorConfig.h>
#include <core/FrameSimulation.h>
#include <core/Project.h>
#include <core/commands/LayerCommands.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <QUndoStack>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

namespace ug::ui {

namespace {
using Clock = std::chrono::steady_clock;

// A shot holding only the frame the simulation needs: copying the whole shot would copy
// every frame's plane pointers.
core::Shot oneFrameShot(const core::Shot& shot, int frameIndex)
{
    core::Shot s;
    s.id = shot.id;
    s.name = shot.name;
    s.layers = shot.layers;
    s.frames.push_back(shot.frames[std::size_t(frameIndex)]);
    return s;
}

inline quint8 toByte(float v)
{
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    return quint8(v * 255.0f + 0.5f);
}

float srgbEncode(float v)
{
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}
} // namespace

SimulationController::SimulationController(ProjectSession* session, QObject* parent)
    : QObject(parent), m_session(session)
{
    connect(session, &ProjectSession::projectChanged, this, &SimulationController::onProjectChanged);
    connect(session, &ProjectSession::currentFrameChanged, this, &SimulationController::reload);
    connect(session, &ProjectSession::activeLayerChanged, this, &SimulationController::syncActiveLayer);
    m_thread = std::thread([this] { run(); });
    onProjectChanged(session->project());
}

SimulationController::~SimulationController()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable())
        m_thread.join();
}

void SimulationController::post(Task task)
{
    {
        std::lock_guard lock(m_mutex);
        m_tasks.push_back(std::move(task));
    }
    m_wake.notify_all();
}

void SimulationController::onProjectChanged(core::Project* project)
{
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    m_project = project;
    if (project) {
        connect(project, &core::Project::canvasChanged, this, &SimulationController::onCanvasChanged);
        connect(project, &core::Project::layersChanged, this, [this](core::Id shot) {
            if (shot == m_session->shotId())
                reloadLayers();
        });
        connect(project, &core::Project::framesChanged, this, [this](core::Id shot) {
            if (shot == m_session->shotId())
                reload();
        });
        // Drying and palette edits keep the live paint; a new substrate needs a new paper.
        connect(project, &core::Project::settingsChanged, this, [this] {
            const core::ProjectSettings& s = m_project->settings();
            if (s.substrate != m_substrate || s.paperSeed != m_paperSeed)
                reload();
            else
                reloadLayers();
        });
    }
    reload();
}

void SimulationController::reload()
{
    const core::Project* p = m_session->project();
    const core::Shot* shot = m_session->shot();
    const int frame = m_session->frameIndex();
    if (!p || !shot || frame < 0 || shot->layers.empty()) {
        m_layerIds.clear();
        post([](std::unique_ptr<core::FrameSimulation>& sim) { sim.reset(); });
        return;
    }
    m_layerIds.clear();
    for (const core::Layer& l : shot->layers)
        m_layerIds.push_back(l.id);
    const int active = std::max(0, p->layerIndex(shot->id, m_session->activeLayerId()));
    core::ProjectSettings settings = p->settings();
    m_substrate = settings.substrate;
    m_paperSeed = settings.paperSeed;
    core::Shot one = oneFrameShot(*shot, frame);
    const core::ToolId tool = m_tool;
    post([this, settings = std::move(settings), one = std::move(one), active, tool](
             std::unique_ptr<core::FrameSimulation>& sim) {
        std::array<core::ToolSettings, core::kToolCount> tools;
        bool haveTools = false;
        if (sim) {
            for (int t = 0; t < core::kToolCount; ++t)
                tools[std::size_t(t)] = sim->tools().settings(core::ToolId(t));
            haveTools = true;
            sim->load(settings, one, 0);
        } else {
            // One core stays with the GUI thread.
            const int threads = std::max(1, int(std::thread::hardware_concurrency()) - 1);
            sim = std::make_unique<core::FrameSimulation>(settings, one, 0, sim::Backend::Cpu, threads);
        }
        if (haveTools)
            for (int t = 0; t < core::kToolCount; ++t)
                sim->tools().setSettings(core::ToolId(t), tools[std::size_t(t)]);
        sim->tools().setActiveTool(tool);
        sim->setActiveLayer(std::min(active, sim->layerCount() - 1));
        std::lock_guard lock(m_mutex);
        m_backend = QString::fromLatin1(sim->backendName());
        m_needComposite = true;
    });
}

void SimulationController::reloadLayers()
{
    const core::Project* p = m_session->project();
    const core::Shot* shot = m_session->shot();
    if (!p || !shot)
        return reload();
    std::vector<core::Id> ids;
    for (const core::Layer& l : shot->layers)
        ids.push_back(l.id);
    if (ids != m_layerIds)
        return reload();
    core::ProjectSettings settings = p->settings();
    core::Shot layersOnly;
    layersOnly.id = shot->id;
    layersOnly.layers = shot->layers;
    post([this, settings = std::move(settings), layersOnly = std::move(layersOnly)](
             std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        sim->updateLayers(settings, layersOnly);
        std::lock_guard lock(m_mutex);
        m_needComposite = true;
    });
    syncActiveLayer();
}

void SimulationController::syncActiveLayer()
{
    const auto it = std::find(m_layerIds.begin(), m_layerIds.end(), m_session->activeLayerId());
    if (it == m_layerIds.end())
        return;
    const int index = int(it - m_layerIds.begin());
    post([index](std::unique_ptr<core::FrameSimulation>& sim) {
        if (sim && index < sim->layerCount())
            sim->setActiveLayer(index);
    });
}

void SimulationController::onCanvasChanged(core::Id shotId, core::Id frameId, core::Id layerId)
{
    if (m_ownPush || shotId != m_session->shotId() || frameId != m_session->frameId() || !m_project)
        return;
    const auto it = std::find(m_layerIds.begin(), m_layerIds.end(), layerId);
    const sim::CanvasState* canvas = m_project->canvas(shotId, frameId, layerId);
    if (it == m_layerIds.end() || !canvas)
        return reload();
    const int index = int(it - m_layerIds.begin());
    post([this, index, state = *canvas](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim || index >= sim->layerCount())
            return;
        sim->setState(index, state);
        std::lock_guard lock(m_mutex);
        m_needComposite = true;
    });
}

void SimulationController::onContact(const input::Contact& contact)
{
    if (contact.phase == input::ContactPhase::Down)
        m_strokeActive = true;
    post([this, contact](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        const core::FrameSimulation::ContactResult r = sim->applyContact(contact);
        m_strokeActive = sim->isStrokeActive();
        if (!r.warning.isEmpty())
            QMetaObject::invokeMethod(this, [this, w = r.warning] { Q_EMIT warning(w); }, Qt::QueuedConnection);
        if (r.strokeEnded && sim->hasPendingStroke()) {
            core::StrokeRecord s = sim->takeStroke();
            Finished f;
            f.shotId = sim->shotId();
            f.frameId = sim->frameId();
            f.layerId = s.layerId;
            f.before = std::move(s.before);
            f.after = std::move(s.after);
            f.layerChanged = s.layerChanged;
            f.layerAfter = std::move(s.layerAfter);
            f.text = s.text;
            std::lock_guard lock(m_mutex);
            m_finished.push_back(std::move(f));
            ++m_pendingDeliveries;
            QMetaObject::invokeMethod(this, &SimulationController::deliverFinished, Qt::QueuedConnection);
        }
        std::lock_guard lock(m_mutex);
        m_needComposite = true;
    });
}

void SimulationController::onCommand(const input::SessionCommand& command)
{
    Q_UNUSED(command) // recorded UI commands are replayed by the session player's owner
}

void SimulationController::setActiveTool(core::ToolId tool)
{
    m_tool = tool;
    post([tool](std::unique_ptr<core::FrameSimulation>& sim) {
        if (sim)
            sim->tools().setActiveTool(tool);
    });
}

void SimulationController::setToolSettings(core::ToolId tool, const core::ToolSettings& settings)
{
    post([this, tool, settings](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        try {
            sim->tools().setSettings(tool, settings);
        } catch (const std::exception& e) {
            QMetaObject::invokeMethod(
                this, [this, w = QString::fromUtf8(e.what())] { Q_EMIT warning(w); }, Qt::QueuedConnection);
        }
    });
}

void SimulationController::dryNow()
{
    post([this](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim || sim->layerCount() == 0)
            return;
        const int l = sim->activeLayer();
        if (sim->layer(l).locked)
            return;
        Finished f;
        f.shotId = sim->shotId();
        f.frameId = sim->frameId();
        f.layerId = sim->layer(l).id;
        f.before = sim->state(l);
        sim->dryNow(l);
        f.after = sim->state(l);
        f.text = tr("Dry now");
        std::lock_guard lock(m_mutex);
        m_finished.push_back(std::move(f));
        ++m_pendingDeliveries;
        m_needComposite = true;
        QMetaObject::invokeMethod(this, &SimulationController::deliverFinished, Qt::QueuedConnection);
    });
}

void SimulationController::deliverFinished()
{
    std::vector<Finished> done;
    {
        std::lock_guard lock(m_mutex);
        done.swap(m_finished);
    }
    core::Project* p = m_project;
    for (Finished& f : done) {
        if (!p || !p->canvas(f.shotId, f.frameId, f.layerId))
            continue; // the frame or layer went away while the stroke was painted
        m_ownPush = true;
        try {
            QUndoStack* stack = p->undoStack();
            if (f.layerChanged) {
                stack->beginMacro(f.text);
                stack->push(new core::SetLayerCommand(p, f.shotId, f.layerAfter, f.text));
                stack->push(new StrokeCommand(p, f.shotId, f.frameId, f.layerId, f.before, f.after, f.text));
                stack->endMacro();
            } else {
                stack->push(new StrokeCommand(p, f.shotId, f.frameId, f.layerId, f.before, f.after, f.text));
            }
        } catch (const std::exception& e) {
            Q_EMIT warning(QString::fromUtf8(e.what()));
        }
        m_ownPush = false;
    }
    m_pendingDeliveries -= int(done.size());
    if (!done.empty())
        Q_EMIT strokeCommitted();
}

void SimulationController::setRunning(bool running)
{
    m_running = running;
    m_wake.notify_all();
}

void SimulationController::setStepDt(double seconds)
{
    m_stepDt = std::clamp(seconds, 1e-4, 1.0);
}

void SimulationController::setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display,
                                          const QString& view)
{
    {
        std::lock_guard lock(m_mutex);
        m_config = std::move(config);
        m_display = display;
        m_view = view;
        m_needComposite = true;
    }
    m_wake.notify_all();
}

std::shared_ptr<const QImage> SimulationController::latestImage() const
{
    std::lock_guard lock(m_mutex);
    return m_image;
}

QString SimulationController::backendName() const
{
    std::lock_guard lock(m_mutex);
    return m_backend;
}

bool SimulationController::waitForIdle(int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    for (;;) {
        QCoreApplication::processEvents();
        {
            std::lock_guard lock(m_mutex);
            if (m_tasks.empty() && !m_busy && m_pendingDeliveries.load() == 0)
                return true;
        }
        if (timer.elapsed() > timeoutMs)
            return false;
        QThread::msleep(2);
    }
}

void SimulationController::publish(core::FrameSimulation& sim)
{
    const sim::Image img = sim.composite(false);
    std::shared_ptr<const core::ColorConfig> config;
    QString display, view;
    {
        std::lock_guard lock(m_mutex);
        config = m_config;
        display = m_display;
        view = m_view;
    }
    const int w = img.width, h = img.height, ch = img.channels;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    std::vector<float> rgba(n * 4);
    for (std::size_t i = 0; i < n; ++i) {
        rgba[i * 4 + 0] = img.pixels[i * std::size_t(ch) + 0];
        rgba[i * 4 + 1] = img.pixels[i * std::size_t(ch) + 1];
        rgba[i * 4 + 2] = img.pixels[i * std::size_t(ch) + 2];
        rgba[i * 4 + 3] = 1.0f;
    }
    bool displayed = false;
    if (config && !display.isEmpty())
        displayed = config->applyDisplay(rgba.data(), w, h, display, view);
    if (!displayed)
        for (std::size_t i = 0; i < n * 4; ++i)
            if (i % 4 != 3)
                rgba[i] = srgbEncode(rgba[i]);
    QImage out(w, h, QImage::Format_RGBX8888); // opaque: the view draws it without blending
    for (int y = 0; y < h; ++y) {
        uchar* line = out.scanLine(y);
        const float* src = rgba.data() + std::size_t(y) * std::size_t(w) * 4;
        for (int x = 0; x < w * 4; ++x)
            line[x] = toByte(src[x]);
    }
    auto image = std::make_shared<const QImage>(std::move(out));
    {
        std::lock_guard lock(m_mutex);
        m_image = std::move(image);
    }
    ++m_imageSerial;
    if (!m_imageNotifyPending.exchange(true))
        QMetaObject::invokeMethod(
            this,
            [this] {
                m_imageNotifyPending = false;
                Q_EMIT imageReady();
            },
            Qt::QueuedConnection);
}

void SimulationController::run()
{
#ifdef __linux__
    // Below the GUI thread: a busy simulation must never make the view stutter. Linux nice
    // values are per thread and inherited, so the simulation's pool threads get it too.
    setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 8);
#endif
    Clock::time_point nextTick = Clock::now();
    Clock::time_point lastComposite{};
    Clock::time_point rateStart = Clock::now();
    const auto compositeInterval = std::chrono::milliseconds(33);
    int steps = 0;
    bool simActive = false;
    for (;;) {
        std::deque<Task> tasks;
        {
            std::unique_lock lock(m_mutex);
            const bool stepping = m_sim && m_running && simActive;
            if (m_tasks.empty() && !m_stop) {
                if (!stepping && !m_needComposite) {
                    m_wake.wait(lock, [&] { return m_stop || !m_tasks.empty() || (m_running && simActive); });
                } else {
                    Clock::time_point until = stepping ? nextTick : Clock::time_point::max();
                    if (m_needComposite)
                        until = std::min(until, lastComposite + compositeInterval);
                    m_wake.wait_until(lock, until, [&] { return m_stop || !m_tasks.empty(); });
                }
            }
            if (m_stop)
                break;
            tasks.swap(m_tasks);
            m_busy = true;
        }
        bool strokeEnded = false;
        for (Task& t : tasks) {
            try {
                const bool wasActive = m_strokeActive.load();
                t(m_sim);
                strokeEnded = strokeEnded || (wasActive && !m_strokeActive.load());
            } catch (const std::exception& e) {
                QMetaObject::invokeMethod(
                    this, [this, w = QString::fromUtf8(e.what())] { Q_EMIT warning(w); }, Qt::QueuedConnection);
            }
        }
        const Clock::time_point now = Clock::now();
        if (m_sim && m_running) {
            if (!tasks.empty() || now >= nextTick) {
                // Anything left to move? Dry, still paint costs nothing.
                simActive = m_strokeActive.load();
                for (int l = 0; l < m_sim->layerCount() && !simActive; ++l)
                    simActive = !m_sim->stepper(l).activeTiles().empty();
            }
            if (simActive && now >= nextTick) {
                const double dt = m_stepDt.load();
                try {
                    m_sim->step(dt);
                } catch (const std::exception& e) {
                    QMetaObject::invokeMethod(
                        this, [this, w = QString::fromUtf8(e.what())] { Q_EMIT warning(w); }, Qt::QueuedConnection);
                }
                ++steps;
                {
                    std::lock_guard lock(m_mutex);
                    m_needComposite = true;
                }
                nextTick += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
                if (nextTick < now)
                    nextTick = now; // slower than real time: run flat out, don't try to catch up
            } else if (!simActive) {
                nextTick = now;
            }
        } else {
            simActive = false;
        }
        bool composite = false;
        {
            std::lock_guard lock(m_mutex);
            composite = m_sim && m_needComposite && (strokeEnded || Clock::now() - lastComposite >= compositeInterval);
            if (!m_sim)
                m_needComposite = false;
        }
        if (composite) {
            {
                std::lock_guard lock(m_mutex);
                m_needComposite = false;
            }
            try {
                publish(*m_sim);
            } catch (const std::exception& e) {
                QMetaObject::invokeMethod(
                    this, [this, w = QString::fromUtf8(e.what())] { Q_EMIT warning(w); }, Qt::QueuedConnection);
            }
            lastComposite = Clock::now();
        }
        const double elapsed = std::chrono::duration<double>(Clock::now() - rateStart).count();
        if (elapsed >= 0.5) {
            const double rate = steps / elapsed;
            if (rate != m_stepsPerSecond.load()) {
                m_stepsPerSecond = rate;
                QMetaObject::invokeMethod(this, [this, rate] { Q_EMIT rateChanged(rate); }, Qt::QueuedConnection);
            }
            steps = 0;
            rateStart = Clock::now();
        }
        {
            std::lock_guard lock(m_mutex);
            m_busy = false;
        }
    }
    m_sim.reset();
}

} // namespace ug::ui
