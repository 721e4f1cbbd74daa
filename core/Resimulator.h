#pragma once
// Re-runs frames from the input that made them (Frame::recordedInput).
//
// Ripple: after an earlier frame is edited, every later frame is replayed, in order, on the
// new state of its predecessor; the result lands as one undo step, or not at all when
// cancelled. Re-simulation: a whole shot replayed from blank, at any resolution (the input
// is in millimetres), for `underglass-cli export --resimulate`.
#include "Document.h"

#include <sim/Stepper.h>

#include <QString>

#include <functional>
#include <memory>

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
    };

    // Replays frames editedFrame+1 .. last onto the edited frame's state, as one undo step.
    static Result rippleForward(Project& project, Id shotId, int editedFrame, const Progress& progress = {});
    // The replay half of rippleForward, on a snapshot of the shot: touches no document, so
    // it may run on a worker thread. `out` is filled only when the result is ok.
    static Result computeRipple(const ProjectSettings& settings, const Shot& shot, int editedFrame, Ripple* out,
                                const Progress& progress = {});
    // The other half: pushes a computed ripple onto the project's undo stack as one step.
    // False (nothing pushed) when the shot no longer has the frames or layers it was made for.
    static bool applyRipple(Project& project, const Ripple& ripple);

    // The shot re-simulated from blank at `scale` times its resolution, in a new project
    // holding that shot alone. Null on failure or cancel (see *result).
    // `backend`: the simulation it runs on (the GL one needs a QGuiApplication, on its thread).
    static std::unique_ptr<Project> resimulatedShot(const Project& project, Id shotId, double scale, Result* result,
                                                   const Progress& progress = {}, sim::Backend backend = sim::Backend::Cpu);
};

} // namespace ug::core
