#include "DryingDock.h"

#include "ProjectSession.h"

#include <core/LayerModel.h>
#include <core/Project.h>
#include <core/commands/CommandIds.h>
#include <core/commands/LayerCommands.h>
#include <core/commands/StructureCommands.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSlider>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace ug::ui {

namespace {
// The slider is logarithmic: 0 -> x0.1 .. 100 -> x10, 50 -> x1.
double speedOfSlider(int v)
{
    return std::pow(10.0, (v - 50) / 50.0);
}
int sliderOfSpeed(double s)
{
    return int(std::lround(50.0 + 50.0 * std::log10(std::max(s, 0.1))));
}
} // namespace

DryingDock::DryingDock(ProjectSession* session, QWidget* parent)
    : QDockWidget(tr("Drying"), parent), m_session(session)
{
    setObjectName(QStringLiteral("DryingDock"));
    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(4, 4, 4, 4);
    m_status = new QLabel(w);
    m_status->setObjectName(QStringLiteral("dryingStatus"));
    m_status->setAlignment(Qt::AlignCenter);
    m_status->setMargin(4);
    v->addWidget(m_status);

    auto* form = new QFormLayout;
    auto* speedRow = new QHBoxLayout;
    m_speed = new QSlider(Qt::Horizontal, w);
    m_speed->setObjectName(QStringLiteral("dryingSpeed"));
    m_speed->setRange(0, 100);
    m_speedLabel = new QLabel(w);
    m_speedLabel->setMinimumWidth(40);
    speedRow->addWidget(m_speed, 1);
    speedRow->addWidget(m_speedLabel);
    connect(m_speed, &QSlider::valueChanged, this, [this](int value) {
        m_speedLabel->setText(tr("\u00d7%1").arg(QLocale().toString(speedOfSlider(value), 'f', 1)));
    });
    // One undo step per drag, not per pixel of it.
    connect(m_speed, &QSlider::sliderReleased, this, [this] { setGlobalSpeed(speedOfSlider(m_speed->value())); });
    connect(m_speed, &QSlider::actionTriggered, this, [this](int action) {
        if (action != QAbstractSlider::SliderMove)
            QMetaObject::invokeMethod(
                this, [this] { setGlobalSpeed(speedOfSlider(m_speed->value())); }, Qt::QueuedConnection);
    });
    form->addRow(tr("Speed"), speedRow);
    m_pause = new QCheckBox(tr("Pause drying"), w);
    m_pause->setObjectName(QStringLiteral("dryingPaused"));
    connect(m_pause, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_updating)
            setPaused(on);
    });
    form->addRow(QString(), m_pause);
    m_wet = new QCheckBox(tr("Active layer stays wet"), w);
    m_wet->setObjectName(QStringLiteral("permanentlyWet"));
    connect(m_wet, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_updating)
            setLayerPermanentlyWet(on);
    });
    form->addRow(QString(), m_wet);
    m_layerSpeed = new QDoubleSpinBox(w);
    m_layerSpeed->setObjectName(QStringLiteral("layerDryingSpeed"));
    m_layerSpeed->setRange(0.0, 100.0);
    m_layerSpeed->setSingleStep(0.1);
    m_layerSpeed->setPrefix(tr("\u00d7"));
    // Arrows and the wheel apply at once (one undo step, merged by layer); typed text at
    // Return or when the box is left.
    m_layerSpeed->setKeyboardTracking(false);
    connect(m_layerSpeed, &QDoubleSpinBox::valueChanged, this, [this] {
        core::Project* p = m_session->project();
        const core::Layer* l = m_session->activeLayer();
        if (!p || !l || m_updating || float(m_layerSpeed->value()) == l->dryingSpeed)
            return;
        core::Layer after = *l;
        after.dryingSpeed = float(m_layerSpeed->value());
        p->undoStack()->push(new core::SetLayerCommand(p, m_session->shotId(), after, tr("Layer drying speed"),
                                                       core::CmdLayerDryingSpeed));
    });
    form->addRow(tr("Layer speed"), m_layerSpeed);
    v->addLayout(form);
    m_dryNow = new QPushButton(tr("Dry now"), w);
    m_dryNow->setObjectName(QStringLiteral("dryNow"));
    m_dryNow->setToolTip(tr("Dry the active layer of this frame at once (undoable)"));
    connect(m_dryNow, &QPushButton::clicked, this, &DryingDock::dryNowRequested);
    v->addWidget(m_dryNow);
    v->addStretch(1);
    setWidget(w);

    auto hook = [this](core::Project* p) {
        if (p) {
            connect(p, &core::Project::settingsChanged, this, &DryingDock::refresh);
            connect(p, &core::Project::layersChanged, this, &DryingDock::refresh);
        }
        refresh();
    };
    connect(session, &ProjectSession::projectChanged, this, hook);
    connect(session, &ProjectSession::activeLayerChanged, this, &DryingDock::refresh);
    hook(session->project());
}

QString DryingDock::statusText() const
{
    const core::Project* p = m_session->project();
    if (!p)
        return {};
    const core::Layer* l = m_session->activeLayer();
    if (l && l->permanentlyWet)
        return tr("Layer stays wet");
    if (p->settings().dryingPaused)
        return tr("Drying paused");
    const double speed = double(p->settings().dryingSpeed) * (l ? double(l->dryingSpeed) : 1.0);
    // Below x0.1 (a slow layer at a slow global speed) one decimal would read x0.0: still drying.
    return speed >= 0.095 ? tr("Drying \u00d7%1").arg(QLocale().toString(speed, 'f', 1))
                          : tr("Drying \u00d7%1").arg(QLocale().toString(speed, 'g', 1));
}

void DryingDock::refresh()
{
    const core::Project* p = m_session->project();
    setEnabled(p != nullptr);
    if (!p)
        return;
    m_updating = true;
    const core::Layer* l = m_session->activeLayer();
    m_speed->setValue(sliderOfSpeed(p->settings().dryingSpeed));
    m_speedLabel->setText(tr("\u00d7%1").arg(QLocale().toString(p->settings().dryingSpeed, 'f', 1)));
    m_pause->setChecked(p->settings().dryingPaused);
    m_wet->setChecked(l && l->permanentlyWet);
    m_layerSpeed->setValue(l ? l->dryingSpeed : 1.0);
    const QString text = statusText();
    m_status->setText(text);
    // Blue: wet for ever; amber: frozen; green: drying.
    const QString colour = (l && l->permanentlyWet)      ? QStringLiteral("#2f6fb0")
                           : p->settings().dryingPaused ? QStringLiteral("#b07a1f")
                                                         : QStringLiteral("#3c8a3c");
    m_status->setStyleSheet(QStringLiteral("QLabel { background: %1; color: white; border-radius: 3px; }").arg(colour));
    m_updating = false;
    Q_EMIT statusChanged(text);
}

void DryingDock::pushSettings(const core::ProjectSettings& s, const QString& text)
{
    core::Project* p = m_session->project();
    if (p)
        p->undoStack()->push(new core::SetSettingsCommand(p, s, text));
}

void DryingDock::setPaused(bool paused)
{
    const core::Project* p = m_session->project();
    if (!p || p->settings().dryingPaused == paused)
        return;
    core::ProjectSettings s = p->settings();
    s.dryingPaused = paused;
    pushSettings(s, paused ? tr("Pause drying") : tr("Resume drying"));
}

void DryingDock::setGlobalSpeed(double speed)
{
    const core::Project* p = m_session->project();
    if (!p || std::abs(p->settings().dryingSpeed - speed) < 1e-6)
        return;
    core::ProjectSettings s = p->settings();
    s.dryingSpeed = float(speed);
    pushSettings(s, tr("Drying speed"));
}

void DryingDock::setLayerPermanentlyWet(bool wet)
{
    core::Project* p = m_session->project();
    const core::Layer* l = m_session->activeLayer();
    if (!p || !l || l->permanentlyWet == wet)
        return;
    core::Layer after = *l;
    after.permanentlyWet = wet;
    p->undoStack()->push(new core::SetLayerCommand(p, m_session->shotId(), after,
                                                   wet ? tr("Keep layer wet") : tr("Let layer dry")));
}

} // namespace ug::ui
