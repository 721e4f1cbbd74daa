#pragma once
// The timeline (exposure sheet) of the current shot: a column per frame with thumbnails,
// frame numbers, key marks and holds, a row per layer (top layer first), the current frame
// marked. Press or drag over it to scrub (the frame under the mouse becomes current, the
// row's layer active); the context menu holds the frame operations. Scene and shot
// selectors navigate the project; the flipbook's mode and range sit in its bar. Every edit
// goes through core::TimelineModel or the Frame actions, so it lands on the undo stack.
#include <core/Document.h>
#include <core/Flipbook.h>

#include <QDockWidget>
#include <QList>

class QAction;
class QComboBox;
class QLabel;
class QSpinBox;
class QTableView;
class QToolButton;

namespace ug::core {
class ColorConfig;
class Project;
class TimelineModel;
}

namespace ug::ui {

class ProjectSession;
class ThumbnailCache;
class TimelineDelegate;

class TimelineDock : public QDockWidget
{
    Q_OBJECT
public:
    TimelineDock(ProjectSession* session, QWidget* parent = nullptr);
    ~TimelineDock() override;

    QTableView* view() const { return m_view; }
    // "Frame 4 of 5 (drawing 2 of 3)": drawing `drawing` (an index) in frames as the timeline's
    // header counts them, holds included.
    static QString frameText(const core::Shot* shot, int drawing);
    core::TimelineModel* model() const { return m_model; }
    ThumbnailCache* thumbnails() const { return m_thumbs; }
    void setContextActions(const QList<QAction*>& actions) { m_contextActions = actions; }
    void setFlipAction(QAction* play);
    void setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display, const QString& view);

    core::Flipbook::Mode flipMode() const;
    void setFlipMode(core::Flipbook::Mode mode);
    // The flipbook range as shot indices (first..last); the whole shot by default.
    std::pair<int, int> flipRange() const;
    void setFlipRange(int first, int last);
    // While the flipbook plays: the column it shows (-1: back to the current frame).
    void setPlayhead(int column);

Q_SIGNALS:
    void labelRequested();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void onProjectChanged(core::Project* project);
    void onCurrentFrameChanged();
    void refreshNavigation();
    void refreshMarker();
    void scrubTo(const QPoint& viewportPos);

    ProjectSession* m_session;
    core::TimelineModel* m_model;
    ThumbnailCache* m_thumbs;
    TimelineDelegate* m_delegate;
    QTableView* m_view;
    QComboBox* m_scene;
    QComboBox* m_shot;
    QComboBox* m_mode;
    QSpinBox* m_from;
    QSpinBox* m_to;
    QToolButton* m_play;
    QLabel* m_info;
    QList<QAction*> m_contextActions;
    core::Id m_modelShot = 0;
    int m_playhead = -1;
    bool m_updating = false;
    bool m_scrubbing = false;
};

} // namespace ug::ui
