#pragma once
// Small pictures of the timeline's cells (one layer of one frame), rendered off the GUI
// thread by a BackgroundRenderer and kept until the cell's canvas changes
// (Project::canvasChanged). A missing or stale picture is asked for and arrives later
// through thumbnailReady(); until then the old one (or none) is shown.
#include <core/Document.h>

#include <QHash>
#include <QImage>
#include <QObject>
#include <QPointer>

#include <memory>

namespace ug::core {
class ColorConfig;
class Project;
}

namespace ug::ui {

class BackgroundRenderer;

class ThumbnailCache : public QObject
{
    Q_OBJECT
public:
    explicit ThumbnailCache(QObject* parent = nullptr);
    ~ThumbnailCache() override;

    void setProject(core::Project* project, core::Id shotId);
    void setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display, const QString& view);
    void setMaxWidth(int pixels) { m_maxWidth = pixels; }
    // The picture of a cell, possibly stale or null; asks for a fresh one when needed.
    QImage thumbnail(core::Id frameId, core::Id layerId);
    bool isIdle() const;
    int size() const { return int(m_entries.size()); }

Q_SIGNALS:
    void thumbnailReady(ug::core::Id frameId, ug::core::Id layerId);

private:
    struct Key
    {
        core::Id frame = 0, layer = 0;
        bool operator==(const Key& o) const { return frame == o.frame && layer == o.layer; }
    };
    friend size_t qHash(const Key& k, size_t seed) { return qHashMulti(seed, k.frame, k.layer); }
    struct Entry
    {
        QImage image;
        quint64 generation = 0; // bumped on every change of the cell
        quint64 rendered = 0;   // generation the image shows
        bool requested = false;
    };
    void invalidate(core::Id frameId, core::Id layerId);

    QPointer<core::Project> m_project;
    core::Id m_shotId = 0;
    QHash<Key, Entry> m_entries;
    quint64 m_generation = 0;
    int m_maxWidth = 72;
    std::shared_ptr<const core::ColorConfig> m_config;
    QString m_display, m_view;
    std::unique_ptr<BackgroundRenderer> m_renderer;
};

} // namespace ug::ui
