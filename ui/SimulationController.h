#pragma once
// Runs the live simulation of the current frame on a worker thread, so the GUI never waits
// on a step. The GUI posts work (contacts, tool changes, "reload from the document") to a
// queue; the worker owns a core::FrameSimulation, drains the queue, steps at a fixed
// simulation dt paced to real time, composites, applies the OCIO display transform and
// publishes the newest finished image (a shared_ptr swapped under a mutex). When a stroke
// ends the GUI pushes one undo step from its before/after canvases: nothing is
// re-simulated on undo; undo, redo, frame switches and loads reset the worker from the
// document instead.
#include <core/Document.h>
#include <core/LiveSessionRecorder.h>
#include <core/OnionSkin.h>
#include <core/ToolSettings.h>
#include <input/SessionSink.h>

#include <QImage>
#include <QJsonObject>
#include <QMap>
#include <QObject>
#include <QPointer>

class QUndoCommand;
class QUndoStack;

#include <array>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

class QBuffer;
class QOffscreenSurface;

namespace ug::input {
class SessionWriter;
struct SessionCommand;
}

namespace ug::core {
class ColorConfig;
class FrameSimulation;
class Project;
}

namespace ug::ui {

class ProjectSession;

class SimulationController : public QObject, public input::SessionSink
{
    Q_OBJECT
public:
    explicit SimulationController(ProjectSession* session, QObject* parent = nullptr);
    ~SimulationController() override;

    // --- GUI thread ---------------------------------------------------------------------
    void onContact(const input::Contact& contact) override;
    void onCommand(const input::SessionCommand& command) override;

    void setActiveTool(core::ToolId tool);
    core::ToolId activeTool() const { return m_tool; }
    void setToolSettings(core::ToolId tool, const core::ToolSettings& settings);
    // The Brush tool's preset (index into the project's brushes) and its load between strokes.
    void setActiveBrush(int index);
    int activeBrush() const { return m_brushIndex; }
    void setKeepBrushLoad(bool on);
    void reloadBrush();
    void cleanBrush();
    // Dries the active layer of the current frame as one undo step.
    void dryNow();
    // Stops stepping (the canvas keeps showing the last image); contacts still apply.
    void setRunning(bool running);
    bool isRunning() const { return m_running.load(); }
    // Simulated seconds per step; the worker paces steps to real time.
    void setStepDt(double seconds);
    double stepDt() const { return m_stepDt.load(); }
    void setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display, const QString& view);

    // Which simulation backend interaction uses. Auto: the GL one on a hardware GPU, the
    // CPU one on a software renderer (llvmpipe) or when GL 4.3 compute is not there; Gl:
    // the GL one wherever it works (else the CPU one, with the reason). The live paint is
    // committed and the frame reloaded on the new backend, so a switch is refused (false,
    // with a warning) during a stroke or a rehearsal. backendReason() says why the CPU one
    // runs when another was asked for.
    enum class BackendChoice { Auto, Cpu, Gl };
    bool setBackendChoice(BackendChoice choice);
    BackendChoice backendChoice() const { return m_choice; }
    QString backendReason() const;
    static QString choiceKey(BackendChoice c);                  // "auto", "cpu", "gl"
    static bool choiceFromKey(const QString& key, BackendChoice& out);

    // The newest finished display image (RGBA8, one pixel per canvas cell); null before the first.
    std::shared_ptr<const QImage> latestImage() const;
    quint64 imageSerial() const { return m_imageSerial.load(); }
    double stepsPerSecond() const { return m_stepsPerSecond.load(); }
    QString backendName() const;
    bool isStrokeActive() const { return m_strokeActive.load(); }
    // Writes the worker's current states of its frame into the document without an undo
    // step (paint that went on drying after the last stroke is no edit). Waits for the
    // worker; does nothing while a stroke is in flight or while rehearsing. True when the
    // document now holds what the artist sees.
    bool commitLive();
    // The next frame change does not commit: the frame just committed was copied, and
    // what its paint does after that belongs to no frame (FrameOperations, next frame).
    void skipNextLeaveCommit() { m_skipLeaveCommit = true; }
    // A frame one goes to holds still (no step, so it neither dries nor flows, and leaving it
    // leaves it as it was) until the artist paints on it or dries it: looking at frames, or
    // scrubbing through them, changes none. The next frame change arrives on a live frame
    // instead (FrameOperations: a new frame made from this one goes on where it left off).
    void arriveLive() { m_arriveLive = true; }
    // Whether the live frame is holding still (GUI thread).
    bool isHoldingStill() const { return m_stillFrame.load(); }
    // The worker's current states of its frame (waits for the worker).
    std::vector<sim::CanvasState> liveStates(core::Id* frameId = nullptr);

    // Per-frame recording: from now on the live input that shapes `frameId` (contacts,
    // tool and layer commands, the worker's steps) is written as a session into a buffer,
    // stored as the frame's recordedInput when the frame is left, or by storeRecording().
    void startRecording(core::Id shotId, core::Id frameId);
    // A later visit to a frame that has a recording made on the frame now before it: what
    // the visit does is added to that recording (the frame stays re-runnable with it).
    void continueRecording(core::Id shotId, core::Id frameId, const QByteArray& recording);
    void storeRecording(); // writes what was recorded so far into the document
    bool isRecording() const { return m_recordFrameId != 0; }
    core::Id recordingFrameId() const { return m_recordFrameId; }
    // (What undo and redo do to a frame's paint goes into its recording as the canvas they
    // leave: onCanvasChanged, onUndoIndexChanged.)

    // Whole-session recording to a file (File > Record Session): everything the live frame
    // and its successors go through, from now until stopSessionRecording(), replayable by
    // `underglass-cli replay`. False with *error when the file cannot be written.
    bool startSessionRecording(const QString& path, QString* error);
    bool stopSessionRecording(QString* error);
    bool isRecordingSession() const { return m_sessionRecording; }
    QString sessionRecordingPath() const { return m_sessionPath; }

    // FrameOperations: before making a frame from the live one, commit and stop stepping
    // (so the copy and a replay's copy agree); after, say what was made (0: nothing).
    bool commitForNewFrame();
    // `record`: startRecording() of the new frame follows; the steps wait for it too.
    void frameInserted(core::Id frameId, bool beforeCurrent, bool blank, bool go, bool record);

    // Rehearsal: strokes go to the worker but not onto the undo stack; keepRehearsal()
    // pushes one paint step from the rehearsal's start to now, discardRehearsal() goes back.
    void startRehearsal();
    bool keepRehearsal();
    void discardRehearsal();
    bool isRehearsing() const { return m_rehearsing; }

    // Onion skin: neighbour composites (scene-linear, from the onion cache) composed under
    // or over the live image before the display transform; wet states for the overlay.
    struct OnionNeighbour
    {
        std::shared_ptr<const sim::Image> image;
        core::OnionFrame frame;
        std::vector<sim::CanvasState> wet; // the neighbour's canvases when the overlay is on
    };
    void setOnionSkin(const core::OnionSkinSettings& settings, std::vector<OnionNeighbour> neighbours,
                      std::array<float, 3> backdrop);
    core::OnionSkinSettings onionSkin() const;

    // Blocks until the worker has done everything posted so far and delivered finished
    // strokes (tests and shutdown); false on timeout.
    bool waitForIdle(int timeoutMs = 5000);

Q_SIGNALS:
    void imageReady();
    void strokeCommitted();
    void warning(const QString& message);
    void rateChanged(double stepsPerSecond);
    // The live simulation now runs on `backend`; `reason` is why it is not the one asked for.
    void backendChanged(const QString& backend, const QString& reason);
    void rehearsalChanged(bool rehearsing);
    // A contact came down on the live frame (GUI thread): the artist paints.
    void contactStarted();
    // The session recording ended by itself (a change a session cannot hold); the file
    // holds everything up to there.
    void sessionRecordingStopped(const QString& path, const QString& reason);

private:
    void onUndoIndexChanged(int index);
    static void seenUndoCommands(const QUndoStack* stack, std::vector<const QUndoCommand*>& out);
    static void strokeFrames(const QUndoCommand* command, std::vector<std::pair<core::Id, core::Id>>& out);
    void recCanvasLoad(const core::FrameSimulation& sim, int layer, const sim::CanvasState& state); // worker
    std::vector<const QUndoCommand*> m_undoSeen; // the stack's commands at the last index change
    int m_undoIndexSeen = 0;

    using Task = std::function<void(std::unique_ptr<core::FrameSimulation>&)>;
    struct Finished
    {
        core::Id shotId = 0, frameId = 0, layerId = 0;
        sim::CanvasState before, after;
        bool layerChanged = false;
        core::Layer layerAfter;
        QString text;
        // The frame's recording as it stands after this edit (when one is being recorded): stored
        // with the edit, so that an undo that takes the frame away (of its deletion, of the new
        // frame) keeps all of it.
        bool haveRecording = false;
        QByteArray recording;
    };

    void post(Task task);
    void reload();               // whole frame from the document
    void reloadLayers();         // layer properties only (or reload when the layers changed)
    void onProjectChanged(core::Project* project);
    void onCanvasChanged(core::Id shotId, core::Id frameId, core::Id layerId);
    void syncActiveLayer();
    void deliverFinished();
    void run();                  // the worker loop
    void publish(core::FrameSimulation& sim);
    void finishStroke(core::FrameSimulation& sim, QString text);
    // Worker thread: the recording of the live frame.
    void recStart(core::FrameSimulation& sim);
    void recContact(const input::Contact& contact);
    void recCommand(const QString& type, const QJsonObject& args);
    void recStep(double dt);
    void recFlushSteps();
    QByteArray recTake(bool close);
    void storeRecording(bool finish);
    std::vector<core::LiveSessionRecorder::FrameInfo> frameInfos() const; // the current shot's
    void fileSynchronise(const core::LiveSessionRecorder::Snapshot& before, core::FrameSimulation& sim,
                         const std::vector<core::LiveSessionRecorder::FrameInfo>& frames);
    void fileStopped();
    void discardRehearsalState();

    ProjectSession* m_session;
    QPointer<core::Project> m_project;
    core::ToolId m_tool = core::ToolId::Brush;
    int m_brushIndex = 0;
    bool m_keepLoad = false;
    std::vector<core::Id> m_layerIds; // the worker's layers, as last loaded
    core::Id m_loadedShotId = 0, m_loadedFrameId = 0; // the frame last posted to the worker
    float m_recDryingSpeed = -1.f;
    bool m_recDryingPaused = false;
    bool runSync(const std::function<void(std::unique_ptr<core::FrameSimulation>&)>& task);
    // Waits for what was posted so far (the step in progress at most, since the worker runs
    // its tasks before its next step), then hands the strokes it finished to the document.
    void flushFinished();
    QMap<core::Id, core::Layer> m_rehearsalLayers; // layer changes of rehearsed strokes
    bool m_ownPush = false;
    sim::Substrate m_substrate = sim::Substrate::Glass; // of the paper last loaded
    std::uint32_t m_paperSeed = 0;

    std::thread m_thread;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_idle;
    std::deque<Task> m_tasks;
    bool m_busy = false;
    bool m_stop = false;
    bool m_needComposite = true;
    std::unique_ptr<core::FrameSimulation> m_sim; // worker-owned once created
    std::shared_ptr<const QImage> m_image;
    std::vector<Finished> m_finished;
    std::shared_ptr<const core::ColorConfig> m_config;
    QString m_display, m_view;
    QString m_backend;
    QString m_backendReason;                 // under m_mutex
    BackendChoice m_choice = BackendChoice::Cpu;
    bool m_recreateSim = false; // the next reload makes the simulation anew (another backend)
    std::shared_ptr<QOffscreenSurface> m_glSurface; // made on the GUI thread, lent to the worker
    QString m_glSurfaceError;
    // Worker: a FrameSimulation on the chosen backend (falls back to the CPU one).
    std::unique_ptr<core::FrameSimulation> makeSimulation(const core::ProjectSettings& settings, const core::Shot& one,
                                                          BackendChoice choice);

    std::atomic<bool> m_running{true};
    std::atomic<double> m_stepDt{1.0 / 60.0};
    std::atomic<double> m_stepsPerSecond{0.0};
    std::atomic<quint64> m_imageSerial{0};
    std::atomic<bool> m_imageNotifyPending{false};
    std::atomic<bool> m_strokeActive{false};
    // GUI thread: the last contact of each stroke that a recording can hold (onContact).
    std::unordered_map<quint64, input::Contact> m_recordable;
    std::atomic<int> m_pendingDeliveries{0};
    std::atomic<int> m_syncWaiting{0}; // runSync() calls the GUI thread is blocked in

    // Recording (the ids are the GUI's view; the buffer and writer belong to the worker).
    core::Id m_recordShotId = 0, m_recordFrameId = 0;
    core::LiveSessionRecorder m_fileRec; // worker-owned
    bool m_sessionRecording = false;     // GUI's view
    QString m_sessionPath;
    // Steps wait from a new frame's copy until its first state is loaded (and its recording
    // started): no step may fall between what was copied and what a recording says was.
    enum class Hold { None, Pending, UntilLoad, UntilRecording };
    std::atomic<bool> m_holdSteps{false};
    std::atomic<bool> m_stillFrame{false}; // a frame gone to, not painted on since: no steps
    bool m_arriveLive = false;             // GUI: the next arrival is on a live frame
    bool m_stillBeforeRehearsal = false;   // GUI: m_stillFrame when the rehearsal began
    Hold m_hold = Hold::None;   // worker
    core::Id m_holdFrame = 0;   // worker: the frame whose load ends Hold::UntilLoad
    void releaseHold() { m_hold = Hold::None; m_holdSteps = false; }
    std::unique_ptr<QBuffer> m_recBuffer;
    std::unique_ptr<input::SessionWriter> m_recWriter;
    qint64 m_recLastUs = 0;
    double m_recStepDt = 0.0;
    int m_recStepCount = 0;
    qint64 m_recRehearsalMark = -1; // buffer size when the rehearsal began
    // A recording continued on a later visit to its frame (continueRecording): the live times
    // are moved past its last event (the old part may come from another run of the program),
    // and while the visit adds nothing the recording stays the bytes it was.
    qint64 m_liveLastUs = 0;                       // the latest live contact time (worker)
    core::Id m_visitFrameId = 0;                   // GUI: the frame loaded, and its paint when it was
    std::vector<sim::CanvasState> m_visitCanvases; // (to see whether a visit changed it)
    qint64 m_recTimeOffset = 0;
    bool m_recNeedOffset = false;
    QByteArray m_recOriginal;
    qint64 m_recVisitStart = -1; // buffer size once the visit's tool state is written

    bool m_rehearsing = false;
    bool m_skipLeaveCommit = false;
    core::Id m_rehearsalFrameId = 0;

    core::OnionSkinSettings m_onion;           // under m_mutex
    std::vector<OnionNeighbour> m_onionFrames; // under m_mutex
    std::array<float, 3> m_onionBackdrop{1.f, 1.f, 1.f};
};

} // namespace ug::ui
