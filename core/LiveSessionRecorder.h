#pragma once
// Records what an artist does in the application as a whole session file (File > Record
// Session): every contact, tool and layer command and simulation step in the order the
// live simulation applied them, and every change that reached the simulation from the
// document instead of from a contact (undo and redo, layer edits, frames made, deleted or
// moved, a palette or paper change), written as the commands that make a replay do the same.
//
// The rule that keeps a replay exact: the live FrameSimulation is a mirror of what a replay
// holds. Whenever it is about to re-read the document, capture() it; after, synchronise()
// writes the difference (layer structure and properties, masks, canvases, frame marks,
// settings). A recording starts on the current frame, with its paint, layers, palette and
// brushes in the file; frames made before the recording began are outside it, and
// selecting one ends the recording (stopReason() says so).
//
// Every function runs on the thread that owns the FrameSimulation. The file is written as
// PATH.part and renamed over PATH in one step when the recording ends whole (finish(), or a
// stop for a change it cannot record), after an up for every contact still down (at its last
// sample: the reader refuses a file that ends with a contact down). A recording that could
// not be written keeps its .part and leaves PATH as it was. A crash leaves the .part too, with
// every line written before it; the reader refuses it when its last line was cut short
// (naming the last complete line) or a contact was down at the crash, so it is a record to
// salvage by hand, not a session that replays as it is.
#include "Document.h"

#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <map>
#include <memory>
#include <vector>

class QFile;

namespace ug::input {
class SessionWriter;
struct Contact;
struct SessionCommand;
}

namespace ug::core {

class FrameSimulation;

class LiveSessionRecorder
{
public:
    LiveSessionRecorder();
    ~LiveSessionRecorder();

    struct FrameInfo
    {
        Id id = 0;
        int hold = 1;
        bool isKey = false;
        QString keyLabel;
    };
    // Opens PATH.part, writes the header and the starting state of `sim` (the frame `frame`).
    bool start(const QString& path, const FrameSimulation& sim, const FrameInfo& frame, qint64 timeUs,
               QString* error);
    bool isOpen() const { return bool(m_writer); }
    QString path() const { return m_path; }
    // Why the recording stopped by itself (empty while it runs or after finish()).
    QString stopReason() const { return m_stopReason; }

    void contact(const input::Contact& contact);
    void command(const QString& type, const QJsonObject& args);
    void step(double dt);

    struct Snapshot
    {
        Id shotId = 0, frameId = 0;
        std::vector<Layer> layers;
        std::vector<sim::CanvasState> states;
        ProjectSettings settings;
        int activeLayer = 0;
        bool valid = false;
    };
    Snapshot capture(const FrameSimulation& sim) const;
    // After `sim` re-read the document: `frames` is its shot's frames in order, `frame` the
    // one loaded. False when the change cannot be recorded: the file is then closed.
    bool synchronise(const Snapshot& before, const FrameSimulation& sim, const std::vector<FrameInfo>& frames);
    // Before the live simulation's layer `layer` takes `state` from the document.
    void canvasSet(const FrameSimulation& sim, int layer, const sim::CanvasState& state);
    // A frame made from the live one (its paint as it is now, or blank), just before or
    // after it; `go`: the artist goes on on it. Record before any further step.
    void frameInserted(const FrameSimulation& sim, Id newFrame, bool beforeCurrent, bool blank, bool go);

    // Brings the frames that are not live to the document's paint and marks (`frames`,
    // `canvases` by frame id in layer order), flushes, closes and renames PATH.part to PATH.
    bool finish(const FrameSimulation* sim, const std::vector<FrameInfo>& frames,
                const std::map<Id, std::vector<sim::CanvasState>>& canvases, QString* error);
    // Closes without renaming (the document went away); the .part stays, its contacts ended.
    void abandon();
    // Ends the recording here, for `reason`: the file keeps what came before (renamed). A
    // contact the writer refuses (ContactJson::check()) ends it the same way.
    void end(const QString& reason) { stop(reason); }

private:
    void write(const QString& type, const QJsonObject& args);
    void flushSteps();
    QJsonValue data(const QByteArray& bytes); // base64, or "@parts" after data.part lines
    QJsonObject layerJson(const Layer& layer, int index, const Layer* before);
    void writeCanvases(const FrameSimulation& sim, const std::map<Id, sim::CanvasState>& known);
    void syncMeta(const FrameInfo& frame);
    bool stop(const QString& reason, bool flush = true);
    void endContacts();
    // Closes the file and renames it over m_path; false with why when it keeps the .part.
    bool closeFile(QString* error);
    int indexOf(Id frame) const;

    QString m_path;
    std::unique_ptr<QFile> m_file;
    std::unique_ptr<input::SessionWriter> m_writer;
    QString m_stopReason;
    qint64 m_lastUs = 0;
    int m_stepCount = 0;
    double m_stepDt = 0.0;
    Id m_shotId = 0;
    // What a replay holds: its frames in order, which is current, and per frame the paint
    // by layer id and the marks.
    std::vector<Id> m_frames;
    int m_current = 0;
    std::map<Id, std::map<Id, sim::CanvasState>> m_known;
    std::map<Id, FrameInfo> m_meta;
    std::vector<Id> m_dropped; // recorded frames deleted since (an undo may bring them back)
};

} // namespace ug::core
