#pragma once
// Edits the project's brush presets (round, flat, filbert, fan, rigger, mop, knife, and any
// the artist adds): each one's tuft geometry, stiffness, friction, splay and load. Every
// control's range is what BrushPreset::validate() accepts, so nothing typed is clamped
// behind the artist's back; names must be unique. The caller pushes the result as one undo
// step.
#include <sim/brush/BrushPreset.h>

#include <QDialog>

#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QSpinBox;

namespace ug::ui {

class BrushPresetDialog : public QDialog
{
    Q_OBJECT
public:
    explicit BrushPresetDialog(const std::vector<sim::brush::BrushPreset>& presets, QWidget* parent = nullptr);

    std::vector<sim::brush::BrushPreset> presets() const { return m_presets; }
    // Empty when every preset is valid and the names are unique, else what is wrong.
    QString problem() const;

    void selectPreset(int index);
    void addPreset();     // a copy of the selected one, named "<name> 2"
    void removePreset();  // at least one stays
    void restoreDefaults();

    void accept() override;

private:
    void showPreset();
    void readControls();
    void refreshList();

    std::vector<sim::brush::BrushPreset> m_presets;
    int m_current = 0;
    bool m_updating = false;
    QListWidget* m_list;
    QLineEdit* m_name;
    struct RealField
    {
        double sim::brush::BrushPreset::*member;
        QDoubleSpinBox* box;
    };
    std::vector<RealField> m_reals;
    QSpinBox* m_bristles;
    QSpinBox* m_segments;
    QCheckBox* m_rigid;
};

} // namespace ug::ui
