#include "SimulationController.h"

#include "FrameRenderer.h"
#include "ProjectSession.h"
#include "StrokeCommand.h"

#include <core/ColorConfig.h>
#include <core/FrameSimulation.h>
#include <core/Project.h>
#include <core/Resimulator.h>
#include <core/SessionReplayer.h>
#include <core/commands/LayerCommands.h>
#include <input/Contact.h>
#include <input/ContactJson.h>
#include <input/SessionHeader.h>
#include <input/SessionReader.h>
#include <input/SessionWriter.h>
#ifdef UG_HAVE_SIM_GL
#include <sim/KernelIsa.h>
#include <sim/gl/GlBackend.h>
#endif

#include <QBuffer>
#include <QFile>
#include <QJsonObject>
#include <QOffscreenSurface>
#include <map>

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
#include <future>

namespace ug::ui {

namespace {
using Clock = std::chrono::steady_clock;

core::Shot oneFrameShot(const core::Shot& shot, int frameIndex)
{
    return FrameRenderer::oneFrameShot(shot, frameIndex);
}

QJsonObject settingsJson(core::ToolId tool, const core::ToolSettings& s)
{
    return {{QStringLiteral("tool"), QLatin1String(core::toolKey(tool))},
            {QStringLiteral("size"), s.sizeMm},
            {QStringLiteral("pressure_response"), s.pressureResponse},
            {QStringLiteral("load"), s.load},
            {QStringLiteral("water"), s.water},
            {QStringLiteral("hardness"), s.hardness},
            {QStringLiteral("strength"), s.strength},
            {QStringLiteral("pigment"), s.pigment}};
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
    m_recordable.clear();
    if (m_project) {
        disconnect(m_project, nullptr, this, nullptr);
        disconnect(m_project->undoStack(), nullptr, this, nullptr);
    }
    if (m_project != project) {
        // Another document: nothing of the old one's live state or recording carries over.
        m_loadedFrameId = m_loadedShotId = 0;
        m_recordFrameId = m_recordShotId = 0;
        m_rehearsing = false;
        post([this](std::unique_ptr<core::FrameSimulation>&) {
            m_recWriter.reset();
            m_recBuffer.reset();
            releaseHold();
        });
        if (m_sessionRecording) {
            post([this](std::unique_ptr<core::FrameSimulation>&) {
                m_fileRec.finish(nullptr, {}, {}, nullptr);
            });
            m_sessionRecording = false;
            Q_EMIT sessionRecordingStopped(m_sessionPath, tr("the recording ended where another document was opened"));
        }
    }
    m_project = project;
    if (project) {
        connect(project, &core::Project::canvasChanged, this, &SimulationController::onCanvasChanged);
        // Undo and redo of the recorded frame's strokes, however asked for (the actions, the
        // History view), go into its recording.
        seenUndoCommands(project->undoStack(), m_undoSeen);
        m_undoIndexSeen = project->undoStack()->index();
        connect(project->undoStack(), &QUndoStack::indexChanged, this,
                &SimulationController::onUndoIndexChanged);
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
            if (s.substrate != m_substrate || s.paperSeed != m_paperSeed) {
                // The frame is read again: what the paint did since its last stroke goes into
                // the document first, or the paint would jump back to the stroke's end.
                commitLive();
                reload();
            } else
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
    {
        // A frame that is left gets its recording stored.
        const bool leaving = m_session->frameId() != m_loadedFrameId || m_session->shotId() != m_loadedShotId;
        // Leaving a frame, or its layers changing under the worker: what the paint did
        // since the last stroke goes into the document first. (Edits that re-read the same
        // frame commit before they push: FrameOperations.)
        std::vector<core::Id> ids;
        if (shot)
            for (const core::Layer& l : shot->layers)
                ids.push_back(l.id);
        if (m_loadedFrameId != 0 && p == m_project && (leaving || ids != m_layerIds)) {
            if (leaving && m_rehearsing)
                discardRehearsalState(); // leaving a rehearsal drops it: nothing to commit
            else if (!(leaving && m_skipLeaveCommit))
                commitLive();
        }
        if (leaving)
            m_skipLeaveCommit = false;
        const bool recordedVisit = m_recordFrameId != 0 && m_recordFrameId == m_loadedFrameId;
        if (leaving && m_recordFrameId != 0 && m_recordFrameId != m_session->frameId())
            storeRecording(true);
        // A frame painted on a visit its recording did not follow (it stood out of place):
        // the recording no longer makes it, and a re-run stops there rather than replace it.
        if (leaving && !recordedVisit && p == m_project && p && m_visitFrameId == m_loadedFrameId) {
            const core::Frame* f = p->frame(m_loadedShotId, m_loadedFrameId);
            if (f && !f->recordedInput.isEmpty() && !(f->canvases == m_visitCanvases))
                m_project->setRecordedInput(m_loadedShotId, m_loadedFrameId,
                                            core::Resimulator::markedStale(f->recordedInput));
        }
    }
    const bool arrived = m_session->frameId() != m_loadedFrameId || m_session->shotId() != m_loadedShotId;
    if (arrived) {
        m_visitFrameId = 0;
        m_visitCanvases.clear();
        m_stillFrame = !std::exchange(m_arriveLive, false);
    }
    m_loadedShotId = m_session->shotId();
    m_loadedFrameId = m_session->frameId();
    if (!p || !shot || frame < 0 || shot->layers.empty()) {
        m_layerIds.clear();
        m_loadedFrameId = 0;
        post([this](std::unique_ptr<core::FrameSimulation>& sim) {
            if (m_fileRec.isOpen()) {
                // Nothing to mirror any more: what a replay holds is unknown from here on.
                m_fileRec.end(tr("the recording ended where no frame or layer was left to paint on"));
                fileStopped();
            }
            sim.reset();
        });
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
    const BackendChoice choice = m_choice;
    const bool recreate = std::exchange(m_recreateSim, false);
    const int brush = m_brushIndex;
    const bool keep = m_keepLoad;
    auto frames = m_sessionRecording ? frameInfos() : std::vector<core::LiveSessionRecorder::FrameInfo>{};
    post([this, settings = std::move(settings), one = std::move(one), active, tool, brush, keep, choice, recreate,
          frames = std::move(frames)](std::unique_ptr<core::FrameSimulation>& sim) {
        std::array<core::ToolSettings, core::kToolCount> tools;
        bool haveTools = false;
        core::LiveSessionRecorder::Snapshot before;
        if (sim && recreate) {
            // Another backend: the same frame and tools on a new simulation.
            before = m_fileRec.capture(*sim);
            core::ToolEngine keepTools = sim->tools();
            sim.reset();
            sim = makeSimulation(settings, one, choice);
            sim->tools() = keepTools;
            sim->tools().reset();
        } else if (sim) {
            before = m_fileRec.capture(*sim);
            for (int t = 0; t < core::kToolCount; ++t)
                tools[std::size_t(t)] = sim->tools().settings(core::ToolId(t));
            haveTools = true;
            sim->load(settings, one, 0);
        } else {
            sim = makeSimulation(settings, one, choice);
        }
        if (haveTools)
            for (int t = 0; t < core::kToolCount; ++t)
                sim->tools().setSettings(core::ToolId(t), tools[std::size_t(t)]);
        sim->tools().setActiveBrush(std::clamp(brush, 0, std::max(0, int(sim->tools().brushPresets().size()) - 1)));
        sim->tools().setKeepBrushLoad(keep);
        sim->tools().setActiveTool(tool);
        sim->setActiveLayer(std::min(active, sim->layerCount() - 1));
        if (m_hold == Hold::UntilLoad && sim->frameId() == m_holdFrame)
            releaseHold();
        fileSynchronise(before, *sim, frames);
        std::lock_guard lock(m_mutex);
        m_needComposite = true;
    });
    if (arrived) {
        m_visitFrameId = shot->frames[std::size_t(frame)].id;
        m_visitCanvases = shot->frames[std::size_t(frame)].canvases; // copy-on-write: no planes copied
    }
    // Back on a frame painted from the one before it: the visit goes on its recording.
    // (A new frame's recording is started by FrameOperations once it is made.)
    QString why;
    if (arrived && m_recordFrameId == 0 && !shot->frames[std::size_t(frame)].recordedInput.isEmpty() &&
        core::Resimulator::followsPredecessor(*shot, frame, &why))
        continueRecording(shot->id, shot->frames[std::size_t(frame)].id,
                          shot->frames[std::size_t(frame)].recordedInput);
}

std::unique_ptr<core::FrameSimulation> SimulationController::makeSimulation(const core::ProjectSettings& settings,
                                                                            const core::Shot& one, BackendChoice choice)
{
    // One core stays with the GUI thread.
    const int threads = std::max(1, int(std::thread::hardware_concurrency()) - 1);
    sim::Backend backend = sim::Backend::Cpu;
    QString reason, device;
    if (choice != BackendChoice::Cpu) {
#ifdef UG_HAVE_SIM_GL
        std::string why;
        if (!m_glSurface) {
            reason = tr("OpenGL is not available: %1").arg(m_glSurfaceError);
        } else {
            sim::gl::useWorkerSurface(m_glSurface.get());
            if (!sim::gl::registerGlBackend(&why)) {
                reason = tr("OpenGL 4.3 compute is not available: %1").arg(QString::fromStdString(why));
            } else {
                device = QString::fromStdString(sim::gl::glRenderer());
                if (choice == BackendChoice::Auto && sim::gl::isSoftwareRenderer(device.toStdString()))
                    reason = tr("%1 is a software renderer, slower than the CPU backend (choose GPU to use it anyway)").arg(device);
                else
                    backend = sim::Backend::Gl;
            }
        }
#else
        reason = tr("this build has no OpenGL backend");
#endif
    }
    std::unique_ptr<core::FrameSimulation> made;
    if (backend == sim::Backend::Gl) {
        try {
            made = std::make_unique<core::FrameSimulation>(settings, one, 0, backend, threads);
        } catch (const std::exception& e) {
            reason = tr("the OpenGL backend failed: %1").arg(QString::fromUtf8(e.what()));
            backend = sim::Backend::Cpu;
        }
    }
    if (!made)
        made = std::make_unique<core::FrameSimulation>(settings, one, 0, sim::Backend::Cpu, threads);
    QString name = QString::fromLatin1(made->backendName());
    if (backend == sim::Backend::Gl && !device.isEmpty())
        name += QStringLiteral(" (%1)").arg(device);
    else if (backend == sim::Backend::Cpu) // which instruction set its kernels run with
        name += QStringLiteral(" (%1)").arg(QString::fromLatin1(sim::kernelIsaName(sim::kernelIsa())));
    {
        std::lock_guard lock(m_mutex);
        m_backend = name;
        m_backendReason = reason;
    }
    if (reason.isEmpty())
        qInfo("simulation backend: %s", qPrintable(name));
    else
        qInfo("simulation backend: %s; %s", qPrintable(name), qPrintable(reason));
    QMetaObject::invokeMethod(this, [this, name, reason] { Q_EMIT backendChanged(name, reason); }, Qt::QueuedConnection);
    return made;
}

bool SimulationController::setBackendChoice(BackendChoice choice)
{
    if (choice == m_choice && m_loadedFrameId != 0)
        return true;
    if (m_rehearsing || m_strokeActive.load()) {
        Q_EMIT warning(m_rehearsing ? tr("Keep or discard the rehearsal before changing the simulation backend")
                                    : tr("Finish the stroke before changing the simulation backend"));
        return false;
    }
    m_choice = choice;
#ifdef UG_HAVE_SIM_GL
    if (choice != BackendChoice::Cpu && !m_glSurface) {
        std::string why;
        m_glSurface = sim::gl::makeWorkerSurface(&why); // the GUI thread's part
        m_glSurfaceError = QString::fromStdString(why);
    }
#endif
    // The live paint goes into the document, then the simulation is made anew on the backend.
    commitLive();
    m_recreateSim = true;
    reload();
    return true;
}

QString SimulationController::backendReason() const
{
    std::lock_guard lock(m_mutex);
    return m_backendReason;
}

QString SimulationController::choiceKey(BackendChoice c)
{
    switch (c) {
    case BackendChoice::Auto: return QStringLiteral("auto");
    case BackendChoice::Gl: return QStringLiteral("gl");
    case BackendChoice::Cpu: break;
    }
    return QStringLiteral("cpu");
}

bool SimulationController::choiceFromKey(const QString& key, BackendChoice& out)
{
    for (BackendChoice c : {BackendChoice::Auto, BackendChoice::Cpu, BackendChoice::Gl})
        if (key == choiceKey(c)) {
            out = c;
            return true;
        }
    return false;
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
    const bool dryingChanged = settings.dryingSpeed != m_recDryingSpeed || settings.dryingPaused != m_recDryingPaused;
    m_recDryingSpeed = settings.dryingSpeed;
    m_recDryingPaused = settings.dryingPaused;
    auto frames = m_sessionRecording ? frameInfos() : std::vector<core::LiveSessionRecorder::FrameInfo>{};
    post([this, settings = std::move(settings), layersOnly = std::move(layersOnly), dryingChanged,
          frames = std::move(frames)](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        const core::LiveSessionRecorder::Snapshot before = m_fileRec.capture(*sim);
        std::vector<bool> locks;
        for (int l = 0; l < sim->layerCount(); ++l)
            locks.push_back(sim->layer(l).locked);
        sim->updateLayers(settings, layersOnly);
        // A lock taken or released while the frame is recorded: its tool state again, which
        // says which layers refuse paint from here on.
        bool lockChanged = false;
        for (int l = 0; l < sim->layerCount() && l < int(locks.size()); ++l)
            lockChanged = lockChanged || sim->layer(l).locked != locks[std::size_t(l)];
        if (lockChanged && m_recWriter) {
            recFlushSteps();
            m_recWriter->writeCommand(core::SessionReplayer::toolState(*sim, m_recLastUs));
        }
        if (sim->tools().activeBrush() >= int(sim->tools().brushPresets().size()))
            sim->tools().setActiveBrush(0);
        fileSynchronise(before, *sim, frames);
        if (dryingChanged)
            recCommand(QStringLiteral("drying.set"), {{QStringLiteral("speed"), double(settings.dryingSpeed)},
                                                      {QStringLiteral("paused"), settings.dryingPaused}});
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
    post([this, index](std::unique_ptr<core::FrameSimulation>& sim) {
        if (sim && index < sim->layerCount() && index != sim->activeLayer()) {
            sim->setActiveLayer(index);
            recCommand(QStringLiteral("layer.select"), {{QStringLiteral("index"), index}});
        }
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
    // Paint the document gave the live frame (an undo or redo, a stamp): its recording says
    // what the canvas became, exactly.
    const bool recorded = frameId == m_recordFrameId && !core::Resimulator::isChangingPaint();
    post([this, index, recorded, state = *canvas](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim || index >= sim->layerCount())
            return;
        m_fileRec.canvasSet(*sim, index, state);
        if (recorded)
            recCanvasLoad(*sim, index, state);
        sim->setState(index, state);
        std::lock_guard lock(m_mutex);
        m_needComposite = true;
    });
}

void SimulationController::onContact(const input::Contact& sample)
{
    // What a recording cannot hold (a pointer dragged more than half a canvas past its edge, a
    // footprint out there) reaches neither the paint nor the recordings, so that a replay of
    // either does what the live frame did: the stroke waits for the pointer to come back
    // within reach (a stroke pressed out there starts there), and a release out there ends it
    // where it last was.
    input::Contact contact = sample;
    if (m_project) {
        const sim::CanvasGeometry& g = m_project->settings().geometry;
        input::SessionHeader h;
        h.canvasWidthMm = g.widthMm;
        h.canvasHeightMm = g.heightMm;
        h.canvasWidthCells = g.width;
        h.canvasHeightCells = g.height;
        QString problem;
        const auto last = m_recordable.find(contact.key());
        if (!input::ContactJson::check(contact, h, &problem)) {
            if (contact.phase != input::ContactPhase::Up || last == m_recordable.end())
                return;
            input::Contact up = last->second;
            up.phase = input::ContactPhase::Up;
            up.timeUs = std::max(up.timeUs, contact.timeUs);
            contact = up;
        } else if (contact.phase != input::ContactPhase::Down && last == m_recordable.end()) {
            if (contact.phase == input::ContactPhase::Up)
                return;
            contact.phase = input::ContactPhase::Down;
        }
        if (contact.phase == input::ContactPhase::Up)
            m_recordable.erase(contact.key());
        else
            m_recordable[contact.key()] = contact;
    }
    if (contact.phase == input::ContactPhase::Down) {
        m_strokeActive = true;
        Q_EMIT contactStarted();
    }
    post([this, contact](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        const core::FrameSimulation::ContactResult r = sim->applyContact(contact);
        if (r.applied)
            m_stillFrame = false; // painted on: the frame lives again (a locked layer's refusal does not)
        recContact(contact);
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
            f.haveRecording = m_recWriter != nullptr;
            f.recording = recTake(false);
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
    post([this, tool](std::unique_ptr<core::FrameSimulation>& sim) {
        if (sim && sim->tools().activeTool() != tool) {
            sim->tools().setActiveTool(tool);
            recCommand(QStringLiteral("tool.select"), {{QStringLiteral("tool"), QLatin1String(core::toolKey(tool))}});
        }
    });
}

void SimulationController::setToolSettings(core::ToolId tool, const core::ToolSettings& settings)
{
    post([this, tool, settings](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        try {
            const bool changed = !(sim->tools().settings(tool) == settings);
            sim->tools().setSettings(tool, settings);
            if (changed)
                recCommand(QStringLiteral("tool.settings"), settingsJson(tool, settings));
        } catch (const std::exception& e) {
            QMetaObject::invokeMethod(
                this, [this, w = QString::fromUtf8(e.what())] { Q_EMIT warning(w); }, Qt::QueuedConnection);
        }
    });
}

void SimulationController::setActiveBrush(int index)
{
    m_brushIndex = std::max(0, index);
    post([this, index](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim || index < 0 || index >= int(sim->tools().brushPresets().size()) || sim->tools().activeBrush() == index)
            return;
        sim->tools().setActiveBrush(index);
        recCommand(QStringLiteral("brush.select"), {{QStringLiteral("index"), index}});
    });
}

void SimulationController::setKeepBrushLoad(bool on)
{
    m_keepLoad = on;
    post([this, on](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim || sim->tools().keepBrushLoad() == on)
            return;
        sim->tools().setKeepBrushLoad(on);
        recCommand(QStringLiteral("brush.keep"), {{QStringLiteral("on"), on}});
    });
}

void SimulationController::reloadBrush()
{
    post([this](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        sim->tools().reloadBrush();
        recCommand(QStringLiteral("brush.reload"), {});
    });
}

void SimulationController::cleanBrush()
{
    post([this](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        sim->tools().cleanBrush();
        recCommand(QStringLiteral("brush.clean"), {});
    });
}

void SimulationController::dryNow()
{
    post([this](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim || sim->layerCount() == 0)
            return;
        const int l = sim->activeLayer();
        if (sim->layer(l).locked) {
            // Said, as a stroke on a locked layer is: the button must not look broken.
            QMetaObject::invokeMethod(
                this,
                [this, name = sim->layer(l).name] {
                    Q_EMIT warning(tr("The layer '%1' is locked: Dry now leaves it wet").arg(name));
                },
                Qt::QueuedConnection);
            return;
        }
        Finished f;
        f.shotId = sim->shotId();
        f.frameId = sim->frameId();
        f.layerId = sim->layer(l).id;
        f.before = sim->state(l);
        sim->dryNow(l);
        m_stillFrame = false;
        recCommand(QStringLiteral("dry.now"), {{QStringLiteral("layer"), l}});
        f.after = sim->state(l);
        f.text = tr("Dry now");
        f.haveRecording = m_recWriter != nullptr;
        f.recording = recTake(false);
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
        if (m_rehearsing && f.frameId == m_rehearsalFrameId) {
            if (f.layerChanged)
                m_rehearsalLayers[f.layerId] = f.layerAfter;
            continue; // rehearsed: the worker keeps it, the undo stack does not
        }
        // Only a recording that goes on from what the frame holds: one stored since this edit
        // (Duplicate, an autosave, a re-run) is newer and stays.
        if (f.haveRecording && !f.recording.isEmpty() && f.shotId == m_recordShotId &&
            f.frameId == m_recordFrameId) {
            const QByteArray& stored = p->frame(f.shotId, f.frameId)->recordedInput;
            if (f.recording.size() > stored.size() && f.recording.startsWith(stored))
                p->setRecordedInput(f.shotId, f.frameId, f.recording);
        }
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
    sim::Image img = sim.composite(false);
    std::shared_ptr<const core::ColorConfig> config;
    QString display, view;
    core::OnionSkinSettings onion;
    std::vector<OnionNeighbour> neighbours;
    std::array<float, 3> backdrop;
    {
        std::lock_guard lock(m_mutex);
        config = m_config;
        display = m_display;
        view = m_view;
        onion = m_onion;
        if (onion.enabled)
            neighbours = m_onionFrames;
        backdrop = m_onionBackdrop;
    }
    if (onion.enabled && !neighbours.empty()) {
        std::vector<std::pair<const sim::Image*, core::OnionFrame>> list;
        for (const OnionNeighbour& n : neighbours)
            if (n.image)
                list.emplace_back(n.image.get(), n.frame);
        core::OnionSkin::compose(img, list, onion, backdrop);
        if (onion.wetOverlay)
            for (const OnionNeighbour& n : neighbours)
                for (const sim::CanvasState& st : n.wet)
                    if (st.width() == img.width && st.height() == img.height)
                        core::OnionSkin::overlayWet(img, st, n.frame.tint, std::min(1.f, n.frame.opacity * 1.5f));
    }
    QImage out = FrameRenderer::toDisplay(img, config.get(), display, view);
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
            // A frame holding still waits for its next task (the contact or Dry now that ends it).
            const bool stepping = m_sim && m_running && simActive && !m_stillFrame.load();
            if (m_tasks.empty() && !m_stop) {
                if (!stepping && !m_needComposite) {
                    m_wake.wait(lock, [&] {
                        return m_stop || !m_tasks.empty() ||
                               (m_running && simActive && !m_stillFrame.load()) || m_needComposite;
                    });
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
            if (simActive && now >= nextTick && !m_holdSteps.load() && !m_stillFrame.load() &&
                m_syncWaiting.load() == 0) {
                const double dt = m_stepDt.load();
                try {
                    m_sim->step(dt);
                    recStep(dt);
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
            // The GUI thread waiting for a task (a frame change, a save) goes first: the picture
            // follows on the next round, after the task.
            composite = m_sim && m_needComposite && m_syncWaiting.load() == 0 &&
                        (strokeEnded || Clock::now() - lastComposite >= compositeInterval);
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
    if (m_fileRec.isOpen())
        m_fileRec.finish(m_sim.get(), {}, {}, nullptr);
    m_sim.reset();
}

// --- committing the live paint ----------------------------------------------------------------

bool SimulationController::runSync(const std::function<void(std::unique_ptr<core::FrameSimulation>&)>& task)
{
    auto done = std::make_shared<std::promise<void>>();
    std::future<void> f = done->get_future();
    ++m_syncWaiting; // the worker composites after this, not before
    post([this, task, done](std::unique_ptr<core::FrameSimulation>& sim) {
        try {
            task(sim);
        } catch (...) {
        }
        --m_syncWaiting;
        done->set_value();
    });
    f.wait(); // the worker never waits on the GUI, and a step is short
    return true;
}

void SimulationController::flushFinished()
{
    runSync([](std::unique_ptr<core::FrameSimulation>&) {});
    deliverFinished(); // the queued calls that announced them then find nothing left
}

std::vector<sim::CanvasState> SimulationController::liveStates(core::Id* frameId)
{
    std::vector<sim::CanvasState> states;
    core::Id frame = 0;
    runSync([&](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        states = sim->states();
        frame = sim->frameId();
    });
    if (frameId)
        *frameId = frame;
    return states;
}

bool SimulationController::commitLive()
{
    if (m_rehearsing || !m_project)
        return false;
    bool have = false, stroke = false;
    core::Id shotId = 0, frameId = 0;
    std::vector<sim::CanvasState> states;
    runSync([&](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim)
            return;
        have = true;
        stroke = sim->isStrokeActive();
        shotId = sim->shotId();
        frameId = sim->frameId();
        if (!stroke)
            states = sim->states();
    });
    if (!have)
        return true;
    if (stroke || states.size() != m_layerIds.size())
        return false;
    for (std::size_t i = 0; i < states.size(); ++i) {
        const sim::CanvasState* c = m_project->canvas(shotId, frameId, m_layerIds[i]);
        if (!c || *c == states[i])
            continue;
        m_ownPush = true;
        m_project->setCanvas(shotId, frameId, m_layerIds[i], std::move(states[i]));
        m_ownPush = false;
    }
    return true;
}

// --- recording ----------------------------------------------------------------------------------

void SimulationController::startRecording(core::Id shotId, core::Id frameId)
{
    const core::Project* p = m_session->project();
    if (!p) {
        post([this](std::unique_ptr<core::FrameSimulation>&) { releaseHold(); });
        return;
    }
    if (m_recordFrameId != 0 && m_recordFrameId != frameId)
        storeRecording(true);
    m_recordShotId = shotId;
    m_recordFrameId = frameId;
    // The recording names the frame it is made on top of: a ripple replays it only there.
    const int index = p->frameIndex(shotId, frameId);
    const core::Shot* shot = p->shot(shotId);
    const core::Id predecessor = shot && index > 0 ? shot->frames[std::size_t(index - 1)].id : 0;
    const input::SessionHeader header = core::Resimulator::recordingHeader(
        p->settings(), predecessor, shot ? shot->layers : std::vector<core::Layer>{});
    m_recDryingSpeed = p->settings().dryingSpeed;
    m_recDryingPaused = p->settings().dryingPaused;
    post([this, header, frameId](std::unique_ptr<core::FrameSimulation>& sim) {
        releaseHold();
        m_recWriter.reset();
        m_recBuffer.reset();
        if (!sim || sim->frameId() != frameId)
            return;
        m_recBuffer = std::make_unique<QBuffer>();
        m_recBuffer->open(QIODevice::ReadWrite);
        m_recWriter = std::make_unique<input::SessionWriter>();
        m_recWriter->open(m_recBuffer.get(), header);
        m_recStepCount = 0;
        m_recRehearsalMark = -1;
        m_recLastUs = m_liveLastUs; // the live clock (a continued recording may have moved it)
        m_recTimeOffset = 0;
        m_recNeedOffset = false;
        m_recOriginal.clear();
        m_recVisitStart = -1;
        recStart(*sim);
    });
}

void SimulationController::continueRecording(core::Id shotId, core::Id frameId, const QByteArray& recording)
{
    m_recordShotId = shotId;
    m_recordFrameId = frameId;
    post([this, frameId, recording](std::unique_ptr<core::FrameSimulation>& sim) {
        m_recWriter.reset();
        m_recBuffer.reset();
        if (!sim || sim->frameId() != frameId)
            return;
        m_recBuffer = std::make_unique<QBuffer>();
        m_recBuffer->open(QIODevice::ReadWrite);
        m_recWriter = std::make_unique<input::SessionWriter>();
        core::Resimulator::Reopened old;
        if (!core::Resimulator::reopenRecording(recording, m_recBuffer.get(), *m_recWriter, &old)) {
            // Left as it is: a ripple replaying it reports what is wrong with it.
            m_recWriter.reset();
            m_recBuffer.reset();
            return;
        }
        const qint64 last = old.lastUs;
        if (!old.lifted.empty()) {
            // The frame was left during a stroke, which the live frame then dropped (it
            // reloaded what the document held): the replay lifts the contact and takes the
            // paint the frame came back with.
            for (const input::Contact& up : old.lifted)
                m_recWriter->writeContact(up);
            for (int l = 0; l < sim->layerCount(); ++l)
                for (const input::SessionCommand& c :
                     core::Resimulator::canvasLoadCommands(l, sim->state(l), last))
                    m_recWriter->writeCommand(c);
        }
        m_recLastUs = last;
        m_recStepCount = 0;
        m_recRehearsalMark = -1;
        m_recTimeOffset = 0;
        m_recNeedOffset = true;
        recStart(*sim); // the tools as they are now
        m_recOriginal = recording;
        m_recVisitStart = m_recBuffer->size();
    });
}

void SimulationController::storeRecording()
{
    storeRecording(false);
}

void SimulationController::storeRecording(bool finish)
{
    if (m_recordFrameId == 0)
        return;
    QByteArray data;
    runSync([&](std::unique_ptr<core::FrameSimulation>&) { data = recTake(finish); });
    const core::Id shot = m_recordShotId, frame = m_recordFrameId;
    if (finish)
        m_recordFrameId = m_recordShotId = 0;
    if (m_project && m_project->frame(shot, frame) && !data.isEmpty() && m_project->frame(shot, frame)->recordedInput != data)
        m_project->setRecordedInput(shot, frame, data);
}

void SimulationController::seenUndoCommands(const QUndoStack* stack, std::vector<const QUndoCommand*>& out)
{
    out.resize(std::size_t(stack->count()));
    for (int i = 0; i < stack->count(); ++i)
        out[std::size_t(i)] = stack->command(i);
}

// The frames whose paint an undone or redone step changed: a stroke or Dry now (a
// StrokeCommand, alone or in the macro that also claims a pigment slot). A re-run's own steps
// (PaintCommand) are left out: their paint is what the recordings make.
void SimulationController::strokeFrames(const QUndoCommand* c,
                                        std::vector<std::pair<core::Id, core::Id>>& out)
{
    if (!c)
        return;
    auto add = [&out](const QUndoCommand* x) {
        if (const auto* s = dynamic_cast<const StrokeCommand*>(x))
            out.emplace_back(s->frameId(), s->paintedLayerId());
    };
    add(c);
    for (int i = 0; i < c->childCount(); ++i)
        add(c->child(i));
}

void SimulationController::onUndoIndexChanged(int index)
{
    const QUndoStack* stack = m_project ? m_project->undoStack() : nullptr;
    if (!stack)
        return;
    std::vector<const QUndoCommand*> now;
    seenUndoCommands(stack, now);
    const int was = m_undoIndexSeen;
    // The commands between the two indices are the ones seen before at the same places
    // when they were undone or redone; a push (or the budget dropping the oldest steps)
    // puts others there.
    auto same = [&](int i) {
        return i >= 0 && i < int(now.size()) && i < int(m_undoSeen.size()) &&
               now[std::size_t(i)] == m_undoSeen[std::size_t(i)];
    };
    std::vector<std::pair<core::Id, core::Id>> touched; // (frame, layer)
    for (int i = std::min(index, was); i < std::max(index, was); ++i)
        if (same(i))
            strokeFrames(now[std::size_t(i)], touched);
    m_undoSeen = std::move(now);
    m_undoIndexSeen = index;
    // The live frame's recording gets the canvas the undo left (onCanvasChanged). Another
    // frame's stored recording gets it at its end, so that it still makes what the frame
    // holds: an undo of its stroke from the History view is part of its paint's story too.
    const core::Shot* shot = m_session->shot();
    if (!shot)
        return;
    for (const auto& [frameId, layerId] : touched) {
        if (frameId == m_recordFrameId)
            continue;
        const core::Frame* f = m_project->frame(shot->id, frameId);
        const sim::CanvasState* c = m_project->canvas(shot->id, frameId, layerId);
        const int layer = m_project->layerIndex(shot->id, layerId);
        if (!f || !c || layer < 0 || f->recordedInput.isEmpty())
            continue;
        const QByteArray rec = core::Resimulator::withCanvasLoad(f->recordedInput, layer, *c);
        if (!rec.isEmpty())
            m_project->setRecordedInput(shot->id, frameId, rec);
    }
}

void SimulationController::recCanvasLoad(const core::FrameSimulation& sim, int layer,
                                         const sim::CanvasState& state)
{
    if (!m_recWriter || sim.state(layer) == state)
        return;
    recFlushSteps();
    for (const input::SessionCommand& c : core::Resimulator::canvasLoadCommands(layer, state, m_recLastUs))
        m_recWriter->writeCommand(c);
}

void SimulationController::recStart(core::FrameSimulation& sim)
{
    if (!m_recWriter)
        return;
    m_recWriter->writeCommand(core::SessionReplayer::toolState(sim, m_recLastUs));
}

void SimulationController::recFlushSteps()
{
    if (!m_recWriter || m_recStepCount == 0)
        return;
    input::SessionCommand c;
    c.timeUs = m_recLastUs;
    c.type = QStringLiteral("sim.step");
    c.args = {{QStringLiteral("dt"), m_recStepDt}, {QStringLiteral("count"), m_recStepCount}};
    m_recWriter->writeCommand(c);
    m_recStepCount = 0;
}

void SimulationController::recContact(const input::Contact& contact)
{
    m_fileRec.contact(contact);
    m_liveLastUs = std::max(m_liveLastUs, contact.timeUs);
    if (!m_recWriter)
        return;
    recFlushSteps();
    input::Contact c = contact;
    if (m_recNeedOffset) {
        m_recTimeOffset = std::max<qint64>(0, m_recLastUs + 1000 - c.timeUs);
        m_recNeedOffset = false;
    }
    c.timeUs = std::max(c.timeUs + m_recTimeOffset, m_recLastUs);
    m_recLastUs = c.timeUs;
    m_recWriter->writeContact(c);
}

void SimulationController::recCommand(const QString& type, const QJsonObject& args)
{
    // The session file says what undo and drying changes did, from the document.
    if (type != QLatin1String("undo") && type != QLatin1String("redo") && type != QLatin1String("drying.set"))
        m_fileRec.command(type, args);
    if (!m_recWriter)
        return;
    recFlushSteps();
    input::SessionCommand c;
    c.timeUs = m_recLastUs;
    c.type = type;
    c.args = args;
    m_recWriter->writeCommand(c);
}

void SimulationController::recStep(double dt)
{
    m_fileRec.step(dt);
    if (!m_recWriter)
        return;
    if (m_recStepCount > 0 && (dt != m_recStepDt || m_recStepCount >= 100000))
        recFlushSteps();
    m_recStepDt = dt;
    ++m_recStepCount;
}

QByteArray SimulationController::recTake(bool close)
{
    if (!m_recWriter)
        return {};
    recFlushSteps();
    QByteArray data = m_recBuffer->data();
    if (m_recVisitStart >= 0 && m_recBuffer->size() == m_recVisitStart)
        data = m_recOriginal; // a visit that changed nothing leaves the recording as it was
    if (close) {
        m_recWriter->close();
        m_recWriter.reset();
        m_recBuffer.reset();
    }
    return data;
}

// --- session recording to a file ----------------------------------------------------------------

std::vector<core::LiveSessionRecorder::FrameInfo> SimulationController::frameInfos() const
{
    std::vector<core::LiveSessionRecorder::FrameInfo> out;
    if (const core::Shot* shot = m_session->shot())
        for (const core::Frame& f : shot->frames)
            out.push_back({f.id, f.hold, f.isKey, f.keyLabel});
    return out;
}

void SimulationController::fileSynchronise(const core::LiveSessionRecorder::Snapshot& before, core::FrameSimulation& sim,
                                           const std::vector<core::LiveSessionRecorder::FrameInfo>& frames)
{
    if (!m_fileRec.isOpen() || !before.valid)
        return;
    if (!m_fileRec.synchronise(before, sim, frames))
        fileStopped();
}

void SimulationController::fileStopped()
{
    const QString path = m_fileRec.path(), reason = m_fileRec.stopReason();
    QMetaObject::invokeMethod(
        this,
        [this, path, reason] {
            if (!m_sessionRecording)
                return;
            m_sessionRecording = false;
            Q_EMIT sessionRecordingStopped(path, reason);
        },
        Qt::QueuedConnection);
}

bool SimulationController::startSessionRecording(const QString& path, QString* error)
{
    if (m_sessionRecording) {
        *error = tr("a session is already being recorded to '%1'").arg(m_sessionPath);
        return false;
    }
    const core::Frame* frame = m_project ? m_project->frame(m_session->shotId(), m_session->frameId()) : nullptr;
    if (!frame) {
        *error = tr("there is no frame to record on");
        return false;
    }
    commitLive();
    const core::LiveSessionRecorder::FrameInfo info{frame->id, frame->hold, frame->isKey, frame->keyLabel};
    bool ok = false;
    QString why;
    runSync([&](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim || sim->frameId() != info.id) {
            why = tr("the frame is not loaded yet; try again");
            return;
        }
        try {
            ok = m_fileRec.start(path, *sim, info, m_liveLastUs, &why);
        } catch (const std::exception& e) {
            m_fileRec.abandon();
            QFile::remove(path + QStringLiteral(".part"));
            why = QString::fromUtf8(e.what());
            ok = false;
        }
    });
    if (!ok) {
        *error = why;
        return false;
    }
    m_sessionRecording = true;
    m_sessionPath = path;
    return true;
}

bool SimulationController::stopSessionRecording(QString* error)
{
    if (!m_sessionRecording)
        return true;
    m_sessionRecording = false;
    std::vector<core::LiveSessionRecorder::FrameInfo> frames = frameInfos();
    std::map<core::Id, std::vector<sim::CanvasState>> canvases;
    if (const core::Shot* shot = m_session->shot())
        for (const core::Frame& f : shot->frames)
            canvases[f.id] = f.canvases;
    bool ok = false;
    QString why;
    runSync([&](std::unique_ptr<core::FrameSimulation>& sim) {
        ok = m_fileRec.finish(sim && sim->shotId() == m_session->shotId() ? sim.get() : nullptr, frames, canvases, &why);
    });
    if (!ok && error)
        *error = why;
    return ok;
}

bool SimulationController::commitForNewFrame()
{
    runSync([this](std::unique_ptr<core::FrameSimulation>&) {
        m_holdSteps = true;
        m_hold = Hold::Pending; // a reload of this same frame (the insert's) does not end it
    });
    return commitLive();
}

void SimulationController::frameInserted(core::Id frameId, bool beforeCurrent, bool blank, bool go, bool record)
{
    post([this, frameId, beforeCurrent, blank, go, record](std::unique_ptr<core::FrameSimulation>& sim) {
        if (sim && frameId != 0)
            m_fileRec.frameInserted(*sim, frameId, beforeCurrent, blank, go);
        if (!go || frameId == 0) {
            releaseHold(); // we stay: the live frame steps on
        } else if (record) {
            m_hold = Hold::UntilRecording;
        } else {
            m_hold = Hold::UntilLoad;
            m_holdFrame = frameId;
        }
    });
}

// --- rehearsal ----------------------------------------------------------------------------------

void SimulationController::startRehearsal()
{
    if (m_rehearsing || !m_project)
        return;
    commitLive();
    m_rehearsing = true;
    m_stillBeforeRehearsal = m_stillFrame.load(); // a discard gives it back
    m_rehearsalFrameId = m_session->frameId();
    m_rehearsalLayers.clear();
    post([this](std::unique_ptr<core::FrameSimulation>&) {
        recFlushSteps();
        m_recRehearsalMark = m_recBuffer ? m_recBuffer->size() : -1;
    });
    Q_EMIT rehearsalChanged(true);
}

bool SimulationController::keepRehearsal()
{
    if (!m_rehearsing)
        return false;
    // One wait for the worker: its states after everything posted so far, then the strokes it
    // finished meanwhile (their layer changes go with the rehearsal).
    core::Id frameId = 0;
    std::vector<sim::CanvasState> states = liveStates(&frameId);
    deliverFinished();
    m_rehearsing = false;
    post([this](std::unique_ptr<core::FrameSimulation>&) { m_recRehearsalMark = -1; });
    core::Project* p = m_project;
    const core::Id shotId = m_session->shotId();
    bool pushed = false;
    if (p && frameId == m_rehearsalFrameId && states.size() == m_layerIds.size()) {
        QUndoStack* stack = p->undoStack();
        m_ownPush = true;
        stack->beginMacro(tr("Rehearsal"));
        for (auto it = m_rehearsalLayers.begin(); it != m_rehearsalLayers.end(); ++it)
            if (p->layer(shotId, it.key()))
                stack->push(new core::SetLayerCommand(p, shotId, it.value(), tr("Rehearsal")));
        for (std::size_t i = 0; i < states.size(); ++i) {
            const sim::CanvasState* c = p->canvas(shotId, frameId, m_layerIds[i]);
            if (c && !(*c == states[i])) {
                stack->push(new StrokeCommand(p, shotId, frameId, m_layerIds[i], *c, states[i], tr("Rehearsal")));
                pushed = true;
            }
        }
        stack->endMacro();
        m_ownPush = false;
    }
    m_rehearsalLayers.clear();
    Q_EMIT rehearsalChanged(false);
    return pushed;
}

void SimulationController::discardRehearsalState()
{
    m_rehearsing = false;
    m_rehearsalLayers.clear();
    post([this](std::unique_ptr<core::FrameSimulation>&) {
        if (m_recBuffer && m_recRehearsalMark >= 0) {
            // The rehearsed input never happened: the recording goes back to where it began.
            m_recStepCount = 0;
            QByteArray& b = m_recBuffer->buffer();
            b.truncate(m_recRehearsalMark);
            m_recBuffer->seek(m_recRehearsalMark);
        }
        m_recRehearsalMark = -1;
    });
    Q_EMIT rehearsalChanged(false);
}

void SimulationController::discardRehearsal()
{
    if (!m_rehearsing)
        return;
    flushFinished();
    discardRehearsalState();
    // Back to the document, which still holds the frame as it was when the rehearsal began.
    m_loadedFrameId = m_session->frameId();
    reload();
    // A frame that held still before the rehearsal holds still again (its strokes woke it).
    m_stillFrame = m_stillBeforeRehearsal;
    // The tools and locks stay as the rehearsal left them, but the recording lost what
    // changed them: it says again how they are.
    post([this](std::unique_ptr<core::FrameSimulation>& sim) {
        if (!sim || !m_recWriter)
            return;
        recFlushSteps();
        m_recWriter->writeCommand(core::SessionReplayer::toolState(*sim, m_recLastUs));
    });
}

// --- onion skin ---------------------------------------------------------------------------------

void SimulationController::setOnionSkin(const core::OnionSkinSettings& settings, std::vector<OnionNeighbour> neighbours,
                                        std::array<float, 3> backdrop)
{
    {
        std::lock_guard lock(m_mutex);
        m_onion = settings;
        m_onionFrames = std::move(neighbours);
        m_onionBackdrop = backdrop;
        m_needComposite = true;
    }
    m_wake.notify_all();
}

core::OnionSkinSettings SimulationController::onionSkin() const
{
    std::lock_guard lock(m_mutex);
    return m_onion;
}

} // namespace ug::ui
