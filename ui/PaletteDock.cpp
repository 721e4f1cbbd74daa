#include "PaletteDock.h"

#include "MediumNames.h"
#include "PigmentDialog.h"
#include "PigmentSwatch.h"
#include "ProjectSession.h"

#include <core/Palette.h>
#include <core/Project.h>
#include <core/commands/LayerCommands.h>
#include <core/commands/StructureCommands.h>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ug::ui {

PaletteDock::PaletteDock(ProjectSession* session, QWidget* parent)
    : QDockWidget(tr("Palette"), parent), m_session(session)
{
    setObjectName(QStringLiteral("PaletteDock"));
    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(4, 4, 4, 4);
    auto* form = new QFormLayout;
    m_medium = new QComboBox(w);
    m_medium->setObjectName(QStringLiteral("paletteMedium"));
    for (int i = 0; i < sim::kMediumCount; ++i)
        m_medium->addItem(MediumNames::medium(sim::Medium(i)), i);
    m_medium->setToolTip(tr("The medium of the active layer"));
    connect(m_medium, &QComboBox::activated, this, [this](int index) {
        core::Project* p = m_session->project();
        const core::Layer* l = m_session->activeLayer();
        const auto m = sim::Medium(m_medium->itemData(index).toInt());
        if (!p || !l || l->medium == m)
            return;
        core::Layer after = *l;
        after.medium = m;
        p->undoStack()->push(new core::SetLayerCommand(p, m_session->shotId(), after, tr("Layer medium")));
    });
    form->addRow(tr("Medium"), m_medium);
    m_substrate = new QComboBox(w);
    m_substrate->setObjectName(QStringLiteral("substrate"));
    for (int i = 0; i < sim::kSubstrateCount; ++i)
        m_substrate->addItem(MediumNames::substrate(sim::Substrate(i)), i);
    connect(m_substrate, &QComboBox::activated, this,
            [this](int index) { setSubstrate(m_substrate->itemData(index).toInt()); });
    form->addRow(tr("Substrate"), m_substrate);
    v->addLayout(form);

    m_pigments = new QListWidget(w);
    m_pigments->setObjectName(QStringLiteral("pigmentList"));
    m_pigments->setIconSize(QSize(36, 18));
    connect(m_pigments, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!m_updating && row >= 0)
            Q_EMIT pigmentSelected(row);
    });
    v->addWidget(m_pigments, 1);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("New pigment\u2026"), w);
    add->setObjectName(QStringLiteral("addPigment"));
    connect(add, &QPushButton::clicked, this, &PaletteDock::addPigment);
    buttons->addWidget(add);
    buttons->addStretch(1);
    v->addLayout(buttons);
    setWidget(w);

    auto hook = [this](core::Project* p) {
        if (p) {
            connect(p, &core::Project::settingsChanged, this, &PaletteDock::refresh);
            connect(p, &core::Project::layersChanged, this, &PaletteDock::refresh);
        }
        refresh();
    };
    connect(session, &ProjectSession::projectChanged, this, hook);
    connect(session, &ProjectSession::activeLayerChanged, this, &PaletteDock::refresh);
    hook(session->project());
}

int PaletteDock::currentPigment() const
{
    return m_pigments->currentRow();
}

void PaletteDock::setCurrentPigment(int paletteIndex)
{
    m_pigments->setCurrentRow(paletteIndex);
}

void PaletteDock::refresh()
{
    const core::Project* p = m_session->project();
    setEnabled(p != nullptr);
    if (!p)
        return;
    m_updating = true;
    const int current = std::max(0, m_pigments->currentRow());
    const auto& palette = p->settings().palette;
    const int builtin = int(core::Palette::defaultPalette().size());
    m_pigments->clear();
    for (std::size_t i = 0; i < palette.size(); ++i) {
        const sim::Pigment& pig = palette[i];
        QString name = QString::fromStdString(pig.name);
        if (int(i) >= builtin)
            name = tr("%1 (user)").arg(name);
        auto* item = new QListWidgetItem(PigmentSwatch::icon(pig, 18), name, m_pigments);
        item->setToolTip(tr("K %1 %2 %3, S %4 %5 %6")
                             .arg(QLocale().toString(pig.K[0], 'g', 3))
                             .arg(QLocale().toString(pig.K[1], 'g', 3))
                             .arg(QLocale().toString(pig.K[2], 'g', 3))
                             .arg(QLocale().toString(pig.S[0], 'g', 3))
                             .arg(QLocale().toString(pig.S[1], 'g', 3))
                             .arg(QLocale().toString(pig.S[2], 'g', 3)));
    }
    const int row = std::min(current, m_pigments->count() - 1);
    m_pigments->setCurrentRow(row);
    if (const core::Layer* l = m_session->activeLayer())
        m_medium->setCurrentIndex(m_medium->findData(int(l->medium)));
    m_substrate->setCurrentIndex(m_substrate->findData(int(p->settings().substrate)));
    m_updating = false;
    // The palette lost the selected pigment (an added pigment undone): the tools take the one
    // now shown instead of keeping an index past the palette's end.
    if (row != current && row >= 0)
        Q_EMIT pigmentSelected(row);
}

void PaletteDock::addPigment()
{
    core::Project* p = m_session->project();
    if (!p)
        return;
    PigmentDialog dialog(this);
    if (dialog.exec() != QDialog::Accepted || !dialog.isValid())
        return;
    core::ProjectSettings s = p->settings();
    s.palette.push_back(dialog.pigment());
    p->undoStack()->push(new core::SetSettingsCommand(p, s, tr("Add pigment")));
    setCurrentPigment(int(s.palette.size()) - 1);
}

void PaletteDock::setSubstrate(int substrate)
{
    core::Project* p = m_session->project();
    if (!p || substrate < 0 || substrate >= sim::kSubstrateCount || int(p->settings().substrate) == substrate)
        return;
    core::ProjectSettings s = p->settings();
    s.substrate = sim::Substrate(substrate);
    p->undoStack()->push(new core::SetSettingsCommand(p, s, tr("Substrate")));
}

} // namespace ug::ui
