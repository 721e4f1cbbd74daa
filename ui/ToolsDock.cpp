#include "ToolsDock.h"

#include "FootprintPreview.h"

#include <QButtonGroup>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QSettings>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ug::ui {

namespace {
QSlider* unitSlider(QWidget* parent, const QString& name)
{
    auto* s = new QSlider(Qt::Horizontal, parent);
    s->setObjectName(name);
    s->setRange(0, 100);
    return s;
}
} // namespace

ToolsDock::ToolsDock(QWidget* parent) : QDockWidget(tr("Tools"), parent)
{
    setObjectName(QStringLiteral("ToolsDock"));
    for (int t = 0; t < core::kToolCount; ++t)
        m_settings[std::size_t(t)] = core::ToolSettings::defaultsFor(core::ToolId(t));

    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(4, 4, 4, 4);
    auto* grid = new QGridLayout;
    grid->setSpacing(2);
    m_group = new QButtonGroup(this);
    m_group->setExclusive(true);
    // The painting tools; the mask tools live here too but are reached from the layers dock.
    for (int t = 0; t < core::kToolCount; ++t) {
        auto* b = new QToolButton(w);
        b->setObjectName(QStringLiteral("tool-%1").arg(QLatin1String(core::toolKey(core::ToolId(t)))));
        b->setText(core::toolName(core::ToolId(t)));
        b->setCheckable(true);
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        m_group->addButton(b, t);
        grid->addWidget(b, t / 2, t % 2);
    }
    m_group->button(0)->setChecked(true);
    connect(m_group, &QButtonGroup::idClicked, this, [this](int id) { setActiveTool(core::ToolId(id)); });
    v->addLayout(grid);

    auto* form = new QFormLayout;
    m_size = new QDoubleSpinBox(w);
    m_size->setObjectName(QStringLiteral("toolSize"));
    m_size->setRange(0.1, 200.0);
    m_size->setDecimals(1);
    m_size->setSuffix(tr(" mm"));
    form->addRow(tr("Size"), m_size);
    m_response = new QDoubleSpinBox(w);
    m_response->setObjectName(QStringLiteral("toolPressureResponse"));
    m_response->setRange(0.1, 10.0);
    m_response->setSingleStep(0.1);
    m_response->setToolTip(tr("Below 1 the tool responds to a light touch, above 1 it needs a firm one"));
    form->addRow(tr("Pressure response"), m_response);
    m_load = unitSlider(w, QStringLiteral("toolLoad"));
    m_load->setToolTip(tr("How much pigment the tool carries"));
    form->addRow(tr("Load"), m_load);
    m_water = unitSlider(w, QStringLiteral("toolWater"));
    form->addRow(tr("Water"), m_water);
    m_hardness = unitSlider(w, QStringLiteral("toolHardness"));
    form->addRow(tr("Hardness"), m_hardness);
    m_strength = unitSlider(w, QStringLiteral("toolStrength"));
    form->addRow(tr("Strength"), m_strength);
    v->addLayout(form);
    m_preview = new FootprintPreview(w);
    v->addWidget(m_preview);
    v->addStretch(1);
    setWidget(w);

    connect(m_size, &QDoubleSpinBox::valueChanged, this, &ToolsDock::readControls);
    connect(m_response, &QDoubleSpinBox::valueChanged, this, &ToolsDock::readControls);
    for (QSlider* s : {m_load, m_water, m_hardness, m_strength})
        connect(s, &QSlider::valueChanged, this, &ToolsDock::readControls);
    showSettings();
}

void ToolsDock::setActiveTool(core::ToolId tool)
{
    if (QAbstractButton* b = m_group->button(int(tool)))
        b->setChecked(true);
    if (tool == m_active)
        return;
    m_active = tool;
    showSettings();
    Q_EMIT activeToolChanged(tool);
}

void ToolsDock::setSettings(core::ToolId tool, const core::ToolSettings& settings)
{
    if (!settings.validate().isEmpty())
        return;
    m_settings[std::size_t(tool)] = settings;
    if (tool == m_active)
        showSettings();
    Q_EMIT settingsChanged(tool, settings);
}

void ToolsDock::setPigment(int paletteIndex)
{
    for (int t = 0; t < core::kToolCount; ++t) {
        core::ToolSettings s = m_settings[std::size_t(t)];
        if (s.pigment == paletteIndex)
            continue;
        s.pigment = paletteIndex;
        setSettings(core::ToolId(t), s);
    }
}

void ToolsDock::scaleSize(double factor)
{
    core::ToolSettings s = settings(m_active);
    s.sizeMm = std::clamp(s.sizeMm * factor, 0.1, 200.0);
    setSettings(m_active, s);
}

void ToolsDock::showSettings()
{
    const core::ToolSettings& s = m_settings[std::size_t(m_active)];
    m_updating = true;
    m_size->setValue(s.sizeMm);
    m_response->setValue(s.pressureResponse);
    m_load->setValue(int(std::lround(s.load * 100)));
    m_water->setValue(int(std::lround(s.water * 100)));
    m_hardness->setValue(int(std::lround(s.hardness * 100)));
    m_strength->setValue(int(std::lround(s.strength * 100)));
    m_updating = false;
    m_preview->setTool(m_active, s);
}

void ToolsDock::readControls()
{
    if (m_updating)
        return;
    core::ToolSettings s = m_settings[std::size_t(m_active)];
    s.sizeMm = m_size->value();
    s.pressureResponse = m_response->value();
    s.load = m_load->value() / 100.0;
    s.water = m_water->value() / 100.0;
    s.hardness = m_hardness->value() / 100.0;
    s.strength = m_strength->value() / 100.0;
    if (s == m_settings[std::size_t(m_active)])
        return;
    m_settings[std::size_t(m_active)] = s;
    m_preview->setTool(m_active, s);
    Q_EMIT settingsChanged(m_active, s);
}

void ToolsDock::saveSettings() const
{
    QSettings q;
    q.beginGroup(QStringLiteral("tools"));
    q.setValue(QStringLiteral("active"), QLatin1String(core::toolKey(m_active)));
    for (int t = 0; t < core::kToolCount; ++t) {
        const core::ToolSettings& s = m_settings[std::size_t(t)];
        q.beginGroup(QLatin1String(core::toolKey(core::ToolId(t))));
        q.setValue(QStringLiteral("size"), s.sizeMm);
        q.setValue(QStringLiteral("pressureResponse"), s.pressureResponse);
        q.setValue(QStringLiteral("load"), s.load);
        q.setValue(QStringLiteral("water"), s.water);
        q.setValue(QStringLiteral("hardness"), s.hardness);
        q.setValue(QStringLiteral("strength"), s.strength);
        q.endGroup();
    }
    q.endGroup();
}

void ToolsDock::restoreSettings()
{
    QSettings q;
    q.beginGroup(QStringLiteral("tools"));
    for (int t = 0; t < core::kToolCount; ++t) {
        core::ToolSettings s = m_settings[std::size_t(t)];
        q.beginGroup(QLatin1String(core::toolKey(core::ToolId(t))));
        s.sizeMm = q.value(QStringLiteral("size"), s.sizeMm).toDouble();
        s.pressureResponse = q.value(QStringLiteral("pressureResponse"), s.pressureResponse).toDouble();
        s.load = q.value(QStringLiteral("load"), s.load).toDouble();
        s.water = q.value(QStringLiteral("water"), s.water).toDouble();
        s.hardness = q.value(QStringLiteral("hardness"), s.hardness).toDouble();
        s.strength = q.value(QStringLiteral("strength"), s.strength).toDouble();
        q.endGroup();
        if (s.validate().isEmpty())
            setSettings(core::ToolId(t), s);
    }
    core::ToolId active;
    if (core::toolFromKey(q.value(QStringLiteral("active")).toString(), active))
        setActiveTool(active);
    q.endGroup();
}

} // namespace ug::ui
