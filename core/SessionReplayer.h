#pragma once
// Plays a recorded session (contacts and commands) into a project, headless: the same
// FrameSimulation and undo commands the application uses, so a replay gives the paint the
// artist saw, bit for bit. Also cuts the stream into per-frame recordings: each frame keeps
// the input that turned its predecessor into it (Frame::recordedInput), which is what ripple
// re-simulation and `export --resimulate` replay.
//
// Commands (type {args}):
//   tool.select {tool}            tool.settings {tool, size, pressure_response, load, water,
//   tool.state {active, layer, tools:{key:{...}}}    hardness, strength, pigment}
//   layer.select {index}          layer.add {name, medium}
//   layer.set {index, name, medium, opacity, visible, locked, drying_speed, permanently_wet,
//              mask_enabled, mask_inverted}
//   frame.new {blank, index}  (default: a copy of this frame after it; selects it)
//   frame.select {index}          frame.delete {index}            frame.move {from, to}
//   layer.remove {index}          layer.move {from, to}           layer.add also takes index
//   palette.set {palette:[...]}   paper.set {substrate, seed}
//   frame.key {label}             frame.hold {hold}
//   sim.step {dt, count}          drying.set {speed, paused}      dry.now {layer}
//   undo {}                       redo {}
//   brush.select {index}          brush.presets {presets:[...]}   (as the project file's)
//   brush.keep {on}               brush.reload {}                 brush.clean {}
//   canvas.load {layer, data}     the active frame's canvas of that layer, exactly
//   data.part {data}              base64 pieces of a long payload; a field "@parts" takes them
//   layer.set also takes pigment_slots:[...], mask:data, mask_clear:true
// Header settings: fps, substrate, paper_seed, pigment_slots, layers, media:[...],
//   layer_names:[...], palette:[...], brush_presets:[...], drying_speed, drying_paused
//   (media and layer_names: one entry per layer).
// A setting or argument that is present must have its type (a whole number be whole, in
// range): one that does not is refused, named with its value as written, never replaced by
// a default, rounded or converted out of range.
#include "FrameSimulation.h"

#include <input/SessionHeader.h>
#include <input/SessionSink.h>
#include <input/SessionWriter.h>

#include <QBuffer>
#include <QJsonValue>

#include <memory>

namespace ug::core {

class Project;

class SessionReplayer : public input::SessionSink
{
public:
    // A new project shaped by the session header: its canvas (cells times `scale`, same mm)
    // and settings {fps, substrate, paper_seed, layers, pigment_slots, name}.
    static std::unique_ptr<Project> createProject(const input::SessionHeader& header, double scale, QString* error);

    SessionReplayer(Project& project, Id shotId, int frameIndex, sim::Backend backend = sim::Backend::Cpu,
                    int threads = 0);
    ~SessionReplayer() override;

    // Cut recordings into the frames' recordedInput (on by default).
    void setRecordFrames(bool on) { m_recordFrames = on; }
    void setHeader(const input::SessionHeader& header) { m_header = header; }

    void onContact(const input::Contact& contact) override;
    void onCommand(const input::SessionCommand& command) override;
    // Writes the live paint and the current frame's recording into the document.
    void finish();

    bool hasError() const { return !m_error.isEmpty(); }
    QString error() const { return m_error; }
    int currentFrame() const { return m_frameIndex; }
    Id shotId() const { return m_shotId; }
    FrameSimulation& simulation() { return *m_sim; }

    // The command that restores the whole tool state (recorded at the start of each frame).
    static input::SessionCommand toolState(const FrameSimulation& sim, qint64 timeUs);
    static bool applyToolState(FrameSimulation& sim, const QJsonObject& args, QString* error);

private:
    void commitLive();
    void reloadSimulation();
    void startFrameRecording(qint64 timeUs);
    void storeFrameRecording();
    void record(const input::Contact* contact, const input::SessionCommand* command);
    void fail(const QString& message);
    // The bytes of a data field: base64 text, or "@parts" for the data.part lines before it.
    bool takeData(const QJsonValue& value, QByteArray& out, QString* why);

    Project& m_project;
    Id m_shotId;
    int m_frameIndex;
    std::unique_ptr<FrameSimulation> m_sim;
    input::SessionHeader m_header;
    bool m_recordFrames = true;
    QBuffer m_frameBuffer;
    std::unique_ptr<input::SessionWriter> m_frameWriter;
    QString m_error;
    QByteArray m_pendingData;
    static constexpr qsizetype kMaxPendingData = qsizetype(1) << 30;
};

} // namespace ug::core
