#pragma once
// What the paint is made of: the active layer's medium, the project's pigments (the Curtis
// palette and the user's own, defined by K/S or by a swatch) with the one on the brush
// selected, and the substrate (glass over the light table, or a paper).
#include <QDockWidget>

class QComboBox;
class QListWidget;

namespace ug::core {
class Project;
}

namespace ug::ui {

class ProjectSession;

class PaletteDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit PaletteDock(ProjectSession* session, QWidget* parent = nullptr);

    int currentPigment() const;
    void setCurrentPigment(int paletteIndex);
    QListWidget* pigmentList() const { return m_pigments; }
    // Opens the pigment dialog; adds the pigment as one undo step.
    void addPigment();
    void setSubstrate(int substrate);

Q_SIGNALS:
    void pigmentSelected(int paletteIndex);

private:
    void refresh();

    ProjectSession* m_session;
    QComboBox* m_medium;
    QListWidget* m_pigments;
    QComboBox* m_substrate;
    bool m_updating = false;
};

} // namespace ug::ui
