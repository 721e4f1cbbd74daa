#include "TimelineDock.h"

#include "ProjectSession.h"
#include "ThumbnailCache.h"
#include "TimelineDelegate.h"

#include <core/Project.h>
#include <core/TimelineModel.h>

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QSpinBox>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

namespace ug::ui {

TimelineDock::TimelineDock(ProjectSession* session, QWidget* parent)
    : QDockWidget(tr("Timeline"), parent), m_session(session), m_model(new core::TimelineModel(this)),
      m_thumbs(new ThumbnailCache(this)), m_delegate(new TimelineDelegate(m_thumbs, this))
{
    setObjectName(QStringLiteral("TimelineDock"));
    auto* w = new QWidget(this);
    auto* layout = new QVBoxLayout(w);
    layout->setContentsMargins(4, 2, 4, 2);
    auto* bar = new QHBoxLayout;
    m_scene = new QComboBox(w);
    m_scene->setObjectName(QStringLiteral("timelineScene"));
    m_shot = new QComboBox(w);
    m_shot->setObjectName(QStringLiteral("timelineShot"));
    bar->addWidget(new QLabel(tr("Scene"), w));
    bar->addWidget(m_scene);
    bar->addWidget(new QLabel(tr("Shot"), w));
    bar->addWidget(m_shot);
    bar->addSpacing(12);
    m_play = new QToolButton(w);
    m_play->setObjectName(QStringLiteral("timelinePlay"));
    bar->addWidget(m_play);
    m_mode = new QComboBox(w);
    m_mode->setObjectName(QStringLiteral("flipMode"));
    m_mode->addItem(tr("Once"), int(core::Flipbook::Mode::Once));
    m_mode->addItem(tr("Loop"), int(core::Flipbook::Mode::Loop));
    m_mode->addItem(tr("Ping-pong"), int(core::Flipbook::Mode::PingPong));
    m_mode->setCurrentIndex(1);
    bar->addWidget(m_mode);
    m_from = new QSpinBox(w);
    m_from->setObjectName(QStringLiteral("flipFrom"));
    m_to = new QSpinBox(w);
    m_to->setObjectName(QStringLiteral("flipTo"));
    m_from->setToolTip(tr("First frame the flipbook plays"));
    m_to->setToolTip(tr("Last frame the flipbook plays"));
    bar->addWidget(new QLabel(tr("from"), w));
    bar->addWidget(m_from);
    bar->addWidget(new QLabel(tr("to"), w));
    bar->addWidget(m_to);
    bar->addStretch(1);
    m_info = new QLabel(w);
    m_info->setObjectName(QStringLiteral("timelineInfo"));
    bar->addWidget(m_info);
    layout->addLayout(bar);

    m_view = new QTableView(w);
    m_view->setObjectName(QStringLiteral("timelineView"));
    m_view->setModel(m_model);
    m_view->setItemDelegate(m_delegate);
    m_view->setSelectionMode(QAbstractItemView::NoSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setShowGrid(false);
    m_view->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
    m_view->horizontalHeader()->setDefaultSectionSize(78);
    m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_view->verticalHeader()->setDefaultSectionSize(64);
    m_view->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_view->setContextMenuPolicy(Qt::CustomContextMenu);
    m_view->viewport()->installEventFilter(this);
    m_view->viewport()->setMouseTracking(false);
    layout->addWidget(m_view, 1);
    setWidget(w);

    connect(m_view, &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
        scrubTo(pos);
        QMenu menu(this);
        for (QAction* a : std::as_const(m_contextActions)) {
            if (a)
                menu.addAction(a);
            else
                menu.addSeparator();
        }
        menu.exec(m_view->viewport()->mapToGlobal(pos));
    });
    connect(m_thumbs, &ThumbnailCache::thumbnailReady, this, [this] { m_view->viewport()->update(); });
    connect(m_model, &QAbstractItemModel::modelReset, this, &TimelineDock::refreshMarker);
    connect(m_model, &QAbstractItemModel::dataChanged, this, [this] { m_view->viewport()->update(); });
    connect(session, &ProjectSession::projectChanged, this, &TimelineDock::onProjectChanged);
    connect(session, &ProjectSession::currentFrameChanged, this, &TimelineDock::onCurrentFrameChanged);
    connect(session, &ProjectSession::activeLayerChanged, this, &TimelineDock::refreshMarker);
    connect(m_scene, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (m_updating || !m_session->project() || i < 0 || i >= m_session->project()->sceneCount())
            return;
        const core::Scene& s = m_session->project()->scenes()[std::size_t(i)];
        if (!s.shots.empty())
            m_session->setShot(s.shots.front().id);
    });
    connect(m_shot, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (m_updating || i < 0)
            return;
        m_session->setShot(core::Id(m_shot->itemData(i).toULongLong()));
    });
    onProjectChanged(session->project());
}

TimelineDock::~TimelineDock() = default;

void TimelineDock::setFlipAction(QAction* play)
{
    m_play->setDefaultAction(play);
}

void TimelineDock::setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display,
                                  const QString& view)
{
    m_thumbs->setColorConfig(std::move(config), display, view);
    m_view->viewport()->update();
}

core::Flipbook::Mode TimelineDock::flipMode() const
{
    return core::Flipbook::Mode(m_mode->currentData().toInt());
}

void TimelineDock::setFlipMode(core::Flipbook::Mode mode)
{
    m_mode->setCurrentIndex(m_mode->findData(int(mode)));
}

std::pair<int, int> TimelineDock::flipRange() const
{
    const int n = m_session->frameCount();
    const int first = std::clamp(m_from->value() - 1, 0, std::max(0, n - 1));
    const int last = std::clamp(m_to->value() - 1, first, std::max(0, n - 1));
    return {first, last};
}

void TimelineDock::setFlipRange(int first, int last)
{
    m_from->setValue(first + 1);
    m_to->setValue(last + 1);
}

void TimelineDock::setPlayhead(int column)
{
    m_playhead = column;
    refreshMarker();
    if (column >= 0)
        m_view->scrollTo(m_model->index(0, column));
}

void TimelineDock::onProjectChanged(core::Project* project)
{
    if (project) {
        connect(project, &core::Project::structureChanged, this, &TimelineDock::refreshNavigation,
                Qt::UniqueConnection);
        connect(project, &core::Project::framesChanged, this, &TimelineDock::refreshNavigation,
                Qt::UniqueConnection);
    }
    m_modelShot = 0;
    onCurrentFrameChanged();
}

void TimelineDock::onCurrentFrameChanged()
{
    core::Project* p = m_session->project();
    if (m_session->shotId() != m_modelShot || m_model->project() != p) {
        m_modelShot = m_session->shotId();
        m_model->setProject(p, m_modelShot);
        m_thumbs->setProject(p, m_modelShot);
        refreshNavigation();
    }
    refreshMarker();
}

void TimelineDock::refreshNavigation()
{
    const core::Project* p = m_session->project();
    m_updating = true;
    m_scene->clear();
    m_shot->clear();
    const int n = m_session->frameCount();
    const bool whole = m_to->value() == m_to->maximum() && m_from->value() <= 1;
    m_from->setRange(1, std::max(1, n));
    m_to->setRange(1, std::max(1, n));
    if (whole || m_to->value() > n) {
        m_from->setValue(1);
        m_to->setValue(std::max(1, n));
    }
    if (p) {
        const core::ShotRef ref = p->shotRef(m_session->shotId());
        for (const core::Scene& s : p->scenes())
            m_scene->addItem(s.name.isEmpty() ? tr("Scene %1").arg(m_scene->count() + 1) : s.name);
        m_scene->setCurrentIndex(ref.scene);
        if (ref.isValid()) {
            const core::Scene& scene = p->scenes()[std::size_t(ref.scene)];
            for (const core::Shot& s : scene.shots)
                m_shot->addItem(s.name.isEmpty() ? tr("Shot %1").arg(m_shot->count() + 1) : s.name,
                                QVariant::fromValue<qulonglong>(s.id));
            m_shot->setCurrentIndex(ref.shot);
        }
    }
    m_updating = false;
}

QString TimelineDock::frameText(const core::Shot* shot, int drawing)
{
    // In frames as the header counts them (a drawing held n frames is n of them), and in drawings
    // when holds make the two differ.
    if (!shot || drawing < 0 || drawing >= int(shot->frames.size()))
        return tr("Frame %1 of %2").arg(drawing + 1).arg(shot ? shot->frames.size() : 0);
    int first = 1, total = 0;
    for (int c = 0; c < int(shot->frames.size()); ++c) {
        if (c < drawing)
            first += shot->frames[std::size_t(c)].hold;
        total += shot->frames[std::size_t(c)].hold;
    }
    if (total == int(shot->frames.size()))
        return tr("Frame %1 of %2").arg(first).arg(total);
    return tr("Frame %1 of %2 (drawing %3 of %4)")
        .arg(first)
        .arg(total)
        .arg(drawing + 1)
        .arg(shot->frames.size());
}

void TimelineDock::refreshMarker()
{
    const int column = m_playhead >= 0 ? m_playhead : m_session->frameIndex();
    const core::Project* p = m_session->project();
    int row = -1;
    if (p && m_session->shot()) {
        const int li = p->layerIndex(m_session->shotId(), m_session->activeLayerId());
        if (li >= 0)
            row = int(m_session->shot()->layers.size()) - 1 - li;
    }
    m_delegate->setCurrentColumn(column);
    m_delegate->setActiveRow(row);
    if (column >= 0 && column < m_model->columnCount() && m_playhead < 0)
        m_view->scrollTo(m_model->index(std::max(0, row), column));
    m_info->setText(frameText(m_session->shot(), column));
    m_view->viewport()->update();
}

void TimelineDock::scrubTo(const QPoint& pos)
{
    const QModelIndex i = m_view->indexAt(pos);
    if (!i.isValid())
        return;
    m_session->setFrameIndex(i.column());
    m_session->setActiveLayer(core::Id(i.data(core::TimelineModel::LayerIdRole).toULongLong()));
}

bool TimelineDock::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_view->viewport()) {
        switch (event->type()) {
        case QEvent::MouseButtonPress: {
            auto* e = static_cast<QMouseEvent*>(event);
            if (e->button() == Qt::LeftButton) {
                m_scrubbing = true;
                scrubTo(e->position().toPoint());
                return true;
            }
            break;
        }
        case QEvent::MouseMove: {
            auto* e = static_cast<QMouseEvent*>(event);
            if (m_scrubbing && (e->buttons() & Qt::LeftButton)) {
                const QModelIndex i = m_view->indexAt(e->position().toPoint());
                if (i.isValid())
                    m_session->setFrameIndex(i.column()); // scrubbing keeps the layer
                return true;
            }
            break;
        }
        case QEvent::MouseButtonRelease:
            m_scrubbing = false;
            break;
        case QEvent::MouseButtonDblClick: {
            auto* e = static_cast<QMouseEvent*>(event);
            scrubTo(e->position().toPoint());
            Q_EMIT labelRequested();
            return true;
        }
        default: break;
        }
    }
    return QDockWidget::eventFilter(watched, event);
}

} // namespace ug::ui
