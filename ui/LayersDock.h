#pragma once
// The layers of the current shot, top first: add, delete, duplicate, reorder, rename, hide,
// lock, opacity and medium, and the layer's mask (paint/erase it, invert, enable, show as an
// overlay). Every edit goes through core::LayerModel or an undo command; the dock never
// writes the document.
#include <core/Document.h>

#include <QDockWidget>

class QCheckBox;
class QComboBox;
class QListView;
class QSlider;
class QToolButton;

namespace ug::core {
class LayerModel;
class Project;
}

namespace ug::ui {

class ProjectSession;

class LayersDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit LayersDock(ProjectSession* session, QWidget* parent = nullptr);

    core::LayerModel* model() const { return m_model; }
    QListView* view() const { return m_view; }
    bool maskOverlayShown() const;
    // The "Show" box, kept with View > Show Mask Overlay (maskOverlayToggled when it changes).
    void setMaskOverlayShown(bool shown);

    // Actions, also used by the Layer menu.
    void addLayer();
    void removeLayer();
    void duplicateLayer();
    void moveLayer(int delta); // +1 up, -1 down
    void toggleLock();
    void toggleVisible();
    void invertMask();
    void setMaskEnabled(bool on);
    void clearMask();

Q_SIGNALS:
    void maskOverlayToggled(bool shown);
    // The mask tools are tools of the tools dock; the dock asks for them.
    void maskToolRequested(bool erase);

private:
    void onProjectChanged(core::Project* project);
    void onActiveLayerChanged(core::Id layerId);
    void onSelectionChanged();
    void refreshControls();
    QModelIndex activeIndex() const;
    bool setActive(int role, const QVariant& value);

    ProjectSession* m_session;
    core::LayerModel* m_model;
    QListView* m_view;
    QSlider* m_opacity;
    QComboBox* m_medium;
    QToolButton* m_lock;
    QCheckBox* m_maskEnabled;
    QCheckBox* m_maskInverted;
    QCheckBox* m_maskOverlay;
    bool m_updating = false;
};

} // namespace ug::ui
