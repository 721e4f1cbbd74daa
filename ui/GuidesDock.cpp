#include "GuidesDock.h"

#include "CanvasView.h"
#include "ProjectSession.h"

#include <core/Project.h>
#include <core/commands/StructureCommands.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ug::ui {

GuidesDock::GuidesDock(ProjectSession* session, CanvasView* canvas, QWidget* parent)
    : QDockWidget(tr("Guides"), parent), m_session(session), m_canvas(canvas)
{
    setObjectName(QStringLiteral("GuidesDock"));
    auto* w = new QWidget(this);
    auto* layout = new QVBoxLayout(w);
    m_list = new QListWidget(w);
    m_list->setObjectName(QStringLiteral("guideList"));
    layout->addWidget(m_list);
    auto* buttons = new QGridLayout;
    auto button = [w](const QString& name, const QString& text) {
        auto* b = new QPushButton(text, w);
        b->setObjectName(name);
        return b;
    };
    m_draw = button(QStringLiteral("guideDrawOutline"), tr("Draw outline"));
    m_draw->setCheckable(true);
    m_draw->setToolTip(tr("Click points on the canvas; click again here to close the outline"));
    QPushButton* ref = button(QStringLiteral("guideAddReference"), tr("Reference image"));
    QPushButton* remove = button(QStringLiteral("guideRemove"), tr("Remove"));
    buttons->addWidget(m_draw, 0, 0);
    buttons->addWidget(ref, 0, 1);
    buttons->addWidget(remove, 0, 2);
    layout->addLayout(buttons);
    auto* form = new QFormLayout;
    auto dspin = [w](const QString& name, double lo, double hi, double step, const QString& suffix) {
        auto* s = new QDoubleSpinBox(w);
        s->setObjectName(name);
        s->setRange(lo, hi);
        s->setSingleStep(step);
        s->setSuffix(suffix);
        return s;
    };
    m_x = dspin(QStringLiteral("guideX"), -10000, 10000, 1, tr(" mm"));
    m_y = dspin(QStringLiteral("guideY"), -10000, 10000, 1, tr(" mm"));
    m_rotation = dspin(QStringLiteral("guideRotation"), -3600, 3600, 5, tr("\u00b0"));
    m_scale = dspin(QStringLiteral("guideScale"), 0.01, 100, 0.05, QString());
    m_opacity = dspin(QStringLiteral("guideOpacity"), 0, 1, 0.05, QString());
    m_easing = new QComboBox(w);
    m_easing->setObjectName(QStringLiteral("guideEasing"));
    m_easing->addItem(tr("Linear"), int(core::GuideKey::Easing::Linear));
    m_easing->addItem(tr("Ease in and out"), int(core::GuideKey::Easing::Ease));
    m_easing->addItem(tr("Hold"), int(core::GuideKey::Easing::Hold));
    form->addRow(tr("X"), m_x);
    form->addRow(tr("Y"), m_y);
    form->addRow(tr("Rotation"), m_rotation);
    form->addRow(tr("Scale"), m_scale);
    form->addRow(tr("Opacity"), m_opacity);
    form->addRow(tr("To the next key"), m_easing);
    layout->addLayout(form);
    auto* keys = new QGridLayout;
    QPushButton* setKey = button(QStringLiteral("guideSetKey"), tr("Set key here"));
    QPushButton* removeKey = button(QStringLiteral("guideRemoveKey"), tr("Remove key"));
    keys->addWidget(setKey, 0, 0);
    keys->addWidget(removeKey, 0, 1);
    layout->addLayout(keys);
    layout->addStretch(1);
    // In a scroll area: its form must not widen the dock column it shares with others.
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(w);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    setWidget(scroll);

    connect(m_draw, &QPushButton::toggled, this, [this](bool on) {
        if (m_updating)
            return;
        if (on)
            startOutline();
        else
            finishOutline();
    });
    connect(ref, &QPushButton::clicked, this, &GuidesDock::addReferenceGuide);
    connect(remove, &QPushButton::clicked, this, &GuidesDock::removeGuide);
    connect(setKey, &QPushButton::clicked, this, &GuidesDock::setKeyHere);
    connect(removeKey, &QPushButton::clicked, this, &GuidesDock::removeKeyHere);
    connect(m_list, &QListWidget::currentRowChanged, this, &GuidesDock::showPose);
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const core::Shot* s = m_session->shot();
        const int i = m_list->row(item);
        if (m_updating || !s || i < 0 || i >= int(s->guides.size()))
            return;
        std::vector<core::Guide> g = s->guides;
        const bool visible = item->checkState() == Qt::Checked;
        if (g[std::size_t(i)].visible == visible)
            return;
        g[std::size_t(i)].visible = visible;
        push(g, visible ? tr("Show guide") : tr("Hide guide"));
    });
    connect(canvas, &CanvasView::guidePointClicked, this, &GuidesDock::addOutlinePoint);
    connect(session, &ProjectSession::currentFrameChanged, this, [this] {
        showPose();
        updateCanvas();
    });
    connect(session, &ProjectSession::projectChanged, this, [this](core::Project* p) {
        if (p)
            connect(p, &core::Project::guidesChanged, this, &GuidesDock::refresh);
        refresh();
    });
    if (session->project())
        connect(session->project(), &core::Project::guidesChanged, this, &GuidesDock::refresh);
    refresh();
}

void GuidesDock::push(const std::vector<core::Guide>& guides, const QString& text)
{
    core::Project* p = m_session->project();
    if (!p || !m_session->shot())
        return;
    try {
        p->undoStack()->push(new core::SetGuidesCommand(p, m_session->shotId(), guides, text));
    } catch (const std::exception&) {
        // An invalid guide (too few points) is not pushed.
    }
}

void GuidesDock::refresh()
{
    const core::Shot* s = m_session->shot();
    const int keep = m_list->currentRow();
    m_updating = true;
    m_list->clear();
    if (s)
        for (const core::Guide& g : s->guides) {
            auto* item = new QListWidgetItem(g.name, m_list);
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
            item->setCheckState(g.visible ? Qt::Checked : Qt::Unchecked);
        }
    m_list->setCurrentRow(std::min(keep < 0 ? 0 : keep, m_list->count() - 1));
    m_updating = false;
    showPose();
    updateCanvas();
}

int GuidesDock::currentGuide() const
{
    return m_list->currentRow();
}

void GuidesDock::setCurrentGuide(int index)
{
    m_list->setCurrentRow(index);
}

void GuidesDock::startOutline()
{
    m_outline.clear();
    m_drawing = true;
    m_canvas->setGuideDrawing(true, {});
    m_updating = true;
    m_draw->setChecked(true);
    m_updating = false;
}

void GuidesDock::addOutlinePoint(QPointF mm)
{
    if (!m_drawing)
        return;
    m_outline.push_back(mm);
    m_canvas->setGuideDrawing(true, m_outline);
}

bool GuidesDock::finishOutline()
{
    const bool was = m_drawing;
    m_drawing = false;
    m_canvas->setGuideDrawing(false, {});
    m_updating = true;
    m_draw->setChecked(false);
    m_updating = false;
    const core::Shot* s = m_session->shot();
    if (!was || !s || m_outline.size() < 2)
        return false;
    // The guide's origin is the outline's first point; its first key holds it there.
    core::Guide g;
    g.name = tr("Outline %1").arg(s->guides.size() + 1);
    g.kind = core::Guide::Kind::Outline;
    const QPointF origin = m_outline.front();
    for (const QPointF& p : m_outline)
        g.outline.push_back(p - origin);
    core::GuideKey k;
    k.frame = std::max(0, m_session->frameIndex());
    k.positionMm = origin;
    g.keys.push_back(k);
    std::vector<core::Guide> all = s->guides;
    all.push_back(g);
    push(all, tr("Add guide"));
    m_list->setCurrentRow(int(all.size()) - 1);
    return true;
}

void GuidesDock::addReferenceGuide()
{
    const core::Shot* s = m_session->shot();
    if (!s)
        return;
    core::Guide g;
    g.name = tr("Reference %1").arg(s->guides.size() + 1);
    g.kind = core::Guide::Kind::Reference;
    core::GuideKey k;
    k.frame = std::max(0, m_session->frameIndex());
    k.opacity = 0.5;
    g.keys.push_back(k);
    std::vector<core::Guide> all = s->guides;
    all.push_back(g);
    push(all, tr("Add guide"));
    m_list->setCurrentRow(int(all.size()) - 1);
}

void GuidesDock::removeGuide()
{
    const core::Shot* s = m_session->shot();
    const int i = currentGuide();
    if (!s || i < 0 || i >= int(s->guides.size()))
        return;
    std::vector<core::Guide> all = s->guides;
    all.erase(all.begin() + i);
    push(all, tr("Remove guide"));
}

core::GuideKey GuidesDock::pose() const
{
    core::GuideKey k;
    k.frame = std::max(0, m_session->frameIndex());
    k.positionMm = QPointF(m_x->value(), m_y->value());
    k.rotationDeg = m_rotation->value();
    k.scale = m_scale->value();
    k.opacity = m_opacity->value();
    k.easing = core::GuideKey::Easing(m_easing->currentData().toInt());
    return k;
}

void GuidesDock::setPose(const core::GuideKey& k)
{
    m_x->setValue(k.positionMm.x());
    m_y->setValue(k.positionMm.y());
    m_rotation->setValue(k.rotationDeg);
    m_scale->setValue(k.scale);
    m_opacity->setValue(k.opacity);
    m_easing->setCurrentIndex(m_easing->findData(int(k.easing)));
}

void GuidesDock::showPose()
{
    const core::Shot* s = m_session->shot();
    const int i = currentGuide();
    if (!s || i < 0 || i >= int(s->guides.size()))
        return;
    setPose(s->guides[std::size_t(i)].evaluate(std::max(0, m_session->frameIndex())));
}

void GuidesDock::setKeyHere()
{
    const core::Shot* s = m_session->shot();
    const int i = currentGuide();
    if (!s || i < 0 || i >= int(s->guides.size()))
        return;
    std::vector<core::Guide> all = s->guides;
    all[std::size_t(i)].setKey(pose());
    push(all, tr("Set guide key"));
}

void GuidesDock::removeKeyHere()
{
    const core::Shot* s = m_session->shot();
    const int i = currentGuide();
    if (!s || i < 0 || i >= int(s->guides.size()))
        return;
    std::vector<core::Guide> all = s->guides;
    if (all[std::size_t(i)].keys.size() <= 1 || !all[std::size_t(i)].removeKey(m_session->frameIndex()))
        return;
    push(all, tr("Remove guide key"));
}

void GuidesDock::updateCanvas()
{
    const core::Shot* s = m_session->shot();
    m_canvas->setGuides(s ? s->guides : std::vector<core::Guide>{}, std::max(0, m_session->frameIndex()));
}

} // namespace ug::ui
