#pragma once
// The project the window edits and where in it the artist is: the current shot, frame and
// active layer. Every widget reads "where am I" from here instead of keeping its own copy,
// so switching frame or opening a file is one signal that all views follow.
#include <core/Document.h>

#include <QObject>

#include <memory>

namespace ug::core {
class Project;
}

namespace ug::ui {

class ProjectSession : public QObject
{
    Q_OBJECT
public:
    explicit ProjectSession(QObject* parent = nullptr);
    ~ProjectSession() override;

    // Takes the project; the previous one is deleted after projectChanged() was emitted.
    void setProject(std::unique_ptr<core::Project> project);
    core::Project* project() const { return m_project.get(); }

    core::Id shotId() const { return m_shotId; }
    core::Id frameId() const { return m_frameId; }
    core::Id activeLayerId() const { return m_layerId; }
    int frameIndex() const;
    int frameCount() const;
    const core::Shot* shot() const;
    const core::Layer* activeLayer() const;

    void setShot(core::Id shotId);
    void setFrameIndex(int index);
    void setActiveLayer(core::Id layerId);

Q_SIGNALS:
    void projectChanged(ug::core::Project* project);
    void currentFrameChanged(ug::core::Id shotId, ug::core::Id frameId);
    void activeLayerChanged(ug::core::Id layerId);

private:
    void repair(); // keeps shot/frame/layer pointing at things that exist after an edit

    std::unique_ptr<core::Project> m_project;
    core::Id m_shotId = 0;
    core::Id m_frameId = 0;
    core::Id m_layerId = 0;
    int m_lastFrameIndex = 0;
};

} // namespace ug::ui
