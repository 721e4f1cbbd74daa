#include "Project.h"

#include <QCoreApplication>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ug::core {

namespace {
template <typename T> void moveElement(std::vector<T>& v, int from, int to)
{
    if (from == to)
        return;
    T item = std::move(v[std::size_t(from)]);
    v.erase(v.begin() + from);
    v.insert(v.begin() + to, std::move(item));
}
} // namespace

Project::Project(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this))
{
    connect(m_undo, &QUndoStack::cleanChanged, this, [this] { Q_EMIT filePathChanged(m_filePath); });
    // QUndoStack emits indexChanged for a merge too (the index then stays the same).
    connect(m_undo, &QUndoStack::indexChanged, this, [this] { ++m_revision; });
}

Project::~Project() = default;

double Project::emptyProjectBytes(const ProjectSettings& settings, int scenes, int shotsPerScene,
                                  int framesPerShot, int layersPerShot)
{
    const double tiles = std::ceil(settings.geometry.width / double(sim::kTileSize)) *
                         std::ceil(settings.geometry.height / double(sim::kTileSize));
    const double channels = sim::CanvasState::channelCountFor(settings.pigmentSlotsPerLayer);
    // A canvas: its plane table (a shared pointer per tile and channel, and the allocator's
    // share) and its bookkeeping; a frame and a shot: their records. Calibrated on the CLI's
    // peak memory (new, then saved): 2000 frames of 10 layers of 1024^2 cells 2.9 GB (this
    // says 2.2), 200000 one-frame shots of 64^2 cells 0.48 GB (this says 0.58).
    const double canvas = tiles * channels * double(sizeof(sim::PlanePtr)) * 1.25 + 1000.0;
    const double shots = double(scenes) * double(shotsPerScene);
    return shots * (1000.0 + double(framesPerShot) * (500.0 + double(layersPerShot) * canvas));
}

bool Project::scaledGeometry(const sim::CanvasGeometry& in, double scale, sim::CanvasGeometry& out,
                             QString* error)
{
    const sim::CanvasGeometry g = in; // out may be in
    out = g;
    out.width = std::max(1, int(std::lround(g.width * scale)));
    out.height = std::max(1, int(std::lround(g.height * scale)));
    const double ax = out.widthMm / out.width, ay = out.heightMm / out.height;
    if (std::abs(ax - ay) <= 1e-6 * std::max(ax, ay))
        return true;
    // Square cells need a whole multiple of the smallest grid of the canvas's proportions.
    const int d = std::gcd(g.width, g.height);
    const double nearest = std::max(1.0, std::round(scale * d)) / d;
    if (error)
        *error =
            QCoreApplication::translate(
                "ug::core::Project", "scale %1 makes the %2x%3-cell canvas %4x%5 cells, whose cells are not "
                                     "square (%6 x %7 mm); the nearest scale that keeps them square is %8")
                .arg(scale)
                .arg(g.width)
                .arg(g.height)
                .arg(out.width)
                .arg(out.height)
                .arg(ax, 0, 'g', 6)
                .arg(ay, 0, 'g', 6)
                .arg(nearest, 0, 'g', 8);
    return false;
}

std::unique_ptr<Project> Project::create(const ProjectSettings& settings, int scenes, int shotsPerScene,
                                         int framesPerShot, int layersPerShot)
{
    auto check = [](bool ok, const char* what, double value) {
        if (!ok)
            throw std::invalid_argument(std::string(what) + " " + std::to_string(value) + " is out of range");
    };
    check(settings.geometry.width >= 1 && settings.geometry.height >= 1 && settings.geometry.width <= 16384 &&
              settings.geometry.height <= 16384,
          "canvas size (cells, 1 to 16384 a side)",
          settings.geometry.width < 1 || settings.geometry.width > 16384 ? settings.geometry.width
                                                                         : settings.geometry.height);
    {
        const double w = settings.geometry.widthMm, h = settings.geometry.heightMm;
        const auto fits = [](double mm) { return mm > 0.0 && mm <= sim::CanvasGeometry::kMaxMm; };
        check(fits(w) && fits(h), "canvas size in mm (more than 0 and at most 10000 a side)",
              fits(w) ? h : w);
    }
    check(settings.geometry.isValid(), "canvas geometry", settings.geometry.width);
    {
        const double ax = settings.geometry.widthMm / settings.geometry.width;
        const double ay = settings.geometry.heightMm / settings.geometry.height;
        if (std::abs(ax - ay) > 1e-6 * std::max(ax, ay))
            throw std::invalid_argument("canvas cells must be square: " + std::to_string(ax) + " x " +
                                        std::to_string(ay) + " mm per cell (match the mm size to the cell size)");
    }
    check(settings.fps > 0.0 && settings.fps <= 1000.0, "frame rate", settings.fps);
    check(scenes >= 1 && scenes <= 10000, "scene count", scenes);
    check(shotsPerScene >= 1 && shotsPerScene <= 10000, "shot count", shotsPerScene);
    check(framesPerShot >= 1 && framesPerShot <= 100000, "frame count", framesPerShot);
    check(layersPerShot >= 1 && layersPerShot <= 256, "layer count", layersPerShot);
    check(settings.pigmentSlotsPerLayer >= 0 && settings.pigmentSlotsPerLayer <= sim::kMaxPigmentSlots,
          "pigment slots per layer", settings.pigmentSlotsPerLayer);
    if (const double bytes = emptyProjectBytes(settings, scenes, shotsPerScene, framesPerShot, layersPerShot);
        bytes > kMaxNewProjectBytes)
        throw std::invalid_argument(
            QCoreApplication::translate(
                "ug::core::Project",
                "%1 scene(s) x %2 shot(s) x %3 frame(s) x %4 layer(s) of %5x%6 cells would "
                "take about %7 GiB of memory before any paint (at most %8 GiB)")
                .arg(scenes)
                .arg(shotsPerScene)
                .arg(framesPerShot)
                .arg(layersPerShot)
                .arg(settings.geometry.width)
                .arg(settings.geometry.height)
                .arg(bytes / (1024.0 * 1024.0 * 1024.0), 0, 'f', 1)
                .arg(kMaxNewProjectBytes / (1024.0 * 1024.0 * 1024.0), 0, 'f', 0)
                .toStdString());

    auto project = std::make_unique<Project>();
    project->m_settings = settings;
    const sim::CanvasState empty = project->emptyCanvas();
    for (int s = 0; s < scenes; ++s) {
        Scene scene;
        scene.id = project->allocateId();
        scene.name = QCoreApplication::translate("ug::core::Project", "Scene %1").arg(s + 1);
        for (int h = 0; h < shotsPerScene; ++h) {
            Shot shot;
            shot.id = project->allocateId();
            shot.name = QCoreApplication::translate("ug::core::Project", "Shot %1").arg(h + 1);
            for (int l = 0; l < layersPerShot; ++l) {
                Layer layer;
                layer.id = project->allocateId();
                layer.name = QCoreApplication::translate("ug::core::Project", "Layer %1").arg(l + 1);
                layer.pigmentSlots.assign(std::size_t(settings.pigmentSlotsPerLayer), -1);
                shot.layers.push_back(std::move(layer));
            }
            for (int f = 0; f < framesPerShot; ++f) {
                Frame frame;
                frame.id = project->allocateId();
                frame.canvases.assign(std::size_t(layersPerShot), empty);
                shot.frames.push_back(std::move(frame));
            }
            scene.shots.push_back(std::move(shot));
        }
        project->m_scenes.push_back(std::move(scene));
    }
    return project;
}

int Project::shotCount() const
{
    int n = 0;
    for (const auto& s : m_scenes)
        n += int(s.shots.size());
    return n;
}

int Project::frameCount() const
{
    int n = 0;
    for (const auto& s : m_scenes)
        for (const auto& h : s.shots)
            n += int(h.frames.size());
    return n;
}

const Scene* Project::scene(Id id) const
{
    for (const auto& s : m_scenes)
        if (s.id == id)
            return &s;
    return nullptr;
}

Scene* Project::sceneMut(Id id)
{
    return const_cast<Scene*>(std::as_const(*this).scene(id));
}

ShotRef Project::shotRef(Id shotId) const
{
    for (int s = 0; s < int(m_scenes.size()); ++s)
        for (int h = 0; h < int(m_scenes[std::size_t(s)].shots.size()); ++h)
            if (m_scenes[std::size_t(s)].shots[std::size_t(h)].id == shotId)
                return {s, h};
    return {};
}

const Shot* Project::shot(Id id) const
{
    const ShotRef r = shotRef(id);
    return r.isValid() ? &m_scenes[std::size_t(r.scene)].shots[std::size_t(r.shot)] : nullptr;
}

Shot* Project::shotMut(Id id)
{
    return const_cast<Shot*>(std::as_const(*this).shot(id));
}

int Project::layerIndex(Id shotId, Id layerId) const
{
    const Shot* s = shot(shotId);
    if (!s)
        return -1;
    for (int i = 0; i < int(s->layers.size()); ++i)
        if (s->layers[std::size_t(i)].id == layerId)
            return i;
    return -1;
}

const Layer* Project::layer(Id shotId, Id layerId) const
{
    const int i = layerIndex(shotId, layerId);
    return i < 0 ? nullptr : &shot(shotId)->layers[std::size_t(i)];
}

int Project::frameIndex(Id shotId, Id frameId) const
{
    const Shot* s = shot(shotId);
    if (!s)
        return -1;
    for (int i = 0; i < int(s->frames.size()); ++i)
        if (s->frames[std::size_t(i)].id == frameId)
            return i;
    return -1;
}

const Frame* Project::frame(Id shotId, Id frameId) const
{
    const int i = frameIndex(shotId, frameId);
    return i < 0 ? nullptr : &shot(shotId)->frames[std::size_t(i)];
}

const sim::CanvasState* Project::canvas(Id shotId, Id frameId, Id layerId) const
{
    const Frame* f = frame(shotId, frameId);
    const int l = layerIndex(shotId, layerId);
    if (!f || l < 0)
        return nullptr;
    return &f->canvases[std::size_t(l)];
}

sim::CanvasState Project::emptyCanvas() const
{
    return sim::CanvasState(m_settings.geometry.width, m_settings.geometry.height,
                            m_settings.pigmentSlotsPerLayer);
}

void Project::setFilePath(const QString& path)
{
    if (path == m_filePath)
        return;
    m_filePath = path;
    Q_EMIT filePathChanged(path);
}

bool Project::isModified() const
{
    return !m_undo->isClean();
}

void Project::setSettings(const ProjectSettings& settings)
{
    m_settings = settings;
    Q_EMIT settingsChanged();
}

void Project::insertScene(int index, Scene scene)
{
    m_scenes.insert(m_scenes.begin() + index, std::move(scene));
    Q_EMIT structureChanged();
}

Scene Project::takeScene(int index)
{
    Scene s = std::move(m_scenes[std::size_t(index)]);
    m_scenes.erase(m_scenes.begin() + index);
    Q_EMIT structureChanged();
    return s;
}

void Project::setSceneName(Id sceneId, const QString& name)
{
    if (Scene* s = sceneMut(sceneId)) {
        s->name = name;
        Q_EMIT structureChanged();
    }
}

void Project::insertShot(Id sceneId, int index, Shot shot)
{
    Scene* s = sceneMut(sceneId);
    s->shots.insert(s->shots.begin() + index, std::move(shot));
    Q_EMIT structureChanged();
}

Shot Project::takeShot(Id shotId)
{
    const ShotRef r = shotRef(shotId);
    auto& shots = m_scenes[std::size_t(r.scene)].shots;
    Shot s = std::move(shots[std::size_t(r.shot)]);
    shots.erase(shots.begin() + r.shot);
    Q_EMIT structureChanged();
    return s;
}

void Project::setShotName(Id shotId, const QString& name)
{
    if (Shot* s = shotMut(shotId)) {
        s->name = name;
        Q_EMIT structureChanged();
    }
}

void Project::setReference(Id shotId, const ReferenceImage& reference)
{
    if (Shot* s = shotMut(shotId)) {
        s->reference = reference;
        Q_EMIT referenceChanged(shotId);
    }
}

void Project::setGuides(Id shotId, const std::vector<Guide>& guides)
{
    if (Shot* s = shotMut(shotId)) {
        s->guides = guides;
        Q_EMIT guidesChanged(shotId);
    }
}

void Project::insertFrame(Id shotId, int index, Frame frame)
{
    Shot* s = shotMut(shotId);
    s->frames.insert(s->frames.begin() + index, std::move(frame));
    Q_EMIT framesChanged(shotId);
}

Frame Project::takeFrame(Id shotId, int index)
{
    Shot* s = shotMut(shotId);
    Frame f = std::move(s->frames[std::size_t(index)]);
    s->frames.erase(s->frames.begin() + index);
    Q_EMIT framesChanged(shotId);
    return f;
}

void Project::moveFrame(Id shotId, int from, int to)
{
    moveElement(shotMut(shotId)->frames, from, to);
    Q_EMIT framesChanged(shotId);
}

void Project::setFrameMeta(Id shotId, Id frameId, int hold, bool isKey, const QString& keyLabel)
{
    Shot* s = shotMut(shotId);
    const int i = frameIndex(shotId, frameId);
    Frame& f = s->frames[std::size_t(i)];
    f.hold = hold;
    f.isKey = isKey;
    f.keyLabel = keyLabel;
    Q_EMIT framesChanged(shotId);
}

void Project::setRecordedInput(Id shotId, Id frameId, const QByteArray& input)
{
    Shot* s = shotMut(shotId);
    s->frames[std::size_t(frameIndex(shotId, frameId))].recordedInput = input;
    ++m_revision; // a document to save, though nothing on screen changed
    Q_EMIT recordedInputChanged(shotId, frameId);
}

void Project::insertLayer(Id shotId, int index, Layer layer, std::vector<sim::CanvasState> canvases)
{
    Shot* s = shotMut(shotId);
    if (canvases.size() != s->frames.size())
        throw std::logic_error("insertLayer: one canvas per frame expected");
    s->layers.insert(s->layers.begin() + index, std::move(layer));
    for (std::size_t f = 0; f < s->frames.size(); ++f)
        s->frames[f].canvases.insert(s->frames[f].canvases.begin() + index, std::move(canvases[f]));
    Q_EMIT layersChanged(shotId);
}

std::pair<Layer, std::vector<sim::CanvasState>> Project::takeLayer(Id shotId, int index)
{
    Shot* s = shotMut(shotId);
    Layer layer = std::move(s->layers[std::size_t(index)]);
    s->layers.erase(s->layers.begin() + index);
    std::vector<sim::CanvasState> canvases;
    canvases.reserve(s->frames.size());
    for (auto& f : s->frames) {
        canvases.push_back(std::move(f.canvases[std::size_t(index)]));
        f.canvases.erase(f.canvases.begin() + index);
    }
    Q_EMIT layersChanged(shotId);
    return {std::move(layer), std::move(canvases)};
}

void Project::moveLayer(Id shotId, int from, int to)
{
    Shot* s = shotMut(shotId);
    moveElement(s->layers, from, to);
    for (auto& f : s->frames)
        moveElement(f.canvases, from, to);
    Q_EMIT layersChanged(shotId);
}

void Project::setLayer(Id shotId, const Layer& layer)
{
    Shot* s = shotMut(shotId);
    const int i = layerIndex(shotId, layer.id);
    s->layers[std::size_t(i)] = layer;
    Q_EMIT layersChanged(shotId);
}

void Project::setCanvas(Id shotId, Id frameId, Id layerId, sim::CanvasState canvas)
{
    Shot* s = shotMut(shotId);
    const int f = frameIndex(shotId, frameId);
    const int l = layerIndex(shotId, layerId);
    s->frames[std::size_t(f)].canvases[std::size_t(l)] = std::move(canvas);
    ++m_revision; // also paint drying, which is committed without an undo step
    Q_EMIT canvasChanged(shotId, frameId, layerId);
}

void Project::resetDocument(ProjectSettings settings, std::vector<Scene> scenes, Id nextId)
{
    m_settings = std::move(settings);
    m_scenes = std::move(scenes);
    m_nextId = nextId;
    m_undo->clear();
    ++m_revision;
    Q_EMIT settingsChanged();
    Q_EMIT structureChanged();
}

} // namespace ug::core
