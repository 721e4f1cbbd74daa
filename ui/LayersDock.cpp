#include "LayersDock.h"

#include "MediumNames.h"
#include "ProjectSession.h"

#include <core/LayerModel.h>
#include <core/Project.h>
#include <core/commands/LayerCommands.h>

#include <QCheckBox>
#include <algorithm>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QListView>
#include <QSlider>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ug::ui {

LayersDock::LayersDock(ProjectSession* session, QWidget* parent)
    : QDockWidget(tr("Layers"), parent), m_session(session), m_model(new core::LayerModel(this))
{
    setObjectName(QStringLiteral("LayersDock"));
    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(4, 4, 4, 4);

    m_view = new QListView(w);
    m_view->setObjectName(QStringLiteral("layerList"));
    m_view->setModel(m_model);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_view->setDragDropMode(QAbstractItemView::InternalMove);
    m_view->setDefaultDropAction(Qt::MoveAction);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    v->addWidget(m_view, 1);

    auto* buttons = new QHBoxLayout;
    auto button = [&](const QString& name, const QString& text, const QString& tip, auto slot) {
        auto* b = new QToolButton(w);
        b->setObjectName(name);
        b->setText(text);
        b->setToolTip(tip);
        connect(b, &QToolButton::clicked, this, slot);
        buttons->addWidget(b);
        return b;
    };
    button(QStringLiteral("addLayer"), tr("+"), tr("Add a layer above the active one"), [this] { addLayer(); });
    button(QStringLiteral("removeLayer"), tr("\u2212"), tr("Delete the active layer"), [this] { removeLayer(); });
    button(QStringLiteral("duplicateLayer"), tr("Dup"), tr("Duplicate the active layer"),
           [this] { duplicateLayer(); });
    button(QStringLiteral("raiseLayer"), tr("\u25b2"), tr("Move the layer up"), [this] { moveLayer(+1); });
    button(QStringLiteral("lowerLayer"), tr("\u25bc"), tr("Move the layer down"), [this] { moveLayer(-1); });
    m_lock = button(QStringLiteral("lockLayer"), tr("Lock"), tr("Lock the layer against painting"),
                    [this] { toggleLock(); });
    m_lock->setCheckable(true);
    buttons->addStretch(1);
    v->addLayout(buttons);

    auto* form = new QFormLayout;
    m_opacity = new QSlider(Qt::Horizontal, w);
    m_opacity->setObjectName(QStringLiteral("layerOpacity"));
    m_opacity->setRange(0, 100);
    connect(m_opacity, &QSlider::valueChanged, this, [this](int value) {
        if (!m_updating)
            setActive(core::LayerModel::OpacityRole, float(value) / 100.0f);
    });
    form->addRow(tr("Opacity"), m_opacity);
    m_medium = new QComboBox(w);
    m_medium->setObjectName(QStringLiteral("layerMedium"));
    for (int i = 0; i < sim::kMediumCount; ++i)
        m_medium->addItem(MediumNames::medium(sim::Medium(i)), i);
    connect(m_medium, &QComboBox::activated, this, [this](int index) {
        setActive(core::LayerModel::MediumRole, m_medium->itemData(index));
    });
    form->addRow(tr("Medium"), m_medium);
    v->addLayout(form);

    auto* mask = new QHBoxLayout;
    auto* paintMask = new QToolButton(w);
    paintMask->setObjectName(QStringLiteral("paintMask"));
    paintMask->setText(tr("Paint mask"));
    paintMask->setToolTip(tr("Paint where the paint may not go"));
    connect(paintMask, &QToolButton::clicked, this, [this] { Q_EMIT maskToolRequested(false); });
    auto* eraseMask = new QToolButton(w);
    eraseMask->setObjectName(QStringLiteral("eraseMask"));
    eraseMask->setText(tr("Erase mask"));
    connect(eraseMask, &QToolButton::clicked, this, [this] { Q_EMIT maskToolRequested(true); });
    mask->addWidget(paintMask);
    mask->addWidget(eraseMask);
    mask->addStretch(1);
    v->addLayout(mask);
    auto* maskFlags = new QHBoxLayout;
    m_maskEnabled = new QCheckBox(tr("Mask on"), w);
    m_maskEnabled->setObjectName(QStringLiteral("maskEnabled"));
    connect(m_maskEnabled, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_updating)
            setMaskEnabled(on);
    });
    m_maskInverted = new QCheckBox(tr("Inverted"), w);
    m_maskInverted->setObjectName(QStringLiteral("maskInverted"));
    connect(m_maskInverted, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_updating)
            setActive(core::LayerModel::MaskInvertedRole, on);
    });
    m_maskOverlay = new QCheckBox(tr("Show"), w);
    m_maskOverlay->setObjectName(QStringLiteral("maskOverlay"));
    m_maskOverlay->setToolTip(tr("Show the mask as a red overlay on the canvas"));
    m_maskOverlay->setChecked(true);
    connect(m_maskOverlay, &QCheckBox::toggled, this, &LayersDock::maskOverlayToggled);
    maskFlags->addWidget(m_maskEnabled);
    maskFlags->addWidget(m_maskInverted);
    maskFlags->addWidget(m_maskOverlay);
    maskFlags->addStretch(1);
    v->addLayout(maskFlags);
    setWidget(w);

    connect(session, &ProjectSession::projectChanged, this, &LayersDock::onProjectChanged);
    connect(session, &ProjectSession::activeLayerChanged, this, &LayersDock::onActiveLayerChanged);
    connect(m_model, &QAbstractItemModel::dataChanged, this, &LayersDock::refreshControls);
    connect(m_model, &QAbstractItemModel::modelReset, this, [this] {
        onActiveLayerChanged(m_session->activeLayerId());
    });
    connect(m_view->selectionModel(), &QItemSelectionModel::currentChanged, this, &LayersDock::onSelectionChanged);
    onProjectChanged(session->project());
}

bool LayersDock::maskOverlayShown() const
{
    return m_maskOverlay->isChecked();
}

void LayersDock::setMaskOverlayShown(bool shown)
{
    m_maskOverlay->setChecked(shown);
}

void LayersDock::onProjectChanged(core::Project* project)
{
    m_model->setProject(project, m_session->shotId());
    onActiveLayerChanged(m_session->activeLayerId());
}

void LayersDock::onActiveLayerChanged(core::Id layerId)
{
    if (m_model->shotId() != m_session->shotId())
        m_model->setProject(m_session->project(), m_session->shotId());
    const int row = m_model->rowOf(layerId);
    m_updating = true;
    if (row >= 0)
        m_view->selectionModel()->setCurrentIndex(m_model->index(row), QItemSelectionModel::ClearAndSelect);
    m_updating = false;
    refreshControls();
}

void LayersDock::onSelectionChanged()
{
    if (m_updating)
        return;
    const QModelIndex i = m_view->currentIndex();
    if (i.isValid())
        m_session->setActiveLayer(m_model->layerIdAt(i.row()));
}

QModelIndex LayersDock::activeIndex() const
{
    const int row = m_model->rowOf(m_session->activeLayerId());
    return row >= 0 ? m_model->index(row) : QModelIndex();
}

bool LayersDock::setActive(int role, const QVariant& value)
{
    const QModelIndex i = activeIndex();
    return i.isValid() && m_model->setData(i, value, role);
}

void LayersDock::refreshControls()
{
    const QModelIndex i = activeIndex();
    m_updating = true;
    setEnabled(m_session->project() != nullptr);
    if (i.isValid()) {
        m_opacity->setValue(qRound(i.data(core::LayerModel::OpacityRole).toFloat() * 100.0f));
        m_medium->setCurrentIndex(m_medium->findData(i.data(core::LayerModel::MediumRole).toInt()));
        m_lock->setChecked(i.data(core::LayerModel::LockedRole).toBool());
        m_maskEnabled->setChecked(i.data(core::LayerModel::MaskEnabledRole).toBool());
        m_maskInverted->setChecked(i.data(core::LayerModel::MaskInvertedRole).toBool());
    }
    m_updating = false;
}

void LayersDock::addLayer()
{
    core::Project* p = m_session->project();
    const core::Shot* s = m_session->shot();
    if (!p || !s)
        return;
    const int at = p->layerIndex(s->id, m_session->activeLayerId()) + 1;
    const core::Layer* active = m_session->activeLayer();
    auto* cmd = new core::AddLayerCommand(p, s->id, std::clamp(at, 0, int(s->layers.size())),
                                          tr("Layer %1").arg(s->layers.size() + 1),
                                          active ? active->medium : sim::Medium::Watercolour);
    const core::Id id = cmd->layerId();
    p->undoStack()->push(cmd);
    m_session->setActiveLayer(id);
}

void LayersDock::removeLayer()
{
    core::Project* p = m_session->project();
    const core::Shot* s = m_session->shot();
    if (!p || !s || s->layers.size() <= 1 || !m_session->activeLayer())
        return;
    p->undoStack()->push(new core::RemoveLayerCommand(p, s->id, m_session->activeLayerId()));
}

void LayersDock::duplicateLayer()
{
    core::Project* p = m_session->project();
    if (!p || !m_session->activeLayer())
        return;
    auto* cmd = new core::DuplicateLayerCommand(p, m_session->shotId(), m_session->activeLayerId());
    const core::Id id = cmd->layerId();
    p->undoStack()->push(cmd);
    m_session->setActiveLayer(id);
}

void LayersDock::moveLayer(int delta)
{
    const QModelIndex i = activeIndex();
    if (!i.isValid())
        return;
    // Rows are top first: up is row - 1. moveRows takes "insert before row".
    const int row = i.row();
    const int target = delta > 0 ? row - 1 : row + 2;
    if (target < 0 || target > m_model->rowCount())
        return;
    m_model->moveRows({}, row, 1, {}, target);
    onActiveLayerChanged(m_session->activeLayerId());
}

void LayersDock::toggleLock()
{
    const QModelIndex i = activeIndex();
    if (i.isValid())
        m_model->setData(i, !i.data(core::LayerModel::LockedRole).toBool(), core::LayerModel::LockedRole);
    refreshControls();
}

void LayersDock::toggleVisible()
{
    const QModelIndex i = activeIndex();
    if (i.isValid())
        m_model->setData(i, !i.data(core::LayerModel::VisibleRole).toBool(), core::LayerModel::VisibleRole);
}

void LayersDock::invertMask()
{
    const QModelIndex i = activeIndex();
    if (i.isValid())
        m_model->setData(i, !i.data(core::LayerModel::MaskInvertedRole).toBool(),
                         core::LayerModel::MaskInvertedRole);
}

void LayersDock::setMaskEnabled(bool on)
{
    setActive(core::LayerModel::MaskEnabledRole, on);
}

void LayersDock::clearMask()
{
    core::Project* p = m_session->project();
    const core::Layer* l = m_session->activeLayer();
    if (!p || !l || l->mask.isNull())
        return;
    core::Layer after = *l;
    after.mask = sim::TiledGrid();
    p->undoStack()->push(new core::SetLayerCommand(p, m_session->shotId(), after, tr("Clear mask")));
}

} // namespace ug::ui
