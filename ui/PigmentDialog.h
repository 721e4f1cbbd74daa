#pragma once
// Defines a user pigment: either by its Kubelka-Munk absorption K and scattering S per
// channel, or by a painted swatch measured over white and over black (the swatch inversion
// of sim::KubelkaMunk). An impossible swatch is refused with the reason.
#include <sim/Pigment.h>

#include <QColor>
#include <QDialog>

#include <array>

class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QStackedWidget;

namespace ug::ui {

class PigmentDialog : public QDialog
{
    Q_OBJECT
public:
    explicit PigmentDialog(QWidget* parent = nullptr);

    sim::Pigment pigment() const { return m_pigment; }
    bool isValid() const { return m_valid; }

    // For tests and scripts: fill the swatch mode.
    void setSwatch(const QColor& overWhite, const QColor& overBlack);
    void setKS(const std::array<float, 3>& K, const std::array<float, 3>& S);
    void setName(const QString& name);

private:
    void recompute();
    void pickColor(bool white);

    QLineEdit* m_name = nullptr;
    QRadioButton* m_byKS = nullptr;
    QRadioButton* m_bySwatch = nullptr;
    QStackedWidget* m_pages = nullptr;
    std::array<QDoubleSpinBox*, 3> m_K{};
    std::array<QDoubleSpinBox*, 3> m_S{};
    QPushButton* m_whiteButton = nullptr;
    QPushButton* m_blackButton = nullptr;
    QColor m_overWhite{200, 120, 90};
    QColor m_overBlack{60, 30, 25};
    QDoubleSpinBox* m_density = nullptr;
    QDoubleSpinBox* m_staining = nullptr;
    QDoubleSpinBox* m_granulation = nullptr;
    QLabel* m_preview = nullptr;
    QLabel* m_error = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
    sim::Pigment m_pigment;
    bool m_valid = false;
};

} // namespace ug::ui
