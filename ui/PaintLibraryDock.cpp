#include "PaintLibraryDock.h"

#include "PaintLibrary.h"
#include "ProjectSession.h"
#include "SimulationController.h"
#include "StrokeCommand.h"

#include <core/Project.h>
#include <core/commands/LayerCommands.h>

#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ug::ui {

PaintLibraryDock::PaintLibraryDock(ProjectSession* session, PaintLibrary* library, SimulationController* sim,
                                   QWidget* parent)
    : QDockWidget(tr("Paint Library"), parent), m_session(session), m_library(library), m_sim(sim)
{
    setObjectName(QStringLiteral("PaintLibraryDock"));
    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(4, 4, 4, 4);
    m_list = new QListWidget(w);
    m_list->setObjectName(QStringLiteral("assetList"));
    v->addWidget(m_list, 1);
    auto* h = new QHBoxLayout;
    auto* save = new QPushButton(tr("Save layer\u2026"), w);
    save->setToolTip(tr("Keep the active layer of this frame as an asset"));
    auto* stamp = new QPushButton(tr("Stamp"), w);
    stamp->setToolTip(tr("Stamp the selected asset into the active layer"));
    auto* del = new QPushButton(tr("Delete"), w);
    h->addWidget(save);
    h->addWidget(stamp);
    h->addWidget(del);
    v->addLayout(h);
    setWidget(w);

    connect(save, &QPushButton::clicked, this, [this] {
        bool ok = false;
        const QString name = QInputDialog::getText(this, tr("Save to Paint Library"), tr("Asset name"),
                                                   QLineEdit::Normal, tr("Wash"), &ok);
        if (!ok || name.trimmed().isEmpty())
            return;
        // Names that differ only in characters a file name cannot hold share one file.
        const QString path = m_library->pathOf(name);
        if (QFileInfo::exists(path) &&
            QMessageBox::question(
                this, tr("Paint Library"),
                tr("The paint library already has '%1'. Replace it?").arg(QFileInfo(path).completeBaseName()),
                QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
            return;
        QString error;
        if (!saveActiveLayer(name, &error))
            QMessageBox::warning(this, tr("Paint Library"), error);
    });
    connect(stamp, &QPushButton::clicked, this, [this] {
        if (!m_list->currentItem())
            return;
        QString error;
        if (!stampIntoActiveLayer(m_list->currentItem()->text(), &error))
            QMessageBox::warning(this, tr("Paint Library"), error);
    });
    connect(m_list, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
        QString error;
        if (!stampIntoActiveLayer(item->text(), &error))
            QMessageBox::warning(this, tr("Paint Library"), error);
    });
    connect(del, &QPushButton::clicked, this, [this] {
        if (!m_list->currentItem())
            return;
        const QString name = m_list->currentItem()->text();
        if (QMessageBox::question(this, tr("Paint Library"),
                                  tr("Delete '%1' from the paint library? This cannot be undone.").arg(name),
                                  QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
            return;
        if (m_library->remove(name))
            refresh();
    });
    refresh();
}

void PaintLibraryDock::refresh()
{
    m_list->clear();
    m_list->addItems(m_library->assets());
}

bool PaintLibraryDock::saveActiveLayer(const QString& name, QString* error)
{
    const core::Project* p = m_session->project();
    if (!p)
        return false;
    if (m_sim)
        m_sim->commitLive(); // the layer as it looks now, not as its last stroke left it
    const bool ok = m_library->saveLayer(*p, m_session->shotId(), m_session->frameId(), m_session->activeLayerId(),
                                         name, error);
    refresh();
    if (ok)
        Q_EMIT message(tr("Saved '%1' to the paint library").arg(name));
    return ok;
}

bool PaintLibraryDock::stampIntoActiveLayer(const QString& name, QString* error)
{
    core::Project* p = m_session->project();
    const core::Layer* layer = m_session->activeLayer();
    if (!p || !layer)
        return false;
    if (layer->locked) {
        if (error)
            *error = tr("The layer '%1' is locked.").arg(layer->name);
        return false;
    }
    // The paint as it is now is what the stamp goes onto (and what undo gives back): the live
    // frame's flow since its last stroke would otherwise be replaced by the stroke's end.
    if (m_sim && !m_sim->commitLive()) {
        if (error)
            *error = tr("Finish the stroke or the rehearsal before stamping.");
        return false;
    }
    PaintLibrary::Stamp s;
    const core::Id shot = m_session->shotId(), frame = m_session->frameId(), id = layer->id;
    if (!m_library->stamp(name, *p, shot, frame, id, s, error))
        return false;
    const sim::CanvasState before = *p->canvas(shot, frame, id);
    const QString text = tr("Stamp '%1'").arg(name);
    QUndoStack* stack = p->undoStack();
    if (s.layerChanged) {
        stack->beginMacro(text);
        stack->push(new core::SetLayerCommand(p, shot, s.layer, text));
        stack->push(new StrokeCommand(p, shot, frame, id, before, s.canvas, text));
        stack->endMacro();
    } else {
        stack->push(new StrokeCommand(p, shot, frame, id, before, s.canvas, text));
    }
    Q_EMIT message(text);
    return true;
}

} // namespace ug::ui
