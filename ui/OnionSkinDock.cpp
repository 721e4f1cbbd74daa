#include "OnionSkinDock.h"

#include "OnionSkinCache.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>

namespace ug::ui {

namespace {
QColor toColor(const std::array<float, 3>& c)
{
    return QColor::fromRgbF(c[0], c[1], c[2]);
}
void paintButton(QPushButton* b, const std::array<float, 3>& c)
{
    b->setStyleSheet(QStringLiteral("background-color: %1;").arg(toColor(c).name()));
}
} // namespace

OnionSkinDock::OnionSkinDock(OnionSkinCache* cache, QWidget* parent)
    : QDockWidget(tr("Onion Skin"), parent), m_cache(cache)
{
    setObjectName(QStringLiteral("OnionSkinDock"));
    auto* w = new QWidget(this);
    auto* form = new QFormLayout(w);
    m_enabled = new QCheckBox(tr("Show onion skin"), w);
    m_enabled->setObjectName(QStringLiteral("onionEnabled"));
    form->addRow(m_enabled);
    auto spin = [w](const QString& name, int lo, int hi) {
        auto* s = new QSpinBox(w);
        s->setObjectName(name);
        s->setRange(lo, hi);
        return s;
    };
    auto dspin = [w](const QString& name) {
        auto* s = new QDoubleSpinBox(w);
        s->setObjectName(name);
        s->setRange(0.0, 1.0);
        s->setSingleStep(0.05);
        s->setDecimals(2);
        return s;
    };
    m_before = spin(QStringLiteral("onionBefore"), 0, 10);
    m_after = spin(QStringLiteral("onionAfter"), 0, 10);
    m_opacity = dspin(QStringLiteral("onionOpacity"));
    m_falloff = dspin(QStringLiteral("onionFalloff"));
    m_step = spin(QStringLiteral("onionStep"), 1, 100);
    form->addRow(tr("Frames before"), m_before);
    form->addRow(tr("Frames after"), m_after);
    form->addRow(tr("Opacity"), m_opacity);
    form->addRow(tr("Falloff per frame"), m_falloff);
    form->addRow(tr("Every k-th frame"), m_step);
    m_pastTint = new QPushButton(w);
    m_pastTint->setObjectName(QStringLiteral("onionPastTint"));
    m_futureTint = new QPushButton(w);
    m_futureTint->setObjectName(QStringLiteral("onionFutureTint"));
    form->addRow(tr("Past tint"), m_pastTint);
    form->addRow(tr("Future tint"), m_futureTint);
    m_keysOnly = new QCheckBox(tr("Keyframes only"), w);
    m_keysOnly->setObjectName(QStringLiteral("onionKeysOnly"));
    m_over = new QCheckBox(tr("Over the live frame"), w);
    m_over->setObjectName(QStringLiteral("onionOver"));
    m_wet = new QCheckBox(tr("Show the neighbours' wet areas"), w);
    m_wet->setObjectName(QStringLiteral("onionWet"));
    form->addRow(m_keysOnly);
    form->addRow(m_over);
    form->addRow(m_wet);
    // In a scroll area: its form must not widen the dock column it shares with others.
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(w);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    setWidget(scroll);

    for (QCheckBox* c : {m_enabled, m_keysOnly, m_over, m_wet})
        connect(c, &QCheckBox::toggled, this, &OnionSkinDock::apply);
    for (QSpinBox* s : {m_before, m_after, m_step})
        connect(s, &QSpinBox::valueChanged, this, &OnionSkinDock::apply);
    for (QDoubleSpinBox* s : {m_opacity, m_falloff})
        connect(s, &QDoubleSpinBox::valueChanged, this, &OnionSkinDock::apply);
    connect(m_pastTint, &QPushButton::clicked, this, [this] { pickTint(true); });
    connect(m_futureTint, &QPushButton::clicked, this, [this] { pickTint(false); });
    connect(cache, &OnionSkinCache::settingsChanged, this, &OnionSkinDock::fromSettings);
    fromSettings(cache->settings());
}

void OnionSkinDock::fromSettings(const core::OnionSkinSettings& s)
{
    m_updating = true;
    m_enabled->setChecked(s.enabled);
    m_before->setValue(s.before);
    m_after->setValue(s.after);
    m_opacity->setValue(s.opacity);
    m_falloff->setValue(s.falloff);
    m_step->setValue(s.step);
    m_keysOnly->setChecked(s.keysOnly);
    m_over->setChecked(s.over);
    m_wet->setChecked(s.wetOverlay);
    m_past = s.pastTint;
    m_future = s.futureTint;
    paintButton(m_pastTint, m_past);
    paintButton(m_futureTint, m_future);
    m_updating = false;
}

void OnionSkinDock::apply()
{
    if (m_updating)
        return;
    core::OnionSkinSettings s = m_cache->settings();
    s.enabled = m_enabled->isChecked();
    s.before = m_before->value();
    s.after = m_after->value();
    s.opacity = float(m_opacity->value());
    s.falloff = float(m_falloff->value());
    s.step = m_step->value();
    s.keysOnly = m_keysOnly->isChecked();
    s.over = m_over->isChecked();
    s.wetOverlay = m_wet->isChecked();
    s.pastTint = m_past;
    s.futureTint = m_future;
    m_cache->setSettings(s);
}

void OnionSkinDock::pickTint(bool past)
{
    const QColor c = QColorDialog::getColor(toColor(past ? m_past : m_future), this,
                                            past ? tr("Past frames' tint") : tr("Future frames' tint"));
    if (!c.isValid())
        return;
    (past ? m_past : m_future) = {float(c.redF()), float(c.greenF()), float(c.blueF())};
    apply();
}

} // namespace ug::ui
