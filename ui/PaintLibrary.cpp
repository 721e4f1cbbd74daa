#include "PaintLibrary.h"

#include <core/Project.h>
#include <core/ProjectStore.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace ug::ui {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("ug::ui::PaintLibrary", s);
}

QString safeName(const QString& name)
{
    QString out;
    for (const QChar c : name.trimmed())
        out += (c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_') || c == QLatin1Char(' '))
                   ? c
                   : QLatin1Char('_');
    return out.isEmpty() ? QStringLiteral("asset") : out;
}
} // namespace

PaintLibrary::PaintLibrary(const QString& directory) : m_dir(directory.isEmpty() ? defaultDirectory() : directory) {}

QString PaintLibrary::defaultDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/paint-library");
}

QStringList PaintLibrary::assets() const
{
    QStringList out;
    for (const QFileInfo& fi : QDir(m_dir).entryInfoList({QStringLiteral("*.ugproj")}, QDir::Files, QDir::Time))
        out << fi.completeBaseName();
    return out;
}

QString PaintLibrary::pathOf(const QString& name) const
{
    return m_dir + QLatin1Char('/') + safeName(name) + QStringLiteral(".ugproj");
}

bool PaintLibrary::remove(const QString& name) const
{
    return QFile::remove(pathOf(name));
}

bool PaintLibrary::saveLayer(const core::Project& project, core::Id shotId, core::Id frameId, core::Id layerId,
                             const QString& name, QString* error) const
{
    const core::Layer* layer = project.layer(shotId, layerId);
    const core::Frame* frame = project.frame(shotId, frameId);
    const sim::CanvasState* canvas = project.canvas(shotId, frameId, layerId);
    if (!layer || !frame || !canvas) {
        if (error)
            *error = tr("There is no layer to save.");
        return false;
    }
    // One scene, one shot, one frame, one layer: the document of the asset.
    core::DocumentSnapshot doc;
    doc.settings = project.settings();
    doc.settings.name = name;
    core::Scene scene;
    scene.id = 1;
    scene.name = name;
    core::Shot shot;
    shot.id = 2;
    shot.name = name;
    core::Layer l = *layer;
    l.id = 3;
    l.mask = sim::TiledGrid();
    l.maskEnabled = false;
    shot.layers.push_back(l);
    core::Frame f;
    f.id = 4;
    f.canvases.push_back(*canvas);
    shot.frames.push_back(std::move(f));
    scene.shots.push_back(std::move(shot));
    doc.scenes.push_back(std::move(scene));
    doc.nextId = 5;
    QDir().mkpath(m_dir);
    const core::ProjectStore::Result r = core::ProjectStore::save(doc, pathOf(name));
    if (!r.ok && error)
        *error = r.error;
    return r.ok;
}

bool PaintLibrary::stamp(const QString& name, const core::Project& project, core::Id shotId, core::Id frameId,
                         core::Id layerId, Stamp& out, QString* error) const
{
    auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return false;
    };
    const core::Layer* target = project.layer(shotId, layerId);
    const sim::CanvasState* canvas = project.canvas(shotId, frameId, layerId);
    if (!target || !canvas)
        return fail(tr("There is no layer to stamp into."));
    std::unique_ptr<core::Project> asset;
    const core::ProjectStore::Result r = core::ProjectStore::load(pathOf(name), asset);
    if (!r.ok)
        return fail(r.error);
    const core::Shot& ashot = asset->scenes().front().shots.front();
    if (ashot.layers.empty() || ashot.frames.empty())
        return fail(tr("The asset '%1' holds no paint.").arg(name));
    const core::Layer& alayer = ashot.layers.front();
    const sim::CanvasState& src = ashot.frames.front().canvases.front();
    if (src.width() != canvas->width() || src.height() != canvas->height())
        return fail(tr("The asset '%1' is %2 \u00d7 %3 cells; this canvas is %4 \u00d7 %5.")
                        .arg(name)
                        .arg(src.width())
                        .arg(src.height())
                        .arg(canvas->width())
                        .arg(canvas->height()));

    // The asset's slot k holds asset palette entry alayer.pigmentSlots[k]; find (or take) the
    // target slot holding the same pigment of this project's palette.
    out.layer = *target;
    out.layerChanged = false;
    const auto& palette = project.settings().palette;
    const auto& apalette = asset->settings().palette;
    std::vector<int> slotMap(std::size_t(src.pigmentSlots()), -1);
    for (int k = 0; k < src.pigmentSlots(); ++k) {
        const bool used = src.grid().sum(sim::CanvasState::suspendedChannel(k)) != 0.0 ||
                          src.grid().sum(sim::CanvasState::depositedChannel(k)) != 0.0;
        const int ap = k < int(alayer.pigmentSlots.size()) ? alayer.pigmentSlots[std::size_t(k)] : -1;
        if (!used || ap < 0 || ap >= int(apalette.size()))
            continue;
        int pi = -1;
        for (std::size_t i = 0; i < palette.size(); ++i)
            if (palette[i] == apalette[std::size_t(ap)])
                pi = int(i);
        if (pi < 0)
            return fail(tr("The pigment '%1' of the asset is not in this project's palette.")
                            .arg(QString::fromStdString(apalette[std::size_t(ap)].name)));
        int slot = -1;
        for (std::size_t s = 0; s < out.layer.pigmentSlots.size(); ++s)
            if (out.layer.pigmentSlots[s] == pi)
                slot = int(s);
        for (std::size_t s = 0; s < out.layer.pigmentSlots.size() && slot < 0; ++s)
            if (out.layer.pigmentSlots[s] < 0) {
                out.layer.pigmentSlots[s] = pi;
                slot = int(s);
                out.layerChanged = true;
            }
        if (slot < 0 || slot >= canvas->pigmentSlots())
            return fail(tr("The layer '%1' has no free pigment slot for '%2'.")
                            .arg(target->name, QString::fromStdString(apalette[std::size_t(ap)].name)));
        slotMap[std::size_t(k)] = slot;
    }

    out.canvas = *canvas;
    sim::TiledGrid& dst = out.canvas.grid();
    const sim::TiledGrid& sg = src.grid();
    for (int t = 0; t < sg.tileCount(); ++t) {
        if (sg.isTileEmpty(t))
            continue;
        for (int c = 0; c < sim::kFixedChannels; ++c)
            dst.setPlane(t, c, sg.planePtr(t, c));
        for (int k = 0; k < src.pigmentSlots(); ++k) {
            const int s = slotMap[std::size_t(k)];
            if (s < 0)
                continue;
            dst.setPlane(t, sim::CanvasState::suspendedChannel(s), sg.planePtr(t, sim::CanvasState::suspendedChannel(k)));
            dst.setPlane(t, sim::CanvasState::depositedChannel(s), sg.planePtr(t, sim::CanvasState::depositedChannel(k)));
        }
    }
    return true;
}

} // namespace ug::ui
