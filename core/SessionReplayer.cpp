#include "SessionReplayer.h"

#include "BrushPresetJson.h"
#include "CanvasCodec.h"
#include "Palette.h"
#include "Project.h"
#include "Resimulator.h"
#include "commands/FrameCommands.h"
#include "commands/LayerCommands.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QUndoStack>

#include <cmath>
#include <limits>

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

// A JSON value as the file has it (compact), for messages; a long one is cut.
QString written(const QJsonValue& v)
{
    const QByteArray list = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
    const QString text = QString::fromUtf8(list.mid(1, list.size() - 2));
    return text.size() > 60 ? text.left(57) + QStringLiteral("...") : text;
}

// Reads the fields of the header's settings or of a command's arguments. A missing field gives
// its fallback; a present one of the wrong type, a fractional whole number or one outside its
// range is refused (the first problem is kept, naming the field and its value as written) and
// also gives the fallback: a refused value is never converted.
class Fields
{
    // The replayer's context, so that lupdate files these messages where they are looked up.
    Q_DECLARE_TR_FUNCTIONS(ug::core::SessionReplayer)

public:
    enum class Of { Setting, Argument };
    Fields(const QJsonObject& o, Of of) : m_o(o), m_of(of) {}

    bool has(const char* key) const { return m_o.contains(QLatin1String(key)); }
    bool ok() const { return m_why.isEmpty(); }
    const QString& why() const { return m_why; }
    void refuse(const QString& why)
    {
        if (m_why.isEmpty())
            m_why = why;
    }
    // An argument that must be given.
    void need(const char* key)
    {
        if (!has(key))
            refuse(tr("argument '%1' is missing").arg(QLatin1String(key)));
    }
    QString text(const char* key, const QString& fallback)
    {
        const QJsonValue v = value(key);
        if (v.isUndefined() || v.isString())
            return v.toString(fallback);
        refuse(m_of == Of::Setting ? tr("the session's setting '%1' is not text").arg(QLatin1String(key))
                                   : tr("argument '%1' is %2, not text").arg(QLatin1String(key), written(v)));
        return fallback;
    }
    double number(const char* key, double fallback)
    {
        const QJsonValue v = value(key);
        if (v.isUndefined() || v.isDouble())
            return v.toDouble(fallback);
        refuse(m_of == Of::Setting
                   ? tr("the session's setting '%1' is not a number").arg(QLatin1String(key))
                   : tr("argument '%1' is %2, not a number").arg(QLatin1String(key), written(v)));
        return fallback;
    }
    double number(const char* key, double fallback, double lo, double hi)
    {
        const QJsonValue v = value(key);
        if (v.isUndefined() || (v.isDouble() && v.toDouble() >= lo && v.toDouble() <= hi))
            return v.toDouble(fallback);
        refuse(tr("argument '%1' is %2, not a number in %3..%4")
                   .arg(QLatin1String(key), written(v), written(lo), written(hi)));
        return fallback;
    }
    double whole(const char* key, double fallback, double lo, double hi)
    {
        const QJsonValue v = value(key);
        const double d = v.toDouble();
        if (v.isUndefined() || (v.isDouble() && d == std::floor(d) && d >= lo && d <= hi))
            return v.toDouble(fallback);
        if (m_of == Of::Setting && !v.isDouble())
            return number(key, fallback);
        refuse(m_of == Of::Setting ? tr("the session's setting '%1' is %2, not a whole number in %3..%4")
                                         .arg(QLatin1String(key), written(v), written(lo), written(hi))
                                   : tr("argument '%1' is %2, not a whole number in %3..%4")
                                         .arg(QLatin1String(key), written(v), written(lo), written(hi)));
        return fallback;
    }
    // Any int; the range it must lie in is checked where it is used.
    int integer(const char* key, int fallback)
    {
        const QJsonValue v = value(key);
        const double d = v.toDouble();
        if (v.isUndefined() || (v.isDouble() && d == std::floor(d)))
            return int(
                whole(key, fallback, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
        refuse(tr("argument '%1' is %2, not a whole number").arg(QLatin1String(key), written(v)));
        return fallback;
    }
    int integer(const char* key, int fallback, int lo, int hi) { return int(whole(key, fallback, lo, hi)); }
    bool boolean(const char* key, bool fallback)
    {
        const QJsonValue v = value(key);
        if (v.isUndefined() || v.isBool())
            return v.toBool(fallback);
        refuse(m_of == Of::Setting
                   ? tr("the session's setting '%1' is not true or false").arg(QLatin1String(key))
                   : tr("argument '%1' is %2, not true or false").arg(QLatin1String(key), written(v)));
        return fallback;
    }
    QJsonArray list(const char* key)
    {
        const QJsonValue v = value(key);
        if (v.isUndefined() || v.isArray())
            return v.toArray();
        refuse(m_of == Of::Setting
                   ? tr("the session's setting '%1' is not a list").arg(QLatin1String(key))
                   : tr("argument '%1' is %2, not a list").arg(QLatin1String(key), written(v)));
        return {};
    }
    QJsonObject object(const char* key)
    {
        const QJsonValue v = value(key);
        if (!v.isUndefined() && !v.isObject())
            refuse(tr("argument '%1' is %2, not an object").arg(QLatin1String(key), written(v)));
        return v.toObject();
    }

private:
    QJsonValue value(const char* key) const { return m_o.value(QLatin1String(key)); }

    const QJsonObject& m_o;
    Of m_of;
    QString m_why;
};

// Unset fields keep their current values; a field of the wrong type is refused (`why` names it
// and its value).
ToolSettings settingsFromJson(const QJsonObject& o, ToolSettings s, QString& why)
{
    Fields f(o, Fields::Of::Argument);
    s.sizeMm = f.number("size", s.sizeMm);
    s.pressureResponse = f.number("pressure_response", s.pressureResponse);
    s.load = f.number("load", s.load);
    s.water = f.number("water", s.water);
    s.hardness = f.number("hardness", s.hardness);
    s.strength = f.number("strength", s.strength);
    s.pigment = f.integer("pigment", s.pigment);
    why = f.ok() ? s.validate() : f.why();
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
    Fields f(st, Fields::Of::Setting);
    ProjectSettings s;
    s.name = f.text("name", QStringLiteral("session"));
    s.fps = f.number("fps", 24.0);
    if (f.ok() && !(s.fps >= 0.001 && s.fps <= 1000.0))
        f.refuse(tr("the session's frame rate %1 is outside 0.001..1000").arg(s.fps));
    const QString substrateId = f.text("substrate", QStringLiteral("glass"));
    s.paperSeed = std::uint32_t(f.whole("paper_seed", 1, 0, 4294967295.0));
    s.pigmentSlotsPerLayer = int(f.whole("pigment_slots", 4, 0, sim::kMaxPigmentSlots));
    const int layers = int(f.whole("layers", 1, 1, 256));
    s.dryingPaused = f.boolean("drying_paused", false);
    const QJsonArray media = f.list("media");
    const QJsonArray names = f.list("layer_names");
    f.list("palette");
    f.list("brush_presets");
    // One entry per layer: a list of another length is a session written for other layers.
    auto onePerLayer = [&](const char* key, const QJsonArray& entries) {
        for (const QJsonValue& v : entries)
            if (!v.isString())
                f.refuse(
                    tr("the session's setting '%1' holds an entry that is not text").arg(QLatin1String(key)));
        if (f.ok() && f.has(key) && entries.size() != layers)
            f.refuse(tr("the session's setting '%1' has length %2, not the %3 of 'layers'")
                         .arg(QLatin1String(key))
                         .arg(entries.size())
                         .arg(layers));
    };
    onePerLayer("media", media);
    onePerLayer("layer_names", names);
    const double dryingSpeed = f.number("drying_speed", double(s.dryingSpeed));
    if (f.ok() && !(dryingSpeed >= 0.0 && dryingSpeed <= 100.0))
        f.refuse(tr("the session's drying speed %1 is outside 0..100").arg(dryingSpeed));
    if (!f.ok()) {
        *error = f.why();
        return nullptr;
    }
    s.dryingSpeed = float(dryingSpeed);
    if (!(scale > 0.0 && scale <= 16.0)) {
        *error = tr("scale %1 is outside 0..16").arg(scale);
        return nullptr;
    }
    const sim::CanvasGeometry recorded{header.canvasWidthCells, header.canvasHeightCells,
                                       header.canvasWidthMm, header.canvasHeightMm};
    s.geometry = recorded;
    if (scale != 1.0 && recorded.isValid() && !Project::scaledGeometry(recorded, scale, s.geometry, error))
        return nullptr;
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
    try {
        auto p = Project::create(s, 1, 1, 1, layers);
        Shot shot = p->scenes().front().shots.front();
        for (int i = 0; i < names.size(); ++i) {
            Layer l = shot.layers[std::size_t(i)];
            l.name = names[i].toString(l.name);
            p->setLayer(shot.id, l);
            shot.layers[std::size_t(i)] = l;
        }
        for (int i = 0; i < media.size(); ++i) {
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
    // Which layers refuse paint right now: a replay of this frame later, when the layers may
    // be locked or unlocked otherwise, refuses the same strokes and no others.
    QJsonArray locked;
    for (int l = 0; l < sim.layerCount(); ++l)
        if (sim.layer(l).locked)
            locked.append(l);
    c.args.insert(QStringLiteral("locked_layers"), locked);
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
    Fields arg(args, Fields::Of::Argument);
    arg.need("active");
    const QString activeKey = arg.text("active", QString());
    const QJsonObject tools = arg.object("tools");
    const int brush = arg.integer("brush", sim.tools().activeBrush());
    const bool keepLoad = arg.boolean("keep_load", false);
    const QJsonObject carriedArgs = arg.object("carried");
    const int layer = arg.integer("layer", 0);
    const bool cleanNext = arg.boolean("clean_next", false);
    if (!arg.ok()) {
        *error = tr("tool.state: %1").arg(arg.why());
        return false;
    }
    ToolId active;
    if (!toolFromKey(activeKey, active)) {
        *error = tr("tool.state names unknown tool '%1'").arg(activeKey);
        return false;
    }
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
            *error = tr("tool.state: the settings of tool '%1': %2").arg(it.key(), bad);
            return false;
        }
        // A pigment the palette lacks is kept: the live tools held it (a pigment added and
        // undone again) and painted clear water with it, and so does the replay.
        sim.tools().setSettings(t, s);
    }
    sim.tools().setActiveTool(active);
    if (args.contains(QStringLiteral("brush"))) {
        // No presets: the built-in round, index 0.
        if (brush < 0 || brush >= std::max(1, int(sim.tools().brushPresets().size()))) {
            *error = tr("tool.state selects brush %1 of %2").arg(brush + 1).arg(sim.tools().brushPresets().size());
            return false;
        }
        sim.tools().setActiveBrush(brush);
    }
    sim.tools().setKeepBrushLoad(keepLoad);
    std::optional<sim::brush::BrushLoad> carried;
    if (args.contains(QStringLiteral("carried"))) {
        Fields load(carriedArgs, Fields::Of::Argument);
        load.need("capacity");
        load.need("water");
        load.need("pigment");
        const double capacity = load.number("capacity", 0.0);
        const double water = load.number("water", 0.0);
        const QJsonArray pigment = load.list("pigment");
        if (!load.ok()) {
            *error = tr("tool.state: the brush's carried load: %1").arg(load.why());
            return false;
        }
        std::array<double, sim::kMaxPigmentSlots> amounts{};
        bool ok = pigment.size() == sim::kMaxPigmentSlots;
        for (int k = 0; ok && k < sim::kMaxPigmentSlots; ++k) {
            ok = pigment[k].isDouble();
            amounts[std::size_t(k)] = pigment[k].toDouble();
        }
        try {
            carried.emplace(capacity);
            ok = ok && carried->restore(water, amounts);
        } catch (const std::invalid_argument&) {
            ok = false;
        }
        if (!ok) {
            *error = tr("tool.state: the brush's carried load is not valid");
            return false;
        }
    }
    if (layer < 0 || layer >= sim.layerCount()) {
        *error = tr("tool.state selects layer %1 of %2").arg(layer + 1).arg(sim.layerCount());
        return false;
    }
    sim.setActiveLayer(layer);
    sim.tools().setCarried(carried, cleanNext); // after: a layer change drops it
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
    // Named after the frame it is made on top of: a ripple replays it only there.
    input::SessionHeader header = m_header;
    const Shot* shot = m_project.shot(m_shotId);
    const Id predecessor = m_frameIndex > 0 ? shot->frames[std::size_t(m_frameIndex - 1)].id : 0;
    const QJsonObject mine =
        Resimulator::recordingHeader(m_project.settings(), predecessor, shot->layers).settings;
    for (auto it = mine.begin(); it != mine.end(); ++it)
        if (it.key() != QLatin1String("fps") || !header.settings.contains(it.key()))
            header.settings.insert(it.key(), it.value());
    m_frameWriter->open(&m_frameBuffer, header);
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
    // Every argument is read through `arg`: one of the wrong type is refused before the command acts.
    Fields arg(a, Fields::Of::Argument);
    const bool frameSwitch = type == QLatin1String("frame.new") || type == QLatin1String("frame.select") ||
                             type == QLatin1String("frame.delete") || type == QLatin1String("frame.move");
    if (!frameSwitch)
        record(nullptr, &c);
    try {
        const Shot* shot = m_project.shot(m_shotId);
        if (type == QLatin1String("tool.select")) {
            arg.need("tool");
            const QString key = arg.text("tool", QString());
            if (!arg.ok())
                return bad(arg.why());
            ToolId t;
            if (!toolFromKey(key, t))
                return bad(tr("unknown tool '%1'").arg(key));
            m_sim->tools().setActiveTool(t);
        } else if (type == QLatin1String("tool.settings")) {
            arg.need("tool");
            const QString key = arg.text("tool", QString());
            if (!arg.ok())
                return bad(arg.why());
            ToolId t;
            if (!toolFromKey(key, t))
                return bad(tr("unknown tool '%1'").arg(key));
            QString why;
            const ToolSettings s = settingsFromJson(a, m_sim->tools().settings(t), why);
            if (!why.isEmpty())
                return bad(why);
            if (s.pigment >= int(m_project.settings().palette.size()))
                return bad(tr("pigment %1 is not in the palette").arg(s.pigment));
            m_sim->tools().setSettings(t, s);
        } else if (type == QLatin1String("tool.state")) {
            if (arg.has("locked_layers")) {
                // The locks as they were: on this document's layers, outside its undo history
                // (a lock is not a step of the frame's paint). Before the tools: a layer
                // change would drop the brush's carried load the tool state restores.
                const QJsonArray locked = arg.list("locked_layers");
                if (!arg.ok())
                    return bad(arg.why());
                const Shot* shot = m_project.shot(m_shotId);
                std::vector<bool> want(shot->layers.size(), false);
                for (const QJsonValue& v : locked) {
                    const double k = v.toDouble(-1.0);
                    if (!v.isDouble() || k != std::floor(k) || k < 0 || k >= double(want.size()))
                        return bad(tr("tool.state: 'locked_layers' holds %1, not a layer of the %2")
                                       .arg(written(v))
                                       .arg(want.size()));
                    want[std::size_t(k)] = true;
                }
                bool changed = false;
                for (std::size_t i = 0; i < want.size(); ++i)
                    if (shot->layers[i].locked != want[i]) {
                        Layer l = shot->layers[i];
                        l.locked = want[i];
                        commitLive();
                        m_project.setLayer(m_shotId, l);
                        changed = true;
                    }
                if (changed)
                    m_sim->updateLayers(m_project.settings(), *m_project.shot(m_shotId));
            }
            QString why;
            if (!applyToolState(*m_sim, a, &why))
                return bad(why);
        } else if (type == QLatin1String("layer.select")) {
            arg.need("index");
            const int i = arg.integer("index", -1);
            if (!arg.ok())
                return bad(arg.why());
            if (i < 0 || i >= m_sim->layerCount())
                return bad(tr("layer %1 does not exist (the shot has %2)").arg(i).arg(m_sim->layerCount()));
            m_sim->setActiveLayer(i);
        } else if (type == QLatin1String("layer.add")) {
            const QString medium = arg.text("medium", QStringLiteral("watercolour"));
            const int at = arg.integer("index", int(shot->layers.size()));
            const QString name = arg.text("name", tr("Layer"));
            if (!arg.ok())
                return bad(arg.why());
            commitLive();
            const auto m = sim::mediumFromId(medium.toStdString());
            if (!m)
                return bad(tr("unknown medium '%1'").arg(medium));
            if (at < 0 || at > int(shot->layers.size()))
                return bad(tr("layer index %1 is outside 0..%2").arg(at).arg(shot->layers.size()));
            m_project.undoStack()->push(new AddLayerCommand(&m_project, m_shotId, at, name, *m));
            reloadSimulation();
            m_sim->setActiveLayer(at);
        } else if (type == QLatin1String("layer.remove")) {
            arg.need("index");
            const int i = arg.integer("index", -1);
            if (!arg.ok())
                return bad(arg.why());
            if (i < 0 || i >= int(shot->layers.size()) || shot->layers.size() < 2)
                return bad(tr("layer %1 cannot be removed (the shot has %2)").arg(i).arg(shot->layers.size()));
            commitLive();
            m_project.undoStack()->push(new RemoveLayerCommand(&m_project, m_shotId, shot->layers[std::size_t(i)].id));
            const int active = m_sim->activeLayer();
            reloadSimulation();
            m_sim->setActiveLayer(std::clamp(active > i ? active - 1 : active, 0, m_sim->layerCount() - 1));
        } else if (type == QLatin1String("layer.move")) {
            arg.need("from");
            arg.need("to");
            const int from = arg.integer("from", -1), to = arg.integer("to", -1);
            if (!arg.ok())
                return bad(arg.why());
            const int n = int(shot->layers.size());
            if (from < 0 || from >= n || to < 0 || to >= n)
                return bad(tr("layer move %1 -> %2 is outside 0..%3").arg(from).arg(to).arg(n - 1));
            commitLive();
            m_project.undoStack()->push(new MoveLayerCommand(&m_project, m_shotId, from, to));
            reloadSimulation();
        } else if (type == QLatin1String("layer.set")) {
            commitLive();
            arg.need("index");
            const int i = arg.integer("index", -1);
            if (!arg.ok())
                return bad(arg.why());
            if (i < 0 || i >= int(shot->layers.size()))
                return bad(tr("layer %1 does not exist (the shot has %2)").arg(i).arg(shot->layers.size()));
            Layer l = shot->layers[std::size_t(i)];
            l.name = arg.text("name", l.name);
            const QString medium = arg.text("medium", QString());
            // Checked as doubles, so that no value outside a float's range is converted to one.
            const double opacity = arg.number("opacity", double(l.opacity), 0.0, 1.0);
            const double dryingSpeed = arg.number("drying_speed", double(l.dryingSpeed), 0.0, 100.0);
            const QJsonArray slots = arg.list("pigment_slots");
            const bool maskClear = arg.boolean("mask_clear", false);
            for (auto [key, field] : {std::pair{"visible", &l.visible},
                                      {"locked", &l.locked},
                                      {"permanently_wet", &l.permanentlyWet},
                                      {"mask_enabled", &l.maskEnabled},
                                      {"mask_inverted", &l.maskInverted}})
                *field = arg.boolean(key, *field);
            if (!arg.ok())
                return bad(arg.why());
            l.opacity = float(opacity);
            l.dryingSpeed = float(dryingSpeed);
            if (arg.has("medium")) {
                const auto m = sim::mediumFromId(medium.toStdString());
                if (!m)
                    return bad(tr("unknown medium '%1'").arg(medium));
                l.medium = *m;
            }
            if (arg.has("pigment_slots")) {
                if (slots.size() > sim::kMaxPigmentSlots)
                    return bad(tr("%1 pigment slots, at most %2").arg(slots.size()).arg(sim::kMaxPigmentSlots));
                l.pigmentSlots.clear();
                for (const QJsonValue& v : slots) {
                    const double k = v.toDouble();
                    if (!v.isDouble() || k != std::floor(k))
                        return bad(
                            tr("argument 'pigment_slots' holds %1, not a whole number").arg(written(v)));
                    if (k < -1 || k >= double(m_project.settings().palette.size()))
                        return bad(
                            tr("pigment slot names palette entry %1, which does not exist").arg(written(v)));
                    l.pigmentSlots.push_back(int(k));
                }
            }
            if (maskClear)
                l.mask = {};
            if (arg.has("mask")) {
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
            m_project.undoStack()->push(new SetLayerCommand(&m_project, m_shotId, l, tr("Layer settings")));
            reloadSimulation();
        } else if (type == QLatin1String("frame.new")) {
            const int at = arg.integer("index", m_frameIndex + 1);
            const bool blank = arg.boolean("blank", false);
            if (!arg.ok())
                return bad(arg.why());
            if (at < 0 || at > int(shot->frames.size()))
                return bad(tr("frame index %1 is outside 0..%2").arg(at).arg(shot->frames.size()));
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
            arg.need("index");
            const int i = arg.integer("index", -1);
            if (!arg.ok())
                return bad(arg.why());
            if (i < 0 || i >= int(shot->frames.size()) || shot->frames.size() < 2)
                return bad(tr("frame %1 cannot be deleted (the shot has %2)").arg(i).arg(shot->frames.size()));
            commitLive();
            storeFrameRecording();
            m_project.undoStack()->push(new RemoveFrameCommand(&m_project, m_shotId, shot->frames[std::size_t(i)].id));
            if (i < m_frameIndex)
                --m_frameIndex;
            reloadSimulation(); // clamps the index when the last frame went
        } else if (type == QLatin1String("frame.move")) {
            arg.need("from");
            arg.need("to");
            const int from = arg.integer("from", -1), to = arg.integer("to", -1);
            if (!arg.ok())
                return bad(arg.why());
            const int n = int(shot->frames.size());
            if (from < 0 || from >= n || to < 0 || to >= n)
                return bad(tr("frame move %1 -> %2 is outside 0..%3").arg(from).arg(to).arg(n - 1));
            commitLive();
            const Id current = shot->frames[std::size_t(m_frameIndex)].id;
            m_project.undoStack()->push(new MoveFrameCommand(&m_project, m_shotId, from, to));
            m_frameIndex = m_project.frameIndex(m_shotId, current);
            reloadSimulation();
        } else if (type == QLatin1String("frame.select")) {
            arg.need("index");
            const int i = arg.integer("index", -1);
            if (!arg.ok())
                return bad(arg.why());
            if (i < 0 || i >= int(shot->frames.size()))
                return bad(tr("frame %1 does not exist (the shot has %2)").arg(i).arg(shot->frames.size()));
            commitLive();
            storeFrameRecording();
            m_frameIndex = i;
            reloadSimulation();
        } else if (type == QLatin1String("frame.key") || type == QLatin1String("frame.hold")) {
            const Frame& f = shot->frames[std::size_t(m_frameIndex)];
            int hold = f.hold;
            bool key = f.isKey;
            QString label = f.keyLabel;
            if (type == QLatin1String("frame.hold")) {
                arg.need("hold");
                hold = arg.integer("hold", f.hold, 1, 1000);
            } else {
                key = arg.boolean("key", true);
                label = arg.text("label", QString());
            }
            if (!arg.ok())
                return bad(arg.why());
            m_project.undoStack()->push(new SetFrameMetaCommand(&m_project, m_shotId, f.id, hold, key, label));
        } else if (type == QLatin1String("data.part")) {
            arg.need("data");
            const QString data = arg.text("data", QString());
            if (!arg.ok())
                return bad(arg.why());
            m_pendingData += data.toLatin1();
            if (m_pendingData.size() > kMaxPendingData)
                return bad(tr("data parts exceed %1 bytes").arg(kMaxPendingData));
        } else if (type == QLatin1String("canvas.load")) {
            arg.need("layer");
            arg.need("data");
            const int i = arg.integer("layer", -1);
            if (!arg.ok())
                return bad(arg.why());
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
            arg.need("palette");
            const QJsonArray palette = arg.list("palette");
            if (!arg.ok())
                return bad(arg.why());
            commitLive();
            ProjectSettings s = m_project.settings();
            QString why;
            const QByteArray json = QJsonDocument(palette).toJson(QJsonDocument::Compact);
            if (!Palette::fromJson(json, s.palette, why))
                return bad(why);
            // A palette without a pigment some layer's slots hold would leave a document that
            // names pigments it does not have (and that no file can hold).
            for (const Scene& scene : m_project.scenes())
                for (const Shot& sh : scene.shots)
                    for (const Layer& l : sh.layers)
                        for (int k : l.pigmentSlots)
                            if (k >= int(s.palette.size()))
                                return bad(tr("the new palette has %1 pigments; layer '%2' holds pigment %3")
                                               .arg(s.palette.size())
                                               .arg(l.name)
                                               .arg(k + 1));
            m_project.setSettings(s);
            m_sim->updateLayers(m_project.settings(), *m_project.shot(m_shotId));
        } else if (type == QLatin1String("paper.set")) {
            ProjectSettings s = m_project.settings();
            arg.need("substrate");
            const QString substrateId = arg.text("substrate", QString());
            // The header's paper_seed check: a whole number a seed holds, never converted otherwise.
            const double seed = arg.whole("seed", double(s.paperSeed), 0, 4294967295.0);
            if (!arg.ok())
                return bad(arg.why());
            commitLive();
            const auto substrate = sim::substrateFromId(substrateId.toStdString());
            if (!substrate)
                return bad(tr("unknown substrate '%1'").arg(substrateId));
            s.substrate = *substrate;
            s.paperSeed = std::uint32_t(seed);
            m_project.setSettings(s);
            reloadSimulation();
        } else if (type == QLatin1String("brush.select")) {
            arg.need("index");
            const int i = arg.integer("index", -1);
            if (!arg.ok())
                return bad(arg.why());
            if (i < 0 || i >= int(m_sim->tools().brushPresets().size()))
                return bad(tr("brush %1 does not exist (there are %2)").arg(i).arg(m_sim->tools().brushPresets().size()));
            m_sim->tools().setActiveBrush(i);
        } else if (type == QLatin1String("brush.keep")) {
            const bool on = arg.boolean("on", false);
            if (!arg.ok())
                return bad(arg.why());
            m_sim->tools().setKeepBrushLoad(on);
        } else if (type == QLatin1String("brush.reload")) {
            m_sim->tools().reloadBrush();
        } else if (type == QLatin1String("brush.clean")) {
            m_sim->tools().cleanBrush();
        } else if (type == QLatin1String("brush.presets")) {
            arg.need("presets");
            const QJsonArray presets = arg.list("presets");
            if (!arg.ok())
                return bad(arg.why());
            commitLive();
            ProjectSettings s = m_project.settings();
            QString why;
            const QByteArray json = QJsonDocument(presets).toJson(QJsonDocument::Compact);
            if (!brushPresetsFromJson(QString::fromUtf8(json), s.brushPresets, &why))
                return bad(why);
            if (s.brushPresets.empty())
                return bad(tr("no brush presets"));
            m_project.setSettings(s);
            m_sim->updateLayers(m_project.settings(), *m_project.shot(m_shotId));
            if (m_sim->tools().activeBrush() >= int(s.brushPresets.size()))
                m_sim->tools().setActiveBrush(0);
        } else if (type == QLatin1String("sim.step")) {
            arg.need("dt");
            const double dt = arg.number("dt", 0.0, 0.0, 10.0);
            const int count = arg.integer("count", 1, 1, 100000);
            if (!arg.ok())
                return bad(arg.why());
            for (int i = 0; i < count; ++i)
                m_sim->step(dt);
        } else if (type == QLatin1String("drying.set")) {
            ProjectSettings s = m_project.settings();
            const double speed = arg.number("speed", double(s.dryingSpeed), 0.0, 100.0);
            s.dryingPaused = arg.boolean("paused", s.dryingPaused);
            if (!arg.ok())
                return bad(arg.why());
            commitLive();
            s.dryingSpeed = float(speed);
            m_project.setSettings(s);
            m_sim->updateLayers(m_project.settings(), *m_project.shot(m_shotId));
        } else if (type == QLatin1String("dry.now")) {
            const int layer = arg.integer("layer", -1);
            if (!arg.ok())
                return bad(arg.why());
            if (layer < -1 || layer >= m_sim->layerCount())
                return bad(tr("layer %1 does not exist (the shot has %2)").arg(layer).arg(m_sim->layerCount()));
            // An undo step, as Dry Now is in the application: a recorded undo of it (or of a
            // stroke after it) finds the same steps on this stack.
            std::vector<sim::CanvasState> before;
            for (int l = 0; l < m_sim->layerCount(); ++l)
                before.push_back(m_sim->state(l));
            m_sim->dryNow(layer);
            const Shot* shot = m_project.shot(m_shotId);
            const Id frameId = shot->frames[std::size_t(m_frameIndex)].id;
            QUndoStack* stack = m_project.undoStack();
            stack->beginMacro(tr("Dry now"));
            for (int l = 0; l < m_sim->layerCount(); ++l)
                if (layer < 0 || l == layer)
                    stack->push(new PaintCommand(&m_project, m_shotId, frameId,
                                                 shot->layers[std::size_t(l)].id, before[std::size_t(l)],
                                                 m_sim->state(l), tr("Dry now")));
            stack->endMacro();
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
