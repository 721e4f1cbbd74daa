#include "SessionReplayer.h"

#include "Palette.h"
#include "Project.h"
#include "commands/FrameCommands.h"
#include "commands/LayerCommands.h"

#include <QCoreApplication>
#include <QJsonArray>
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

// Unset fields keep their current values.
ToolSettings settingsFromJson(const QJsonObject& o, ToolSettings s)
{
    auto num = [&](const char* key, double& dst) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isDouble())
            dst = v.toDouble();
    };
    num("size", s.sizeMm);
    num("pressure_response", s.pressureResponse);
    num("load", s.load);
    num("water", s.water);
    num("hardness", s.hardness);
    num("strength", s.strength);
    if (o.value(QStringLiteral("pigment")).isDouble())
        s.pigment = o.value(QStringLiteral("pigment")).toInt(-1);
    return s;
}
} // namespace

std::unique_ptr<Project> SessionReplayer::createProject(const input::SessionHeader& header, double scale, QString* error)
{
    const QJsonObject st = header.settings;
    ProjectSettings s;
    s.name = st.value(QStringLiteral("name")).toString(QStringLiteral("session"));
    s.fps = st.value(QStringLiteral("fps")).toDouble(24.0);
    if (!(scale > 0.0 && scale <= 16.0)) {
        *error = tr("scale %1 is outside 0..16").arg(scale);
        return nullptr;
    }
    s.geometry = {int(std::lround(header.canvasWidthCells * scale)), int(std::lround(header.canvasHeightCells * scale)),
                  header.canvasWidthMm, header.canvasHeightMm};
    const auto substrate = sim::substrateFromId(st.value(QStringLiteral("substrate")).toString(QStringLiteral("glass")).toStdString());
    if (!substrate) {
        *error = tr("the session's substrate '%1' is unknown").arg(st.value(QStringLiteral("substrate")).toString());
        return nullptr;
    }
    s.substrate = *substrate;
    s.paperSeed = std::uint32_t(st.value(QStringLiteral("paper_seed")).toDouble(1));
    s.pigmentSlotsPerLayer = st.value(QStringLiteral("pigment_slots")).toInt(4);
    s.palette = Palette::defaultPalette();
    const int layers = st.value(QStringLiteral("layers")).toInt(1);
    try {
        auto p = Project::create(s, 1, 1, 1, layers);
        const QJsonArray media = st.value(QStringLiteral("media")).toArray();
        Shot shot = p->scenes().front().shots.front();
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
              {QStringLiteral("tools"), tools}};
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
        const ToolSettings s = settingsFromJson(it.value().toObject(), sim.tools().settings(t));
        const QString bad = s.validate();
        if (!bad.isEmpty()) {
            *error = bad;
            return false;
        }
        sim.tools().setSettings(t, s);
    }
    sim.tools().setActiveTool(active);
    const int layer = args.value(QStringLiteral("layer")).toInt(0);
    if (layer < 0 || layer >= sim.layerCount()) {
        *error = tr("tool.state selects layer %1 of %2").arg(layer + 1).arg(sim.layerCount());
        return false;
    }
    sim.setActiveLayer(layer);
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
    if (type != QLatin1String("frame.new") && type != QLatin1String("frame.select"))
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
            const ToolSettings s = settingsFromJson(a, m_sim->tools().settings(t));
            const QString why = s.validate();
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
            m_project.undoStack()->push(new AddLayerCommand(&m_project, m_shotId, int(shot->layers.size()),
                                                            a.value(QStringLiteral("name")).toString(tr("Layer")), *m));
            reloadSimulation();
            m_sim->setActiveLayer(m_sim->layerCount() - 1);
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
            for (auto [key, field] : {std::pair{"visible", &l.visible}, {"locked", &l.locked}, {"permanently_wet", &l.permanentlyWet},
                                      {"mask_enabled", &l.maskEnabled}, {"mask_inverted", &l.maskInverted}})
                if (a.contains(QLatin1String(key)))
                    *field = a.value(QLatin1String(key)).toBool();
            m_project.undoStack()->push(new SetLayerCommand(&m_project, m_shotId, l, tr("Layer settings")));
            reloadSimulation();
        } else if (type == QLatin1String("frame.new")) {
            commitLive();
            storeFrameRecording();
            auto* cmd = new InsertFrameCommand(&m_project, m_shotId, m_frameIndex + 1, InsertFrameCommand::CopyOf,
                                               shot->frames[std::size_t(m_frameIndex)].id);
            m_project.undoStack()->push(cmd);
            ++m_frameIndex;
            reloadSimulation();
            record(nullptr, &c);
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
