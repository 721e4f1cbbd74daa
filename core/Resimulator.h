#pragma once
// Re-runs frames from the input that made them (Frame::recordedInput).
//
// Ripple: after an earlier frame is edited, every later frame is replayed, in order, on the
// new state of its predecessor; the result lands as one undo step, or not at all when
// cancelled. Re-simulation: a whole shot replayed from blank, at any resolution (the input
// is in millimetres), for `underglass-cli export --resimulate`.
#include "Document.h"

#include <input/Contact.h>
#include <input/SessionCommand.h>
#include <input/SessionHeader.h>
#include <sim/Stepper.h>

#include <QString>

#include <functional>
#include <memory>
#include <vector>

class QIODevice;

namespace ug::input {
class SessionWriter;
}

namespace ug::core {

class Project;

class Resimulator
{
public:
    struct Result
    {
        bool ok = false;
        bool cancelled = false;
        QString error;
        int framesDone = 0;
        // A ripple stops at the first frame that was not painted from the one before it (no
        // recording, or recorded after another frame): its index, and why. -1 when it ran to
        // the end. The frames before it are re-run; it and the frames after it are kept.
        int stoppedAt = -1;
        QString stopReason;
    };
    // (frames done, frames total); returning false cancels.
    using Progress = std::function<bool(int done, int total)>;

    // Replays one frame's recording onto `states` (one per layer, changed in place) with the
    // shot's `layers` (changed in place: pigment slots, masks, layer settings).
    static bool replayFrame(const ProjectSettings& settings, std::vector<Layer>& layers,
                            std::vector<sim::CanvasState>& states, const QByteArray& recording, QString* error,
                            sim::Backend backend = sim::Backend::Cpu);

    // What a ripple produced, not yet in any document: the shot's layers after the replay
    // and, for each frame after the edited one, its new canvases (one per layer).
    struct Ripple
    {
        Id shotId = 0;
        int editedFrame = -1;
        std::vector<Layer> layers;
        std::vector<std::vector<sim::CanvasState>> frames;
        // What the replay started from, to check that nothing changed meanwhile: the ids of
        // the edited frame and the frames re-run, and their canvases then.
        std::vector<Id> frameIds;
        std::vector<std::vector<sim::CanvasState>> before;
    };

    // True while a re-run's result is put in place or taken back (applyRipple's undo steps):
    // the paint that changes is what the recordings make, not something to record.
    static bool isChangingPaint();

    // The key of a recording's header settings that names the frame (its id) it was recorded
    // on top of: the frame before it when its recording started.
    static constexpr const char* kRecordedAfterKey = "recorded_after_frame";
    // The header a frame's recording starts with, naming its predecessor (0: it is the first)
    // and the shot's layers (their ids, in order: a recording names layers by index).
    static input::SessionHeader recordingHeader(const ProjectSettings& settings, Id predecessorId,
                                                const std::vector<Layer>& layers);
    // The recording of a frame that is a copy of `predecessorId` and nothing more (a
    // duplicated frame): replaying it changes nothing.
    static QByteArray holdRecording(const ProjectSettings& settings, Id predecessorId,
                                    const std::vector<Layer>& layers);
    // `recording` marked as no longer making its frame (it was painted on where the recording
    // could not follow): a re-run stops there instead of replacing that paint.
    static QByteArray markedStale(const QByteArray& recording);
    // The commands that make a replay's layer `layer` hold `state` exactly (canvas.load, with
    // data.part pieces before it when the data is long), at `timeUs`.
    static std::vector<input::SessionCommand> canvasLoadCommands(int layer, const sim::CanvasState& state,
                                                                 qint64 timeUs);
    // A recording to go on: its header and events written again to `writer` (opened here on
    // `device`), the time of its last event, and an "up" for each contact still down at its
    // end (not written: for the caller to lift them if it goes on). False when it cannot be read.
    struct Reopened
    {
        qint64 lastUs = 0;
        std::vector<input::Contact> lifted;
    };
    static bool reopenRecording(const QByteArray& recording, QIODevice* device, input::SessionWriter& writer,
                                Reopened* out);
    // `recording` with, at its end, layer `layer` made to hold `state` (a contact still down
    // there is lifted first). Empty when `recording` cannot be read.
    static QByteArray withCanvasLoad(const QByteArray& recording, int layer, const sim::CanvasState& state);
    // Whether frame `index` of `shot` can be replayed on its predecessor: it has a recording,
    // and that recording was made after the frame now before it. False with the reason.
    static bool followsPredecessor(const Shot& shot, int index, QString* why);

    // Replays frames editedFrame+1 .. last onto the edited frame's state, as one undo step.
    static Result rippleForward(Project& project, Id shotId, int editedFrame, const Progress& progress = {});
    // The replay half of rippleForward, on a snapshot of the shot: touches no document, so
    // it may run on a worker thread. `out` is filled only when the result is ok.
    static Result computeRipple(const ProjectSettings& settings, const Shot& shot, int editedFrame, Ripple* out,
                                const Progress& progress = {});
    // The other half: pushes a computed ripple onto the project's undo stack as one step
    // (nothing when it changes nothing). False (nothing pushed) when the shot no longer has the
    // frames, layers or canvases it was computed from.
    static bool applyRipple(Project& project, const Ripple& ripple);

    // The shot re-simulated from blank at `scale` times its resolution, in a new project
    // holding that shot alone. Null on failure or cancel (see *result).
    // `backend`: the simulation it runs on (the GL one needs a QGuiApplication, on its thread).
    static std::unique_ptr<Project> resimulatedShot(const Project& project, Id shotId, double scale, Result* result,
                                                   const Progress& progress = {}, sim::Backend backend = sim::Backend::Cpu);

private:
    // replayFrame, which catches what this throws (the simulation's refusals) as the frame's error.
    static bool replayFrameOrThrow(const ProjectSettings& settings, std::vector<Layer>& layers,
                                   std::vector<sim::CanvasState>& states, const QByteArray& recording,
                                   QString* error, sim::Backend backend);
};

} // namespace ug::core
