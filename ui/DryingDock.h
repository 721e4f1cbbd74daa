#pragma once
// Drying at a glance: the project's drying speed and pause, the active layer's "stays wet"
// and speed, and "dry now". The header line says in words and colour what the paint under
// the brush is doing (drying, paused, stays wet) so the animator never has to guess.
#include <core/Document.h>

#include <QDockWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace ug::ui {

class ProjectSession;

class DryingDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit DryingDock(ProjectSession* session, QWidget* parent = nullptr);

    // One short phrase: "Drying ×1.0", "Drying paused", "Layer stays wet".
    QString statusText() const;

    void setPaused(bool paused);
    void setGlobalSpeed(double speed);
    void setLayerPermanentlyWet(bool wet);

Q_SIGNALS:
    void dryNowRequested();
    void statusChanged(const QString& text);

private:
    void refresh();
    void pushSettings(const core::ProjectSettings& s, const QString& text);

    ProjectSession* m_session;
    QLabel* m_status;
    QSlider* m_speed;
    QLabel* m_speedLabel;
    QCheckBox* m_pause;
    QCheckBox* m_wet;
    QDoubleSpinBox* m_layerSpeed;
    QPushButton* m_dryNow;
    bool m_updating = false;
};

} // namespace ug::ui
