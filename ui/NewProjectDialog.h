#pragma once
// File > New: the canvas size in cells and in millimetres (kept in proportion), the frame
// rate, the substrate and how many layers the first shot starts with.
#include <core/Document.h>

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace ug::ui {

class NewProjectDialog : public QDialog
{
    Q_OBJECT
public:
    explicit NewProjectDialog(QWidget* parent = nullptr);

    // Cells are square: the height in mm is the width's times the cell ratio, exactly (the
    // height box shows it to 0.1 mm; with "Square cells" off, OK waits for a height that
    // matches to that precision).
    core::ProjectSettings settings() const;
    int layers() const;
    void setCanvas(int widthCells, int heightCells, double widthMm, double heightMm);

private:
    void syncFromWidth();
    void updateInfo();

    QLineEdit* m_name;
    QSpinBox* m_width;
    QSpinBox* m_height;
    QDoubleSpinBox* m_widthMm;
    QDoubleSpinBox* m_heightMm;
    QCheckBox* m_square;
    QDoubleSpinBox* m_fps;
    QComboBox* m_substrate;
    QSpinBox* m_layers;
    QLabel* m_info;
    QPushButton* m_ok = nullptr;
    bool m_syncing = false;
};

} // namespace ug::ui
