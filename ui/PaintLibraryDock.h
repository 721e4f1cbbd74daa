#pragma once
// The paint library as a dock: save the active layer of this frame as an asset, and stamp
// an asset into the active layer of whatever frame or shot is current (one undo step).
#include <QDockWidget>

class QListWidget;

namespace ug::ui {

class PaintLibrary;
class ProjectSession;
class SimulationController;

class PaintLibraryDock : public QDockWidget
{
    Q_OBJECT
public:
    // `sim` (may be null): the live frame, whose paint went on moving since its last stroke;
    // it is put into the document before a layer is saved or stamped.
    PaintLibraryDock(ProjectSession* session, PaintLibrary* library, SimulationController* sim = nullptr,
                     QWidget* parent = nullptr);

    QListWidget* list() const { return m_list; }
    bool saveActiveLayer(const QString& name, QString* error = nullptr);
    bool stampIntoActiveLayer(const QString& name, QString* error = nullptr);
    void refresh();

Q_SIGNALS:
    void message(const QString& text);

private:
    ProjectSession* m_session;
    PaintLibrary* m_library;
    SimulationController* m_sim;
    QListWidget* m_list;
};

} // namespace ug::ui
