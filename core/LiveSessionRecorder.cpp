#include "LiveSessionRecorder.h"

#include "BrushPresetJson.h"
#include "CanvasCodec.h"
#include "FrameSimulation.h"
#include "Palette.h"
#include "SessionReplayer.h"

#include <input/Contact.h>
#include <input/SessionCommand.h>
#include <input/SessionWriter.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace ug::core {

namespace {

QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::LiveSessionRecorder", s);
}

constexpr qsizetype kPartBytes = qsizetype(3) << 20; // well inside the reader's 4 MiB line

QJsonArray jsonArray(const QByteArray& json)
{
    return QJsonDocument::fromJson(json).array();
}

QJsonArray slotsJson(const std::vector<int>& slots)
{
    QJsonArray a;
    for (int s : slots)
        a.append(s);
    return a;
}

sim::CanvasState blankLike(const sim::CanvasState& s)
{
    return sim::CanvasState(s.width(), s.height(), s.pigmentSlots());
}

} // namespace

LiveSessionRecorder::LiveSessionRecorder() = default;

LiveSessionRecorder::~LiveSessionRecorder()
{
    abandon();
}

bool LiveSessionRecorder::start(const QString& path, const FrameSimulation& sim, const FrameInfo& frame, qint64 timeUs,
                                QString* error)
{
    abandon();
    m_stopReason.clear();
    const ProjectSettings& s = sim.settings();
    input::SessionHeader header;
    header.canvasWidthMm = s.geometry.widthMm;
    header.canvasHeightMm = s.geometry.heightMm;
    header.canvasWidthCells = s.geometry.width;
    header.canvasHeightCells = s.geometry.height;
    header.application = QStringLiteral("Underglass");
    header.created = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    QJsonArray media, names;
    for (int l = 0; l < sim.layerCount(); ++l) {
        media.append(QString::fromLatin1(sim::mediumId(sim.layer(l).medium).data()));
        names.append(sim.layer(l).name);
    }
    header.settings = {{QStringLiteral("name"), s.name},
                       {QStringLiteral("fps"), s.fps},
                       {QStringLiteral("substrate"), QString::fromLatin1(sim::substrateId(s.substrate).data())},
                       {QStringLiteral("paper_seed"), double(s.paperSeed)},
                       {QStringLiteral("pigment_slots"), s.pigmentSlotsPerLayer},
                       {QStringLiteral("layers"), sim.layerCount()},
                       {QStringLiteral("media"), media},
                       {QStringLiteral("layer_names"), names},
                       {QStringLiteral("palette"), jsonArray(Palette::toJson(s.palette))},
                       {QStringLiteral("brush_presets"), jsonArray(brushPresetsToJson(s.brushPresets).toUtf8())},
                       {QStringLiteral("drying_speed"), double(s.dryingSpeed)},
                       {QStringLiteral("drying_paused"), s.dryingPaused}};

    auto file = std::make_unique<QFile>(path + QStringLiteral(".part"));
    if (!file->open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        *error = tr("cannot write '%1': %2").arg(file->fileName(), file->errorString());
        return false;
    }
    auto writer = std::make_unique<input::SessionWriter>();
    if (!writer->open(file.get(), header)) {
        *error = tr("cannot write '%1': %2").arg(file->fileName(), writer->errorString());
        file->remove();
        return false;
    }
    m_path = path;
    m_file = std::move(file);
    m_writer = std::move(writer);
    m_lastUs = timeUs;
    m_stepCount = 0;
    m_shotId = sim.shotId();
    m_frames = {frame.id};
    m_current = 0;
    m_known.clear();
    m_meta.clear();
    m_dropped.clear();
    m_meta[frame.id] = FrameInfo{frame.id, 1, false, {}};

    // The starting state: what the header cannot say about the layers, then the paint.
    for (int l = 0; l < sim.layerCount(); ++l) {
        Layer fresh;
        fresh.name = sim.layer(l).name;
        fresh.medium = sim.layer(l).medium;
        const QJsonObject o = layerJson(sim.layer(l), l, &fresh);
        if (o.size() > 1)
            write(QStringLiteral("layer.set"), o);
    }
    std::map<Id, sim::CanvasState> blank;
    for (int l = 0; l < sim.layerCount(); ++l)
        blank[sim.layer(l).id] = blankLike(sim.state(l));
    writeCanvases(sim, blank);
    syncMeta(frame);
    const input::SessionCommand tools = SessionReplayer::toolState(sim, m_lastUs);
    write(tools.type, tools.args);
    if (!isOpen())
        *error = m_stopReason;
    return isOpen();
}

void LiveSessionRecorder::write(const QString& type, const QJsonObject& args)
{
    if (!m_writer)
        return;
    if (type != QLatin1String("sim.step"))
        flushSteps();
    input::SessionCommand c;
    c.timeUs = m_lastUs;
    c.type = type;
    c.args = args;
    if (!m_writer->writeCommand(c))
        stop(tr("cannot write '%1': %2").arg(m_file->fileName(), m_writer->errorString()), false);
}

void LiveSessionRecorder::flushSteps()
{
    if (!m_writer || m_stepCount == 0)
        return;
    const int count = std::exchange(m_stepCount, 0);
    write(QStringLiteral("sim.step"), {{QStringLiteral("dt"), m_stepDt}, {QStringLiteral("count"), count}});
}

void LiveSessionRecorder::contact(const input::Contact& contact)
{
    if (!m_writer)
        return;
    flushSteps();
    input::Contact c = contact;
    c.timeUs = std::max(c.timeUs, m_lastUs);
    m_lastUs = c.timeUs;
    if (m_writer->writeContact(c))
        return;
    if (m_file->error() != QFileDevice::NoError)
        stop(tr("cannot write '%1': %2").arg(m_file->fileName(), m_writer->errorString()), false);
    else // refused, nothing written: the file is whole up to here
        stop(tr("the recording ended where a contact could not be recorded: %1").arg(m_writer->errorString()),
             false);
}

void LiveSessionRecorder::command(const QString& type, const QJsonObject& args)
{
    write(type, args);
}

void LiveSessionRecorder::step(double dt)
{
    if (!m_writer)
        return;
    if (m_stepCount > 0 && (dt != m_stepDt || m_stepCount >= 100000))
        flushSteps();
    m_stepDt = dt;
    ++m_stepCount;
}

QJsonValue LiveSessionRecorder::data(const QByteArray& bytes)
{
    const QByteArray text = bytes.toBase64();
    if (text.size() <= kPartBytes)
        return QString::fromLatin1(text);
    for (qsizetype at = 0; at < text.size(); at += kPartBytes)
        write(QStringLiteral("data.part"), {{QStringLiteral("data"), QString::fromLatin1(text.mid(at, kPartBytes))}});
    return QStringLiteral("@parts");
}

QJsonObject LiveSessionRecorder::layerJson(const Layer& l, int index, const Layer* b)
{
    QJsonObject o{{QStringLiteral("index"), index}};
    if (!b || l.name != b->name)
        o.insert(QStringLiteral("name"), l.name);
    if (!b || l.medium != b->medium)
        o.insert(QStringLiteral("medium"), QString::fromLatin1(sim::mediumId(l.medium).data()));
    if (!b || l.opacity != b->opacity)
        o.insert(QStringLiteral("opacity"), double(l.opacity));
    if (!b || l.dryingSpeed != b->dryingSpeed)
        o.insert(QStringLiteral("drying_speed"), double(l.dryingSpeed));
    for (auto [key, field] : {std::pair{"visible", &Layer::visible}, {"locked", &Layer::locked},
                              {"permanently_wet", &Layer::permanentlyWet}, {"mask_enabled", &Layer::maskEnabled},
                              {"mask_inverted", &Layer::maskInverted}})
        if (!b || l.*field != b->*field)
            o.insert(QLatin1String(key), l.*field);
    if (!b || l.pigmentSlots != b->pigmentSlots)
        o.insert(QStringLiteral("pigment_slots"), slotsJson(l.pigmentSlots));
    if (!b || !(l.mask == b->mask)) {
        if (l.mask.isNull()) {
            if (b && !b->mask.isNull())
                o.insert(QStringLiteral("mask_clear"), true);
        } else {
            o.insert(QStringLiteral("mask"), data(CanvasCodec::encode(l.mask)));
        }
    }
    return o;
}

void LiveSessionRecorder::writeCanvases(const FrameSimulation& sim, const std::map<Id, sim::CanvasState>& known)
{
    for (int l = 0; l < sim.layerCount(); ++l) {
        const sim::CanvasState now = sim.state(l);
        const auto it = known.find(sim.layer(l).id);
        const bool same = it != known.end() ? it->second == now : now == blankLike(now);
        if (!same)
            write(QStringLiteral("canvas.load"),
                  {{QStringLiteral("layer"), l}, {QStringLiteral("data"), data(CanvasCodec::encode(now))}});
    }
}

void LiveSessionRecorder::syncMeta(const FrameInfo& f)
{
    FrameInfo& m = m_meta[f.id];
    if (f.isKey != m.isKey || f.keyLabel != m.keyLabel)
        write(QStringLiteral("frame.key"), {{QStringLiteral("key"), f.isKey}, {QStringLiteral("label"), f.keyLabel}});
    if (f.hold != m.hold)
        write(QStringLiteral("frame.hold"), {{QStringLiteral("hold"), f.hold}});
    m = f;
}

int LiveSessionRecorder::indexOf(Id frame) const
{
    const auto it = std::find(m_frames.begin(), m_frames.end(), frame);
    return it == m_frames.end() ? -1 : int(it - m_frames.begin());
}

LiveSessionRecorder::Snapshot LiveSessionRecorder::capture(const FrameSimulation& sim) const
{
    Snapshot s;
    if (!m_writer)
        return s;
    s.shotId = sim.shotId();
    s.frameId = sim.frameId();
    for (int l = 0; l < sim.layerCount(); ++l)
        s.layers.push_back(sim.layer(l));
    s.states = sim.states();
    s.settings = sim.settings();
    s.activeLayer = sim.activeLayer();
    s.valid = true;
    return s;
}

bool LiveSessionRecorder::synchronise(const Snapshot& before, const FrameSimulation& sim,
                                      const std::vector<FrameInfo>& frames)
{
    if (!m_writer || !before.valid)
        return true;
    if (sim.shotId() != m_shotId)
        return stop(tr("the recording ended where another shot was opened: a session records one shot"));

    // The live paint is what the replay holds in its current frame; it commits it there
    // before any frame changes.
    if (m_current < int(m_frames.size()) && before.frameId == m_frames[std::size_t(m_current)])
        for (std::size_t l = 0; l < before.layers.size(); ++l)
            m_known[before.frameId][before.layers[l].id] = before.states[l];

    // Frames deleted and moved in the document, in the replay's terms.
    std::vector<Id> order;
    for (const FrameInfo& f : frames)
        if (indexOf(f.id) >= 0)
            order.push_back(f.id);
    for (int i = int(m_frames.size()) - 1; i >= 0; --i) {
        const Id id = m_frames[std::size_t(i)];
        if (std::find(order.begin(), order.end(), id) != order.end())
            continue;
        if (m_frames.size() < 2)
            return stop(tr("the recording ended where its last frame was deleted"));
        write(QStringLiteral("frame.delete"), {{QStringLiteral("index"), i}});
        m_dropped.push_back(id);
        m_frames.erase(m_frames.begin() + i);
        m_known.erase(id);
        if (i < m_current)
            --m_current;
        m_current = std::clamp(m_current, 0, int(m_frames.size()) - 1);
    }
    for (int p = 0; p < int(order.size()); ++p) {
        if (m_frames[std::size_t(p)] == order[std::size_t(p)])
            continue;
        const int from = indexOf(order[std::size_t(p)]);
        const Id current = m_frames[std::size_t(m_current)];
        write(QStringLiteral("frame.move"), {{QStringLiteral("from"), from}, {QStringLiteral("to"), p}});
        const Id moved = m_frames[std::size_t(from)];
        m_frames.erase(m_frames.begin() + from);
        m_frames.insert(m_frames.begin() + p, moved);
        m_current = indexOf(current);
    }

    // The frame now live.
    const int idx = indexOf(sim.frameId());
    if (idx < 0) {
        int docIndex = 0;
        for (std::size_t i = 0; i < frames.size(); ++i)
            if (frames[i].id == sim.frameId())
                docIndex = int(i);
        if (std::find(m_dropped.begin(), m_dropped.end(), sim.frameId()) != m_dropped.end())
            return stop(tr("the recording ended at frame %1, a frame it had deleted that came back (undo or redo)").arg(docIndex + 1));
        return stop(tr("the recording ended at frame %1, which was made before the recording began").arg(docIndex + 1));
    }
    if (idx != m_current) {
        write(QStringLiteral("frame.select"), {{QStringLiteral("index"), idx}});
        m_current = idx;
    }
    const Id frameId = sim.frameId();

    // Settings the replay must follow (paper first: it reloads the frame).
    const ProjectSettings& a = sim.settings();
    const ProjectSettings& b = before.settings;
    if (a.substrate != b.substrate || a.paperSeed != b.paperSeed)
        write(QStringLiteral("paper.set"), {{QStringLiteral("substrate"), QString::fromLatin1(sim::substrateId(a.substrate).data())},
                                            {QStringLiteral("seed"), double(a.paperSeed)}});
    if (a.palette != b.palette)
        write(QStringLiteral("palette.set"), {{QStringLiteral("palette"), jsonArray(Palette::toJson(a.palette))}});
    if (a.brushPresets != b.brushPresets)
        write(QStringLiteral("brush.presets"),
              {{QStringLiteral("presets"), jsonArray(brushPresetsToJson(a.brushPresets).toUtf8())}});
    if (a.dryingSpeed != b.dryingSpeed || a.dryingPaused != b.dryingPaused)
        write(QStringLiteral("drying.set"),
              {{QStringLiteral("speed"), double(a.dryingSpeed)}, {QStringLiteral("paused"), a.dryingPaused}});

    // Layer structure: removed, added, moved, then each one's properties.
    std::vector<Layer> replay = before.layers;
    bool structure = false;
    for (int i = int(replay.size()) - 1; i >= 0; --i) {
        bool kept = false;
        for (int l = 0; l < sim.layerCount(); ++l)
            kept = kept || sim.layer(l).id == replay[std::size_t(i)].id;
        if (kept)
            continue;
        if (replay.size() < 2)
            return stop(tr("the recording ended where every layer was replaced"));
        write(QStringLiteral("layer.remove"), {{QStringLiteral("index"), i}});
        replay.erase(replay.begin() + i);
        structure = true;
    }
    for (int p = 0; p < sim.layerCount(); ++p) {
        const Layer& want = sim.layer(p);
        auto it = std::find_if(replay.begin(), replay.end(), [&](const Layer& l) { return l.id == want.id; });
        if (it == replay.end()) {
            write(QStringLiteral("layer.add"), {{QStringLiteral("index"), p},
                                                {QStringLiteral("name"), want.name},
                                                {QStringLiteral("medium"), QString::fromLatin1(sim::mediumId(want.medium).data())}});
            Layer fresh;
            fresh.id = want.id;
            fresh.name = want.name;
            fresh.medium = want.medium;
            replay.insert(replay.begin() + p, fresh);
            // The replay's new layer is blank in every frame.
            for (auto& [frame, known] : m_known)
                known.erase(want.id);
            structure = true;
        } else if (int(it - replay.begin()) != p) {
            const int from = int(it - replay.begin());
            write(QStringLiteral("layer.move"), {{QStringLiteral("from"), from}, {QStringLiteral("to"), p}});
            Layer moved = *it;
            replay.erase(it);
            replay.insert(replay.begin() + p, moved);
            structure = true;
        }
    }
    for (int p = 0; p < sim.layerCount(); ++p) {
        const QJsonObject o = layerJson(sim.layer(p), p, &replay[std::size_t(p)]);
        if (o.size() > 1)
            write(QStringLiteral("layer.set"), o);
    }
    if (structure || sim.activeLayer() != before.activeLayer)
        write(QStringLiteral("layer.select"), {{QStringLiteral("index"), sim.activeLayer()}});

    // The paint, where the document's differs from the replay's.
    writeCanvases(sim, m_known[frameId]);
    m_known.erase(frameId); // live again: the simulation is the record
    for (const FrameInfo& f : frames)
        if (f.id == frameId)
            syncMeta(f);
    return isOpen();
}

void LiveSessionRecorder::canvasSet(const FrameSimulation& sim, int layer, const sim::CanvasState& state)
{
    if (!m_writer || m_current >= int(m_frames.size()) || sim.frameId() != m_frames[std::size_t(m_current)])
        return;
    if (!(sim.state(layer) == state))
        write(QStringLiteral("canvas.load"),
              {{QStringLiteral("layer"), layer}, {QStringLiteral("data"), data(CanvasCodec::encode(state))}});
}

void LiveSessionRecorder::frameInserted(const FrameSimulation& sim, Id newFrame, bool beforeCurrent, bool blank, bool go)
{
    if (!m_writer || newFrame == 0 || indexOf(sim.frameId()) != m_current)
        return;
    const int before = m_current;
    const int at = beforeCurrent ? m_current : m_current + 1;
    write(QStringLiteral("frame.new"), {{QStringLiteral("blank"), blank}, {QStringLiteral("index"), at}});
    auto& old = m_known[sim.frameId()];
    auto& made = m_known[newFrame];
    for (int l = 0; l < sim.layerCount(); ++l) {
        const sim::CanvasState s = sim.state(l);
        old[sim.layer(l).id] = s;
        made[sim.layer(l).id] = blank ? blankLike(s) : s;
    }
    m_frames.insert(m_frames.begin() + at, newFrame);
    m_meta[newFrame] = FrameInfo{newFrame, 1, false, {}};
    m_current = at;
    if (!go) {
        const int back = before + (at <= before ? 1 : 0);
        write(QStringLiteral("frame.select"), {{QStringLiteral("index"), back}});
        m_current = back;
        m_known.erase(sim.frameId()); // the live frame again
    }
}

bool LiveSessionRecorder::finish(const FrameSimulation* sim, const std::vector<FrameInfo>& frames,
                                 const std::map<Id, std::vector<sim::CanvasState>>& canvases, QString* error)
{
    if (!m_writer) {
        if (error && !m_stopReason.isEmpty())
            *error = m_stopReason;
        return m_stopReason.isEmpty();
    }
    // Frames left since their last visit in a state other than the document's (a rehearsal
    // dropped on leaving, an undo on another frame): visit them and set their paint and marks.
    const int live = m_current;
    bool moved = false;
    if (sim) {
        for (int i = 0; i < int(m_frames.size()); ++i) {
            const Id id = m_frames[std::size_t(i)];
            if (i == live)
                continue;
            const auto doc = canvases.find(id);
            const auto meta = std::find_if(frames.begin(), frames.end(), [&](const FrameInfo& f) { return f.id == id; });
            if (doc == canvases.end() || meta == frames.end() || int(doc->second.size()) != sim->layerCount())
                continue;
            const auto& known = m_known[id];
            std::vector<int> differ;
            for (int l = 0; l < sim->layerCount(); ++l) {
                const auto it = known.find(sim->layer(l).id);
                const sim::CanvasState& want = doc->second[std::size_t(l)];
                if (!(it != known.end() ? it->second == want : want == blankLike(want)))
                    differ.push_back(l);
            }
            const FrameInfo& had = m_meta[id];
            const bool metaDiffers = had.hold != meta->hold || had.isKey != meta->isKey || had.keyLabel != meta->keyLabel;
            if (differ.empty() && !metaDiffers)
                continue;
            write(QStringLiteral("frame.select"), {{QStringLiteral("index"), i}});
            moved = true;
            for (int l : differ)
                write(QStringLiteral("canvas.load"), {{QStringLiteral("layer"), l},
                                                      {QStringLiteral("data"), data(CanvasCodec::encode(doc->second[std::size_t(l)]))}});
            syncMeta(*meta);
        }
        if (moved)
            write(QStringLiteral("frame.select"), {{QStringLiteral("index"), live}});
    }
    flushSteps();
    QString why;
    if (!closeFile(&why)) {
        if (error)
            *error = why;
        return false;
    }
    return true;
}

void LiveSessionRecorder::endContacts()
{
    // A contact still down gets its up where it was last recorded: the reader refuses a file
    // that ends with a contact down, and a replay ends the stroke where the recording does.
    for (input::Contact c : m_writer->downContacts()) {
        c.phase = input::ContactPhase::Up;
        c.timeUs = m_lastUs;
        if (!m_writer->writeContact(c))
            return; // a write error: closeFile() keeps the .part
    }
}

bool LiveSessionRecorder::closeFile(QString* error)
{
    endContacts();
    m_writer->close();
    m_writer.reset();
    m_file->flush();
    m_file->close();
    const bool written = m_file->error() == QFileDevice::NoError;
    const QString part = m_file->fileName();
    m_file.reset();
    if (!written) {
        *error =
            tr("the recording could not be written: it is cut short in '%1', and '%2' was left as it was")
                .arg(part, m_path);
        return false;
    }
    // Over the old file in one step: PATH is the old recording or the new one, never neither.
    std::error_code ec;
    std::filesystem::rename(std::filesystem::path(part.toStdU16String()),
                            std::filesystem::path(m_path.toStdU16String()), ec);
    if (ec) {
        *error = tr("cannot rename '%1' to '%2' (%3); the recording is in the first")
                     .arg(part, m_path, QString::fromLocal8Bit(ec.message()));
        return false;
    }
    return true;
}

bool LiveSessionRecorder::stop(const QString& reason, bool flush)
{
    if (!m_writer)
        return false;
    if (flush)
        flushSteps(); // what happened before the change that cannot be recorded
    if (!m_writer)
        return false;
    m_stopReason = reason;
    m_stepCount = 0;
    QString why;
    if (!closeFile(&why))
        m_stopReason = tr("%1 (%2)").arg(reason, why);
    return false;
}

void LiveSessionRecorder::abandon()
{
    if (!m_writer)
        return;
    flushSteps();
    endContacts();
    m_writer->close();
    m_writer.reset();
    m_file->close();
    m_file.reset();
}

} // namespace ug::core
