#include "Resimulator.h"

#include "CanvasCodec.h"
#include "Project.h"
#include "SessionReplayer.h"
#include "commands/LayerCommands.h"

#include <input/SessionReader.h>
#include <input/SessionWriter.h>

#include <QBuffer>
#include <QJsonArray>
#include <QJsonDocument>

#include <QCoreApplication>
#include <QUndoStack>

#include <cmath>
#include <map>
#include <optional>

namespace ug::core {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::Resimulator", s);
}

bool sameLayer(const Layer& a, const Layer& b)
{
    return a.name == b.name && a.medium == b.medium && a.visible == b.visible && a.locked == b.locked &&
           a.opacity == b.opacity && a.dryingSpeed == b.dryingSpeed && a.permanentlyWet == b.permanentlyWet &&
           a.pigmentSlots == b.pigmentSlots && a.maskEnabled == b.maskEnabled && a.maskInverted == b.maskInverted &&
           a.mask.isNull() == b.mask.isNull() && (a.mask.isNull() || a.mask == b.mask);
}

sim::TiledGrid resampleMask(const sim::TiledGrid& mask, int width, int height)
{
    if (mask.isNull() || (mask.width() == width && mask.height() == height))
        return mask;
    sim::TiledGrid out(width, height, 1);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int sx = std::min(mask.width() - 1, int((x + 0.5) * mask.width() / width));
            const int sy = std::min(mask.height() - 1, int((y + 0.5) * mask.height() / height));
            const float v = mask.at(0, sx, sy);
            if (v != 0.0f)
                out.set(0, x, y, v);
        }
    return out;
}
// A re-run frame's new paint as an undo step. While it is done or undone, what the document
// shows is what the frames' recordings make (isChangingPaint()): nothing to record.
int g_rerunDepth = 0; // GUI thread: undo steps run there
class RerunPaintCommand : public PaintCommand
{
public:
    using PaintCommand::PaintCommand;
    void redo() override
    {
        ++g_rerunDepth;
        PaintCommand::redo();
        --g_rerunDepth;
    }
    void undo() override
    {
        ++g_rerunDepth;
        PaintCommand::undo();
        --g_rerunDepth;
    }
};
} // namespace

bool Resimulator::isChangingPaint()
{
    return g_rerunDepth > 0;
}

namespace {
constexpr const char* kLayerIdsKey = "layer_ids";
constexpr const char* kStaleKey = "stale";
QJsonArray layerIds(const std::vector<Layer>& layers)
{
    QJsonArray ids;
    for (const Layer& l : layers)
        ids.append(double(l.id));
    return ids;
}
} // namespace

input::SessionHeader Resimulator::recordingHeader(const ProjectSettings& settings, Id predecessorId,
                                                  const std::vector<Layer>& layers)
{
    input::SessionHeader header;
    const auto& g = settings.geometry;
    header.canvasWidthMm = g.widthMm;
    header.canvasHeightMm = g.heightMm;
    header.canvasWidthCells = g.width;
    header.canvasHeightCells = g.height;
    header.application = QStringLiteral("Underglass");
    header.settings = {{QStringLiteral("fps"), settings.fps},
                       {QLatin1String(kRecordedAfterKey), double(predecessorId)},
                       {QLatin1String(kLayerIdsKey), layerIds(layers)}};
    return header;
}

QByteArray Resimulator::holdRecording(const ProjectSettings& settings, Id predecessorId,
                                      const std::vector<Layer>& layers)
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    input::SessionWriter writer;
    writer.open(&buffer, recordingHeader(settings, predecessorId, layers));
    writer.close();
    return buffer.data();
}

QByteArray Resimulator::markedStale(const QByteArray& recording)
{
    const qsizetype end = recording.indexOf('\n');
    QJsonObject header = QJsonDocument::fromJson(recording.left(end < 0 ? recording.size() : end)).object();
    if (header.isEmpty())
        return recording;
    QJsonObject settings = header.value(QLatin1String("settings")).toObject();
    settings.insert(QLatin1String(kStaleKey), true);
    header.insert(QStringLiteral("settings"), settings);
    return QJsonDocument(header).toJson(QJsonDocument::Compact) + '\n' +
           (end < 0 ? QByteArray() : recording.mid(end + 1));
}

namespace {
// The frame a recording names as the one it was made on top of; nullopt when it names none
// (recorded before recordings did) or is not a recording.
std::optional<Id> recordedAfter(const QByteArray& recording)
{
    // The header is the first line; the replay reads and checks the whole recording.
    const qsizetype end = recording.indexOf('\n');
    const QJsonObject header =
        QJsonDocument::fromJson(recording.left(end < 0 ? recording.size() : end)).object();
    const QJsonValue after = header.value(QLatin1String("settings"))
                                 .toObject()
                                 .value(QLatin1String(Resimulator::kRecordedAfterKey));
    if (!after.isDouble())
        return std::nullopt;
    return Id(after.toDouble());
}
// A duplicate's recording: the header and nothing else.
bool isHold(const QByteArray& recording)
{
    const qsizetype end = recording.indexOf('\n');
    return end >= 0 && recording.indexOf('\n', end + 1) < 0 && recording.size() == end + 1;
}
} // namespace

std::vector<input::SessionCommand> Resimulator::canvasLoadCommands(int layer, const sim::CanvasState& state,
                                                                   qint64 timeUs)
{
    // Well inside the reader's 4 MiB line, as the session recorder's pieces.
    constexpr qsizetype kPartBytes = qsizetype(3) << 20;
    std::vector<input::SessionCommand> out;
    auto command = [&](const char* type, QJsonObject args) {
        input::SessionCommand c;
        c.timeUs = timeUs;
        c.type = QLatin1String(type);
        c.args = std::move(args);
        out.push_back(std::move(c));
    };
    const QByteArray text = CanvasCodec::encode(state).toBase64();
    QJsonValue data = QString::fromLatin1(text);
    if (text.size() > kPartBytes) {
        for (qsizetype at = 0; at < text.size(); at += kPartBytes)
            command("data.part", {{QStringLiteral("data"), QString::fromLatin1(text.mid(at, kPartBytes))}});
        data = QStringLiteral("@parts");
    }
    command("canvas.load", {{QStringLiteral("layer"), layer}, {QStringLiteral("data"), data}});
    return out;
}

bool Resimulator::reopenRecording(const QByteArray& recording, QIODevice* device,
                                  input::SessionWriter& writer, Reopened* out)
{
    input::SessionHeader header;
    QList<input::SessionEvent> events;
    QString why;
    if (!input::SessionReader::readAll(recording, tr("recorded input"), &header, &events, &why,
                                       input::SessionReader::OpenAtEnd::Allow))
        return false;
    writer.open(device, header);
    Reopened r;
    std::map<quint64, input::Contact> down;
    for (const input::SessionEvent& e : events) {
        if (e.kind == input::SessionEvent::Kind::Contact) {
            writer.writeContact(e.contact);
            r.lastUs = std::max(r.lastUs, e.contact.timeUs);
            if (e.contact.phase == input::ContactPhase::Up)
                down.erase(e.contact.key());
            else
                down[e.contact.key()] = e.contact;
        } else {
            writer.writeCommand(e.command);
            r.lastUs = std::max(r.lastUs, e.command.timeUs);
        }
    }
    for (auto& [key, c] : down) {
        c.phase = input::ContactPhase::Up;
        c.timeUs = r.lastUs;
        r.lifted.push_back(c);
    }
    *out = std::move(r);
    return true;
}

QByteArray Resimulator::withCanvasLoad(const QByteArray& recording, int layer, const sim::CanvasState& state)
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    input::SessionWriter writer;
    Reopened r;
    if (!reopenRecording(recording, &buffer, writer, &r))
        return {};
    for (const input::Contact& up : r.lifted)
        writer.writeContact(up);
    for (const input::SessionCommand& c : canvasLoadCommands(layer, state, r.lastUs))
        writer.writeCommand(c);
    writer.close();
    return buffer.data();
}

bool Resimulator::followsPredecessor(const Shot& shot, int index, QString* why)
{
    const Frame& f = shot.frames[std::size_t(index)];
    if (f.recordedInput.isEmpty()) {
        *why = tr("it has no recorded input (a blank or imported frame)");
        return false;
    }
    {
        const qsizetype end = f.recordedInput.indexOf('\n');
        const QJsonObject settings =
            QJsonDocument::fromJson(f.recordedInput.left(end < 0 ? f.recordedInput.size() : end))
                .object()
                .value(QLatin1String("settings"))
                .toObject();
        if (settings.value(QLatin1String(kStaleKey)).toBool()) {
            *why =
                tr("it was painted on a visit its recording could not follow (while it stood out of place)");
            return false;
        }
        const QJsonValue ids = settings.value(QLatin1String(kLayerIdsKey));
        if (ids.isArray() && ids.toArray() != layerIds(shot.layers)) {
            *why = tr("the shot's layers were added, removed or reordered since it was recorded");
            return false;
        }
    }
    const std::optional<Id> want = recordedAfter(f.recordedInput);
    if (!want)
        return true; // recorded before recordings named their predecessor
    // The frame before it, or, through duplicates of it inserted since (each a hold of the
    // frame before it, so the same paint), the one it was recorded after.
    for (int k = index - 1;; --k) {
        const Id have = k >= 0 ? shot.frames[std::size_t(k)].id : 0;
        if (*want == have)
            return true;
        if (k < 0)
            break;
        const QByteArray& rec = shot.frames[std::size_t(k)].recordedInput;
        const bool stale = QJsonDocument::fromJson(rec.left(rec.indexOf('\n')))
                               .object()
                               .value(QLatin1String("settings"))
                               .toObject()
                               .value(QLatin1String(kStaleKey))
                               .toBool();
        const std::optional<Id> holdOf = isHold(rec) && !stale ? recordedAfter(rec) : std::nullopt;
        if (!holdOf || *holdOf != (k > 0 ? shot.frames[std::size_t(k - 1)].id : 0))
            break;
    }
    *why = tr("it was recorded on top of another frame than the one now before it (frames were moved, "
              "inserted or deleted since)");
    return false;
}

bool Resimulator::replayFrame(const ProjectSettings& settings, std::vector<Layer>& layers,
                              std::vector<sim::CanvasState>& states, const QByteArray& recording, QString* error,
                              sim::Backend backend)
{
    // The simulation refuses what it cannot run (a canvas it cannot make) by throwing: that is
    // this frame's error, not the end of the program (it ran on a worker, or in the CLI).
    try {
        return replayFrameOrThrow(settings, layers, states, recording, error, backend);
    } catch (const std::exception& e) {
        *error = QString::fromUtf8(e.what());
        return false;
    }
}

bool Resimulator::replayFrameOrThrow(const ProjectSettings& settings, std::vector<Layer>& layers,
                                     std::vector<sim::CanvasState>& states, const QByteArray& recording,
                                     QString* error, sim::Backend backend)
{
    if (recording.isEmpty()) {
        *error = tr("it has no recorded input");
        return false;
    }
    input::SessionHeader header;
    QList<input::SessionEvent> events;
    if (!input::SessionReader::readAll(recording, tr("recorded input"), &header, &events, error,
                                       input::SessionReader::OpenAtEnd::Allow))
        return false;
    // A scratch document holding just this frame: the replay runs through the same code as
    // a live session, and the real document is not touched.
    Project scratch;
    Scene scene;
    scene.id = 1;
    Shot shot;
    shot.id = 2;
    shot.layers = layers;
    Frame frame;
    frame.id = 3;
    frame.canvases = states;
    shot.frames.push_back(std::move(frame));
    scene.shots.push_back(std::move(shot));
    std::vector<Scene> scenes;
    scenes.push_back(std::move(scene));
    Id next = 4;
    for (const Layer& l : layers)
        next = std::max(next, l.id + 1);
    scratch.resetDocument(settings, std::move(scenes), next);
    SessionReplayer replayer(scratch, 2, 0, backend);
    replayer.setRecordFrames(false);
    for (const input::SessionEvent& e : events) {
        if (e.kind == input::SessionEvent::Kind::Command) {
            // Structure belongs to the real shot: the recording's frame change only marks its start.
            if (e.command.type == QLatin1String("frame.new") || e.command.type == QLatin1String("frame.select"))
                continue;
            if (e.command.type == QLatin1String("layer.add")) {
                *error = tr("its recording adds a layer, which re-simulation cannot follow");
                return false;
            }
            replayer.onCommand(e.command);
        } else {
            replayer.onContact(e.contact);
        }
        if (replayer.hasError()) {
            *error = replayer.error();
            return false;
        }
    }
    replayer.finish();
    const Shot* s = scratch.shot(2);
    // The replay took the locks the frame was painted under (its tool states); the shot's
    // own are what they are now.
    std::vector<Layer> out = s->layers;
    for (Layer& l : out)
        for (const Layer& in : layers)
            if (in.id == l.id)
                l.locked = in.locked;
    layers = std::move(out);
    states = s->frames.front().canvases;
    return true;
}

Resimulator::Result Resimulator::computeRipple(const ProjectSettings& settings, const Shot& shot, int editedFrame,
                                               Ripple* out, const Progress& progress)
{
    Result r;
    if (editedFrame < 0 || editedFrame >= int(shot.frames.size())) {
        r.error = tr("no frame %1 in that shot").arg(editedFrame + 1);
        return r;
    }
    const int total = int(shot.frames.size()) - editedFrame - 1;
    Ripple ripple;
    ripple.shotId = shot.id;
    ripple.editedFrame = editedFrame;
    ripple.frameIds.push_back(shot.frames[std::size_t(editedFrame)].id);
    ripple.before.push_back(shot.frames[std::size_t(editedFrame)].canvases);
    std::vector<Layer> layers = shot.layers;
    std::vector<sim::CanvasState> states = shot.frames[std::size_t(editedFrame)].canvases;
    for (int k = editedFrame + 1; k < int(shot.frames.size()); ++k) {
        QString err;
        if (!followsPredecessor(shot, k, &err)) {
            // What was not painted from the frame before it cannot be re-run from it: the
            // ripple ends here, and this frame and the ones after it stay as they are.
            if (k == editedFrame + 1) {
                r.error = tr("frame %1: %2").arg(k + 1).arg(err);
                return r;
            }
            r.stoppedAt = k;
            r.stopReason = err;
            break;
        }
        if (!replayFrame(settings, layers, states, shot.frames[std::size_t(k)].recordedInput, &err)) {
            r.error = tr("frame %1: %2").arg(k + 1).arg(err);
            return r;
        }
        ripple.frames.push_back(states);
        ripple.frameIds.push_back(shot.frames[std::size_t(k)].id);
        ripple.before.push_back(shot.frames[std::size_t(k)].canvases);
        ++r.framesDone;
        if (progress && !progress(r.framesDone, total)) {
            r.cancelled = true;
            r.error = tr("cancelled");
            return r; // nothing was written
        }
    }
    ripple.layers = std::move(layers);
    if (out)
        *out = std::move(ripple);
    r.ok = true;
    return r;
}

bool Resimulator::applyRipple(Project& project, const Ripple& ripple)
{
    const Shot* shot = project.shot(ripple.shotId);
    const std::size_t first = std::size_t(ripple.editedFrame);
    if (!shot || ripple.editedFrame < 0 || ripple.layers.size() != shot->layers.size() ||
        ripple.frameIds.size() != ripple.frames.size() + 1 ||
        ripple.before.size() != ripple.frameIds.size() ||
        first + ripple.frameIds.size() > shot->frames.size())
        return false;
    for (std::size_t l = 0; l < shot->layers.size(); ++l)
        if (ripple.layers[l].id != shot->layers[l].id)
            return false;
    // The frames where they were, holding what the replay started from: a frame moved, or
    // paint that landed meanwhile (input that a window-modal dialog does not stop), refuses it.
    for (std::size_t i = 0; i < ripple.frameIds.size(); ++i) {
        const Frame& f = shot->frames[first + i];
        if (f.id != ripple.frameIds[i] || !(f.canvases == ripple.before[i]))
            return false;
    }
    bool changes = false;
    for (std::size_t l = 0; l < ripple.layers.size(); ++l)
        changes = changes || !sameLayer(ripple.layers[l], shot->layers[l]);
    for (std::size_t i = 0; i < ripple.frames.size() && !changes; ++i)
        changes = !(ripple.frames[i] == shot->frames[first + 1 + i].canvases);
    if (!changes)
        return true; // the same paint: nothing to undo either
    const Id shotId = ripple.shotId;
    const int editedFrame = ripple.editedFrame;
    QUndoStack* stack = project.undoStack();
    stack->beginMacro(tr("Re-run forward from frame %1").arg(editedFrame + 1));
    for (std::size_t l = 0; l < ripple.layers.size(); ++l)
        if (!sameLayer(ripple.layers[l], project.shot(shotId)->layers[l]))
            stack->push(new SetLayerCommand(&project, shotId, ripple.layers[l], tr("Layer settings")));
    for (std::size_t i = 0; i < ripple.frames.size(); ++i) {
        const Frame& f = project.shot(shotId)->frames[first + 1 + i];
        for (std::size_t l = 0; l < ripple.frames[i].size(); ++l)
            if (!(ripple.frames[i][l] == f.canvases[l]))
                stack->push(new RerunPaintCommand(&project, shotId, f.id, project.shot(shotId)->layers[l].id,
                                                  f.canvases[l], ripple.frames[i][l], tr("Re-simulate")));
    }
    stack->endMacro();
    return true;
}

Resimulator::Result Resimulator::rippleForward(Project& project, Id shotId, int editedFrame, const Progress& progress)
{
    const Shot* shot = project.shot(shotId);
    if (!shot) {
        Result r;
        r.error = tr("no frame %1 in that shot").arg(editedFrame + 1);
        return r;
    }
    Ripple ripple;
    Result r = computeRipple(project.settings(), *shot, editedFrame, &ripple, progress);
    if (r.ok)
        applyRipple(project, ripple);
    return r;
}

std::unique_ptr<Project> Resimulator::resimulatedShot(const Project& project, Id shotId, double scale, Result* result,
                                                      const Progress& progress, sim::Backend backend)
{
    Result local;
    Result& r = result ? *result : local;
    const Shot* shot = project.shot(shotId);
    if (!shot) {
        r.error = tr("no shot with id %1").arg(shotId);
        return nullptr;
    }
    if (!(scale > 0.0 && scale <= 16.0)) {
        r.error = tr("scale %1 is outside 0..16").arg(scale);
        return nullptr;
    }
    ProjectSettings settings = project.settings();
    if (!Project::scaledGeometry(project.settings().geometry, scale, settings.geometry, &r.error))
        return nullptr;
    std::vector<Layer> layers = shot->layers;
    for (Layer& l : layers)
        l.mask = resampleMask(l.mask, settings.geometry.width, settings.geometry.height);
    const sim::CanvasState blank(settings.geometry.width, settings.geometry.height, settings.pigmentSlotsPerLayer);
    std::vector<sim::CanvasState> states(layers.size(), blank);
    Shot out;
    out.id = shot->id;
    out.name = shot->name;
    out.reference = shot->reference;
    const int total = int(shot->frames.size());
    for (int k = 0; k < total; ++k) {
        const Frame& src = shot->frames[std::size_t(k)];
        QString err;
        if (!followsPredecessor(*shot, k, &err)) {
            r.error = tr("frame %1: %2").arg(k + 1).arg(err);
            return nullptr;
        }
        if (!replayFrame(settings, layers, states, src.recordedInput, &err, backend)) {
            r.error = tr("frame %1: %2").arg(k + 1).arg(err);
            return nullptr;
        }
        Frame f;
        f.id = src.id;
        f.hold = src.hold;
        f.isKey = src.isKey;
        f.keyLabel = src.keyLabel;
        f.recordedInput = src.recordedInput;
        f.canvases = states;
        out.frames.push_back(std::move(f));
        ++r.framesDone;
        if (progress && !progress(r.framesDone, total)) {
            r.cancelled = true;
            r.error = tr("cancelled");
            return nullptr;
        }
    }
    out.layers = layers;
    const ShotRef ref = project.shotRef(shotId);
    Scene scene;
    scene.id = project.scenes()[std::size_t(ref.scene)].id;
    scene.name = project.scenes()[std::size_t(ref.scene)].name;
    scene.shots.push_back(std::move(out));
    std::vector<Scene> scenes;
    scenes.push_back(std::move(scene));
    auto p = std::make_unique<Project>();
    p->resetDocument(settings, std::move(scenes), project.nextId());
    r.ok = true;
    return p;
}

} // namespace ug::core
