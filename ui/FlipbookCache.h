#pragma once
// The flipbook's frames, composited and put through the display transform (8-bit QImages
// the view draws as they are), filled in the background so playback only swaps images.
// A frame whose paint changes (Project::canvasChanged) is dropped and rendered again.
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

    void setProject(core::Project* project, core::Id shotId);
    void setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display, const QString& view);
    // Renders frames first..last (shot indices) that are not cached yet, in order.
    void fill(int first, int last);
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

private:
    QPointer<core::Project> m_project;
    core::Id m_shotId = 0;
    QHash<core::Id, QImage> m_images;     // by frame id
    QHash<core::Id, quint64> m_requested; // frame id -> generation asked for
    quint64 m_generation = 0;
    int m_wantFirst = 0, m_wantLast = -1;
    std::shared_ptr<const core::ColorConfig> m_config;
    QString m_display, m_view;
    std::unique_ptr<BackgroundRenderer> m_renderer;
};

} // namespace ug::ui
