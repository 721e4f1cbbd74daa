#include "SessionReplayer.h"

#include "BrushPresetJson.h"
#include "CanvasCodec.h"
#include "Palette.h"
#include "Project.h"
#include "commands/FrameCommands.h"
#include "commands/LayerCommands.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QUndoStack>

#include <cmath>

namespace ug::core {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::SessionReplayer", s);
}

QJsonObject settingsToJson(const ToolSettings& s)
{
    return {{QStringLiteral("size"), s.sizeMm},
            {QStringLiteral("pressure_response"), s.pressureResponse},
            {QStringLiteral("load"), s.load},
            {QStringLiteral("water"), s.water},
            {QStringLiteral("hardness"), s.hardness},
            {QStringLiteral("strength"), s.strength},
            {QStringLiteral("pigment"), s.pigment}};
}

// Unset fields keep their current values; a field of the wrong type is refused (`why` names it).
ToolSettings settingsFromJson(const QJsonObject& o, ToolSettings s, QString& why)
{
    auto num = [&](const char* key, double& dst) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return;
        if (v.isDouble())
            dst = v.toDouble();
        else if (why.isEmpty())
            why = tr("tool setting '%1' is not a number").arg(QLatin1String(key));
    };
    num("size", s.sizeMm);
    num("pressure_response", s.pressureResponse);
    num("load", s.load);
    num("water", s.water);
    num("hardness", s.hardness);
    num("strength", s.strength);
    if (const QJsonValue v = o.value(QStringLiteral("pigment")); !v.isUndefined()) {
        if (v.isDouble() && v.toDouble() == std::floor(v.toDouble()) && std::abs(v.toDouble()) < 1e9)
            s.pigment = v.toInt(-1);
        else if (why.isEmpty())
            why = tr("tool setting 'pigment' is not a whole number");
    }
    if (why.isEmpty())
        why = s.validate();
    return s;
}
} // namespace

bool SessionReplayer::takeData(const QJsonValue& value, QByteArray& out, QString* why)
{
    if (!value.isString()) {
        *why = tr("the data is not text");
        return false;
    }
    QByteArray text;
    if (value.toString() == QLatin1String("@parts")) {
        text = std::exchange(m_pendingData, {});
        if (text.isEmpty()) {
            *why = tr("'@parts' with no data.part before it");
            return false;
        }
    } else {
        text = value.toString().toLatin1();
    }
    const auto r = QByteArray::fromBase64Encoding(text, QByteArray::AbortOnBase64DecodingErrors);
    if (!r) {
        *why = tr("the data is not base64");
        return false;
    }
    out = *r;
    return true;
}

std::unique_ptr<Project> SessionReplayer::createProject(const input::SessionHeader& header, double scale, QString* error)
{
    const QJsonObject st = header.settings;
    // A setting that is present must have its type (and whole numbers be whole): a mistyped one
    // is refused, not replaced by its default.
    QString bad;
    auto has = [&](const char* key) { return st.contains(QLatin1String(key)); };
    auto text = [&](const char* key, const QString& fallback) {
        const QJsonValue v = st.value(QLatin1String(key));
        if (v.isUndefined())
            return fallback;
        if (!v.isString() && bad.isEmpty())
            bad = tr("the session's setting '%1' is not text").arg(QLatin1String(key));
        return v.toString(fallback);
    };
    auto number = [&](const char* key, double fallback) {
        const QJsonValue v = st.value(QLatin1String(key));
        if (v.isUndefined())
            return fallback;
        if (!v.isDouble() && bad.isEmpty())
            bad = tr("the session's setting '%1' is not a number").arg(QLatin1String(key));
        return v.toDouble(fallback);
    };
    // (The fallback where the value is refused: a number out of range is never converted.)
    auto whole = [&](const char* key, double fallback, double lo, double hi) {
        const double v = number(key, fallback);
        if (v == std::floor(v) && v >= lo && v <= hi)
            return v;
        if (bad.isEmpty())
            bad = tr("the session's setting '%1' is %2, not a whole number in %3..%4")
                      .arg(QLatin1String(key))
                      .arg(v)
                      .arg(lo, 0, 'f', 0)
                      .arg(hi, 0, 'f', 0);
        return fallback;
    };
    ProjectSettings s;
    s.name = text("name", QStringLiteral("session"));
    s.fps = number("fps", 24.0);
    if (bad.isEmpty() && !(s.fps >= 0.001 && s.fps <= 1000.0))
        bad = tr("the session's frame rate %1 is outside 0.001..1000").arg(s.fps);
    const QString substrateId = text("substrate", QStringLiteral("glass"));
    s.paperSeed = std::uint32_t(whole("paper_seed", 1, 0, 4294967295.0));
    s.pigmentSlotsPerLayer = int(whole("pigment_slots", 4, 0, sim::kMaxPigmentSlots));
    const int layers = int(whole("layers", 1, 1, 256));
    if (has("drying_paused") && !st.value(QStringLiteral("drying_paused")).isBool() && bad.isEmpty())
        bad = tr("the session's setting 'drying_paused' is not true or false");
    for (const char* key : {"media", "layer_names", "palette", "brush_presets"})
        if (has(key) && !st.value(QLatin1String(key)).isArray() && bad.isEmpty())
            bad = tr("the session's setting '%1' is not a list").arg(QLatin1String(key));
    for (const char* key : {"media", "layer_names"})
        for (const QJsonValue& v : st.value(QLatin1String(key)).toArray())
            if (!v.isString() && bad.isEmpty())
                bad =
                    tr("the session's setting '%1' holds an entry that is not text").arg(QLatin1String(key));
    if (!bad.isEmpty()) {
        *error = bad;
        return nullptr;
    }
    if (!(scale > 0.0 && scale <= 16.0)) {
        *error = tr("scale %1 is outside 0..16").arg(scale);
        return nullptr;
    }
    s.geometry = {int(std::lround(header.canvasWidthCells * scale)), int(std::lround(header.canvasHeightCells * scale)),
                  header.canvasWidthMm, header.canvasHeightMm};
    const auto substrate = sim::substrateFromId(substrateId.toStdString());
    if (!substrate) {
        *error = tr("the session's substrate '%1' is unknown").arg(substrateId);
        return nullptr;
    }
    s.substrate = *substrate;
    s.palette = Palette::defaultPalette();
    if (st.contains(QStringLiteral("palette"))) {
        QString why;
        const QByteArray json = QJsonDocument(st.value(QStringLiteral("palette")).toArray()).toJson(QJsonDocument::Compact);
        if (!st.value(QStringLiteral("palette")).isArray() || !Palette::fromJson(json, s.palette, why)) {
            *error = tr("the session's palette is not valid: %1").arg(why.isEmpty() ? tr("not an array") : why);
            return nullptr;
        }
    }
    if (st.contains(QStringLiteral("brush_presets"))) {
        QString why;
        const QByteArray json = QJsonDocument(st.value(QStringLiteral("brush_presets")).toArray()).toJson(QJsonDocument::Compact);
        if (!st.value(QStringLiteral("brush_presets")).isArray() || !brushPresetsFromJson(QString::fromUtf8(json), s.brushPresets, &why)) {
            *error = tr("the session's brush presets are not valid: %1").arg(why.isEmpty() ? tr("not an array") : why);
            return nullptr;
        }
    }
    if (st.contains(QStringLiteral("drying_speed"))) {
        if (!st.value(QStringLiteral("drying_speed")).isDouble()) {
            *error = tr("the session's setting '%1' is not a number").arg(QStringLiteral("drying_speed"));
            return nullptr;
        }
        s.dryingSpeed = float(st.value(QStringLiteral("drying_speed")).toDouble(-1));
        if (!(s.dryingSpeed >= 0.0f && s.dryingSpeed <= 100.0f)) {
            *error = tr("the session's drying speed %1 is outside 0..100").arg(s.dryingSpeed);
            return nullptr;
        }
    }
    s.dryingPaused = st.value(QStringLiteral("drying_paused")).toBool(false);
    try {
        auto p = Project::create(s, 1, 1, 1, layers);
        const QJsonArray media = st.value(QStringLiteral("media")).toArray();
        const QJsonArray names = st.value(QStringLiteral("layer_names")).toArray();
        Shot shot = p->scenes().front().shots.front();
        for (int i = 0; i < names.size() && i < layers; ++i) {
            Layer l = shot.layers[std::size_t(i)];
            l.name = names[i].toString(l.name);
            p->setLayer(shot.id, l);
            shot.layers[std::size_t(i)] = l;
        }
        for (int i = 0; i < media.size() && i < layers; ++i) {
            const auto m = sim::mediumFromId(media[i].toString().toStdString());
            if (!m) {
                *error = tr("the session's layer %1 has unknown medium '%2'").arg(i + 1).arg(media[i].toString());
                return nullptr;
            }
            Layer l = shot.layers[std::size_t(i)];
            l.medium = *m;
            p->setLayer(shot.id, l);
        }
        p->undoStack()->clear();
        return p;
    } catch (const std::exception& e) {
        *error = tr("the session's canvas cannot be made: %1").arg(QString::fromUtf8(e.what()));
        return nullptr;
    }
}

SessionReplayer::SessionReplayer(Project& project, Id shotId, int frameIndex, sim::Backend backend, int threads)
    : m_project(project), m_shotId(shotId), m_frameIndex(frameIndex)
{
    const Shot* shot = project.shot(shotId);
    if (!shot)
        throw std::invalid_argument("no shot with id " + std::to_string(shotId));
    m_sim = std::make_unique<FrameSimulation>(project.settings(), *shot, frameIndex, backend, threads);
    m_header.canvasWidthMm = project.settings().geometry.widthMm;
    m_header.canvasHeightMm = project.settings().geometry.heightMm;
    m_header.canvasWidthCells = project.settings().geometry.width;
    m_header.canvasHeightCells = project.settings().geometry.height;
    m_header.application = QStringLiteral("Underglass");
}

SessionReplayer::~SessionReplayer() = default;

void SessionReplayer::fail(const QString& message)
{
    if (m_error.isEmpty())
        m_error = message;
}

input::SessionCommand SessionReplayer::toolState(const FrameSimulation& sim, qint64 timeUs)
{
    QJsonObject tools;
    for (int i = 0; i < kToolCount; ++i)
        tools[QLatin1String(toolKey(ToolId(i)))] = settingsToJson(sim.tools().settings(ToolId(i)));
    input::SessionCommand c;
    c.timeUs = timeUs;
    c.type = QStringLiteral("tool.state");
    c.args = {{QStringLiteral("active"), QLatin1String(toolKey(sim.tools().activeTool()))},
              {QStringLiteral("layer"), sim.activeLayer()},
              {QStringLiteral("brush"), sim.tools().activeBrush()},
              {QStringLiteral("keep_load"), sim.tools().keepBrushLoad()},
              {QStringLiteral("clean_next"), sim.tools().cleanNext()},
              {QStringLiteral("tools"), tools}};
    if (const auto& carried = sim.tools().carriedLoad()) {
        QJsonArray pigment;
        for (double p : carried->pigments())
            pigment.append(p);
        c.args.insert(QStringLiteral("carried"), QJsonObject{{QStringLiteral("capacity"), carried->capacity()},
                                                             {QStringLiteral("water"), carried->water()},
                                                             {QStringLiteral("pigment"), pigment}});
    }
    return c;
}

bool SessionReplayer::applyToolState(FrameSimulation& sim, const QJsonObject& args, QString* error)
{
    ToolId active;
    if (!toolFromKey(args.value(QStringLiteral("active")).toString(), active)) {
        *error = tr("tool.state names unknown tool '%1'").arg(args.value(QStringLiteral("active")).toString());
        return false;
    }
    const QJsonObject tools = args.value(QStringLiteral("tools")).toObject();
    for (auto it = tools.begin(); it != tools.end(); ++it) {
        ToolId t;
        if (!toolFromKey(it.key(), t)) {
            *error = tr("tool.state names unknown tool '%1'").arg(it.key());
            return false;
        }
        if (!it.value().isObject()) {
            *error = tr("tool.state: the settings of tool '%1' are not an object").arg(it.key());
            return false;
        }
        QString bad;
        const ToolSettings s = settingsFromJson(it.value().toObject(), sim.tools().settings(t), bad);
        if (!bad.isEmpty()) {
            *error = bad;
            return false;
        }
        sim.tools().setSettings(t, s);
    }
    sim.tools().setActiveTool(active);
    if (args.contains(QStringLiteral("brush"))) {
        const int brush = args.value(QStringLiteral("brush")).toInt(-1);
        // No presets: the built-in round, index 0.
        if (brush < 0 || brush >= std::max(1, int(sim.tools().brushPresets().size()))) {
            *error = tr("tool.state selects brush %1 of %2").arg(brush + 1).arg(sim.tools().brushPresets().size());
            return false;
        }
        sim.tools().setActiveBrush(brush);
    }
    sim.tools().setKeepBrushLoad(args.value(QStringLiteral("keep_load")).toBool(false));
    std::optional<sim::brush::BrushLoad> carried;
    if (args.contains(QStringLiteral("carried"))) {
        const QJsonObject o = args.value(QStringLiteral("carried")).toObject();
        const QJsonArray pigment = o.value(QStringLiteral("pigment")).toArray();
        std::array<double, sim::kMaxPigmentSlots> amounts{};
        bool ok = pigment.size() == sim::kMaxPigmentSlots;
        for (int k = 0; ok && k < sim::kMaxPigmentSlots; ++k) {
            ok = pigment[k].isDouble();
            amounts[std::size_t(k)] = pigment[k].toDouble();
        }
        try {
            carried.emplace(o.value(QStringLiteral("capacity")).toDouble(-1));
            ok = ok && carried->restore(o.value(QStringLiteral("water")).toDouble(-1), amounts);
        } catch (const std::invalid_argument&) {
            ok = false;
        }
        if (!ok) {
            *error = tr("tool.state: the brush's carried load is not valid");
            return false;
        }
    }
    const int layer = args.value(QStringLiteral("layer")).toInt(0);
    if (layer < 0 || layer >= sim.layerCount()) {
        *error = tr("tool.state selects layer %1 of %2").arg(layer + 1).arg(sim.layerCount());
        return false;
    }
    sim.setActiveLayer(layer);
    sim.tools().setCarried(carried, args.value(QStringLiteral("clean_next")).toBool(false)); // after: a layer change drops it
    return true;
}

void SessionReplayer::startFrameRecording(qint64 timeUs)
{
    if (!m_recordFrames)
        return;
    m_frameBuffer.close();
    m_frameBuffer.setData(QByteArray());
    m_frameBuffer.open(QIODevice::WriteOnly);
    m_frameWriter = std::make_unique<input::SessionWriter>();
    m_frameWriter->open(&m_frameBuffer, m_header);
    m_frameWriter->writeCommand(toolState(*m_sim, timeUs));
}

void SessionReplayer::storeFrameRecording()
{
    if (!m_frameWriter)
        return;
    m_frameWriter->close();
    m_frameWriter.reset();
    const Shot* shot = m_project.shot(m_shotId);
    m_project.setRecordedInput(m_shotId, shot->frames[std::size_t(m_frameIndex)].id, m_frameBuffer.data());
    m_frameBuffer.close();
}

void SessionReplayer::record(const input::Contact* contact, const input::SessionCommand* command)
{
    if (!m_recordFrames)
        return;
    if (!m_frameWriter)
        startFrameRecording(contact ? contact->timeUs : command->timeUs);
    if (contact)
        m_frameWriter->writeContact(*contact);
    else
        m_frameWriter->writeCommand(*command);
}

void SessionReplayer::commitLive()
{
    if (m_sim->isStrokeActive())
        return; // a stroke in flight lands with its undo step
    const Shot* shot = m_project.shot(m_shotId);
    const Frame& f = shot->frames[std::size_t(m_frameIndex)];
    for (int l = 0; l < m_sim->layerCount(); ++l) {
        sim::CanvasState s = m_sim->state(l);
        if (!(s == f.canvases[std::size_t(l)]))
            m_project.setCanvas(m_shotId, f.id, shot->layers[std::size_t(l)].id, std::move(s));
    }
}

void SessionReplayer::reloadSimulation()
{
    const int active = m_sim->activeLayer();
    const Shot* shot = m_project.shot(m_shotId);
    m_frameIndex = std::clamp(m_frameIndex, 0, int(shot->frames.size()) - 1);
    ToolEngine keep = m_sim->tools();
    m_sim->load(m_project.settings(), *shot, m_frameIndex);
    m_sim->tools() = keep;
    m_sim->tools().reset();
    if (active < m_sim->layerCount())
        m_sim->setActiveLayer(active);
}

void SessionReplayer::onContact(const input::Contact& contact)
{
    if (hasError())
        return;
    record(&contact, nullptr);
    try {
        const auto r = m_sim->applyContact(contact);
        if (r.strokeEnded)
            pushStroke(m_project, m_shotId, m_project.shot(m_shotId)->frames[std::size_t(m_frameIndex)].id,
                       m_sim->takeStroke());
    } catch (const std::exception& e) {
        fail(tr("contact %1 at %2 s: %3").arg(contact.id).arg(contact.timeUs * 1e-6).arg(QString::fromUtf8(e.what())));
    }
}

void SessionReplayer::onCommand(const input::SessionCommand& c)
{
    if (hasError())
        return;
    const QString& type = c.type;
    const QJsonObject& a = c.args;
    auto bad = [&](const QString& why) { fail(tr("command '%1' at %2 s: %3").arg(type).arg(c.timeUs * 1e-6).arg(why)); };
    const bool frameSwitch = type == QLatin1String("frame.new") || type == QLatin1String("frame.select") ||
                             type == QLatin1String("frame.delete") || type == QLatin1String("frame.move");
    if (!frameSwitch)
        record(nullptr, &c);
    try {
        const Shot* shot = m_project.shot(m_shotId);
        if (type == QLatin1String("tool.select")) {
            ToolId t;
            if (!toolFromKey(a.value(QStringLiteral("tool")).toString(), t))
                return bad(tr("unknown tool '%1'").arg(a.value(QStringLiteral("tool")).toString()));
            m_sim->tools().setActiveTool(t);
        } else if (type == QLatin1String("tool.settings")) {
            ToolId t;
            if (!toolFromKey(a.value(QStringLiteral("tool")).toString(), t))
                return bad(tr("unknown tool '%1'").arg(a.value(QStringLiteral("tool")).toString()));
            QString why;
            const ToolSettings s = settingsFromJson(a, m_sim->tools().settings(t), why);
            if (!why.isEmpty())
                return bad(why);
            if (s.pigment >= int(m_project.settings().palette.size()))
                return bad(tr("pigment %1 is not in the palette").arg(s.pigment));
            m_sim->tools().setSettings(t, s);
        } else if (type == QLatin1String("tool.state")) {
            QString why;
            if (!applyToolState(*m_sim, a, &why))
                return bad(why);
        } else if (type == QLatin1String("layer.select")) {
            const int i = a.value(QStringLiteral("index")).toInt(-1);
            if (i < 0 || i >= m_sim->layerCount())
                return bad(tr("layer %1 does not exist (the shot has %2)").arg(i).arg(m_sim->layerCount()));
            m_sim->setActiveLayer(i);
        } else if (type == QLatin1String("layer.add")) {
            commitLive();
            const auto m = sim::mediumFromId(a.value(QStringLiteral("medium")).toString(QStringLiteral("watercolour")).toStdString());
            if (!m)
                return bad(tr("unknown medium '%1'").arg(a.value(QStringLiteral("medium")).toString()));
            const int at = a.value(QStringLiteral("index")).toInt(int(shot->layers.size()));
            if (at < 0 || at > int(shot->layers.size()))
                return bad(tr("layer index %1 is outside 0..%2").arg(at).arg(shot->layers.size()));
            m_project.undoStack()->push(new AddLayerCommand(&m_project, m_shotId, at,
                                                            a.value(QStringLiteral("name")).toString(tr("Layer")), *m));
            reloadSimulation();
            m_sim->setActiveLayer(at);
        } else if (type == QLatin1String("layer.remove")) {
            const int i = a.value(QStringLiteral("index")).toInt(-1);
            if (i < 0 || i >= int(shot->layers.size()) || shot->layers.size() < 2)
                return bad(tr("layer %1 cannot be removed (the shot has %2)").arg(i).arg(shot->layers.size()));
            commitLive();
            m_project.undoStack()->push(new RemoveLayerCommand(&m_project, m_shotId, shot->layers[std::size_t(i)].id));
            const int active = m_sim->activeLayer();
            reloadSimulation();
            m_sim->setActiveLayer(std::clamp(active > i ? active - 1 : active, 0, m_sim->layerCount() - 1));
        } else if (type == QLatin1String("layer.move")) {
            const int from = a.value(QStringLiteral("from")).toInt(-1), to = a.value(QStringLiteral("to")).toInt(-1);
            const int n = int(shot->layers.size());
            if (from < 0 || from >= n || to < 0 || to >= n)
                return bad(tr("layer move %1 -> %2 is outside 0..%3").arg(from).arg(to).arg(n - 1));
            commitLive();
            m_project.undoStack()->push(new MoveLayerCommand(&m_project, m_shotId, from, to));
            reloadSimulation();
        } else if (type == QLatin1String("layer.set")) {
            commitLive();
            const int i = a.value(QStringLiteral("index")).toInt(-1);
            if (i < 0 || i >= int(shot->layers.size()))
                return bad(tr("layer %1 does not exist (the shot has %2)").arg(i).arg(shot->layers.size()));
            Layer l = shot->layers[std::size_t(i)];
            if (a.contains(QStringLiteral("name")))
                l.name = a.value(QStringLiteral("name")).toString();
            if (a.contains(QStringLiteral("medium"))) {
                const auto m = sim::mediumFromId(a.value(QStringLiteral("medium")).toString().toStdString());
                if (!m)
                    return bad(tr("unknown medium '%1'").arg(a.value(QStringLiteral("medium")).toString()));
                l.medium = *m;
            }
            if (a.contains(QStringLiteral("opacity")))
                l.opacity = float(a.value(QStringLiteral("opacity")).toDouble(-1));
            if (a.contains(QStringLiteral("drying_speed")))
                l.dryingSpeed = float(a.value(QStringLiteral("drying_speed")).toDouble(-1));
            if (a.contains(QStringLiteral("pigment_slots"))) {
                const QJsonArray slots = a.value(QStringLiteral("pigment_slots")).toArray();
                if (slots.size() > sim::kMaxPigmentSlots)
                    return bad(tr("%1 pigment slots, at most %2").arg(slots.size()).arg(sim::kMaxPigmentSlots));
                l.pigmentSlots.clear();
                for (const QJsonValue& v : slots) {
                    const int k = v.toInt(-2);
                    if (k < -1 || k >= int(m_project.settings().palette.size()))
                        return bad(tr("pigment slot names palette entry %1, which does not exist").arg(k));
                    l.pigmentSlots.push_back(k);
                }
            }
            if (a.value(QStringLiteral("mask_clear")).toBool(false))
                l.mask = {};
            if (a.contains(QStringLiteral("mask"))) {
                QByteArray bytes;
                QString why;
                const auto& geo = m_project.settings().geometry;
                if (!takeData(a.value(QStringLiteral("mask")), bytes, &why) ||
                    !CanvasCodec::decode(bytes, l.mask, &why, geo.width, geo.height))
                    return bad(tr("mask: %1").arg(why));
                const auto& g = m_project.settings().geometry;
                if (l.mask.width() != g.width || l.mask.height() != g.height || l.mask.channels() != 1)
                    return bad(tr("the mask is %1x%2 cells with %3 channels; the canvas is %4x%5")
                                   .arg(l.mask.width()).arg(l.mask.height()).arg(l.mask.channels()).arg(g.width).arg(g.height));
            }
            for (auto [key, field] : {std::pair{"visible", &l.visible}, {"locked", &l.locked}, {"permanently_wet", &l.permanentlyWet},
                                      {"mask_enabled", &l.maskEnabled}, {"mask_inverted", &l.maskInverted}})
                if (a.contains(QLatin1String(key)))
                    *field = a.value(QLatin1String(key)).toBool();
            m_project.undoStack()->push(new SetLayerCommand(&m_project, m_shotId, l, tr("Layer settings")));
            reloadSimulation();
        } else if (type == QLatin1String("frame.new")) {
            const int at = a.value(QStringLiteral("index")).toInt(m_frameIndex + 1);
            if (at < 0 || at > int(shot->frames.size()))
                return bad(tr("frame index %1 is outside 0..%2").arg(at).arg(shot->frames.size()));
            const bool blank = a.value(QStringLiteral("blank")).toBool(false);
            commitLive();
            storeFrameRecording();
            auto* cmd = new InsertFrameCommand(&m_project, m_shotId, at,
                                               blank ? InsertFrameCommand::Blank : InsertFrameCommand::CopyOf,
                                               shot->frames[std::size_t(m_frameIndex)].id);
            m_project.undoStack()->push(cmd);
            m_frameIndex = at;
            reloadSimulation();
            record(nullptr, &c);
        } else if (type == QLatin1String("frame.delete")) {
            const int i = a.value(QStringLiteral("index")).toInt(-1);
            if (i < 0 || i >= int(shot->frames.size()) || shot->frames.size() < 2)
                return bad(tr("frame %1 cannot be deleted (the shot has %2)").arg(i).arg(shot->frames.size()));
            commitLive();
            storeFrameRecording();
            m_project.undoStack()->push(new RemoveFrameCommand(&m_project, m_shotId, shot->frames[std::size_t(i)].id));
            if (i < m_frameIndex)
                --m_frameIndex;
            reloadSimulation(); // clamps the index when the last frame went
        } else if (type == QLatin1String("frame.move")) {
            const int from = a.value(QStringLiteral("from")).toInt(-1), to = a.value(QStringLiteral("to")).toInt(-1);
            const int n = int(shot->frames.size());
            if (from < 0 || from >= n || to < 0 || to >= n)
                return bad(tr("frame move %1 -> %2 is outside 0..%3").arg(from).arg(to).arg(n - 1));
            commitLive();
            const Id current = shot->frames[std::size_t(m_frameIndex)].id;
            m_project.undoStack()->push(new MoveFrameCommand(&m_project, m_shotId, from, to));
            m_frameIndex = m_project.frameIndex(m_shotId, current);
            reloadSimulation();
        } else if (type == QLatin1String("frame.select")) {
            const int i = a.value(QStringLiteral("index")).toInt(-1);
            if (i < 0 || i >= int(shot->frames.size()))
                return bad(tr("frame %1 does not exist (the shot has %2)").arg(i).arg(shot->frames.size()));
            commitLive();
            storeFrameRecording();
            m_frameIndex = i;
            reloadSimulation();
        } else if (type == QLatin1String("frame.key") || type == QLatin1String("frame.hold")) {
            const Frame& f = shot->frames[std::size_t(m_frameIndex)];
            const int hold = type == QLatin1String("frame.hold") ? a.value(QStringLiteral("hold")).toInt(0) : f.hold;
            const bool key = type == QLatin1String("frame.key") ? a.value(QStringLiteral("key")).toBool(true) : f.isKey;
            const QString label = type == QLatin1String("frame.key") ? a.value(QStringLiteral("label")).toString() : f.keyLabel;
            m_project.undoStack()->push(new SetFrameMetaCommand(&m_project, m_shotId, f.id, hold, key, label));
        } else if (type == QLatin1String("data.part")) {
            if (!a.value(QStringLiteral("data")).isString())
                return bad(tr("no 'data' text"));
            m_pendingData += a.value(QStringLiteral("data")).toString().toLatin1();
            if (m_pendingData.size() > kMaxPendingData)
                return bad(tr("data parts exceed %1 bytes").arg(kMaxPendingData));
        } else if (type == QLatin1String("canvas.load")) {
            const int i = a.value(QStringLiteral("layer")).toInt(-1);
            if (i < 0 || i >= m_sim->layerCount())
                return bad(tr("layer %1 does not exist (the shot has %2)").arg(i).arg(m_sim->layerCount()));
            QByteArray bytes;
            QString why;
            sim::CanvasState state;
            const auto& geo = m_project.settings().geometry;
            if (!takeData(a.value(QStringLiteral("data")), bytes, &why) ||
                !CanvasCodec::decode(bytes, state, &why, geo.width, geo.height))
                return bad(why);
            const sim::CanvasState current = m_sim->state(i);
            if (state.width() != current.width() || state.height() != current.height() ||
                state.pigmentSlots() != current.pigmentSlots())
                return bad(tr("the canvas is %1x%2 cells with %3 pigment slots; the layer's is %4x%5 with %6")
                               .arg(state.width()).arg(state.height()).arg(state.pigmentSlots())
                               .arg(current.width()).arg(current.height()).arg(current.pigmentSlots()));
            m_sim->setState(i, state);
            commitLive();
        } else if (type == QLatin1String("palette.set")) {
            commitLive();
            ProjectSettings s = m_project.settings();
            QString why;
            const QByteArray json = QJsonDocument(a.value(QStringLiteral("palette")).toArray()).toJson(QJsonDocument::Compact);
            if (!a.value(QStringLiteral("palette")).isArray() || !Palette::fromJson(json, s.palette, why))
                return bad(why.isEmpty() ? tr("no 'palette' array") : why);
            m_project.setSettings(s);
            m_sim->updateLayers(m_project.settings(), *m_project.shot(m_shotId));
        } else if (type == QLatin1String("paper.set")) {
            commitLive();
            ProjectSettings s = m_project.settings();
            const auto substrate = sim::substrateFromId(a.value(QStringLiteral("substrate")).toString().toStdString());
            if (!substrate)
                return bad(tr("unknown substrate '%1'").arg(a.value(QStringLiteral("substrate")).toString()));
            s.substrate = *substrate;
            s.paperSeed = std::uint32_t(a.value(QStringLiteral("seed")).toDouble(s.paperSeed));
            m_project.setSettings(s);
            reloadSimulation();
        } else if (type == QLatin1String("brush.select")) {
            const int i = a.value(QStringLiteral("index")).toInt(-1);
            if (i < 0 || i >= int(m_sim->tools().brushPresets().size()))
                return bad(tr("brush %1 does not exist (there are %2)").arg(i).arg(m_sim->tools().brushPresets().size()));
            m_sim->tools().setActiveBrush(i);
        } else if (type == QLatin1String("brush.keep")) {
            m_sim->tools().setKeepBrushLoad(a.value(QStringLiteral("on")).toBool(false));
        } else if (type == QLatin1String("brush.reload")) {
            m_sim->tools().reloadBrush();
        } else if (type == QLatin1String("brush.clean")) {
            m_sim->tools().cleanBrush();
        } else if (type == QLatin1String("brush.presets")) {
            commitLive();
            ProjectSettings s = m_project.settings();
            QString why;
            const QByteArray json = QJsonDocument(a.value(QStringLiteral("presets")).toArray()).toJson(QJsonDocument::Compact);
            if (!a.value(QStringLiteral("presets")).isArray() || !brushPresetsFromJson(QString::fromUtf8(json), s.brushPresets, &why))
                return bad(why.isEmpty() ? tr("no 'presets' array") : why);
            if (s.brushPresets.empty())
                return bad(tr("no brush presets"));
            m_project.setSettings(s);
            m_sim->updateLayers(m_project.settings(), *m_project.shot(m_shotId));
            if (m_sim->tools().activeBrush() >= int(s.brushPresets.size()))
                m_sim->tools().setActiveBrush(0);
        } else if (type == QLatin1String("sim.step")) {
            const double dt = a.value(QStringLiteral("dt")).toDouble(-1.0);
            const int count = a.value(QStringLiteral("count")).toInt(1);
            if (!(dt >= 0.0 && dt <= 10.0))
                return bad(tr("dt %1 is outside 0..10 s").arg(dt));
            if (count < 1 || count > 100000)
                return bad(tr("count %1 is outside 1..100000").arg(count));
            for (int i = 0; i < count; ++i)
                m_sim->step(dt);
        } else if (type == QLatin1String("drying.set")) {
            commitLive();
            ProjectSettings s = m_project.settings();
            if (a.contains(QStringLiteral("speed")))
                s.dryingSpeed = float(a.value(QStringLiteral("speed")).toDouble(-1));
            if (a.contains(QStringLiteral("paused")))
                s.dryingPaused = a.value(QStringLiteral("paused")).toBool();
            if (!(s.dryingSpeed >= 0.0f && s.dryingSpeed <= 100.0f))
                return bad(tr("drying speed %1 is outside 0..100").arg(s.dryingSpeed));
            m_project.setSettings(s);
            m_sim->updateLayers(m_project.settings(), *m_project.shot(m_shotId));
        } else if (type == QLatin1String("dry.now")) {
            const int layer = a.value(QStringLiteral("layer")).toInt(-1);
            if (layer < -1 || layer >= m_sim->layerCount())
                return bad(tr("layer %1 does not exist (the shot has %2)").arg(layer).arg(m_sim->layerCount()));
            m_sim->dryNow(layer);
        } else if (type == QLatin1String("undo") || type == QLatin1String("redo")) {
            commitLive();
            if (type == QLatin1String("undo"))
                m_project.undoStack()->undo();
            else
                m_project.undoStack()->redo();
            reloadSimulation();
        } else {
            bad(tr("unknown command"));
        }
    } catch (const std::exception& e) {
        bad(QString::fromUtf8(e.what()));
    }
}

void SessionReplayer::finish()
{
    commitLive();
    storeFrameRecording();
}

} // namespace ug::core
