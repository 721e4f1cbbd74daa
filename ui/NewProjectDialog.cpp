#include "NewProjectDialog.h"

#include "MediumNames.h"

#include <core/Palette.h>

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace ug::ui {

NewProjectDialog::NewProjectDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("New Project"));
    auto* v = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_name = new QLineEdit(tr("Untitled"), this);
    form->addRow(tr("Name"), m_name);

    auto pair = [this](QWidget* a, QWidget* b) {
        auto* w = new QWidget(this);
        auto* h = new QHBoxLayout(w);
        h->setContentsMargins(0, 0, 0, 0);
        h->addWidget(a);
        h->addWidget(new QLabel(QStringLiteral("\u00d7"), w));
        h->addWidget(b);
        return w;
    };
    m_width = new QSpinBox(this);
    m_height = new QSpinBox(this);
    for (QSpinBox* s : {m_width, m_height}) {
        s->setRange(64, 8192);
        s->setSingleStep(64);
        s->setSuffix(tr(" px"));
    }
    m_width->setObjectName(QStringLiteral("newWidth"));
    m_height->setObjectName(QStringLiteral("newHeight"));
    form->addRow(tr("Canvas"), pair(m_width, m_height));
    m_widthMm = new QDoubleSpinBox(this);
    m_heightMm = new QDoubleSpinBox(this);
    for (QDoubleSpinBox* s : {m_widthMm, m_heightMm}) {
        s->setRange(5.0, 2000.0);
        s->setDecimals(1);
        s->setSuffix(tr(" mm"));
    }
    form->addRow(tr("Glass"), pair(m_widthMm, m_heightMm));
    m_square = new QCheckBox(tr("Square cells (height in mm follows the pixels)"), this);
    m_square->setChecked(true);
    m_square->setObjectName(QStringLiteral("newSquare"));
    m_heightMm->setObjectName(QStringLiteral("newHeightMm"));
    form->addRow(QString(), m_square);
    m_fps = new QDoubleSpinBox(this);
    m_fps->setObjectName(QStringLiteral("newFps"));
    m_fps->setRange(1.0, 120.0);
    m_fps->setDecimals(3);
    m_fps->setValue(24.0);
    m_fps->setSuffix(tr(" fps"));
    form->addRow(tr("Frame rate"), m_fps);
    m_substrate = new QComboBox(this);
    for (int i = 0; i < sim::kSubstrateCount; ++i)
        m_substrate->addItem(MediumNames::substrate(sim::Substrate(i)), i);
    form->addRow(tr("Substrate"), m_substrate);
    m_layers = new QSpinBox(this);
    m_layers->setRange(1, 32);
    m_layers->setValue(2);
    form->addRow(tr("Layers"), m_layers);
    v->addLayout(form);
    m_info = new QLabel(this);
    v->addWidget(m_info);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    v->addWidget(buttons);

    for (QSpinBox* s : {m_width, m_height})
        connect(s, &QSpinBox::valueChanged, this, &NewProjectDialog::syncFromWidth);
    connect(m_widthMm, &QDoubleSpinBox::valueChanged, this, &NewProjectDialog::syncFromWidth);
    connect(m_heightMm, &QDoubleSpinBox::valueChanged, this, &NewProjectDialog::updateInfo);
    connect(m_square, &QCheckBox::toggled, this, &NewProjectDialog::syncFromWidth);
    setCanvas(1024, 768, 200.0, 150.0);
}

void NewProjectDialog::setCanvas(int widthCells, int heightCells, double widthMm, double heightMm)
{
    m_syncing = true;
    m_width->setValue(widthCells);
    m_height->setValue(heightCells);
    m_widthMm->setValue(widthMm);
    m_heightMm->setValue(heightMm);
    m_syncing = false;
    syncFromWidth();
}

void NewProjectDialog::syncFromWidth()
{
    if (m_syncing)
        return;
    m_heightMm->setEnabled(!m_square->isChecked());
    if (m_square->isChecked()) {
        m_syncing = true;
        m_heightMm->setValue(m_widthMm->value() * m_height->value() / m_width->value());
        m_syncing = false;
    }
    updateInfo();
}

void NewProjectDialog::updateInfo()
{
    const double cell = m_widthMm->value() / m_width->value();
    const double squareMm = m_widthMm->value() * m_height->value() / m_width->value();
    // Within the box's 0.1 mm: the height it shows for square cells is rounded too.
    const bool square = m_square->isChecked() || std::abs(m_heightMm->value() - squareMm) <= 0.05 + 1e-9;
    QString text = tr("One cell is %1 mm (%2 cells per mm).")
                       .arg(QLocale().toString(cell, 'f', 3))
                       .arg(QLocale().toString(1.0 / cell, 'f', 2));
    if (!square)
        text += QLatin1Char('\n') +
                tr("Cells must be square: for %1 x %2 cells over %3 mm the glass is %4 mm high.")
                    .arg(m_width->value())
                    .arg(m_height->value())
                    .arg(QLocale().toString(m_widthMm->value(), 'f', 1))
                    .arg(QLocale().toString(squareMm, 'f', 2));
    m_info->setText(text);
    if (m_ok)
        m_ok->setEnabled(square);
}

core::ProjectSettings NewProjectDialog::settings() const
{
    core::ProjectSettings s;
    s.name = m_name->text().trimmed();
    s.fps = m_fps->value();
    s.geometry = sim::CanvasGeometry{m_width->value(), m_height->value(), m_widthMm->value(),
                                     m_widthMm->value() * m_height->value() / m_width->value()};
    s.substrate = sim::Substrate(m_substrate->currentData().toInt());
    s.palette = core::Palette::defaultPalette();
    return s;
}

int NewProjectDialog::layers() const
{
    return m_layers->value();
}

} // namespace ug::ui
