#pragma once
// The flipbook's frames, composited and put through the display transform (8-bit QImages
// the view draws as they are), filled in the background so playback only swaps images.
// A frame whose paint changes (Project::canvasChanged) is dropped and rendered again; a
// layer edit that changes how frames composite, a settings or a display change drop all.
// Images are kept by frame id, so they survive scrubbing and frame inserts, moves, deletes.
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

class FlipbookCache : public QObject
{
    Q_OBJECT
public:
    explicit FlipbookCache(QObject* parent = nullptr);
    ~FlipbookCache() override;

    // Keeps what is cached when the project and the shot are the ones it has.
    void setProject(core::Project* project, core::Id shotId);
    void setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display, const QString& view);
    // Renders frames first..last (shot indices) that are not cached yet, in order.
    void fill(int first, int last);
    // Renders one frame if it is neither cached nor on its way (it was dropped since the
    // fill: its paint changed, or the cache was cleared).
    void request(int frameIndex);
    // Null when the frame is not cached (yet).
    QImage image(int frameIndex) const;
    bool contains(int frameIndex) const { return !image(frameIndex).isNull(); }
    bool isComplete(int first, int last) const;
    bool isIdle() const;
    int cachedCount() const { return int(m_images.size()); }
    void clear();

Q_SIGNALS:
    void frameCached(int frameIndex);
    void progress(int cached, int wanted);
    // A frame could not be composited (asked for again, it is tried again).
    void frameFailed(int frameIndex, const QString& message);

private:
    void onLayersChanged(core::Id shotId);
    int indexOf(core::Id frameId);
    bool isWanted(core::Id frameId);
    void post(const core::Shot& shot, int frameIndex, const core::ProjectSettings& settings);

    QPointer<core::Project> m_project;
    core::Id m_shotId = 0;
    std::vector<core::Layer> m_layers; // the layers the images were composited with
    QHash<core::Id, QImage> m_images;  // by frame id
    // Frame id -> serial of the render in flight for it: a result whose serial is not the one
    // asked for last (the paint changed meanwhile, or the cache was cleared) is dropped.
    QHash<core::Id, quint64> m_requested;
    quint64 m_serial = 0;
    QHash<core::Id, int> m_index; // frame id -> index in the shot, rebuilt after a frame edit
    bool m_indexValid = false;
    int m_wantFirst = 0, m_wantLast = -1;
    int m_wantedCached = 0; // how many of frames m_wantFirst..m_wantLast are cached
    bool m_countValid = false;
    std::shared_ptr<const core::ColorConfig> m_config;
    QString m_display, m_view;
    std::unique_ptr<BackgroundRenderer> m_renderer;
};

} // namespace ug::ui
